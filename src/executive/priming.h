// vAE spatial priming (paper, "vAE"): top-down weight maps that the VH
// multiplies into its AIM saliency before picking maxima. Two primes, as in the
// paper: the runner is expected in the left third of the frame, and objects sit
// on top of the platforms (a band above each detected platform edge). Outside
// every primed region the weight is `floor` (0: ignore, 1: no priming).
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "core/status.h"
#include "vision/types.h"

namespace star::executive {

class Priming {
 public:
  Status init(int width, int height);
  // No priming: every weight 1.
  void clear();
  // Starts a new prime: every weight `floor` in [0, 1], then regions are raised to their weights.
  void begin(float floor);
  // Raises the rectangle [x0, x1) x [y0, y1) (frame pixels, clipped) to `weight`.
  void prime_rect(float x0, float y0, float x1, float y1, float weight = 1.0f);
  // Raises a band of `band_px` above each roughly horizontal line (|slope| < 0.2) to `weight`.
  void prime_above_lines(const std::vector<vision::LineSegment>& lines, float band_px, float weight = 1.0f);
  const cv::Mat& weights() const { return map_; }  // CV_32F, height x width
  bool active() const { return active_; }
  float at(int x, int y) const { return map_.at<float>(y, x); }

 private:
  cv::Mat map_;
  bool active_ = false;
};

}  // namespace star::executive
