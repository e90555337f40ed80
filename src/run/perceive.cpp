#include "run/perceive.h"

#include "vision/dense_cnn.h"
#include "core/stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "executive/priming.h"
#include "executive/game_vision.h"
#include "games/game.h"
#include "vision/classify.h"
#include "vision/feed_forward.h"

namespace star::run {

bool mostly_inside(const cv::Rect2f& b, cv::Size f) {
  cv::Rect2f inter = b & cv::Rect2f(0, 0, static_cast<float>(f.width), static_cast<float>(f.height));
  return b.area() > 0 && inter.area() >= 0.5f * b.area();
}

bool detection_matches(const LabelBox& t, const vision::Detection& d) {
  if (d.class_id != t.class_id) return false;
  if (t.class_id == 0) {  // runner: within a quarter of its height of its (torso's) centre
    const cv::Point2f c = t.centre();
    return std::hypot(d.x - c.x, d.y - c.y) <= 0.25f * t.box.height;
  }
  return t.box.contains({d.x, d.y});
}

namespace {

// What the rooftop program gives the VH from the previous frame (rooftop.yaml:
// the runner's third and a band above the platforms primed over a floor of
// 0.25, and the tWM's runner attended at its last place).
class ProgramAttention {
 public:
  explicit ProgramAttention(cv::Size size) : size_(size) { (void)priming_.init(size.width, size.height); }
  const cv::Mat& priming() const { return priming_.weights(); }
  const std::vector<cv::Point2f>& attended() const { return attended_; }
  void update(const vision::VisionOutput& out, int runner_class) {
    priming_.begin(0.25f);
    priming_.prime_rect(0, 0, size_.width / 3.0f, static_cast<float>(size_.height));
    priming_.prime_above_lines(out.lines, 90);
    // The runner: the detection nearest its last place, else the strongest in its third.
    const vision::Detection* best = nullptr;
    float best_score = 1e30f;
    for (const auto& d : out.detections) {
      if (d.class_id != runner_class || d.x > size_.width / 3.0f) continue;
      const float score = attended_.empty() ? -static_cast<float>(d.votes)
                                            : std::hypot(d.x - attended_[0].x, d.y - attended_[0].y);
      if (score < best_score) {
        best_score = score;
        best = &d;
      }
    }
    if (best != nullptr) {
      attended_.assign(1, {best->x, best->y});
      missed_ = 0;
    } else if (++missed_ > 8) {
      attended_.clear();
    }
  }

 private:
  cv::Size size_;
  executive::Priming priming_;
  std::vector<cv::Point2f> attended_;
  int missed_ = 0;
};

}  // namespace

void score_frame(const std::vector<LabelBox>& truth, const std::vector<vision::Detection>& detections, cv::Size frame,
                 int other_class, PerceiveCounts& c) {
  ++c.frames;
  for (const auto& t : truth) {
    if (!mostly_inside(t.box, frame) || t.class_id >= static_cast<int>(c.present.size())) continue;
    ++c.present[t.class_id];
    if (std::any_of(detections.begin(), detections.end(), [&](const vision::Detection& d) { return detection_matches(t, d); }))
      ++c.found[t.class_id];
  }
  for (const auto& d : detections) {
    if (d.class_id == other_class || d.class_id < 0 || d.class_id >= static_cast<int>(c.present.size())) continue;
    // A detection of a partly visible object is not false: match against every box.
    if (std::none_of(truth.begin(), truth.end(), [&](const LabelBox& t) { return detection_matches(t, d); }))
      ++c.false_positives[d.class_id];
  }
}

std::vector<Json> describe_events(const std::vector<LabelBox>& truth, const vision::VisionOutput& out, cv::Size frame,
                                  const std::vector<std::string>& names) {
  const int other = static_cast<int>(names.size()) - 1;
  std::vector<Json> events;
  for (const auto& t : truth) {
    if (!mostly_inside(t.box, frame) || t.class_id >= other) continue;
    if (std::any_of(out.detections.begin(), out.detections.end(), [&](const vision::Detection& d) { return detection_matches(t, d); }))
      continue;
    const float cx = t.class_id == 0 ? t.centre().x : t.box.x + t.box.width / 2;
    const float cy = t.class_id == 0 ? t.centre().y : t.box.y + t.box.height / 2;
    int in_box = 0, votes = 0;
    float best_conf = 0;
    for (const auto& s : out.samples) {
      if (!t.box.contains({s.x, s.y})) continue;
      ++in_box;
      if (s.class_id == t.class_id) {
        ++votes;
        best_conf = std::max(best_conf, s.confidence);
      }
    }
    float near_max = 1e9f;
    for (const auto& m : out.maxima) near_max = std::min(near_max, std::hypot(m.x - cx, m.y - cy));
    Json e{{"event", "miss"}, {"class", names[static_cast<size_t>(t.class_id)]}, {"x", cx}, {"y", cy},
           {"w", t.box.width}, {"h", t.box.height}, {"samples_in_box", in_box}, {"votes_in_box", votes},
           {"best_conf", best_conf}, {"nearest_max_px", out.maxima.empty() ? -1.f : near_max}};
    const vision::Detection* nd = nullptr;
    float nd_dist = 1e9f;
    for (const auto& d : out.detections) {
      const float dist = std::hypot(d.x - cx, d.y - cy);
      if (dist < nd_dist) { nd_dist = dist; nd = &d; }
    }
    if (nd != nullptr)
      e["nearest_det"] = {{"class", nd->class_id >= 0 && nd->class_id <= other ? names[static_cast<size_t>(nd->class_id)] : "?"},
                          {"dx", nd->x - cx}, {"dy", nd->y - cy}, {"votes", nd->votes}};
    events.push_back(std::move(e));
  }
  for (const auto& d : out.detections) {
    if (d.class_id == other || d.class_id < 0 || d.class_id > other) continue;
    if (std::any_of(truth.begin(), truth.end(), [&](const LabelBox& t) { return detection_matches(t, d); })) continue;
    Json e{{"event", "false"}, {"class", names[static_cast<size_t>(d.class_id)]}, {"x", d.x}, {"y", d.y},
           {"votes", d.votes}, {"confidence", d.confidence}};
    const LabelBox* nt = nullptr;
    float nt_dist = 1e9f;
    for (const auto& t : truth) {
      const float dist = std::hypot(t.box.x + t.box.width / 2 - d.x, t.box.y + t.box.height / 2 - d.y);
      if (dist < nt_dist) { nt_dist = dist; nt = &t; }
    }
    if (nt != nullptr)
      e["nearest_truth"] = {{"class", names[static_cast<size_t>(std::min(nt->class_id, other))]},
                            {"dx", nt->box.x + nt->box.width / 2 - d.x}, {"dy", nt->box.y + nt->box.height / 2 - d.y}};
    events.push_back(std::move(e));
  }
  return events;
}

Json perceive_report(const PerceiveCounts& c, const std::vector<std::string>& names) {
  const int other = static_cast<int>(names.size()) - 1;
  Json j;
  int fp = 0, pres = 0, found = 0;
  for (int id = 0; id < other; ++id) {
    const std::string& n = names[static_cast<size_t>(id)];
    j[n + "_rate"] = c.present[id] ? static_cast<double>(c.found[id]) / c.present[id] : 0.0;
    j[n + "_present"] = c.present[id];
    j[n + "_fp_per_frame"] = static_cast<double>(c.false_positives[id]) / std::max(1, c.frames);
    fp += c.false_positives[id];
    if (id > 0) {
      pres += c.present[id];
      found += c.found[id];
    }
  }
  j["object_rate"] = pres ? static_cast<double>(found) / pres : 0.0;
  j["false_positives_per_frame"] = static_cast<double>(fp) / std::max(1, c.frames);
  return j;
}

Result<Json> perceive(const PerceiveOptions& o) {
  if (o.player != "oracle" && o.player != "agent")
    return Status::error("--player: '" + o.player + "' (expected oracle or agent)");
  if (o.player == "agent" && o.attention != "agent")
    return Status::error("--player agent: needs --attention agent (got " + o.attention + ")");
  if (o.attention == "agent") return perceive_with_agent(o);
  if (o.attention != "program")
    return Status::error("--attention: '" + o.attention + "' (expected agent or program)");
  auto names = classifier_classes(o.game);
  if (!names) return names.status();
  if (o.frames < 1) return Status::error("--frames: " + std::to_string(o.frames) + " (expected >= 1)");
  auto game_r = make_game(o.game);
  if (!game_r) return game_r.status();
  Game& game = *game_r.value();
  const std::string clf_path = o.classifier_path.empty() ? vision::default_classifier_path(o.game) : o.classifier_path;
  auto net = vision::CnnPatchClassifier::load(clf_path, names.value());
  if (!net) return net.status();
  // The agent's evaluator: the dense CNN (same outputs on the 4-px lattice).
  auto clf = vision::DensePatchClassifier::create((*net)->config(), (*net)->weights());
  if (!clf) return Status::error(clf_path + ": " + clf.message());
  const std::string basis_path = o.basis_path.empty() ? vision::default_basis_path(o.game) : o.basis_path;
  auto basis = vision::load_aim_basis(basis_path);
  if (!basis) return basis.status();
  const int k = static_cast<int>(names->size()), other = k - 1;
  // One pass per gaze rule, so each keeps its own sampling stream.
  // The agent's frame geometry for this game (unicorn: 512x512, bandwidth 50; executive/game_vision.h).
  const vision::FeedForwardParams vparams = executive::game_vision_params(o.game);
  vision::FeedForwardPass pass_start(vparams, basis.value(), clf.value().get());
  vision::FeedForwardPass pass_obst(vparams, basis.value(), clf.value().get());
  const std::string verifier_path = o.verifier_path.empty() ? vision::default_verifier_path(o.game) : o.verifier_path;
  std::unique_ptr<vision::PatchClassifier> verifier;
  if (!verifier_path.empty() && verifier_path != "none") {
    auto v = vision::load_verifier(verifier_path, clf.value()->class_names());
    if (!v) return v.status();
    verifier = std::move(v.value());
    pass_start.set_verifier(verifier.get());
    pass_obst.set_verifier(verifier.get());
  }
  vision::FramePrep prep(vparams.prep);
  RgbImage frame(game.frame_width(), game.frame_height());
  GroundTruth truth;
  std::vector<LabelBox> boxes;
  vision::VisionOutput out;
  PerceiveCounts start_c(k), obst_c(k);
  std::vector<double> total_ms, classify_ms, patches;
  int done = 0;
  uint32_t seed = o.seed_base;
  const cv::Size psize = prep.params().output;
  const bool gaze_independent =
      !vparams.classify_foveated && vparams.saliency_on_prepared && vparams.lines_on_prepared;
  while (done < o.frames) {
    game.reset(seed);
    ProgramAttention att_start(psize), att_obst(psize);
    auto player = make_truth_player(o.game, true);
    player->reset();
    const int64_t max_ticks = static_cast<int64_t>(o.max_game_seconds / game.tick_seconds());
    while (!game.over() && game.ticks() < max_ticks && done < o.frames) {
      game.truth(truth);
      game.step(player->act(truth, game.ticks() * game.tick_seconds()));
      if (game.over() || game.ticks() % o.frame_stride != 0) continue;
      game.truth(truth);
      game.render(frame.view());
      prepared_label_boxes(truth, prep, frame.view(), other, boxes);
      // Gaze 1: the START rule.
      const cv::Point2f start_gaze(psize.width / 3.0f, psize.height / 2.0f);
      if (Status s = pass_start.run(frame.view(), start_gaze, att_start.priming(), out, att_start.attended()); !s)
        return s;
      att_start.update(out, 0);
      score_frame(boxes, out.detections, psize, other, start_c);
      total_ms.push_back(out.timings.total);
      classify_ms.push_back(out.timings.classify);
      patches.push_back(static_cast<double>(out.samples.size()));
      // Gaze 2: the nearest crate or bomb ahead of the runner. When no stage that
      // finds objects reads the foveated frame, the gaze changes nothing: the
      // start rule's counts stand for both.
      if (!gaze_independent) {
        cv::Point2f obst_gaze = start_gaze;
        float runner_x = -1e9f, best = 1e9f;
        for (const auto& b : boxes)
          if (b.class_id == 0) runner_x = b.box.x + b.box.width / 2;
        for (const auto& b : boxes) {
          const float cx = b.box.x + b.box.width / 2;
          if (b.class_id != 0 && cx > runner_x && cx < best && cx < psize.width) {
            best = cx;
            obst_gaze = {cx, b.box.y + b.box.height / 2};
          }
        }
        if (Status s = pass_obst.run(frame.view(), obst_gaze, att_obst.priming(), out, att_obst.attended()); !s)
          return s;
        att_obst.update(out, 0);
      }
      score_frame(boxes, out.detections, psize, other, obst_c);
      ++done;
      if (o.progress && (done % 50 == 0 || done == o.frames)) o.progress(done, o.frames);
    }
    ++seed;
  }
  // Time per batch of 500 patches on a real foveated frame.
  std::vector<cv::Point2f> centres;
  Rng rng(7);
  for (int i = 0; i < 500; ++i)
    centres.emplace_back(static_cast<float>(rng.uniform(0, psize.width)), static_cast<float>(rng.uniform(0, psize.height)));
  std::vector<int> cls;
  std::vector<float> conf;
  std::vector<double> batch_ms;
  for (int r = 0; r < 30; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    clf.value()->classify(pass_start.foveated(), centres, cls, conf);
    batch_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }

  auto report = [&](const PerceiveCounts& c) { return perceive_report(c, names.value()); };
  Json j;
  j["game"] = o.game;
  j["attention"] = o.attention;
  j["frames"] = done;
  j["seeds"] = std::to_string(o.seed_base) + "-" + std::to_string(seed - 1);
  j["classifier"] = clf_path;
  j["verifier"] = verifier ? verifier_path : "none";
  j["gaze_start"] = report(start_c);
  j["gaze_obstacle"] = report(obst_c);
  j["gaze_independent"] = gaze_independent;
  j["pass_ms_median"] = median_of(total_ms);
  j["pass_ms_p99"] = percentile_of(total_ms, 0.99);
  j["classify_ms_median"] = median_of(classify_ms);
  j["patches_per_frame_median"] = median_of(patches);
  j["classify_500_patches_ms"] = median_of(batch_ms);
  return j;
}

}  // namespace star::run
