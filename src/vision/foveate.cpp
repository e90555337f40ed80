#include "vision/foveate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace star::vision {

double fovea_radius_px(const FoveationParams& p) {
  const double half_rad = p.fovea_diameter_deg / 2.0 * M_PI / 180.0;
  return p.viewing_distance_cm / 2.54 * std::tan(half_rad) * p.screen_ppi;
}

Foveator::Foveator(FoveationParams params)
    : params_(params),
      radius_(std::max(1e-3, fovea_radius_px(params))),
      levels_(std::clamp(params.max_level, 0, kMaxLevels - 1) + 1) {}

void Foveator::prepare_tables(cv::Size size) {
  size_ = size;
  const int w = size.width, h = size.height, tw = 2 * w - 1;
  level_tab_.create(h, tw, CV_8U);
  weight_tab_.create(h, 3 * tw, CV_8U);
  const double max_lod = levels_ - 1;
  for (int dy = 0; dy < h; ++dy) {
    uint8_t* lv = level_tab_.ptr<uint8_t>(dy);
    uint8_t* wt = weight_tab_.ptr<uint8_t>(dy);
    for (int i = 0; i < tw; ++i) {
      const double dx = i - (w - 1);
      const double d = std::sqrt(dx * dx + double(dy) * dy);
      const double lod = d <= radius_ ? 0.0 : std::min(max_lod, std::log2(d / radius_));
      int l = static_cast<int>(lod);
      int q = static_cast<int>(std::lround((lod - l) * 256.0));
      if (q >= 256) { ++l; q = 0; }           // rounds up to the next level
      if (l >= levels_ - 1) { l = levels_ - 1; q = 0; }
      lv[i] = static_cast<uint8_t>(l);
      wt[3 * i] = wt[3 * i + 1] = wt[3 * i + 2] = static_cast<uint8_t>(q);
    }
  }
}

namespace {
// out = a + (b - a) * w / 256 per byte, rounded; w = 0 copies a exactly.
// Plain integer code over contiguous bytes so the compiler vectorises it.
void blend_run(const uint8_t* a, const uint8_t* b, const uint8_t* w, uint8_t* out, int n) {
  for (int i = 0; i < n; ++i) {
    const int ai = a[i];
    out[i] = static_cast<uint8_t>(ai + (((b[i] - ai) * w[i] + 128) >> 8));
  }
}
}  // namespace

void Foveator::foveate(const cv::Mat& in, cv::Point2f gaze, cv::Mat& out) {
  CV_Assert(in.type() == CV_8UC3);
  if (in.size() != size_) prepare_tables(in.size());
  const int w = in.cols, h = in.rows;
  // The pyramid: a 5-tap Gaussian pyrDown stack (what a GPU mipmap with the
  // demo's Gaussian downsampling gives), each level resized back bilinearly.
  pyr_[0] = in;
  up_[0] = in;
  for (int k = 1; k < levels_; ++k) {
    cv::pyrDown(pyr_[k - 1], pyr_[k]);
    cv::resize(pyr_[k], up_[k], in.size(), 0, 0, cv::INTER_LINEAR);
  }
  out.create(in.size(), CV_8UC3);
  // A gaze off the image is clamped onto it (the fixation controller keeps it
  // inside; this only keeps every offset inside the tables).
  const int gx = std::clamp(static_cast<int>(std::lround(gaze.x)), 0, w - 1);
  const int gy = std::clamp(static_cast<int>(std::lround(gaze.y)), 0, h - 1);
  for (int y = 0; y < h; ++y) {
    const int off = (w - 1) - gx;  // table column of image column 0
    const uint8_t* lv = level_tab_.ptr<uint8_t>(std::abs(y - gy)) + off;
    const uint8_t* wt = weight_tab_.ptr<uint8_t>(std::abs(y - gy)) + 3 * off;
    uint8_t* o = out.ptr<uint8_t>(y);
    int x = 0;
    while (x < w) {
      const int l = lv[x];
      int x_end = x + 1;  // extend the run while the level stays (a few runs per row)
      while (x_end < w && lv[x_end] == l) ++x_end;
      const int n = (x_end - x) * 3;
      const uint8_t* a = up_[l].ptr<uint8_t>(y) + 3 * x;
      if (l == levels_ - 1) {
        std::memcpy(o + 3 * x, a, n);
      } else {
        blend_run(a, up_[l + 1].ptr<uint8_t>(y) + 3 * x, wt + 3 * x, o + 3 * x, n);
      }
      x = x_end;
    }
  }
}

}  // namespace star::vision
