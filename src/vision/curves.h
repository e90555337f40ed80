// Curve tracing: the tops of curved platforms from one frame, by the
// paper's recipe (its section on Robot Unicorn Attack): threshold at 60% of
// the intensity to drop the bright background, shrink to 64x64, connected
// components, the contour of every blob over 20 cells, Douglas-Peucker, then
// the path along the top from the leftmost to the rightmost contour point,
// rescaled to the frame. No game knowledge: any dark shape on a light sky.
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "core/image.h"

namespace star::vision {

struct CurveParams {
  int grid = 64;              // the shrunken image is grid x grid
  double threshold = 0.6;     // foreground: intensity below this share of 255
  int min_area = 20;          // blobs with more cells than this are traced
  double dp_epsilon = 0.8;    // Douglas-Peucker tolerance, grid cells
};

struct TracedCurve {
  std::vector<cv::Point2f> top;     // left to right, frame px
  std::vector<cv::Point2f> contour; // the simplified closed contour, frame px
  cv::Rect2f box;                   // the blob's bounding box, frame px
  int area = 0;                     // the blob's area, grid cells
  // Height of the top at frame x (linear between points); false outside it.
  bool top_at(float x, float* y) const;
};

// Holds its scratch images between frames (only the few output curves are
// allocated per frame).
class CurveTracer {
 public:
  explicit CurveTracer(CurveParams p = {}) : p_(p) {}
  const CurveParams& params() const { return p_; }
  // Traces the curves of an RGB frame into `out` (cleared first), left to right by their first point.
  void trace(const ImageView& frame, std::vector<TracedCurve>& out);
  // The thresholded grid of the last trace (CV_8U, 255 foreground): for tests and the debugger.
  const cv::Mat& mask() const { return mask_; }

 private:
  CurveParams p_;
  cv::Mat grey_, small_, mask_, labels_, stats_, centroids_, blob_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<cv::Point> approx_;
};

// The top chain of a closed polygon: the vertices from its leftmost to its
// rightmost point along the side with the smaller mean y (image y points down).
// Ties in x take the upper point. Exposed for tests.
std::vector<cv::Point2f> top_chain(const std::vector<cv::Point2f>& polygon);

}  // namespace star::vision
