// Edges for the line finder: 3x3 Sobel on the grey foveated frame, gradient
// magnitude against a threshold, thinned by a non-maximum test across the edge
// (along the dominant gradient axis) so that a blurred step in the periphery
// gives a one-pixel ridge instead of a band: the Hough transform then votes
// once per edge, which is both faster and free of parallel duplicates.
#pragma once
#include <opencv2/core.hpp>

namespace star::vision {

struct EdgeParams {
  int magnitude_threshold = 40;  // on sqrt(gx^2 + gy^2) of the 3x3 Sobel (a step of c grey levels gives 4c)
  bool thin = true;              // non-maximum suppression across the edge
};

class EdgeDetector {
 public:
  explicit EdgeDetector(EdgeParams params = {}) : params_(params) {}
  const EdgeParams& params() const { return params_; }
  // `rgb`: CV_8UC3. `mask`: CV_8U, 255 on edges, 0 elsewhere (border rows and
  // columns are 0). Buffers are reused from call to call.
  void detect(const cv::Mat& rgb, cv::Mat& mask);
  const cv::Mat& grey() const { return grey_; }

 private:
  EdgeParams params_;
  cv::Mat grey_, padded_;   // CV_8U: the grey frame, and with a 1 px reflected border
  cv::Mat gx_, gy_, mag2_;  // rings of three rows: CV_16S Sobel gradients, CV_32S squared magnitude
};

}  // namespace star::vision
