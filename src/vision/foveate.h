// LOAD NEW FRAME, second half: foveation by the blurred-mipmap rule of
// Psychtoolbox's BlurredMipmapDemo, as the paper reimplemented it. A pixel at
// distance d from the gaze takes level lod = log2(d / fovea_radius) (clamped to
// [0, max_level]) of a Gaussian pyramid whose levels are upsampled back to full
// size, blending linearly between the two levels around a fractional lod. So
// the fovea (d <= radius) is the input itself, d = 2R is level 1, 4R level 2...
#pragma once
#include <array>
#include <vector>

#include <opencv2/core.hpp>

namespace star::vision {

struct FoveationParams {
  double fovea_diameter_deg = 2.0;   // Strasburger et al. 2011, as in the paper
  double viewing_distance_cm = 57.0; // the human study's set-up
  double screen_ppi = 95.77;         // its monitor
  int max_level = 5;                 // coarsest pyramid level (1024x256 -> 32x8)
};

// Fovea radius in screen pixels: the distance times tan(half the diameter),
// in inches, times pixels per inch (about 37.5 px for the defaults).
double fovea_radius_px(const FoveationParams& p);

class Foveator {
 public:
  explicit Foveator(FoveationParams params = {});
  const FoveationParams& params() const { return params_; }
  double radius_px() const { return radius_; }

  // `in`: CV_8UC3, any fixed size; `gaze` in its pixels (rounded to the nearest
  // pixel). Writes the foveated frame to `out` (allocated on the first call).
  void foveate(const cv::Mat& in, cv::Point2f gaze, cv::Mat& out);

  // The blurred levels of the last call, each upsampled back to the input size;
  // level 0 is the input itself (for tests and the debugger). With lazy
  // upsampling only the boxes the last gaze needed are filled (see foveate.cpp).
  const cv::Mat& level(int k) const { return up_[static_cast<size_t>(k)]; }
  // Upsample each level only where the blend reads it (default), or everywhere.
  void set_lazy(bool lazy) { lazy_ = lazy; }

 private:
  static constexpr int kMaxLevels = 8;
  void prepare_tables(cv::Size size);
  void upsample_needed(int k, int gx, int gy);
  FoveationParams params_;
  double radius_;
  int levels_;  // max_level + 1
  cv::Size size_{0, 0};
  std::array<cv::Mat, kMaxLevels> pyr_;  // pyrDown stack at native sizes
  std::array<cv::Mat, kMaxLevels> up_;   // the same levels resized back to full size
  // Per-pixel level and blend weight for every offset (dx, dy) from the gaze,
  // dx in [-(W-1), W-1], |dy| in [0, H-1], computed once per input size:
  // the gaze only selects a window of them, so nothing per gaze is expensive.
  cv::Mat level_tab_;   // CV_8U, H rows x (2W-1): floor(lod)
  cv::Mat weight_tab_;  // CV_8U, H rows x 3(2W-1): 256 * frac(lod), per channel byte
  bool lazy_ = true;
  cv::Mat scratch_;     // one box's upsampled source window, margins included
};

}  // namespace star::vision
