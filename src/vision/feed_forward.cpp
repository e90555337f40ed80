#include "vision/feed_forward.h"

#include <algorithm>
#include <chrono>
#include <ctime>

#include <opencv2/imgproc.hpp>

#include "vision/dense_cnn.h"

namespace star::vision {

namespace {
// Milliseconds on the wall clock, or on this thread's CPU clock (which a busy
// shared machine does not inflate).
double now_ms(bool cpu) {
  if (cpu) {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double ms_since(double& t, bool cpu) {
  const double now = now_ms(cpu);
  const double ms = now - t;
  t = now;
  return ms;
}
}  // namespace

FeedForwardPass::FeedForwardPass(FeedForwardParams params, AimBasis basis, PatchClassifier* classifier)
    : params_(params),
      prep_(params.prep),
      foveator_(params.foveation),
      edges_(params.edges),
      lines_(params.lines),
      surface_(params.surface),
      saliency_(std::move(basis), params.saliency),
      maxima_(params.maxima),
      clusterer_(params.cluster),
      curve_tracer_(params.curves),
      classifier_(classifier),
      rng_(params.seed) {}

Status FeedForwardPass::run(const ImageView& frame, cv::Point2f gaze, const cv::Mat& priming, VisionOutput& out,
                            const std::vector<cv::Point2f>& attended) {
  const bool cpu = params_.thread_cpu_time;
  double t0 = now_ms(cpu);
  if (Status s = prep_.prepare(frame, prepared_); !s) return s;
  const double prep_ms = ms_since(t0, cpu);
  run_prepared(prepared_, gaze, priming, out, attended);
  out.timings.prep = prep_ms;
  out.timings.total += prep_ms;
  return Status::ok();
}

void FeedForwardPass::run_prepared(const cv::Mat& prepared, cv::Point2f gaze, const cv::Mat& priming,
                                   VisionOutput& out, const std::vector<cv::Point2f>& attended) {
  StageTimings& tm = out.timings;
  tm = StageTimings{};
  const bool cpu = params_.thread_cpu_time;
  const double start = now_ms(cpu);
  double t = start;
  fovea_source_ = prepared;
  fovea_gaze_ = gaze;
  foveated_stale_ = true;
  if (reads_foveated()) {
    foveator_.foveate(prepared, gaze, foveated_);
    foveated_stale_ = false;
  }
  tm.foveate = ms_since(t, cpu);

  edges_.detect(params_.lines_on_prepared ? prepared : foveated_, edges_mask_);
  lines_.find(edges_mask_, out.lines);
  if (params_.lines_on_prepared) surface_.split(prepared, out.lines);
  out.curves.clear();
  if (params_.trace_curves)
    curve_tracer_.trace(ImageView{prepared.data, prepared.cols, prepared.rows, static_cast<int>(prepared.step)},
                        out.curves);
  tm.edges_lines = ms_since(t, cpu);

  saliency_.compute(params_.saliency_on_prepared ? prepared : foveated_, out.saliency);
  out.saliency_scale = 0.5f * (saliency_.cell_w() + saliency_.cell_h());
  if (!priming.empty()) {
    CV_Assert(priming.type() == CV_32F);
    if (priming.size() == out.saliency.size()) {
      cv::multiply(out.saliency, priming, out.saliency);
    } else {
      cv::resize(priming, priming_small_, out.saliency.size(), 0, 0, cv::INTER_AREA);
      cv::multiply(out.saliency, priming_small_, out.saliency);
    }
  }
  tm.saliency = ms_since(t, cpu);

  maxima_.find(out.saliency, saliency_.cell_w(), saliency_.cell_h(), out.maxima);
  // Patch centres: a normal cloud around each maximum, clamped into the frame.
  out.samples.clear();
  centres_.clear();
  const float w = static_cast<float>(prepared.cols - 1), h = static_cast<float>(prepared.rows - 1);
  auto cloud = [&](cv::Point2f c, int n, int maximum) {
    for (int i = 0; i < n; ++i) {
      const float x = std::clamp(c.x + params_.sample_sigma_px * static_cast<float>(rng_.normal()), 0.f, w);
      const float y = std::clamp(c.y + params_.sample_sigma_px * static_cast<float>(rng_.normal()), 0.f, h);
      out.samples.push_back({x, y, maximum, -1, 0.f});
      centres_.emplace_back(x, y);
    }
  };
  for (size_t m = 0; m < out.maxima.size(); ++m)
    cloud({out.maxima[m].x, out.maxima[m].y}, params_.samples_per_maximum, static_cast<int>(m));
  for (const auto& a : attended)
    if (a.x >= 0 && a.y >= 0 && a.x <= w && a.y <= h) cloud(a, params_.samples_per_attended, -1);
  tm.maxima = ms_since(t, cpu);

  out.detections.clear();
  if (classifier_ != nullptr && !centres_.empty()) {
    // The main batch and the refinement's share the dense CNN's cells.
    auto* dense = dynamic_cast<DensePatchClassifier*>(classifier_);
    if (dense != nullptr) dense->begin_frame();
    classifier_->classify(params_.classify_foveated ? foveated_ : prepared, centres_, classes_, confidences_);
    for (size_t i = 0; i < out.samples.size() && i < classes_.size(); ++i) {
      out.samples[i].class_id = other_or(classes_[i], i < confidences_.size() ? confidences_[i] : 0.f);
      out.samples[i].confidence = i < confidences_.size() ? confidences_[i] : 0.f;
    }
    tm.classify = ms_since(t, cpu);
    clusterer_.cluster(out.samples, static_cast<int>(classifier_->class_names().size()),
                       classifier_->other_class(), out.detections);
    auto* vdense = dynamic_cast<DensePatchClassifier*>(verifier_);
    if (vdense != nullptr) vdense->begin_frame();
    refine(params_.classify_foveated ? foveated_ : prepared, out);
    if (vdense != nullptr) vdense->end_frame();
    if (dense != nullptr) dense->end_frame();
    tm.cluster = ms_since(t, cpu);
  }
  tm.total = now_ms(cpu) - start;
}

int FeedForwardPass::other_or(int cls, float conf) const {
  if (params_.min_class_confidence <= 0 || classifier_ == nullptr) return cls;
  const int other = classifier_->other_class();
  return cls != other && cls != 0 && conf < params_.min_class_confidence ? other : cls;
}

const cv::Mat& FeedForwardPass::foveated() const {
  if (foveated_stale_ && !fovea_source_.empty()) {
    foveator_.foveate(fovea_source_, fovea_gaze_, foveated_);
    foveated_stale_ = false;
  }
  return foveated_;
}

void FeedForwardPass::refine(const cv::Mat& image, VisionOutput& out) {
  const int n = params_.refine_samples;
  if (params_.refine_iterations <= 0 || n <= 0 || out.detections.empty()) return;
  const float w = static_cast<float>(image.cols - 1), h = static_cast<float>(image.rows - 1);
  const bool verified = verifier_ != nullptr;
  for (int it = 0; it < params_.refine_iterations; ++it) {
    // One batch for all detections, so the dense CNN shares their tiles.
    refine_centres_.clear();
    for (const auto& d : out.detections)
      for (int i = 0; i < n; ++i)
        refine_centres_.emplace_back(
            std::clamp(d.x + params_.sample_sigma_px * static_cast<float>(rng_.normal()), 0.f, w),
            std::clamp(d.y + params_.sample_sigma_px * static_cast<float>(rng_.normal()), 0.f, h));
    PatchClassifier* judge = verifier_ != nullptr ? verifier_ : classifier_;
    judge->classify(image, refine_centres_, classes_, confidences_);
    for (size_t k = 0; k < out.detections.size(); ++k) {
      Detection& d = out.detections[k];
      double sx = 0, sy = 0;
      int votes = 0;
      for (int i = 0; i < n; ++i) {
        const size_t j = k * n + i;
        if (other_or(classes_[j], confidences_[j]) != d.class_id) continue;
        sx += refine_centres_[j].x;
        sy += refine_centres_[j].y;
        ++votes;
      }
      d.votes = votes;
      d.confidence = static_cast<float>(votes) / n;
      if (votes < params_.min_votes_for(d.class_id, verified)) continue;  // dropped below
      d.x = static_cast<float>(sx / votes);
      d.y = static_cast<float>(sy / votes);
    }
    // A cluster of stray votes (the CNN errs on ~2% of "other" patches, tens per
    // frame) does not survive a second look: its fresh cloud finds too few.
    out.detections.erase(std::remove_if(out.detections.begin(), out.detections.end(),
                                        [&](const Detection& d) { return d.votes < params_.min_votes_for(d.class_id, verified); }),
                         out.detections.end());
    if (out.detections.empty()) return;
  }
}

}  // namespace star::vision
