#include "vision/maxima.h"

#include <algorithm>
#include <cmath>

namespace star::vision {

namespace {
// Offset in [-0.5, 0.5] of the vertex of the parabola through (-1,a) (0,b) (1,c).
float vertex(float a, float b, float c) {
  const float den = a - 2 * b + c;
  if (!(den < 0)) return 0.f;
  return std::clamp(0.5f * (a - c) / den, -0.5f, 0.5f);
}

bool is_peak(const float* v, int w, int h, int x, int y) {
  const float c = v[y * w + x];
  for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
    for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx)
      if (v[yy * w + xx] > c) return false;
  return true;
}
}  // namespace

void MaximaFinder::find(const cv::Mat& map, float cell_w, float cell_h, std::vector<SalientPoint>& out) {
  CV_Assert(map.type() == CV_32F && map.isContinuous());
  out.clear();
  const int w = map.cols, h = map.rows, n = w * h;
  if (n == 0 || params_.max_points <= 0) return;
  const float* v = map.ptr<float>(0);
  const auto [lo_it, hi_it] = std::minmax_element(v, v + n);
  const float lo = *lo_it, hi = *hi_it;
  if (!(hi > lo)) return;  // a flat map has no maxima
  const float thr = lo + params_.threshold_fraction * (hi - lo);
  order_.clear();
  for (int i = 0; i < n; ++i)
    if (v[i] > thr && (!params_.peaks_only || is_peak(v, w, h, i % w, i / w))) order_.push_back(i);
  // strongest first; ties by index, as a row-major rescan would pick them
  std::sort(order_.begin(), order_.end(), [v](int a, int b) { return v[a] > v[b] || (v[a] == v[b] && a < b); });
  inhibited_.assign(static_cast<size_t>(n), 0);
  // Cells whose centres lie strictly within half the box of the pick's centre.
  const float half = params_.inhibition_px / 2;
  const int rx = std::max(0, static_cast<int>(std::ceil(half / cell_w)) - 1);
  const int ry = std::max(0, static_cast<int>(std::ceil(half / cell_h)) - 1);
  for (int idx : order_) {
    if (inhibited_[static_cast<size_t>(idx)]) continue;
    const int x = idx % w, y = idx / w;
    const float fx = (x > 0 && x < w - 1) ? vertex(v[idx - 1], v[idx], v[idx + 1]) : 0.f;
    const float fy = (y > 0 && y < h - 1) ? vertex(v[idx - w], v[idx], v[idx + w]) : 0.f;
    out.push_back({(x + 0.5f + fx) * cell_w, (y + 0.5f + fy) * cell_h, v[idx]});
    if (static_cast<int>(out.size()) >= params_.max_points) break;
    for (int yy = std::max(0, y - ry); yy <= std::min(h - 1, y + ry); ++yy)
      for (int xx = std::max(0, x - rx); xx <= std::min(w - 1, x + rx); ++xx)
        inhibited_[static_cast<size_t>(yy) * w + xx] = 1;
  }
}

}  // namespace star::vision
