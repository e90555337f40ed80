#include "vision/line_surface.h"

#include <algorithm>
#include <cmath>

namespace star::vision {

namespace {
// Runs of `v` equal to `value` narrower than `width` become !value.
void drop_narrow(std::vector<uint8_t>& v, uint8_t value, int width, bool keep_border_runs) {
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n;) {
    if (v[i] != value) { ++i; continue; }
    int j = i;
    while (j < n && v[j] == value) ++j;
    const bool border = i == 0 || j == n;
    if (j - i < width && !(keep_border_runs && border))
      std::fill(v.begin() + i, v.begin() + j, static_cast<uint8_t>(!value));
    i = j;
  }
}
}  // namespace

void surface_profile(const cv::Mat& prepared, const LineSegment& l, const SurfaceParams& p,
                     std::vector<uint8_t>& figure) {
  CV_Assert(prepared.type() == CV_8UC3);
  const int x0 = std::max(0, static_cast<int>(std::lround(l.x1)));
  const int x1 = std::min(prepared.cols - 1, static_cast<int>(std::lround(l.x2)));
  figure.assign(static_cast<size_t>(std::max(0, x1 - x0 + 1)), 0);
  const float dx = l.x2 - l.x1;
  for (int x = x0; x <= x1; ++x) {
    const float y = dx > 0 ? l.y1 + (l.y2 - l.y1) * (static_cast<float>(x) - l.x1) / dx : l.y1;
    const int yr = static_cast<int>(std::lround(y));
    const int r0 = std::max(0, yr + p.rows_from), r1 = std::min(prepared.rows - 1, yr + p.rows_to);
    bool ink = false;
    for (int r = r0; r <= r1 && !ink; ++r) ink = prepared.ptr<uint8_t>(r)[3 * x + 1] < p.ink_level;
    figure[static_cast<size_t>(x - x0)] = ink;
  }
  // A thin dark thing crossing a skyline top (a lamp post, a mast) is no
  // figure's top; a few columns of blend where a facade meets the city
  // behind do not cut it. A run cut by the frame's border is kept (it may
  // be a facade's last columns).
  drop_narrow(figure, 1, p.min_figure_run_px, true);
  drop_narrow(figure, 0, p.max_gap_px + 1, false);
}

void SurfaceSplitter::split(const cv::Mat& prepared, std::vector<LineSegment>& lines) {
  if (!p_.on) return;
  out_.clear();
  for (const auto& l : lines) {
    const float dx = l.x2 - l.x1;
    if (dx <= 0 || std::fabs(l.y2 - l.y1) > p_.max_slope * dx) {
      out_.push_back(l);
      continue;
    }
    surface_profile(prepared, l, p_, figure_);
    const int x0 = std::max(0, static_cast<int>(std::lround(l.x1)));
    const int n = static_cast<int>(figure_.size());
    for (int i = 0; i < n;) {
      int j = i;
      while (j < n && figure_[j] == figure_[i]) ++j;
      // The piece [i, j): the line's own ends where it has them.
      LineSegment s = l;
      s.x1 = i == 0 ? l.x1 : static_cast<float>(x0 + i);
      s.x2 = j == n ? l.x2 : static_cast<float>(x0 + j - 1);
      auto y_at = [&](float x) { return l.y1 + (l.y2 - l.y1) * (x - l.x1) / dx; };
      s.y1 = y_at(s.x1);
      s.y2 = y_at(s.x2);
      s.surface = figure_[i] ? 1 : -1;
      if (s.x2 - s.x1 >= static_cast<float>(p_.min_piece_px) || (i == 0 && j == n)) out_.push_back(s);
      i = j;
    }
  }
  lines.swap(out_);
}

}  // namespace star::vision
