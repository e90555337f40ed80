#include "agent/star_rt.h"

#include "vision/dense_cnn.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "core/paths.h"
#include "executive/game_vision.h"
#include "executive/primitive_sets.h"
#include "memory/method_store.h"

namespace star::agent {

namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Copies `src` into `dst` keeping at most `cap` items, so a blackboard vector
// whose capacity is `cap` never reallocates.
template <class T>
void copy_capped(const std::vector<T>& src, std::vector<T>& dst, int cap) {
  const size_t n = std::min(src.size(), static_cast<size_t>(cap));
  dst.assign(src.begin(), src.begin() + static_cast<long>(n));
}

Status need_file(const std::string& what, const std::string& path, const std::string& how) {
  if (std::filesystem::is_regular_file(path)) return Status::ok();
  return Status::error("star-rt: missing " + what + " " + path + " (expected " + how + ")");
}

}  // namespace

executive::JumpModel rescale_jump_model(const executive::JumpModel& m, double sx, double sy) {
  executive::JumpModel r = m;
  r.gravity_px_s2 = m.gravity_px_s2 * sy;
  r.rise_px_s = m.rise_px_s * sy;
  r.early_rise_px_s = m.early_rise_px_s * sy;
  r.release_px_s = m.release_px_s * sy;
  r.early_release_px_s = m.early_release_px_s * sy;
  r.max_fall_px_s = m.max_fall_px_s * sy;
  // hold limit = k * speed: speed is horizontal, so k is per x pixel.
  r.limit_s_per_px_s = m.limit_s_per_px_s / sx;
  for (double& c : r.height_vs_press) c *= sy;
  r.height_vs_speed[0] = m.height_vs_speed[0] * sy;
  r.height_vs_speed[1] = m.height_vs_speed[1] * sy / sx;
  r.rms_px = m.rms_px * sy;
  return r;
}

Result<std::unique_ptr<StarRt>> make_star_rt(const StarRtConfig& config) {
  std::unique_ptr<StarRt> a(new StarRt());
  a->config_ = config;
  StarRtConfig& c = a->config_;
  if (c.data_dir.empty()) c.data_dir = default_data_dir();
  if (c.task.empty()) c.task = c.game;
  const std::string models = c.data_dir + "/models/" + c.game + "/";
  if (c.basis_path.empty()) c.basis_path = models + "aim_basis.bin";
  if (c.classifier_path.empty()) c.classifier_path = models + "classifier.bin";
  if (c.jump_model_path.empty()) c.jump_model_path = models + "jump_model.json";
  if (c.programs_dir.empty()) c.programs_dir = c.data_dir + "/programs";
  // Per-game geometry (executive/game_vision.h; e.g. unicorn's square 512x512
  // frame, its jump model's frame and its 50 px bandwidth), unless set already.
  // Games on the defaults keep whatever the caller set.
  if (const executive::GameVision g = executive::game_vision(c.game); !(g == executive::GameVision{})) {
    if (c.vision.prep.output == vision::FramePrepParams{}.output) executive::apply_game_vision(g, c.vision, &c.parameters);
    if (c.model_frame_w == StarRtConfig{}.model_frame_w && c.model_frame_h == StarRtConfig{}.model_frame_h) {
      c.model_frame_w = g.model_frame_w;
      c.model_frame_h = g.model_frame_h;
    }
  }
  const cv::Size out = c.vision.prep.output;
  if (out.width < 64 || out.height < 64)
    return Status::error("star-rt: prepared frame " + std::to_string(out.width) + "x" + std::to_string(out.height) +
                         " (expected at least 64x64)");
  if (c.model_frame_w <= 0 || c.model_frame_h <= 0)
    return Status::error("star-rt: model frame " + std::to_string(c.model_frame_w) + "x" +
                         std::to_string(c.model_frame_h) + " (expected a positive size)");

  // The program first: it is the cheapest to check and names the game's primitives.
  auto reg = executive::make_registry(c.game);
  if (!reg) return reg.status();
  a->registry_ = std::move(reg.value());
  memory::MethodStore store;
  if (Status s = store.open(c.programs_dir); !s) return s;
  if (Status s = a->vte_.load(c.task, store, executive::make_task_binding(c.game, out.width, out.height, c.parameters));
      !s)
    return s;

  if (Status s = need_file("AIM basis", c.basis_path, "a file written by star-rt train basis"); !s) return s;
  auto basis = vision::load_aim_basis(c.basis_path);
  if (!basis) return basis.status();

  if (Status s = need_file("jump model", c.jump_model_path, "a file written by star-rt train jumps"); !s) return s;
  auto jm = executive::load_jump_model(c.jump_model_path);
  if (!jm) return jm.status();
  a->jump_model_ = rescale_jump_model(jm.value(), double(out.width) / c.model_frame_w,
                                      double(out.height) / c.model_frame_h);

  if (c.classifier) {
    a->classifier_ = c.classifier;
  } else {
    if (Status s = need_file("classifier", c.classifier_path, "a file written by star-rt train classifier"); !s)
      return s;
    auto cls = vision::load_dense_patch_classifier(c.classifier_path);
    if (!cls) return cls.status();
    a->classifier_ = std::shared_ptr<vision::PatchClassifier>(std::move(cls.value()));
  }
  vision::PatchClassifier* used = a->classifier_.get();
  if (c.cache_cell_px > 0) {
    a->cache_ = std::make_unique<CachingPatchClassifier>(*a->classifier_, c.cache_cell_px);
    used = a->cache_.get();
  }
  a->prep_ = vision::FramePrep(c.vision.prep);
  // The shipped verifier pairs with the shipped classifier: a classifier object
  // handed in (tests, tools) refines alone unless a verifier path is named.
  if (c.verifier_path.empty() && !c.classifier && std::filesystem::exists(models + "verifier.bin"))
    c.verifier_path = models + "verifier.bin";
  if (!c.verifier_path.empty() && c.verifier_path != "none") {
    if (Status s = need_file("verifier", c.verifier_path, "a file written by star-rt train classifier"); !s) return s;
    auto v = vision::load_verifier(c.verifier_path, a->classifier_->class_names());
    if (!v) return v.status();
    a->verifier_ = std::move(v.value());
  }
  a->pass_ = std::make_unique<vision::FeedForwardPass>(c.vision, std::move(basis.value()), used);
  a->pass_->set_verifier(a->verifier_.get());
  if (Status s = a->mem_.init(out.width, out.height); !s) return s;
  a->reset();
  return a;
}

StarRt::~StarRt() = default;

void StarRt::reset() {
  executive::ExecutionContext ctx = mem_.context(0, 1.0 / 60);
  vte_.reset(ctx);
  mem_.blackboard.clear();
  mem_.gaze_x = mem_.width / 3.0f;
  mem_.gaze_y = mem_.height / 2.0f;
  mem_.external.speed.init(config_.parameters.speed_frames);
  mem_.external.tracker.reset();
  mem_.external.pull.reset();
  pass_->reset();
  decision_ = executive::FrameDecision{};
  timings_ = StepTimings{};
  keys_.reset();
  first_ = true;
  frame_ = nullptr;
}

Status StarRt::load_new_frame(executive::ExecutionContext&) {
  if (frame_ == nullptr) return Status::error("load_new_frame: no frame (called outside StarRt::step)");
  const double t = now_ms();
  Status s = prep_.prepare(frame_->image, prepared_);
  timings_.prep = now_ms() - t;
  return s;
}

// The tWM's temporally consistent detections, attended where they should be
// now: the runner at its last place (the camera keeps it still in x), tracked
// objects moved by the last frame's scroll. AIM alone put no maximum near the
// runner in a fifth of the frames, even with its third primed (facade
// windows are more salient than it).
const std::vector<cv::Point2f>& StarRt::attended(const memory::ActiveScriptNotepad& pad) {
  attended_.clear();
  const memory::SceneEstimate& s = pad.scene;
  if (s.runner_known && s.frames_since_runner <= 30) attended_.emplace_back(s.runner_x, s.runner_y);
  for (const auto& t : pad.objects)
    if (t.seen >= 2 && t.missed <= 2) attended_.emplace_back(t.x + s.frame_dx, t.y);
  return attended_;
}

Status StarRt::feed_forward_pass(executive::ExecutionContext& ctx) {
  if (prepared_.empty()) return Status::error("feed_forward_pass: no prepared frame (LOAD NEW FRAME must come first)");
  const cv::Mat& weights = config_.priming && ctx.priming && ctx.priming->active() ? ctx.priming->weights() : cv::Mat();
  const bool own_pass = !config_.vision_source || config_.vision_source->amends_pass();
  if (own_pass)
    pass_->run_prepared(prepared_, cv::Point2f(ctx.gaze_x, ctx.gaze_y), weights, vout_, attended(*ctx.notepad));
  if (config_.vision_source)
    config_.vision_source->perceive(prepared_, cv::Point2f(ctx.gaze_x, ctx.gaze_y), vout_);
  const auto& t = vout_.timings;
  timings_.foveate = t.foveate;
  timings_.lines = t.edges_lines;
  timings_.saliency = t.saliency;
  timings_.maxima = t.maxima;
  timings_.classify = t.classify;
  timings_.cluster = t.cluster;
  timings_.patches = static_cast<int>(vout_.samples.size());
  timings_.patches_classified = cache_ ? cache_->last_classified() : timings_.patches;

  // The vWM blackboard: this frame's attentional sample.
  memory::Blackboard& bb = *ctx.blackboard;
  bb.frame_index = frame_ ? frame_->index : bb.frame_index + 1;
  bb.time_s = ctx.now_s;
  bb.width = prepared_.cols;
  bb.height = prepared_.rows;
  bb.gaze_x = ctx.gaze_x;
  bb.gaze_y = ctx.gaze_y;
  copy_capped(vout_.lines, bb.lines, memory::Blackboard::kMaxLines);
  if (config_.vision.trace_curves && own_pass && !(config_.vision_source && config_.vision_source->gives_lines())) {
    // The paper's curve approximation for curved platforms: each traced top,
    // left to right, as a chain of segments (consecutive ones share a point).
    bb.lines.clear();
    for (const auto& c : vout_.curves)
      for (size_t i = 0; i + 1 < c.top.size() && bb.lines.size() < static_cast<size_t>(memory::Blackboard::kMaxLines); ++i)
        if (c.top[i + 1].x > c.top[i].x)
          bb.lines.push_back({c.top[i].x, c.top[i].y, c.top[i + 1].x, c.top[i + 1].y});
  }
  copy_capped(vout_.maxima, bb.maxima, memory::Blackboard::kMaxMaxima);
  copy_capped(vout_.detections, bb.detections, memory::Blackboard::kMaxDetections);
  ctx.saliency = vout_.saliency;  // shares the buffer (no copy)
  return Status::ok();
}

AgentDecision StarRt::step(const Frame& frame) {
  const double t0 = now_ms();
  timings_ = StepTimings{};
  frame_ = &frame;
  const double dt = first_ ? 1.0 / 60 : std::max(1e-6, frame.time_s - last_time_s_);
  first_ = false;
  last_time_s_ = frame.time_s;

  executive::ExecutionContext ctx = mem_.context(frame.time_s, dt);
  ctx.jump_model = &jump_model_;
  ctx.perception = this;
  ctx.latency_s = config_.latency_s;
  decision_ = vte_.step(ctx);
  mem_.keep(decision_);
  frame_ = nullptr;

  AgentDecision out;
  keys_.convert(decision_.keys, decision_.jumped, mem_.notepad.key.key, decision_.press_s, frame.time_s, out,
                decision_.press_delay_s);
  timings_.total = now_ms() - t0;
  const double vision = timings_.prep + timings_.foveate + timings_.lines + timings_.saliency + timings_.maxima +
                        timings_.classify + timings_.cluster;
  timings_.executive = std::max(0.0, timings_.total - vision);
  return out;
}

Json StarRt::last_timings() const {
  Json j;
  j["prep"] = timings_.prep;
  j["foveate"] = timings_.foveate;
  j["lines"] = timings_.lines;
  j["saliency"] = timings_.saliency;
  j["maxima"] = timings_.maxima;
  j["classify"] = timings_.classify;
  j["cluster"] = timings_.cluster;
  j["executive"] = timings_.executive;
  j["total"] = timings_.total;
  return j;
}

}  // namespace star::agent
