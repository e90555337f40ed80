// star-rt bench vision: times the feed-forward pass, stage by stage, on one
// thread over frames of real play (the play rhythm of `train basis`).
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include <opencv2/imgproc.hpp>

#include "cli/command.h"
#include "core/stats.h"
#include "executive/game_vision.h"
#include "vision/dense_cnn.h"
#include "core/image_io.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "tools/train_basis.h"
#include "vision/classify.h"
#include "vision/feed_forward.h"

namespace {
struct Options {
  std::string game = "rooftop";
  int frames = 500;
  uint64_t seed = 1000;
  std::string basis, classifier, verifier;
  bool no_classifier = false;
  std::string dump;
  bool cpu_time = false;
  bool compare_lines = false;
  bool json = false;
};

struct Series {
  const char* name;
  std::vector<double> ms;
};

star::Json summary(std::vector<double> v) {
  auto q = [&](double f) { return f == 0.5 ? star::median_of(v) : star::percentile_of(v, f); };
  star::Json j;
  j["median_ms"] = q(0.5);
  j["p99_ms"] = q(0.99);
  j["max_ms"] = star::percentile_of(v, 1.0);
  return j;
}

double thread_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// How one line finder's segments match the frame's true platform tops (roofs,
// hallway floors and ceilings) in prepared pixels: a top counts when at least
// min_length px of it are inside the frame; it is found when a flat segment
// lies within 2 px of it over 80% of its visible length. A flat segment near
// no top is "other" (skyline, facade and hallway edges: real edges, not
// platforms); vertical ones have no truth to compare with and are counted.
struct LineScore {
  long tops = 0, found = 0, ends = 0, flat = 0, flat_other = 0, vertical = 0, sloped = 0;
  double end_error_px = 0;
  std::vector<double> ms;
  // Per top, in order: found, and the summed error and number of its ends
  // inside the frame (to compare finders on the tops that both find).
  std::vector<char> top_found;
  std::vector<double> top_error;
  std::vector<int> top_ends;
};

void score_lines(const std::vector<star::vision::LineSegment>& lines, const star::GroundTruth& gt,
                 const star::vision::FramePrep& prep, const star::ImageView& frame, cv::Size size, float min_length,
                 LineScore& sc) {
  struct Top {
    float x0, x1, y;
    bool end0, end1;  // the end is inside the frame
  };
  std::vector<Top> tops;
  for (const auto& s : gt.surfaces) {
    if (s.top.size() != 2 || s.top[0].second != s.top[1].second) continue;
    const cv::Point2f a = prep.to_prepared({float(s.top[0].first), float(s.top[0].second)}, frame);
    const cv::Point2f b = prep.to_prepared({float(s.top[1].first), float(s.top[1].second)}, frame);
    const float x0 = std::max(0.f, a.x), x1 = std::min(float(size.width - 1), b.x);
    if (x1 - x0 < min_length || a.y < 2 || a.y > float(size.height - 3)) continue;
    tops.push_back({x0, x1, a.y, a.x > 3, b.x < float(size.width - 4)});
  }
  auto flat = [](const star::vision::LineSegment& l) { return std::abs(l.y2 - l.y1) <= 0.1f * (l.x2 - l.x1); };
  auto overlap = [](const star::vision::LineSegment& l, const Top& t) { return std::min(l.x2, t.x1) - std::max(l.x1, t.x0); };
  auto mid_y = [](const star::vision::LineSegment& l) { return 0.5f * (l.y1 + l.y2); };
  for (const Top& t : tops) {
    ++sc.tops;
    const star::vision::LineSegment* best = nullptr;
    for (const auto& l : lines)
      if (flat(l) && std::abs(mid_y(l) - t.y) <= 2 && overlap(l, t) >= 0.8f * (t.x1 - t.x0) &&
          (!best || overlap(l, t) > overlap(*best, t)))
        best = &l;
    sc.top_found.push_back(best != nullptr);
    sc.top_error.push_back(0);
    sc.top_ends.push_back(0);
    if (!best) continue;
    ++sc.found;
    if (t.end0) { sc.top_error.back() += std::abs(best->x1 - t.x0); ++sc.top_ends.back(); }
    if (t.end1) { sc.top_error.back() += std::abs(best->x2 - t.x1); ++sc.top_ends.back(); }
    sc.end_error_px += sc.top_error.back();
    sc.ends += sc.top_ends.back();
  }
  for (const auto& l : lines) {
    if (std::abs(l.x2 - l.x1) < 0.5f) { ++sc.vertical; continue; }
    if (!flat(l)) { ++sc.sloped; continue; }
    ++sc.flat;
    bool near = false;
    for (const Top& t : tops) near = near || (std::abs(mid_y(l) - t.y) <= 2 && overlap(l, t) > 0);
    sc.flat_other += !near;
  }
}

star::Json line_json(const LineScore& s, double n) {
  star::Json j;
  j["tops"] = s.tops;
  j["found_rate"] = s.tops ? static_cast<double>(s.found) / s.tops : 0.0;
  j["mean_end_error_px"] = s.ends ? s.end_error_px / s.ends : 0.0;
  j["flat_per_frame"] = s.flat / n;
  j["flat_not_a_top_per_frame"] = s.flat_other / n;
  j["vertical_per_frame"] = s.vertical / n;
  j["sloped_per_frame"] = s.sloped / n;
  j["median_ms"] = star::median_of(s.ms);
  j["p99_ms"] = star::percentile_of(s.ms, 0.99);
  return j;
}

star::Status run_bench(const Options& o) {
  using namespace star;
  // One thread, as the budget says: OpenCV's own parallel loops (resize,
  // connected components) would otherwise spread a stage over the cores and,
  // on the thread CPU clock, hide that work.
  cv::setNumThreads(1);
  if (o.frames < 1) return Status::error("--frames: " + std::to_string(o.frames) + " (expected >= 1)");
  auto made = make_game(o.game);
  if (!made) return made.status();
  const std::string basis_path = o.basis.empty() ? vision::default_basis_path(o.game) : o.basis;
  auto basis = vision::load_aim_basis(basis_path);
  if (!basis) return basis.status();
  std::unique_ptr<vision::PatchClassifier> cls;
  std::string cls_note;
  if (!o.no_classifier) {
    const std::string path = o.classifier.empty() ? vision::default_classifier_path(o.game) : o.classifier;
    if (std::filesystem::exists(path)) {
      auto c = vision::load_dense_patch_classifier(path);
      if (!c) return c.status();
      cls = std::move(c.value());
      cls_note = path;
    } else {
      cls_note = "none: " + path + " not found (classify and cluster not timed)";
    }
  } else {
    cls_note = "none: --no-classifier";
  }
  // The refinement's verifier (FeedForwardPass::set_verifier), as the agent loads it.
  std::unique_ptr<vision::PatchClassifier> verifier;
  std::string verifier_note = "none";
  if (cls && o.verifier != "none") {
    const std::string path = o.verifier.empty() ? vision::default_verifier_path(o.game) : o.verifier;
    if (!path.empty()) {
      auto v = vision::load_verifier(path, cls->class_names());
      if (!v) return v.status();
      verifier = std::move(v.value());
      verifier_note = path;
    }
  }
  // Frames first, so the timed loop measures only the pass.
  std::vector<RgbImage> frames;
  std::vector<GroundTruth> truths;
  frames.reserve(static_cast<size_t>(o.frames));
  Game& game = **made;
  auto played = tools::play_frames(game, o.seed, o.frames, tools::PlayRhythm{},
                                   [&](const ImageView& f, uint64_t, int64_t) {
    if (o.compare_lines) {
      truths.emplace_back();
      game.truth(truths.back());
    }
    RgbImage img(f.width, f.height);
    for (int y = 0; y < f.height; ++y) std::copy(f.row(y), f.row(y) + 3 * f.width, img.pixels.data() + 3L * y * f.width);
    frames.push_back(std::move(img));
  });
  if (!played) return played.status();

  // The game's own geometry and clustering, as the agent and perceive run it.
  vision::FeedForwardParams params = executive::game_vision_params(o.game);
  params.thread_cpu_time = o.cpu_time;
  vision::FeedForwardPass pass(params, basis.value(), cls.get());
  pass.set_verifier(verifier.get());
  vision::VisionOutput out;
  // The paper's resting gaze: a third of the width, half the height.
  const cv::Point2f gaze(static_cast<float>(params.prep.output.width) / 3.f, static_cast<float>(params.prep.output.height) / 2.f);
  Series s[] = {{"prep", {}}, {"foveate", {}}, {"edges_lines", {}}, {"saliency", {}}, {"maxima", {}},
                {"classify", {}}, {"cluster", {}}, {"total", {}}};
  double maxima = 0, samples = 0, lines = 0, detections = 0;
  const auto* dense = dynamic_cast<const vision::DensePatchClassifier*>(cls.get());
  vision::DensePatchClassifier::Work work0;
  for (int warm = 0; warm < 3; ++warm)  // first frames allocate
    if (Status st = pass.run(frames[0].view(), gaze, cv::Mat(), out); !st) return st;
  if (dense != nullptr) work0 = dense->work();
  for (auto& f : frames) {
    if (Status st = pass.run(f.view(), gaze, cv::Mat(), out); !st) return st;
    const auto& t = out.timings;
    const double v[] = {t.prep, t.foveate, t.edges_lines, t.saliency, t.maxima, t.classify, t.cluster, t.total};
    for (int i = 0; i < 8; ++i) s[i].ms.push_back(v[i]);
    maxima += static_cast<double>(out.maxima.size());
    samples += static_cast<double>(out.samples.size());
    lines += static_cast<double>(out.lines.size());
    detections += static_cast<double>(out.detections.size());
  }
  if (!o.dump.empty()) {
    // The last frame for a look: foveated frame with lines (green), maxima
    // (red), detections (yellow), above the saliency map scaled to its size.
    const cv::Mat& f = pass.foveated();
    cv::Mat canvas(f.rows * 2, f.cols, CV_8UC3);
    f.copyTo(canvas(cv::Rect(0, 0, f.cols, f.rows)));
    for (const auto& l : out.lines)
      cv::line(canvas, {cvRound(l.x1), cvRound(l.y1)}, {cvRound(l.x2), cvRound(l.y2)}, {0, 255, 0}, 1);
    for (const auto& m : out.maxima) cv::circle(canvas, {cvRound(m.x), cvRound(m.y)}, 3, {255, 0, 0}, cv::FILLED);
    for (const auto& d : out.detections) cv::circle(canvas, {cvRound(d.x), cvRound(d.y)}, 8, {255, 255, 0}, 2);
    cv::Mat norm, big, grey;
    cv::normalize(out.saliency, norm, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::resize(norm, big, f.size(), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(big, grey, cv::COLOR_GRAY2RGB);
    grey.copyTo(canvas(cv::Rect(0, f.rows, f.cols, f.rows)));
    ImageView v{canvas.data, canvas.cols, canvas.rows, static_cast<int>(canvas.step)};
    if (Status st = write_png(o.dump, v); !st) return st;
  }
  Json j;
  j["game"] = o.game;
  j["frames"] = o.frames;
  j["seeds"] = played.value();
  j["threads"] = 1;
  j["clock"] = o.cpu_time ? "thread CPU time" : "wall clock";
  j["basis"] = basis_path;
  j["basis_K"] = basis->count;
  j["basis_patch"] = basis->patch;
  j["classifier"] = cls_note;
  j["verifier"] = verifier_note;
  for (auto& x : s) j["stages"][x.name] = summary(x.ms);
  const double n = static_cast<double>(o.frames);
  j["mean_per_frame"] = {{"maxima", maxima / n}, {"samples", samples / n}, {"lines", lines / n}, {"detections", detections / n}};
  if (dense != nullptr) {  // the dense CNN's work: patches, distinct corners, pool2 (4 px) and pool1 (2 px) cells computed
    const auto& w = dense->work();
    auto per = [&](long a, long b) { return static_cast<double>(a - b) / n; };
    j["cnn_per_frame"] = {{"calls", per(w.calls, work0.calls)},
                          {"patches", per(w.patches, work0.patches)},
                          {"distinct_patches", per(w.distinct, work0.distinct)},
                          {"pool2_cells", per(w.cells2, work0.cells2)},
                          {"pool1_cells", per(w.cells1, work0.cells1)}};
  }

  if (o.compare_lines) {
    // Every line finder on the same edge masks (those the pass reads), against
    // the truth; the edge detector is timed once, and each finder's time is
    // given alone and with the edges' (the pass's edges_lines stage).
    vision::FramePrep prep(params.prep);
    vision::EdgeDetector edges(params.edges);
    struct Finder {
      const char* name;
      vision::LineMethod method;
      std::unique_ptr<vision::LineFinder> finder;
      LineScore score;
      std::vector<vision::LineSegment> lines;
    };
    Finder finders[] = {{"hough", vision::LineMethod::Hough, nullptr, {}, {}},
                        {"axis_runs", vision::LineMethod::AxisRuns, nullptr, {}, {}},
                        {"grow", vision::LineMethod::Grow, nullptr, {}, {}}};
    for (auto& f : finders) {
      vision::LineParams lp = params.lines;
      lp.method = f.method;
      f.finder = std::make_unique<vision::LineFinder>(lp);
    }
    std::vector<double> edge_ms;
    cv::Mat prepared, mask;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (Status st = prep.prepare(frames[i].view(), prepared); !st) return st;
      double t = thread_ms();
      edges.detect(prepared, mask);
      edge_ms.push_back(thread_ms() - t);
      for (auto& f : finders) {
        t = thread_ms();
        f.finder->find(mask, f.lines);
        f.score.ms.push_back(thread_ms() - t);
        score_lines(f.lines, truths[i], prep, frames[i].view(), prepared.size(), params.lines.min_length, f.score);
      }
    }
    j["lines_compared"]["edges_median_ms"] = star::median_of(edge_ms);
    j["lines_compared"]["default"] = params.lines.method == vision::LineMethod::Grow    ? "grow"
                                     : params.lines.method == vision::LineMethod::Hough ? "hough"
                                                                                        : "axis_runs";
    for (auto& f : finders) {
      std::vector<double> both(edge_ms.size());
      for (size_t i = 0; i < both.size(); ++i) both[i] = edge_ms[i] + f.score.ms[i];
      Json fj = line_json(f.score, n);
      fj["edges_lines_median_ms"] = star::median_of(both);
      // The mean end error over the tops that Hough finds as well: a finder
      // that finds more tops is otherwise judged on harder ones.
      const LineScore& h = finders[0].score;
      double err = 0, found = 0;
      long ends = 0;
      for (size_t k = 0; k < f.score.top_found.size(); ++k)
        if (f.score.top_found[k] && h.top_found[k]) {
          err += f.score.top_error[k];
          ends += f.score.top_ends[k];
          ++found;
        }
      fj["tops_found_with_hough"] = found;
      fj["mean_end_error_on_hough_found_px"] = ends ? err / static_cast<double>(ends) : 0.0;
      j["lines_compared"][f.name] = fj;
    }
  }
  cli::print_result(j, o.json);
  return Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* group = star::cli::group(root, "bench", "time the agent's parts");
  auto* cmd = group->add_subcommand("vision", "median and p99 time of each feed-forward stage, one thread");
  cmd->add_option("--game", opt->game, "game")->default_val("rooftop");
  cmd->add_option("--frames", opt->frames, "frames of real play timed")->default_val(opt->frames);
  cmd->add_option("--seed", opt->seed, "first game seed")->default_val(opt->seed);
  cmd->add_option("--basis", opt->basis, "AIM basis (default data/models/<game>/aim_basis.bin)");
  cmd->add_option("--classifier", opt->classifier, "patch CNN (default data/models/<game>/classifier.bin)");
  cmd->add_option("--verifier", opt->verifier,
                  "the refinement's verifier CNN (default data/models/<game>/verifier.bin if present; none: no verifier)");
  cmd->add_flag("--no-classifier", opt->no_classifier, "time the stages without the CNN");
  cmd->add_flag("--cpu-time", opt->cpu_time, "time on the thread's CPU clock (for a busy shared machine)");
  cmd->add_flag("--compare-lines", opt->compare_lines,
                "every line finder (Hough, axis runs, grow) on the same masks against the true platform tops");
  cmd->add_option("--dump", opt->dump, "write the last frame's lines, maxima and saliency map as PNG");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return run_bench(*opt); }; });
}
STAR_REGISTER_COMMAND("bench_vision", reg);
}  // namespace
