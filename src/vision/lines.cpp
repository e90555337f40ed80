#include "vision/lines.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace star::vision {

float gap_fraction(const cv::Mat& mask, const LineSegment& s) {
  const float dx = s.x2 - s.x1, dy = s.y2 - s.y1;
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(dx), std::abs(dy))));
  if (steps == 0) return 0.f;
  const bool horizontal = std::abs(dx) >= std::abs(dy);
  int missing = 0;
  for (int i = 0; i <= steps; ++i) {
    const float t = static_cast<float>(i) / steps;
    const int x = static_cast<int>(std::lround(s.x1 + t * dx));
    const int y = static_cast<int>(std::lround(s.y1 + t * dy));
    bool hit = false;
    for (int o = -1; o <= 1 && !hit; ++o) {
      const int px = horizontal ? x : x + o, py = horizontal ? y + o : y;
      if (px >= 0 && py >= 0 && px < mask.cols && py < mask.rows && mask.at<uint8_t>(py, px)) hit = true;
    }
    if (!hit) ++missing;
  }
  return static_cast<float>(missing) / (steps + 1);
}

namespace {
// Distance from a point to the infinite line through s.
float line_distance(const LineSegment& s, float x, float y) {
  const float dx = s.x2 - s.x1, dy = s.y2 - s.y1, len = std::hypot(dx, dy);
  return std::abs(dy * (x - s.x1) - dx * (y - s.y1)) / std::max(len, 1e-6f);
}

bool duplicates(const LineSegment& kept, const LineSegment& s, float dist) {
  const float ka = std::atan2(kept.y2 - kept.y1, kept.x2 - kept.x1);
  const float sa = std::atan2(s.y2 - s.y1, s.x2 - s.x1);
  float da = std::abs(ka - sa);
  if (da > static_cast<float>(M_PI) / 2) da = static_cast<float>(M_PI) - da;
  if (da > 0.05f) return false;  // about 3 degrees
  if (line_distance(kept, s.x1, s.y1) > dist || line_distance(kept, s.x2, s.y2) > dist) return false;
  // overlap along the kept segment's direction
  const float ux = (kept.x2 - kept.x1) / kept.length(), uy = (kept.y2 - kept.y1) / kept.length();
  const float t1 = (s.x1 - kept.x1) * ux + (s.y1 - kept.y1) * uy;
  const float t2 = (s.x2 - kept.x1) * ux + (s.y2 - kept.y1) * uy;
  return std::max(t1, t2) > 0 && std::min(t1, t2) < kept.length();
}
}  // namespace

namespace {
// Pieces [lo, hi] of one run: drops the sparser end piece (with the gap that
// parts it from the rest) until the run passes the gap rule. False when the
// run becomes shorter than min_length first.
bool trim_run(const std::vector<std::pair<int, int>>& pieces, int min_length, float max_gap_fraction, int& lo,
              int& hi) {
  long supported = 0;
  for (int i = lo; i <= hi; ++i) supported += pieces[i].second - pieces[i].first + 1;
  for (;;) {
    const int first = pieces[lo].first, last = pieces[hi].second;
    if (last - first < min_length) return false;
    const long span = last - first + 1;
    if (static_cast<float>(span - supported) / static_cast<float>(span) <= max_gap_fraction) return true;
    // lo < hi here: a single piece has no gap.
    const long lp = pieces[lo].second - pieces[lo].first + 1, lg = pieces[lo + 1].first - pieces[lo].second - 1;
    const long rp = pieces[hi].second - pieces[hi].first + 1, rg = pieces[hi].first - pieces[hi - 1].second - 1;
    // lp / (lp + lg) vs rp / (rp + rg): the sparser end goes; on a tie the shorter, then the right one.
    const long l = lp * (rp + rg), r = rp * (lp + lg);
    if (l < r || (l == r && lp < rp)) {
      supported -= lp;
      ++lo;
    } else {
      supported -= rp;
      --hi;
    }
  }
}
}  // namespace

void find_axis_runs(const cv::Mat& mask, int min_length, int max_gap, float max_gap_fraction,
                    std::vector<AxisRun>& out, AxisRunScratch& sc) {
  CV_Assert(mask.type() == CV_8U);
  const int rows = mask.rows, cols = mask.cols;
  const size_t begin = out.size();
  sc.support.assign(static_cast<size_t>(cols) + 8, 0);  // no reallocation once sized
  uint8_t* s = sc.support.data();
  auto emit = [&](int r, const uint8_t* own) {
    if (sc.pieces.empty()) return;
    int lo = 0, hi = static_cast<int>(sc.pieces.size()) - 1;
    if (!trim_run(sc.pieces, min_length, max_gap_fraction, lo, hi)) return;
    // The ends are edge pixels of the row itself: support from a neighbouring
    // row only (another edge one pixel off, such as a skyline roof behind the
    // building's end) does not extend a run.
    AxisRun run{r, sc.pieces[lo].first, sc.pieces[hi].second, 0};
    while (run.first <= run.last && !own[run.first]) ++run.first;
    while (run.last >= run.first && !own[run.last]) --run.last;
    if (run.last - run.first < min_length) return;
    int supported = 0;
    for (int x = run.first; x <= run.last; ++x) {
      supported += s[x] != 0;
      run.exact += own[x] != 0;
    }
    const int span = run.last - run.first + 1;
    if (static_cast<float>(span - supported) / static_cast<float>(span) > max_gap_fraction) return;
    out.push_back(run);
  };
  for (int r = 0; r < rows; ++r) {
    const uint8_t* a = mask.ptr<uint8_t>(std::max(r - 1, 0));
    const uint8_t* b = mask.ptr<uint8_t>(r);
    const uint8_t* c = mask.ptr<uint8_t>(std::min(r + 1, rows - 1));
    for (int x = 0; x < cols; ++x) s[x] = a[x] | b[x] | c[x];
    sc.pieces.clear();
    int x = 0;
    for (;;) {
      // Most of a row has no edge: skip it 8 bytes at a time (the buffer is padded with zeros).
      while (x < cols) {
        uint64_t word;
        std::memcpy(&word, s + x, 8);
        if (word != 0) break;
        x += 8;
      }
      while (x < cols && !s[x]) ++x;
      if (x >= cols) break;
      const int first = x;
      while (x < cols && s[x]) ++x;
      if (!sc.pieces.empty() && first - sc.pieces.back().second - 1 > max_gap) {
        emit(r, b);
        sc.pieces.clear();
      }
      sc.pieces.emplace_back(first, x - 1);
    }
    emit(r, b);
  }
  // One edge gives candidates in up to three adjacent rows (each sees it as
  // support): keep the row that holds the larger share of its own edge pixels.
  const size_t n = out.size() - begin;
  sc.dropped.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const AxisRun& ci = out[begin + i];
    for (size_t j = 0; j < n; ++j) {
      const AxisRun& cj = out[begin + j];
      if (j == i || std::abs(cj.row - ci.row) != 1 || cj.last < ci.first || cj.first > ci.last) continue;
      const long di = static_cast<long>(ci.exact) * (cj.last - cj.first + 1);
      const long dj = static_cast<long>(cj.exact) * (ci.last - ci.first + 1);
      if (dj > di || (dj == di && cj.row < ci.row)) {
        sc.dropped[i] = 1;
        break;
      }
    }
  }
  size_t k = begin;
  for (size_t i = 0; i < n; ++i)
    if (!sc.dropped[i]) out[k++] = out[begin + i];
  out.resize(k);
}

const cv::Mat& LineFinder::without_small_components(const cv::Mat& mask) {
  if (params_.min_component_extent <= 0) return mask;
  {
    const int n = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S);
    keep_.assign(static_cast<size_t>(n), 0);
    for (int i = 1; i < n; ++i)
      keep_[static_cast<size_t>(i)] = std::max(stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT)) >=
                                      params_.min_component_extent;
    filtered_.create(mask.size(), CV_8U);
    for (int y = 0; y < mask.rows; ++y) {
      const int* l = labels_.ptr<int>(y);
      uint8_t* o = filtered_.ptr<uint8_t>(y);
      for (int x = 0; x < mask.cols; ++x) o[x] = keep_[static_cast<size_t>(l[x])] ? 255 : 0;
    }
  }
  return filtered_;
}

void LineFinder::hough_candidates(const cv::Mat& mask) {
  raw_.clear();
  const cv::Mat* src = &without_small_components(mask);
  cv::HoughLinesP(*src, raw_, 1.0, params_.theta_step_deg * M_PI / 180.0, params_.hough_threshold,
                  params_.min_length * 0.7, params_.max_line_gap);
  for (const auto& r : raw_) {
    LineSegment s{float(r[0]), float(r[1]), float(r[2]), float(r[3])};
    if (s.x1 > s.x2) { std::swap(s.x1, s.x2); std::swap(s.y1, s.y2); }
    if (s.length() < params_.min_length) continue;
    if (gap_fraction(*src, s) > params_.max_gap_fraction) continue;
    candidates_.push_back(s);
  }
}

void LineFinder::axis_candidates(const cv::Mat& edges) {
  const cv::Mat& mask = params_.components_for_runs ? without_small_components(edges) : edges;
  const int min_len = static_cast<int>(std::ceil(params_.min_length));
  const int gap = static_cast<int>(params_.max_line_gap);
  runs_.clear();
  find_axis_runs(mask, min_len, gap, params_.max_gap_fraction, runs_, scratch_);
  for (const AxisRun& r : runs_)
    candidates_.push_back({float(r.first), float(r.row), float(r.last), float(r.row)});
  if (!params_.vertical) return;
  cv::transpose(mask, transposed_);
  runs_t_.clear();
  find_axis_runs(transposed_, min_len, gap, params_.max_gap_fraction, runs_t_, scratch_);
  for (const AxisRun& r : runs_t_)
    candidates_.push_back({float(r.row), float(r.first), float(r.row), float(r.last)});
}

void LineFinder::find(const cv::Mat& mask, std::vector<LineSegment>& out) {
  out.clear();
  candidates_.clear();
  if (params_.method == LineMethod::Hough)
    hough_candidates(mask);
  else if (params_.method == LineMethod::Grow)
    grower_.find(mask, params_.min_length, static_cast<int>(params_.max_line_gap), params_.max_gap_fraction, candidates_);
  else
    axis_candidates(mask);
  // Longest first; ties in a fixed order (top, then left), whatever the candidates' order.
  std::sort(candidates_.begin(), candidates_.end(), [](const LineSegment& a, const LineSegment& b) {
    const float la = a.length(), lb = b.length();
    if (la != lb) return la > lb;
    if (a.y1 != b.y1) return a.y1 < b.y1;
    if (a.x1 != b.x1) return a.x1 < b.x1;
    return a.y2 < b.y2;
  });
  const float dup_distance =
      params_.method == LineMethod::Grow ? params_.grow.duplicate_distance : params_.duplicate_distance;
  for (const auto& s : candidates_) {
    if (static_cast<int>(out.size()) >= params_.max_lines) break;
    bool dup = false;
    for (const auto& k : out) dup = dup || duplicates(k, s, dup_distance);
    if (!dup) out.push_back(s);
  }
}

}  // namespace star::vision
