#include "vision/edges.h"

#include <cstdlib>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace star::vision {

void EdgeDetector::detect(const cv::Mat& rgb, cv::Mat& mask) {
  CV_Assert(rgb.type() == CV_8UC3);
  cv::cvtColor(rgb, grey_, cv::COLOR_RGB2GRAY);
  // OpenCV's Sobel is vectorised; the border pixels are cleared below.
  cv::Sobel(grey_, gx_, CV_16S, 1, 0, 3);
  cv::Sobel(grey_, gy_, CV_16S, 0, 1, 3);
  const int h = rgb.rows, w = rgb.cols;
  mag2_.create(h, w, CV_32S);
  mask.create(h, w, CV_8U);
  const int t2 = params_.magnitude_threshold * params_.magnitude_threshold;
  for (int y = 0; y < h; ++y) {
    const int16_t* ax = gx_.ptr<int16_t>(y);
    const int16_t* ay = gy_.ptr<int16_t>(y);
    int32_t* m = mag2_.ptr<int32_t>(y);
    for (int x = 0; x < w; ++x) m[x] = int(ax[x]) * ax[x] + int(ay[x]) * ay[x];
  }
  std::memset(mask.ptr(0), 0, w);
  std::memset(mask.ptr(h - 1), 0, w);
  for (int y = 1; y < h - 1; ++y) {
    const int32_t* m = mag2_.ptr<int32_t>(y);
    const int32_t* up = mag2_.ptr<int32_t>(y - 1);
    const int32_t* dn = mag2_.ptr<int32_t>(y + 1);
    const int16_t* ax = gx_.ptr<int16_t>(y);
    const int16_t* ay = gy_.ptr<int16_t>(y);
    uint8_t* o = mask.ptr<uint8_t>(y);
    o[0] = o[w - 1] = 0;
    for (int x = 1; x < w - 1; ++x) {
      const int v = m[x];
      bool on = v >= t2;
      if (on && params_.thin) {
        // Keep the ridge: >= the neighbour on one side, > on the other, so a
        // plateau two pixels wide keeps exactly one of them.
        if (std::abs(ay[x]) >= std::abs(ax[x])) on = v >= up[x] && v > dn[x];
        else on = v >= m[x - 1] && v > m[x + 1];
      }
      o[x] = on ? 255 : 0;
    }
  }
}

}  // namespace star::vision
