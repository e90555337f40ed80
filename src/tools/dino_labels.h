// Our own labeller for frames captured from Chromium's dino game (no page
// state, pixels only): the sprites are one grey (#535353, inverted at night),
// so a threshold against the measured background, the ground line removed,
// then connected components and size/place rules (facts sheet sections 2-3)
// give dino / cactus / bird / other boxes in canvas units (600x150).
//
// Also a rule-based pixel player built on it (DinoRuleAgent): it jumps over
// what the labeller calls an obstacle and ducks under mid-height birds. It
// plays while `star-rt collect screen` captures, and is the baseline the
// STAR-RT program is compared with.
#pragma once
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agent/frame_agent.h"
#include "core/image.h"
#include "core/status.h"
#include "run/dino_canvas.h"

namespace star::tools {

enum DinoClass { kDinoClass = 0, kCactusClass = 1, kBirdClass = 2, kDinoOtherClass = 3 };

struct DinoObject {
  int class_id = kDinoOtherClass;
  float x = 0, y = 0, w = 0, h = 0;  // canvas units, top-left and size
  int area = 0;                      // sprite pixels (canvas units)
  float cx() const { return x + w / 2; }
  float bottom() const { return y + h; }
};

struct DinoLabels {
  std::vector<DinoObject> objects;  // every component; class kDinoOtherClass for the rest
  run::DinoPalette palette;
  int ground_row = 0;               // canvas row of the ground line
  // False in the middle of a night-mode fade (too little contrast) and on the
  // game-over screen (GAME OVER text and the restart icon would pass for objects).
  bool usable = false;
  const DinoObject* dino() const;
};

class DinoLabeller {
 public:
  // `canvas` is the canvas only (600 s x 150 s pixels for scale s).
  Status label(const ImageView& canvas, int scale, DinoLabels& out);

 private:
  cv::Mat mask_, cc_, stats_, centroids_;
};

struct DinoRuleParams {
  double lead_s = 0.16;          // jump when the obstacle is this long (at the measured speed) from the dino's front
  double hold_s = 0.20;          // full jump (past the 30 px minimum; the game caps the rise itself)
  double duck_lead_s = 0.30;     // duck this long before a mid-height bird arrives
  double high_bird_bottom = 95;  // birds whose bottom is above this row (canvas y) fly over a standing dino
  double mid_bird_bottom = 122;  // birds with the bottom between: duck; lower: jump
};

class DinoRuleAgent final : public FrameAgent {
 public:
  DinoRuleAgent(int scale, DinoRuleParams p = {}) : scale_(scale), p_(p) {}
  std::string name() const override { return "dino-rules"; }
  void reset() override;
  AgentDecision step(const Frame& frame) override;
  const DinoLabels& labels() const { return labels_; }
  double speed_px_s() const { return speed_; }  // canvas px per second (0: not measured yet)

 private:
  int scale_;
  DinoRuleParams p_;
  DinoLabeller labeller_;
  DinoLabels labels_;
  double speed_ = 0, last_t_ = -1, last_x_ = -1, air_until_ = 0;
  bool ducking_ = false;
};

}  // namespace star::tools
