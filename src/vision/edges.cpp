#include "vision/edges.h"

#include <cstdlib>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace star::vision {

namespace {
// Sobel gradients and squared magnitude of one image row from the padded grey
// rows above (a), at (b) and below (c) it: padded column x + 1 is image column x.
void sobel_row(const uint8_t* __restrict a, const uint8_t* __restrict b, const uint8_t* __restrict c,
               int16_t* __restrict gx, int16_t* __restrict gy, int32_t* __restrict m, int w) {
  for (int x = 0; x < w; ++x) {
    const int16_t sx = static_cast<int16_t>((a[x + 2] + 2 * b[x + 2] + c[x + 2]) - (a[x] + 2 * b[x] + c[x]));
    const int16_t sy = static_cast<int16_t>((c[x] + 2 * c[x + 1] + c[x + 2]) - (a[x] + 2 * a[x + 1] + a[x + 2]));
    gx[x] = sx;
    gy[x] = sy;
    m[x] = int32_t{sx} * sx + int32_t{sy} * sy;
  }
}
}  // namespace

// One pass over the grey image: each row's 3x3 Sobel gx, gy and squared
// magnitude go into a ring of three rows, and the row above them is
// thresholded and thinned as soon as its neighbours below are known. Against
// two cv::Sobel calls and whole-image gradient and magnitude planes this
// keeps the working set in cache (0.45 -> ~0.25 ms a 1024x256 frame). The
// padded grey copy (OpenCV's default reflect-101 border, as cv::Sobel) makes
// every row the same loop; GCC vectorises the loops at -O3.
void EdgeDetector::detect(const cv::Mat& rgb, cv::Mat& mask) {
  CV_Assert(rgb.type() == CV_8UC3);
  cv::cvtColor(rgb, grey_, cv::COLOR_RGB2GRAY);
  cv::copyMakeBorder(grey_, padded_, 1, 1, 1, 1, cv::BORDER_REFLECT_101);
  const int h = rgb.rows, w = rgb.cols;
  mask.create(h, w, CV_8U);
  gx_.create(3, w, CV_16S);
  gy_.create(3, w, CV_16S);
  mag2_.create(3, w, CV_32S);
  auto gradients = [&](int r) {  // image row r into ring slot r % 3
    sobel_row(padded_.ptr<uint8_t>(r), padded_.ptr<uint8_t>(r + 1), padded_.ptr<uint8_t>(r + 2),
              gx_.ptr<int16_t>(r % 3), gy_.ptr<int16_t>(r % 3), mag2_.ptr<int32_t>(r % 3), w);
  };
  std::memset(mask.ptr(0), 0, w);
  std::memset(mask.ptr(h - 1), 0, w);
  if (h < 3) {
    for (int y = 1; y < h - 1; ++y) std::memset(mask.ptr(y), 0, w);
    return;
  }
  const int t2 = params_.magnitude_threshold * params_.magnitude_threshold;
  const bool thin = params_.thin;
  gradients(0);
  gradients(1);
  for (int y = 1; y < h - 1; ++y) {
    gradients(y + 1);
    const int32_t* up = mag2_.ptr<int32_t>((y - 1) % 3);
    const int32_t* m = mag2_.ptr<int32_t>(y % 3);
    const int32_t* dn = mag2_.ptr<int32_t>((y + 1) % 3);
    const int16_t* ax = gx_.ptr<int16_t>(y % 3);
    const int16_t* ay = gy_.ptr<int16_t>(y % 3);
    uint8_t* o = mask.ptr<uint8_t>(y);
    o[0] = o[w - 1] = 0;
    if (!thin) {
      for (int x = 1; x < w - 1; ++x) o[x] = m[x] >= t2 ? 255 : 0;
      continue;
    }
    for (int x = 1; x < w - 1; ++x) {
      const int v = m[x];
      // Keep the ridge across the edge (along the dominant gradient axis):
      // >= the neighbour on one side, > on the other, so that a plateau two
      // pixels wide keeps exactly one of them.
      // (Masks rather than branches, so that the loop vectorises.)
      const int vertical_gradient = -static_cast<int>(std::abs(ay[x]) >= std::abs(ax[x]));
      const int before = (up[x] & vertical_gradient) | (m[x - 1] & ~vertical_gradient);
      const int after = (dn[x] & vertical_gradient) | (m[x + 1] & ~vertical_gradient);
      o[x] = static_cast<uint8_t>(-((v >= t2) & (v >= before) & (v > after)));
    }
  }
}

}  // namespace star::vision
