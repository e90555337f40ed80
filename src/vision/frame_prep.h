// LOAD NEW FRAME, first half: crop the game area out of a grabbed frame and
// resize it to the working size. The paper grabbed 320x920 from the browser and
// resized it to 256x1024 (for its GPU); our games render 960x320, which we
// likewise bring to 1024x256 so every pixel-valued parameter of the paper
// (fovea radius, 100 px lines, 20 px bandwidth, 30x30 patches) keeps its meaning.
#pragma once
#include <opencv2/core.hpp>

#include "core/image.h"
#include "core/status.h"

namespace star::vision {

// For two-tone games whose colours change (Chromium's dino inverts the page
// every 700 points, through 1.5 s of greys): the prepared frame's two most
// common grey levels are mapped linearly onto `background` and `ink`, so the
// CNN always sees the palette it was trained on. Off by default.
struct LevelNormalisation {
  bool on = false;
  int background = 255, ink = 83;  // target grey levels
  // Levels closer than this to the background are not the ink; below it
  // (the middle of a fade) the frame is left as it is.
  int min_contrast = 10;
  bool operator==(const LevelNormalisation&) const = default;
};

struct FramePrepParams {
  cv::Rect crop{0, 0, 0, 0};      // game area in the grabbed frame; empty = whole frame
  cv::Size output{1024, 256};     // prepared frame size, pixels
  LevelNormalisation levels;
};

class FramePrep {
 public:
  explicit FramePrep(FramePrepParams params = {}) : params_(params) {}
  const FramePrepParams& params() const { return params_; }
  // Writes the prepared CV_8UC3 (RGB) frame into `out` (allocated once, reused).
  // Fails when the crop does not lie inside the frame.
  Status prepare(const ImageView& frame, cv::Mat& out) const;
  // Maps prepared-frame pixel coordinates back to the grabbed frame and forth.
  cv::Point2f to_frame(cv::Point2f prepared, const ImageView& frame) const;
  cv::Point2f to_prepared(cv::Point2f in_frame, const ImageView& frame) const;

 private:
  cv::Rect crop_for(const ImageView& frame) const;
  void normalise_levels(cv::Mat& out) const;
  FramePrepParams params_;
};

}  // namespace star::vision
