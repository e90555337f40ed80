// The oracle's perception: the ground truth written where the VH would write
// its attentional sample, so that the STAR-RT agent runs the very same
// Cognitive Program, memories and executive on perfect perception
// (`star-rt play --oracle`). The gap between this agent's score and the pixel
// agent's is what perception costs.
//
// What it writes (prepared-frame pixels): one detection per visible truth box
// (the runner and each active object, at the box centre, as mean-shift puts a
// centroid), and each walkable top edge clipped to the frame as a line
// segment, as the Hough stage would find it, and (rooftop) each building's
// left wall as a vertical segment from its roof (or the frame's top) to the
// frame's bottom, and a hallway's window from its floor up to its ceiling's
// underside (clipped to the frame). No saliency map: the fixation controller then chooses from
// the fixation history alone.
#pragma once
#include <memory>
#include <vector>

#include "agent/star_rt.h"
#include "agent/vision_source.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "run/collect.h"
#include "vision/frame_prep.h"

namespace star::run {

// Which parts of perception come from the truth. All of them: the oracle
// (no VH pass at all). Some: an ablation, the VH's pass runs and only those
// parts of its output are replaced, which tells what each part costs.
struct TruthParts {
  bool player = true;   // the player's detection (class 0: runner, unicorn, dino)
  bool objects = true;  // every other class's detections
  bool lines = true;    // the walkable top edges
  bool all() const { return player && objects && lines; }
  std::string name() const;  // "all", or the parts joined by '+'
};
// "all", or parts joined by ',' or '+': player (alias runner), objects, lines.
Result<TruthParts> parse_truth_parts(const std::string& text);

class TruthVision final : public agent::VisionSource {
 public:
  TruthVision(vision::FramePrepParams prep, int other_class, TruthParts parts = {}, bool walls = false)
      : prep_(prep), other_(other_class), parts_(parts), walls_(walls) {}
  // The truth of the frame the agent is about to see.
  void set(const GroundTruth& truth, const ImageView& frame);
  void perceive(const cv::Mat& prepared, cv::Point2f gaze, vision::VisionOutput& out) override;
  bool amends_pass() const override { return !parts_.all(); }
  bool gives_lines() const override { return parts_.lines; }

 private:
  vision::FramePrep prep_;
  int other_;
  TruthParts parts_;
  bool walls_;  // the left walls of surfaces with a solid one, as vertical lines
  std::vector<LabelBox> boxes_;
  std::vector<vision::LineSegment> lines_;
};

// A FrameAgent: the STAR-RT agent whose feed-forward pass is TruthVision.
// It reads the truth of the game it is bound to before each step.
class OracleStarRt final : public FrameAgent {
 public:
  OracleStarRt(std::unique_ptr<agent::StarRt> agent, std::shared_ptr<TruthVision> vision)
      : agent_(std::move(agent)), vision_(std::move(vision)) {}
  void bind(const Game& game) { game_ = &game; }
  std::string name() const override { return "oracle"; }  // the parts: see eval's player name
  void reset() override { agent_->reset(); }
  AgentDecision step(const Frame& frame) override;
  Json last_timings() const override { return agent_->last_timings(); }
  const agent::StarRt& star_rt() const { return *agent_; }

 private:
  std::unique_ptr<agent::StarRt> agent_;
  std::shared_ptr<TruthVision> vision_;
  const Game* game_ = nullptr;
  GroundTruth truth_;
};

// Makes the oracle agent for `game` (programs and jump model from data_dir);
// with some parts only, the pixel agent's models are loaded too.
Result<std::unique_ptr<OracleStarRt>> make_oracle_star_rt(const std::string& game, const std::string& data_dir,
                                                          TruthParts parts = {});

}  // namespace star::run
