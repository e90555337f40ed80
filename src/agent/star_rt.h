// StarRt: the STAR-RT agent (DESIGN.md section 1, the paper's Figure 2b) as a
// FrameAgent. One step(frame) runs the vTE's Cognitive Program over this frame;
// the program's LOAD NEW FRAME and FEED-FORWARD PASS call back into the agent
// (executive::Perception), which prepares the frame (1024x256), runs the VH
// pass at the context's gaze with the vAE's priming weights and writes the
// blackboard. The FrameDecision then becomes key events: a planned jump is one
// press(Jump, press_s), so the release is timed by the runner to the tick, and
// any other change of the held keys is a down or up event.
//
// Every agent-side coordinate (gaze, lines, detections, jump model) is in
// prepared-frame pixels. The agent sees only pixels: src/agent never includes a
// game header (the CMake target does not link star_games).
#pragma once
#include <memory>
#include <string>

#include "agent/frame_agent.h"
#include "agent/key_events.h"
#include "agent/patch_cache.h"
#include "agent/vision_source.h"
#include "core/status.h"
#include "executive/context.h"
#include "executive/jump_model.h"
#include "executive/program.h"
#include "executive/registry.h"
#include "executive/vte.h"
#include "vision/aim_basis.h"
#include "vision/classify.h"
#include "vision/curves.h"
#include "vision/feed_forward.h"

namespace star::agent {

struct StarRtConfig {
  std::string game = "rooftop";
  std::string task;      // CP task in the mLTM; empty: the game's name
  std::string data_dir;  // empty: core/paths.h default_data_dir()
  // Model files; empty: <data_dir>/models/<game>/{aim_basis.bin, classifier.bin, jump_model.json}.
  std::string basis_path, classifier_path, jump_model_path;
  std::string programs_dir;  // empty: <data_dir>/programs
  // A classifier to use instead of loading classifier_path (tests, tools).
  std::shared_ptr<vision::PatchClassifier> classifier;
  // The refinement's verifier CNN (vision::FeedForwardPass::set_verifier).
  // Empty: <data_dir>/models/<game>/verifier.bin when that file exists and no
  // `classifier` object is given (games without one refine with the main
  // classifier); "none": no verifier; a path given must load, with the
  // classifier's classes.
  std::string verifier_path;
  // Perception other than the VH's feed-forward pass (the oracle's ground
  // truth); null: the VH. The program, memories and executive are the same.
  std::shared_ptr<VisionSource> vision_source;
  vision::FeedForwardParams vision;       // prep: 960x320 (any) -> 1024x256
  executive::StarParameters parameters;   // the paper's 13, bound into the script
  // The frame size the jump model was learned in (game frame pixels); it is
  // rescaled to the prepared frame so the planner's units agree with the VH's.
  int model_frame_w = 960, model_frame_h = 320;
  // Classify patches whose centres round to the same cache_cell_px cell once (0: off).
  // Off by default: the dense CNN (vision/dense_cnn.h) already shares the work
  // of overlapping patches.
  int cache_cell_px = 0;
  // Multiply the vAE's priming weights into AIM (false: measure without them).
  bool priming = true;
  // What the executive assumes a key takes to land (ctx.latency_s). A runner
  // lands keys at the next tick at the earliest, so one 60 Hz tick is right
  // whenever a step takes less than that; a fixed value keeps runs repeatable.
  double latency_s = 1.0 / 60;
};

// Per-stage wall-clock times of one step, milliseconds (the paper's Table 1).
struct StepTimings {
  double prep = 0, foveate = 0, lines = 0, saliency = 0, maxima = 0, classify = 0, cluster = 0, executive = 0,
         total = 0;
  int patches = 0, patches_classified = 0;  // sampled centres, and distinct ones sent to the CNN
};

class StarRt final : public FrameAgent, public executive::Perception {
 public:
  ~StarRt() override;
  StarRt(const StarRt&) = delete;
  StarRt& operator=(const StarRt&) = delete;

  // FrameAgent
  std::string name() const override { return "star-rt"; }
  void reset() override;
  AgentDecision step(const Frame& frame) override;
  Json last_timings() const override;

  // executive::Perception (called by the vTE while step() runs)
  Status load_new_frame(executive::ExecutionContext& ctx) override;
  Status feed_forward_pass(executive::ExecutionContext& ctx) override;

  // Read-only views for the visual debugger and tests.
  const vision::VisionOutput& vision_output() const { return vout_; }
  const executive::ExecutiveMemory& executive_memory() const { return mem_; }
  const executive::FrameDecision& last_frame_decision() const { return decision_; }
  std::string vte_path() const { return vte_.describe_path(mem_.notepad); }
  const Status& last_status() const { return decision_.status; }  // an action failed in the last step
  const StepTimings& step_timings() const { return timings_; }
  const cv::Mat& prepared() const { return prepared_; }
  const std::vector<vision::TracedCurve>& traced_curves() const { return vout_.curves; }  // empty unless the game traces curves
  const cv::Mat& foveated() const { return pass_->foveated(); }
  const executive::JumpModel& jump_model() const { return jump_model_; }
  const StarRtConfig& config() const { return config_; }
  const vision::PatchClassifier& classifier() const { return *classifier_; }
  KeySet held_keys() const { return keys_.held(); }  // what the agent's events have left held

 private:
  friend Result<std::unique_ptr<StarRt>> make_star_rt(const StarRtConfig& config);
  StarRt() = default;

  StarRtConfig config_;
  executive::PrimitiveRegistry registry_;  // the vTE points at it: declared before vte_
  executive::Vte vte_{registry_};
  executive::ExecutiveMemory mem_;
  executive::JumpModel jump_model_;
  std::shared_ptr<vision::PatchClassifier> classifier_;
  std::unique_ptr<vision::PatchClassifier> verifier_;
  std::unique_ptr<CachingPatchClassifier> cache_;
  std::unique_ptr<vision::FeedForwardPass> pass_;
  vision::FramePrep prep_;
  vision::VisionOutput vout_;
  const std::vector<cv::Point2f>& attended(const memory::ActiveScriptNotepad& pad);
  std::vector<cv::Point2f> attended_;
  cv::Mat prepared_;
  // Curve tracing for games with curved platforms (executive/game_vision.h):
  // the traced tops replace the Hough lines on the blackboard.
  executive::FrameDecision decision_;
  StepTimings timings_;
  const Frame* frame_ = nullptr;  // the frame of the step in progress
  double last_time_s_ = 0;
  bool first_ = true;
  KeyEventConverter keys_;
};

// Loads everything the agent needs; every missing or bad file is a Status naming it.
Result<std::unique_ptr<StarRt>> make_star_rt(const StarRtConfig& config);

// The jump model learned in a frame of src_w x src_h pixels, expressed in a
// frame of dst_w x dst_h pixels (speeds scale with x, heights with y).
executive::JumpModel rescale_jump_model(const executive::JumpModel& m, double sx, double sy);

}  // namespace star::agent
