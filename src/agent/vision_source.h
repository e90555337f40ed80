// Where the blackboard's attentional sample comes from. By default it is the
// VH's feed-forward pass over the pixels; a VisionSource replaces that pass,
// so that the same Cognitive Program can run on other perception: the oracle
// (src/run/truth_vision.h) writes the ground truth here, which tells how much
// of the agent's score perception costs. The agent never sees a game: a
// VisionSource is only an interface here.
#pragma once
#include <opencv2/core.hpp>

#include "vision/types.h"

namespace star::agent {

class VisionSource {
 public:
  virtual ~VisionSource() = default;
  // Fills `out` (lines, maxima, detections, saliency) for the prepared frame
  // (the agent's frame pixels) with the gaze at `gaze`.
  virtual void perceive(const cv::Mat& prepared, cv::Point2f gaze, vision::VisionOutput& out) = 0;
  // True: the VH's pass runs first and perceive() amends what it wrote
  // (an ablation that replaces only some parts of perception with the truth).
  virtual bool amends_pass() const { return false; }
  // Whether perceive() writes the lines (else the pass's own lines, or traced
  // curves where the game traces them, stand).
  virtual bool gives_lines() const { return true; }
};

}  // namespace star::agent
