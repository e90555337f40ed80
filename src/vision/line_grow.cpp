#include "vision/line_grow.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

#include "vision/lines.h"

namespace star::vision {

Walk walk_line(const cv::Mat& mask, const AxisLine& line, int lo, int hi, int max_gap, double tolerance,
               double end_tolerance, std::vector<cv::Point>* hits) {
  CV_Assert(mask.type() == CV_8U);
  const int n_major = line.horizontal ? mask.cols : mask.rows;
  const int n_minor = line.horizontal ? mask.rows : mask.cols;
  // A pixel's address: major and minor strides (x along a row, y down rows).
  const uint8_t* data = mask.data;
  const size_t major_stride = line.horizontal ? 1 : mask.step, minor_stride = line.horizontal ? mask.step : 1;
  // Distance across from the line to the nearest edge pixel at major
  // coordinate m among the one it rounds to and its two neighbours (the
  // nearer first); -1 when there is none within the tolerance.
  int r = 0;
  auto probe = [&](int m) {
    const double f = line.a + line.b * m;
    if (!(f > -2.0 && f < n_minor + 1.0)) return -1.0;  // the line is outside the frame here
    const int r0 = static_cast<int>(f + 2.5) - 2;        // rounded (f + 2.5 > 0: truncation is floor)
    const int s = f >= r0 ? 1 : -1;
    const uint8_t* col = data + static_cast<size_t>(m) * major_stride;
    for (const int c : {r0, r0 + s, r0 - s}) {
      const double d = std::abs(c - f);
      if (c >= 0 && c < n_minor && d <= tolerance && col[static_cast<size_t>(c) * minor_stride]) {
        r = c;
        return d;
      }
    }
    return -1.0;
  };
  Walk w;
  w.first = INT_MAX;
  w.last = INT_MIN;
  lo = std::max(lo, 0);
  hi = std::min(hi, n_major - 1);
  // 0: no support at m, 1: support, 2: support that can be an end (within end_tolerance).
  auto kind = [&](int m) {
    const double d = probe(m);
    if (d < 0) return 0;
    if (hits) hits->emplace_back(m, r);
    if (d > end_tolerance) return 1;
    w.first = std::min(w.first, m);
    w.last = std::max(w.last, m);
    return 2;
  };
  int first_support = INT_MAX, last_support = INT_MIN;
  for (int m = lo; m <= hi; ++m)
    if (kind(m) > 0) {
      first_support = std::min(first_support, m);
      last_support = std::max(last_support, m);
    }
  // Outward from each side of [lo, hi], counting from its outermost support:
  // on while no more than max_gap px in a row lack support.
  auto outward = [&](int from, int dir, int gap) {
    for (int m = from; m >= 0 && m < n_major; m += dir) {
      gap = kind(m) > 0 ? 0 : gap + 1;
      if (gap > max_gap) break;
    }
  };
  const bool any = last_support >= first_support;
  outward(hi + 1, 1, any ? hi - last_support : 0);
  outward(lo - 1, -1, any ? first_support - lo : 0);
  if (w.last < w.first) {
    w.first = 0;
    w.last = -1;
  }
  return w;
}

namespace {
// Padded-image neighbour steps, clockwise from east (x right, y down).
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
// support_ values: a supporting pixel, and one a grown line has taken.
constexpr uint8_t kSupport = 2, kUsed = 1;

// Least-squares minor-on-major fit of (major, minor) points; false when they
// do not determine a line.
bool fit_axis(const std::vector<cv::Point>& pts, AxisLine& line) {
  if (pts.size() < 2) return false;
  double sm = 0, sr = 0, smm = 0, smr = 0;
  for (const auto& p : pts) {
    sm += p.x;
    sr += p.y;
    smm += double(p.x) * p.x;
    smr += double(p.x) * p.y;
  }
  const double n = static_cast<double>(pts.size());
  const double den = n * smm - sm * sm;
  if (den <= 1e-9) return false;
  line.b = (n * smr - sm * sr) / den;
  line.a = (sr - line.b * sm) / n;
  return true;
}
}  // namespace

void LineGrower::trace_chains() {
  const int rows = work_.rows - 2, cols = work_.cols - 2;
  const int step = static_cast<int>(work_.step);
  int off[8];
  for (int d = 0; d < 8; ++d) off[d] = kDx[d] + kDy[d] * step;
  // Follows unvisited pixels from q (clearing them), first step preferably in
  // direction d0 (-1: 4-neighbours first), then straight on where possible,
  // turning at most 90 degrees a step. Returns the first step's direction, -1 if none.
  auto follow = [&](uint8_t* q, int x, int y, int d0, std::vector<cv::Point>& dst) {
    static constexpr int kFirst[8] = {0, 2, 4, 6, 1, 3, 5, 7};
    static constexpr int kTurn[5] = {0, 1, -1, 2, -2};
    int d = -1, first = -1;
    for (;;) {
      int nd = -1;
      if (d < 0 && d0 < 0) {
        for (const int k : kFirst)
          if (q[off[k]]) { nd = k; break; }
      } else {
        const int c = d < 0 ? d0 : d;
        for (const int t : kTurn) {
          const int k = (c + t + 8) & 7;
          if (q[off[k]]) { nd = k; break; }
        }
        if (nd < 0 && d < 0)  // the preferred direction is empty: any neighbour
          for (const int k : kFirst)
            if (q[off[k]]) { nd = k; break; }
      }
      if (nd < 0) return first;
      if (first < 0) first = nd;
      q += off[nd];
      x += kDx[nd];
      y += kDy[nd];
      *q = 0;
      dst.emplace_back(x, y);
      d = nd;
    }
  };
  const int min_points = static_cast<int>(std::ceil(params_.min_seed_px / std::sqrt(2.0f))) + 1;
  std::vector<cv::Point>& fwd = hits_;  // scratch while tracing
  for (int y = 1; y <= rows; ++y) {
    uint8_t* row = work_.ptr<uint8_t>(y);
    int x = 1;
    while (x <= cols) {
      // Most of a row has no edge: skip 8 bytes at a time (the padding keeps reads inside the row's buffer).
      if (x + 8 <= cols + 1) {
        uint64_t word;
        std::memcpy(&word, row + x, 8);
        if (word == 0) { x += 8; continue; }
      }
      if (!row[x]) { ++x; continue; }
      uint8_t* q = row + x;
      *q = 0;
      back_.clear();
      fwd.clear();
      const int d1 = follow(q, x, y, -1, back_);
      follow(q, x, y, d1 < 0 ? -1 : (d1 + 4) & 7, fwd);
      const int n = static_cast<int>(back_.size() + 1 + fwd.size());
      int x0 = x, x1 = x, y0 = y, y1 = y;
      for (const auto* part : {&back_, &fwd})
        for (const auto& p : *part) {
          x0 = std::min(x0, p.x); x1 = std::max(x1, p.x);
          y0 = std::min(y0, p.y); y1 = std::max(y1, p.y);
        }
      if (std::max(x1 - x0, y1 - y0) + 1 >= params_.min_support_extent) {
        uint8_t* s = support_.ptr<uint8_t>(0);
        const size_t sstep = support_.step;
        s[(y - 1) * sstep + (x - 1)] = kSupport;
        for (const auto* part : {&back_, &fwd})
          for (const auto& p : *part) s[(p.y - 1) * sstep + (p.x - 1)] = kSupport;
      }
      if (n >= min_points) {
        const int begin = static_cast<int>(points_.size());
        for (auto it = back_.rbegin(); it != back_.rend(); ++it) points_.emplace_back(it->x - 1, it->y - 1);
        points_.emplace_back(x - 1, y - 1);
        for (const auto& p : fwd) points_.emplace_back(p.x - 1, p.y - 1);
        split_chain(begin, begin + n - 1);
      }
      ++x;
    }
  }
}

// Douglas-Peucker: pieces no point of which is farther than the tolerance from
// the chord; those at least min_seed_px long are kept.
void LineGrower::split_chain(int begin, int end) {
  const float tol = params_.split_tolerance_px;
  const float min_len = static_cast<float>(params_.min_seed_px);
  stack_.clear();
  stack_.emplace_back(begin, end);
  while (!stack_.empty()) {
    const auto [i, j] = stack_.back();
    stack_.pop_back();
    if ((j - i) * 1.4143f < min_len) continue;  // too few points for a seed
    const cv::Point a = points_[i], b = points_[j];
    const float dx = static_cast<float>(b.x - a.x), dy = static_cast<float>(b.y - a.y);
    const float len = std::hypot(dx, dy);
    float worst = -1;
    int k = -1;
    for (int m = i + 1; m < j; ++m) {
      const float px = static_cast<float>(points_[m].x - a.x), py = static_cast<float>(points_[m].y - a.y);
      const float d = len > 1e-6f ? std::abs(dx * py - dy * px) / len : std::hypot(px, py);
      if (d > worst) { worst = d; k = m; }
    }
    if (k >= 0 && worst > tol) {
      stack_.emplace_back(k, j);  // the left part first (popped next)
      stack_.emplace_back(i, k);
      continue;
    }
    if (len >= min_len) pieces_.push_back({i, j, len});
  }
}

void LineGrower::find(const cv::Mat& mask, float min_length, int max_gap, float max_gap_fraction,
                      std::vector<LineSegment>& out) {
  CV_Assert(mask.type() == CV_8U);
  tried_ = 0;
  work_.create(mask.rows + 2, mask.cols + 2, CV_8U);
  std::memset(work_.ptr(0), 0, work_.cols);
  std::memset(work_.ptr(work_.rows - 1), 0, work_.cols);
  for (int y = 0; y < mask.rows; ++y) {
    uint8_t* o = work_.ptr<uint8_t>(y + 1);
    o[0] = o[mask.cols + 1] = 0;
    std::memcpy(o + 1, mask.ptr(y), mask.cols);
  }
  support_.create(mask.size(), CV_8U);
  support_.setTo(0);
  points_.clear();
  pieces_.clear();
  trace_chains();
  // Longest first; the chains' order breaks ties, so the order is the mask's
  // (std::sort with a total order: no buffer, unlike stable_sort, each frame).
  std::sort(pieces_.begin(), pieces_.end(), [](const Piece& a, const Piece& b) {
    return a.length != b.length ? a.length > b.length : a.begin < b.begin;
  });
  for (const Piece& piece : pieces_) {
    int taken = 0;
    for (int i = piece.begin; i <= piece.end; ++i) taken += support_.at<uint8_t>(points_[i].y, points_[i].x) & kUsed;
    if (2 * taken >= piece.end - piece.begin + 1) continue;
    ++tried_;
    // The seed's line: total least squares over its points (exact for an
    // oblique piece, where a minor-on-major fit of a few px would tilt).
    double cx = 0, cy = 0;
    const int n = piece.end - piece.begin + 1;
    for (int i = piece.begin; i <= piece.end; ++i) { cx += points_[i].x; cy += points_[i].y; }
    cx /= n;
    cy /= n;
    double sxx = 0, syy = 0, sxy = 0;
    for (int i = piece.begin; i <= piece.end; ++i) {
      const double dx = points_[i].x - cx, dy = points_[i].y - cy;
      sxx += dx * dx; syy += dy * dy; sxy += dx * dy;
    }
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);  // direction of the largest spread
    const double ux = std::cos(theta), uy = std::sin(theta);
    AxisLine line;
    line.horizontal = std::abs(ux) >= std::abs(uy);
    int seed_lo, seed_hi;
    const cv::Point pa = points_[piece.begin], pb = points_[piece.end];
    if (line.horizontal) {
      line.b = uy / ux;
      line.a = cy - line.b * cx;
      seed_lo = std::min(pa.x, pb.x);
      seed_hi = std::max(pa.x, pb.x);
    } else {
      line.b = ux / uy;
      line.a = cx - line.b * cy;
      seed_lo = std::min(pa.y, pb.y);
      seed_hi = std::max(pa.y, pb.y);
    }
    Walk w;
    // Each walk starts from the seed, so that a walk carried too far by a
    // tilted line does not keep its reach.
    for (int it = 0; it <= params_.refits; ++it) {
      hits_.clear();
      const bool last = it == params_.refits;
      const double end_tolerance = params_.end_tolerance_px + params_.end_tolerance_slope_px * std::abs(line.b);
      w = walk_line(support_, line, seed_lo, seed_hi, max_gap, params_.follow_tolerance_px,
                    last ? end_tolerance : params_.follow_tolerance_px, &hits_);
      if (w.last < w.first) break;
      fit_axis(hits_, line);
    }
    for (int i = piece.begin; i <= piece.end; ++i) support_.at<uint8_t>(points_[i].y, points_[i].x) |= kUsed;
    if (w.last < w.first) continue;
    for (const auto& h : hits_) {
      if (line.horizontal) support_.at<uint8_t>(h.y, h.x) |= kUsed;
      else support_.at<uint8_t>(h.x, h.y) |= kUsed;
    }
    const float m0 = static_cast<float>(w.first), m1 = static_cast<float>(w.last);
    const float r0 = static_cast<float>(line.a + line.b * w.first), r1 = static_cast<float>(line.a + line.b * w.last);
    LineSegment s = line.horizontal ? LineSegment{m0, r0, m1, r1} : LineSegment{r0, m0, r1, m1};
    if (s.x1 > s.x2) { std::swap(s.x1, s.x2); std::swap(s.y1, s.y2); }
    if (s.length() < min_length || gap_fraction(support_, s) > max_gap_fraction) continue;
    out.push_back(s);
  }
}

}  // namespace star::vision
