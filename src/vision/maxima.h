// Salient points: the paper's iterative selection of AIM maxima. Repeatedly
// take the most salient cell not yet inhibited, keep it if it is above the
// threshold, and inhibit a 20x20 (prepared-frame pixels) box around it; at most
// 100. The threshold is 50% of the map's range above its minimum (the map
// normalised to [0, 1], as AIM maps are shown), because raw self-information
// has a large floor that every patch pays. Done as one sort of the cells above
// the threshold and one walk down it, which picks exactly the same points as
// rescanning the map after each pick.
// A pick must also be a local maximum of the map (>= its 8 neighbours): a
// plateau of texture above the threshold otherwise yields a pick at every
// inhibition-box edge, and frames that the paper found to hold "only a few
// objects" would fill all 100 slots (5,000 patches for the CNN).
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "vision/types.h"

namespace star::vision {

struct MaximaParams {
  int max_points = 100;
  float threshold_fraction = 0.5f;  // of (max - min) above min
  float inhibition_px = 20;         // side of the inhibited box, prepared-frame pixels
  bool peaks_only = true;           // picks must be local maxima of the map (3x3)
};

class MaximaFinder {
 public:
  explicit MaximaFinder(MaximaParams params = {}) : params_(params) {}
  const MaximaParams& params() const { return params_; }
  // `map`: CV_32F on a grid of cell_w x cell_h prepared pixels per cell.
  // Points come out strongest first, at the cell centre refined by a parabola
  // through the neighbours, in prepared-frame pixels.
  void find(const cv::Mat& map, float cell_w, float cell_h, std::vector<SalientPoint>& out);

 private:
  MaximaParams params_;
  std::vector<int> order_;
  std::vector<uint8_t> inhibited_;
};

}  // namespace star::vision
