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
  scratch_.release();  // sized for the frame on the next lazy call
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

// Lazy upsampling. Level k is read only where floor(lod) is k or k - 1, i.e.
// at distances d in [R 2^(k-1), R 2^(k+1)) from the gaze (any d >= R 2^(k-1)
// for the coarsest level): an annulus. Upsampling every level to the full
// frame cost 5 full-frame resizes; covering each annulus by boxes (bands of
// kBand rows, the part left and the part right of the gaze) saves the
// fovea's side of the fine levels and the hole of the coarse ones (about half
// the work at the resting gaze). Each box is resized from its source window
// plus one source pixel of margin and aligned to the level's scale s = 2^k,
// so its pixels are exactly those of the full-frame cv::resize (same scale,
// same phase, no border clamping inside the box).
namespace {
constexpr int kBand = 64;  // rows per band, a multiple of every level's scale (2^5)
}

void Foveator::upsample_needed(int k, int gx, int gy) {
  const int w = size_.width, h = size_.height, s = 1 << k;
  const cv::Mat& src = pyr_[static_cast<size_t>(k)];
  cv::Mat& dst = up_[static_cast<size_t>(k)];
  dst.create(size_, CV_8UC3);
  // Two pixels of slack for the 8-bit rounding of the lod tables at a level boundary.
  const double d_lo = std::max(0.0, radius_ * std::ldexp(1.0, k - 1) - 2);
  const double d_hi = k == levels_ - 1 ? 1e9 : radius_ * std::ldexp(1.0, k + 1) + 2;
  for (int y0 = 0; y0 < h; y0 += kBand) {
    const int y1 = std::min(h, y0 + kBand);
    const double dy_min = (gy >= y0 && gy < y1) ? 0.0 : std::min(std::abs(y0 - gy), std::abs(y1 - 1 - gy));
    const double dy_max = std::max(std::abs(y0 - gy), std::abs(y1 - 1 - gy));
    if (d_hi * d_hi <= dy_min * dy_min) continue;  // the band lies beyond the annulus
    const double dx_in = std::sqrt(std::max(0.0, d_lo * d_lo - dy_max * dy_max));  // hole half-width
    const double dx_out = std::min<double>(2 * w, std::sqrt(d_hi * d_hi - dy_min * dy_min));
    // x intervals [gx + dx_in, gx + dx_out] and [gx - dx_out, gx - dx_in]; one if the hole is empty.
    int boxes[2][2];
    int n = 0;
    auto add = [&](double a, double b) {
      int x0 = std::max(0, static_cast<int>(std::floor(a)));
      int x1 = std::min(w, static_cast<int>(std::ceil(b)) + 1);
      if (x1 > x0) { boxes[n][0] = x0; boxes[n][1] = x1; ++n; }
    };
    if (dx_in < 1) {
      add(gx - dx_out, gx + dx_out);
    } else {
      add(gx - dx_out, gx - dx_in);
      add(gx + dx_in, gx + dx_out);
    }
    for (int b = 0; b < n; ++b) {
      // Align to the scale, then one source pixel of margin each side (clipped at the frame).
      const int X0 = boxes[b][0] / s * s, X1 = std::min(w, (boxes[b][1] + s - 1) / s * s);
      const int sx0 = std::max(0, X0 / s - 1), sx1 = std::min(src.cols, X1 / s + 1);
      const int sy0 = std::max(0, y0 / s - 1), sy1 = std::min(src.rows, (y1 + s - 1) / s + 1);
      const cv::Size out_size((sx1 - sx0) * s, (sy1 - sy0) * s);
      cv::Mat tmp(out_size, CV_8UC3, scratch_.data);  // a view of the preallocated scratch
      cv::resize(src(cv::Range(sy0, sy1), cv::Range(sx0, sx1)), tmp, out_size, 0, 0, cv::INTER_LINEAR);
      tmp(cv::Rect(X0 - sx0 * s, y0 - sy0 * s, X1 - X0, y1 - y0)).copyTo(dst(cv::Rect(X0, y0, X1 - X0, y1 - y0)));
    }
  }
}

void Foveator::foveate(const cv::Mat& in, cv::Point2f gaze, cv::Mat& out) {
  CV_Assert(in.type() == CV_8UC3);
  if (in.size() != size_) prepare_tables(in.size());
  const int w = in.cols, h = in.rows;
  // The pyramid: a 5-tap Gaussian pyrDown stack (what a GPU mipmap with the
  // demo's Gaussian downsampling gives), each level resized back bilinearly.
  // A gaze off the image is clamped onto it (the fixation controller keeps it
  // inside; this only keeps every offset inside the tables).
  const int gx = std::clamp(static_cast<int>(std::lround(gaze.x)), 0, w - 1);
  const int gy = std::clamp(static_cast<int>(std::lround(gaze.y)), 0, h - 1);
  // Boxes are exact only when every level halves the size exactly.
  const int top = 1 << (levels_ - 1);
  const bool lazy = lazy_ && w % top == 0 && h % top == 0;
  if (lazy && scratch_.empty()) scratch_.create(h + 2 * kBand, w + 2 * kBand, CV_8UC3);
  pyr_[0] = in;
  up_[0] = in;
  for (int k = 1; k < levels_; ++k) {
    cv::pyrDown(pyr_[k - 1], pyr_[k]);
    if (lazy)
      upsample_needed(k, gx, gy);
    else
      cv::resize(pyr_[k], up_[k], in.size(), 0, 0, cv::INTER_LINEAR);
  }
  out.create(in.size(), CV_8UC3);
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
