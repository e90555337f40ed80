// Edges against a plain per-pixel Sobel; lines on synthetic masks with known segments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/rng.h"
#include "vision/edges.h"
#include "vision/line_grow.h"
#include "vision/lines.h"

namespace star::vision {
namespace {

// Plain reference of EdgeDetector on a grey image (given as RGB with R=G=B).
cv::Mat reference_edges(const cv::Mat& grey, int thr, bool thin) {
  const int h = grey.rows, w = grey.cols;
  auto px = [&](int y, int x) {  // OpenCV's default border: reflect 101
    y = y < 0 ? -y : (y >= h ? 2 * h - 2 - y : y);
    x = x < 0 ? -x : (x >= w ? 2 * w - 2 - x : x);
    return static_cast<int>(grey.at<uint8_t>(y, x));
  };
  cv::Mat gx(h, w, CV_32S), gy(h, w, CV_32S), m(h, w, CV_32S);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = (px(y - 1, x + 1) + 2 * px(y, x + 1) + px(y + 1, x + 1)) -
                     (px(y - 1, x - 1) + 2 * px(y, x - 1) + px(y + 1, x - 1));
      const int sy = (px(y + 1, x - 1) + 2 * px(y + 1, x) + px(y + 1, x + 1)) -
                     (px(y - 1, x - 1) + 2 * px(y - 1, x) + px(y - 1, x + 1));
      gx.at<int>(y, x) = sx;
      gy.at<int>(y, x) = sy;
      m.at<int>(y, x) = sx * sx + sy * sy;
    }
  cv::Mat out = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const int v = m.at<int>(y, x);
      bool on = std::sqrt(static_cast<double>(v)) >= thr;
      if (on && thin) {
        if (std::abs(gy.at<int>(y, x)) >= std::abs(gx.at<int>(y, x)))
          on = v >= m.at<int>(y - 1, x) && v > m.at<int>(y + 1, x);
        else
          on = v >= m.at<int>(y, x - 1) && v > m.at<int>(y, x + 1);
      }
      out.at<uint8_t>(y, x) = on ? 255 : 0;
    }
  return out;
}

cv::Mat scene_grey() {
  cv::Mat g(96, 200, CV_8U, cv::Scalar(60));
  cv::rectangle(g, cv::Rect(20, 40, 120, 50), cv::Scalar(140), cv::FILLED);  // a "building"
  cv::circle(g, cv::Point(170, 30), 12, cv::Scalar(220), cv::FILLED);
  cv::GaussianBlur(g(cv::Rect(100, 0, 100, 96)), g(cv::Rect(100, 0, 100, 96)), cv::Size(7, 7), 2.0);
  Rng rng(5);
  for (int i = 0; i < 300; ++i) g.at<uint8_t>(rng.range(0, 95), rng.range(0, 199)) = static_cast<uint8_t>(rng.range(0, 255));
  return g;
}

TEST(Edges, MatchPlainSobelReference) {
  const cv::Mat g = scene_grey();
  cv::Mat rgb;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
  for (bool thin : {false, true})
    for (int thr : {20, 40, 120}) {
      EdgeDetector e({thr, thin});
      cv::Mat mask;
      e.detect(rgb, mask);
      const cv::Mat ref = reference_edges(g, thr, thin);
      EXPECT_EQ(cv::countNonZero(mask != ref), 0) << "thr " << thr << " thin " << thin;
    }
}

// The one-pass kernel on noise (every pixel an edge candidate, every border
// case), at sizes that are no multiple of a vector.
TEST(Edges, MatchPlainSobelReferenceOnNoise) {
  Rng rng(11);
  for (const cv::Size size : {cv::Size(53, 37), cv::Size(17, 3), cv::Size(1024, 256)}) {
    cv::Mat g(size, CV_8U);
    for (int y = 0; y < g.rows; ++y)
      for (int x = 0; x < g.cols; ++x) g.at<uint8_t>(y, x) = static_cast<uint8_t>(rng.range(0, 255));
    cv::Mat rgb;
    cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
    for (bool thin : {false, true}) {
      cv::Mat mask;
      EdgeDetector({60, thin}).detect(rgb, mask);
      EXPECT_EQ(cv::countNonZero(mask != reference_edges(g, 60, thin)), 0) << size << " thin " << thin;
    }
  }
}

TEST(Edges, ThinningLeavesOnePixelPerStep) {
  cv::Mat g(40, 200, CV_8U, cv::Scalar(50));
  g(cv::Rect(0, 20, 200, 20)).setTo(150);  // a horizontal step at y = 20
  cv::Mat rgb, mask;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
  EdgeDetector({40, true}).detect(rgb, mask);
  for (int x = 1; x < 199; ++x) EXPECT_EQ(cv::countNonZero(mask.col(x)), 1) << x;
}

LineSegment seg(float x1, float y1, float x2, float y2) { return {x1, y1, x2, y2}; }

bool found(const std::vector<LineSegment>& ls, LineSegment want, float tol = 3) {
  for (const auto& l : ls)
    if (std::abs(l.x1 - want.x1) <= tol && std::abs(l.y1 - want.y1) <= tol && std::abs(l.x2 - want.x2) <= tol &&
        std::abs(l.y2 - want.y2) <= tol)
      return true;
  return false;
}

void dashed(cv::Mat& m, int y, int x0, int x1, int on, int off) {
  for (int x = x0; x <= x1; x += on + off) cv::line(m, {x, y}, {std::min(x + on - 1, x1), y}, 255);
}

TEST(Lines, FindsKnownSegmentsAndAppliesTheRules) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  cv::line(m, {50, 40}, {650, 40}, 255);     // long roof: kept
  cv::line(m, {100, 230}, {300, 150}, 255);  // slanted, 215 px: kept
  cv::line(m, {700, 210}, {780, 210}, 255);  // 80 px: too short
  dashed(m, 80, 100, 499, 40, 20);           // 33% gaps (each bridged by the Hough walk): dropped
  dashed(m, 120, 400, 899, 45, 5);           // 10% gaps: kept
  for (LineMethod method : {LineMethod::Hough, LineMethod::Grow}) {  // any orientation
    LineParams p;
    p.method = method;
    LineFinder f(p);
    std::vector<LineSegment> out;
    f.find(m, out);
    EXPECT_TRUE(found(out, seg(50, 40, 650, 40))) << int(method);
    EXPECT_TRUE(found(out, seg(100, 230, 300, 150))) << int(method);
    EXPECT_TRUE(found(out, seg(400, 120, 894, 120))) << int(method);
    for (const auto& l : out) {
      EXPECT_GE(l.length(), 100.f);
      EXPECT_FALSE(std::abs(l.y1 - 80) < 2 && std::abs(l.y2 - 80) < 2) << "dashed 33% line kept";
      EXPECT_LE(l.x1, l.x2);
    }
    EXPECT_EQ(out.size(), 3u) << int(method);
  }
}

TEST(Lines, SmallEdgeComponentsNeverMakeLines) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  // a facade of 16x10 window outlines in rows: collinear window edges line up
  // every 24 px with 8 px gaps (33%), which is not a line
  for (int y = 20; y < 240; y += 20)
    for (int x = 10; x < 1000; x += 24) cv::rectangle(m, cv::Rect(x, y, 16, 10), 255, 1);
  cv::line(m, {0, 250}, {900, 250}, 255);  // the one real line
  for (int extent : {0, 25})
    for (LineMethod method : {LineMethod::Hough, LineMethod::AxisRuns, LineMethod::Grow}) {
    LineParams p;
    p.method = method;
    p.min_component_extent = extent;
    LineFinder f(p);
    std::vector<LineSegment> out;
    f.find(m, out);
    ASSERT_EQ(out.size(), 1u) << "extent " << extent << " method " << int(method);
    EXPECT_TRUE(found(out, seg(0, 250, 900, 250)));
  }
}

TEST(Lines, GapFraction) {
  cv::Mat m = cv::Mat::zeros(20, 220, CV_8U);
  dashed(m, 10, 0, 199, 20, 5);  // 20 px of every 25 present
  const float g = gap_fraction(m, seg(0, 10, 199, 10));
  EXPECT_NEAR(g, 0.2f, 0.01f);
  // an edge one pixel off the segment still counts as support
  EXPECT_NEAR(gap_fraction(m, seg(0, 11, 199, 11)), g, 1e-6f);
  EXPECT_NEAR(gap_fraction(m, seg(0, 14, 199, 14)), 1.0f, 1e-6f);
}

TEST(Lines, AtMostTenLongestFirstNoDuplicates) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  for (int i = 0; i < 15; ++i) cv::line(m, {10, 10 + 16 * i}, {200 + 40 * i, 10 + 16 * i}, 255);
  cv::line(m, {10, 235}, {760, 235}, 255);  // a doubled edge beside the longest: a duplicate
  for (LineMethod method : {LineMethod::Hough, LineMethod::Grow}) {
  SCOPED_TRACE(int(method));
  LineParams p;
  p.method = method;
  LineFinder f(p);
  std::vector<LineSegment> out;
  f.find(m, out);
  ASSERT_EQ(out.size(), 10u);
  for (size_t i = 1; i < out.size(); ++i) EXPECT_GE(out[i - 1].length(), out[i].length());
  EXPECT_TRUE(found(out, seg(10, 234, 760, 234), 1.5f));  // the longest, once
  int near_longest = 0;
  for (const auto& l : out) near_longest += std::abs(l.y1 - 234.5f) < 2 ? 1 : 0;
  EXPECT_EQ(near_longest, 1);
  EXPECT_FALSE(found(out, seg(10, 10, 200, 10)));   // among the 5 shortest
  }
}

TEST(Lines, RoofOfARenderedBuildingThroughEdges) {
  cv::Mat g(256, 1024, CV_8U, cv::Scalar(180));  // sky
  cv::rectangle(g, cv::Rect(120, 150, 500, 106), cv::Scalar(70), cv::FILLED);  // building, roof at y = 150
  cv::Mat rgb, mask;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
  EdgeDetector().detect(rgb, mask);
  for (LineMethod method : {LineMethod::Hough, LineMethod::Grow}) {
    LineParams p;
    p.method = method;
    std::vector<LineSegment> out;
    LineFinder(p).find(mask, out);
    bool roof = false;
    for (const auto& l : out)
      roof = roof || (std::abs(l.y1 - 150) <= 1.5f && std::abs(l.y2 - 150) <= 1.5f && l.length() > 480);
    EXPECT_TRUE(roof) << int(method);
  }
}

TEST(Lines, AxisRunsFindTheRulesSegmentsAndNoSlantedOnes) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  cv::line(m, {50, 40}, {650, 40}, 255);     // long roof: kept
  cv::line(m, {100, 230}, {300, 150}, 255);  // slanted: not an axis run
  cv::line(m, {700, 210}, {780, 210}, 255);  // 80 px: too short
  dashed(m, 80, 100, 499, 40, 20);           // 33% gaps: dropped
  dashed(m, 120, 400, 899, 45, 5);           // 10% gaps: kept
  cv::line(m, {950, 20}, {950, 200}, 255);   // a wall: kept, vertical
  LineParams axis;
  axis.method = LineMethod::AxisRuns;
  LineFinder f(axis);
  std::vector<LineSegment> out;
  f.find(m, out);
  EXPECT_TRUE(found(out, seg(50, 40, 650, 40), 0.5f));
  EXPECT_TRUE(found(out, seg(400, 120, 894, 120), 0.5f));
  EXPECT_TRUE(found(out, seg(950, 20, 950, 200), 0.5f));
  EXPECT_EQ(out.size(), 3u);
  LineParams p = axis;
  p.vertical = false;
  LineFinder(p).find(m, out);
  EXPECT_EQ(out.size(), 2u);
}

// A run's end stops at its own row's last edge pixel: a collinear edge one
// row below (a skyline roof behind the building's end) does not extend it,
// and one edge gives one segment, in the row that holds it.
TEST(Lines, AxisRunsEndOnTheirOwnRowAndOneEdgeIsOneSegment) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  cv::line(m, {100, 100}, {400, 100}, 255);
  cv::line(m, {401, 101}, {440, 101}, 255);  // 1 px lower, touching
  cv::line(m, {100, 200}, {400, 200}, 255);  // seen as support by rows 199-201
  LineParams p;
  p.method = LineMethod::AxisRuns;
  p.min_component_extent = 0;
  p.vertical = false;
  std::vector<LineSegment> out;
  LineFinder(p).find(m, out);
  EXPECT_TRUE(found(out, seg(100, 100, 400, 100), 0.5f));
  EXPECT_TRUE(found(out, seg(100, 200, 400, 200), 0.5f));
  EXPECT_EQ(out.size(), 2u);
}

// Plain reference of find_axis_runs: per row, per pixel, no word skipping,
// every candidate checked against every other.
std::vector<AxisRun> reference_runs(const cv::Mat& m, int min_len, int max_gap, float frac) {
  std::vector<AxisRun> all;
  for (int r = 0; r < m.rows; ++r) {
    std::vector<int> sup(m.cols, 0);
    for (int dr = -1; dr <= 1; ++dr) {
      const int rr = std::clamp(r + dr, 0, m.rows - 1);
      for (int x = 0; x < m.cols; ++x) sup[x] |= m.at<uint8_t>(rr, x) != 0;
    }
    std::vector<std::pair<int, int>> pieces;
    auto emit = [&] {
      if (pieces.empty()) return;
      size_t lo = 0, hi = pieces.size() - 1;
      auto count = [&](int a, int b) { int c = 0; for (int x = a; x <= b; ++x) c += sup[x]; return c; };
      for (;;) {
        const int a = pieces[lo].first, b = pieces[hi].second;
        if (b - a < min_len) return;
        if (static_cast<float>(b - a + 1 - count(a, b)) / static_cast<float>(b - a + 1) <= frac) break;
        // densities (piece / piece + its gap) compared by cross-multiplying
        const long pl = pieces[lo].second - pieces[lo].first + 1, wl = pieces[lo + 1].first - pieces[lo].first;
        const long ph = pieces[hi].second - pieces[hi].first + 1, wh = pieces[hi].second - pieces[hi - 1].second;
        if (pl * wh < ph * wl || (pl * wh == ph * wl && pl < ph)) ++lo; else --hi;
      }
      AxisRun run{r, pieces[lo].first, pieces[hi].second, 0};
      while (run.first <= run.last && !m.at<uint8_t>(r, run.first)) ++run.first;
      while (run.last >= run.first && !m.at<uint8_t>(r, run.last)) --run.last;
      if (run.last - run.first < min_len) return;
      const int span = run.last - run.first + 1;
      if (static_cast<float>(span - count(run.first, run.last)) / static_cast<float>(span) > frac) return;
      for (int x = run.first; x <= run.last; ++x) run.exact += m.at<uint8_t>(r, x) != 0;
      all.push_back(run);
    };
    for (int x = 0; x < m.cols; ++x) {
      if (!sup[x]) continue;
      int e = x;
      while (e + 1 < m.cols && sup[e + 1]) ++e;
      if (!pieces.empty() && x - pieces.back().second - 1 > max_gap) { emit(); pieces.clear(); }
      pieces.emplace_back(x, e);
      x = e;
    }
    emit();
  }
  std::vector<AxisRun> kept;
  for (const auto& c : all) {
    bool drop = false;
    for (const auto& d : all) {
      if (std::abs(d.row - c.row) != 1 || d.last < c.first || d.first > c.last) continue;
      const long dc = long(c.exact) * (d.last - d.first + 1), dd = long(d.exact) * (c.last - c.first + 1);
      drop = drop || dd > dc || (dd == dc && d.row < c.row);
    }
    if (!drop) kept.push_back(c);
  }
  return kept;
}

TEST(Lines, AxisRunsMatchThePlainReferenceOnRandomMasks) {
  Rng rng(17);
  AxisRunScratch scratch;
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat m = cv::Mat::zeros(96, 300, CV_8U);
    for (int k = 0; k < 12; ++k) {  // dashed horizontal edges, some split over rows, plus noise
      const int y = rng.range(0, 95), x0 = rng.range(0, 200), x1 = std::min(299, x0 + rng.range(20, 200));
      const int on = rng.range(3, 40), off = rng.range(0, 30);
      for (int x = x0; x <= x1; x += on + off)
        cv::line(m, {x, y}, {std::min(x + on - 1, x1), std::clamp(y + rng.range(-1, 1), 0, 95)}, 255);
    }
    for (int k = 0; k < 400; ++k) m.at<uint8_t>(rng.range(0, 95), rng.range(0, 299)) = 255;
    std::vector<AxisRun> got;
    find_axis_runs(m, 40, 10, 0.15f, got, scratch);
    const std::vector<AxisRun> want = reference_runs(m, 40, 10, 0.15f);
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].row, want[i].row);
      EXPECT_EQ(got[i].first, want[i].first);
      EXPECT_EQ(got[i].last, want[i].last);
      EXPECT_EQ(got[i].exact, want[i].exact);
    }
  }
}

// A rendered street (prepared size): buildings with window grids and a
// hallway, blurred a little as the resize does. Both finders give every roof
// top within 2 px over 80% of its length; the axis runs no more flat segments
// away from the tops than the Hough transform.
TEST(Lines, AxisRunsAndHoughOnARenderedStreet) {
  cv::Mat g(256, 1024, CV_8U, cv::Scalar(176));  // sky
  cv::rectangle(g, cv::Rect(700, 90, 324, 166), cv::Scalar(150), cv::FILLED);  // skyline behind
  struct Roof { int x0, x1, y; };
  const Roof roofs[] = {{0, 380, 120}, {450, 760, 150}, {830, 1024, 100}};
  for (const Roof& r : roofs) {
    cv::rectangle(g, cv::Rect(r.x0, r.y, r.x1 - r.x0, 256 - r.y), cv::Scalar(90), cv::FILLED);
    for (int y = r.y + 12; y < 250; y += 28)
      for (int x = r.x0 + 8; x + 20 < r.x1; x += 34) cv::rectangle(g, cv::Rect(x, y, 20, 12), cv::Scalar(50), cv::FILLED);
  }
  cv::rectangle(g, cv::Rect(460, 155, 290, 40), cv::Scalar(120), cv::FILLED);  // a hallway's inside
  cv::GaussianBlur(g, g, cv::Size(3, 3), 0.6);
  cv::Mat rgb, mask;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
  EdgeDetector().detect(rgb, mask);
  for (LineMethod method : {LineMethod::Hough, LineMethod::AxisRuns, LineMethod::Grow}) {
    LineParams p;
    p.method = method;
    std::vector<LineSegment> out;
    LineFinder(p).find(mask, out);
    for (const Roof& r : roofs) {
      const float x1 = std::min(r.x1, 1023);
      bool hit = false;
      for (const auto& l : out)
        hit = hit || (std::abs(l.y1 - r.y) <= 2 && std::abs(l.y2 - r.y) <= 2 &&
                      std::min(l.x2, x1) - std::max(l.x1, float(r.x0)) >= 0.8f * (x1 - r.x0));
      EXPECT_TRUE(hit) << "roof at y " << r.y << " method " << int(method);
    }
  }
  auto away = [&](LineMethod method) {
    LineParams p;
    p.method = method;
    std::vector<LineSegment> out;
    LineFinder(p).find(mask, out);
    int n = 0;
    for (const auto& l : out) {
      if (std::abs(l.y2 - l.y1) > 0.1f * (l.x2 - l.x1) || l.x2 - l.x1 < 1) continue;
      bool near = false;
      for (const Roof& r : roofs) near = near || std::abs(l.y1 - r.y) <= 2;
      n += !near;
    }
    return n;
  };
  EXPECT_LE(away(LineMethod::AxisRuns), away(LineMethod::Hough) + 2);  // hallway edges and the skyline are real edges
}


// Plain reference of walk_line: every major coordinate's support judged on its
// own (all three pixels about the line, the nearest within the tolerance),
// then the extent found by scanning out from the interior.
Walk reference_walk(const cv::Mat& mask, const AxisLine& l, int lo, int hi, int max_gap, double tol, double end_tol,
                    std::vector<int>* support_out = nullptr) {
  const int n_major = l.horizontal ? mask.cols : mask.rows, n_minor = l.horizontal ? mask.rows : mask.cols;
  std::vector<int> sup(n_major, 0);  // 0 none, 1 support, 2 support that can be an end
  for (int m = 0; m < n_major; ++m) {
    const double f = l.a + l.b * m;
    const int r0 = static_cast<int>(std::floor(f + 0.5));
    double best = 1e9;
    for (int r = r0 - 1; r <= r0 + 1; ++r) {
      if (r < 0 || r >= n_minor) continue;
      const bool on = l.horizontal ? mask.at<uint8_t>(r, m) != 0 : mask.at<uint8_t>(m, r) != 0;
      if (on && std::abs(r - f) <= tol) best = std::min(best, std::abs(r - f));
    }
    if (best <= tol) sup[m] = best <= end_tol ? 2 : 1;
  }
  lo = std::max(lo, 0);
  hi = std::min(hi, n_major - 1);
  int a = hi + 1, b = lo - 1;  // outermost support reached to the left and right
  for (int m = lo; m <= hi; ++m)
    if (sup[m]) { a = std::min(a, m); b = std::max(b, m); }
  const bool any = b >= a;
  int right = hi, left = lo;  // the walks' last positions visited
  for (int m = hi + 1, gap = any ? hi - b : 0; m < n_major; ++m) {
    gap = sup[m] ? 0 : gap + 1;
    right = m;
    if (gap > max_gap) break;
  }
  for (int m = lo - 1, gap = any ? a - lo : 0; m >= 0; --m) {
    gap = sup[m] ? 0 : gap + 1;
    left = m;
    if (gap > max_gap) break;
  }
  Walk w;
  w.first = n_major;
  w.last = -1;
  for (int m = left; m <= right; ++m)
    if (sup[m] == 2) { w.first = std::min(w.first, m); w.last = std::max(w.last, m); }
  if (w.last < w.first) { w.first = 0; w.last = -1; }
  if (support_out) *support_out = sup;
  return w;
}

TEST(Lines, GrowWalkMatchesThePlainReference) {
  Rng rng(23);
  std::vector<cv::Point> hits;
  for (int trial = 0; trial < 300; ++trial) {
    cv::Mat m = cv::Mat::zeros(64, 160, CV_8U);
    for (int k = 0; k < 6; ++k)  // dashed lines at any angle, and specks
      cv::line(m, {rng.range(0, 159), rng.range(0, 63)}, {rng.range(0, 159), rng.range(0, 63)}, 255);
    for (int k = 0; k < 300; ++k) m.at<uint8_t>(rng.range(0, 63), rng.range(0, 159)) = 0;
    for (int k = 0; k < 100; ++k) m.at<uint8_t>(rng.range(0, 63), rng.range(0, 159)) = 255;
    AxisLine l;
    l.horizontal = rng.range(0, 1) == 1;
    const int n_minor = l.horizontal ? 64 : 160, n_major = l.horizontal ? 160 : 64;
    l.b = rng.uniform(-1.0, 1.0);
    l.a = rng.uniform(-10.0, n_minor + 10.0) - l.b * n_major / 2;
    const int lo = rng.range(0, n_major - 1), hi = std::min(n_major - 1, lo + rng.range(0, 30));
    const int gap = rng.range(0, 12);
    const double tol = trial % 2 ? 1.5 : 0.9, end_tol = trial % 3 ? 0.6 : tol;
    hits.clear();
    const Walk got = walk_line(m, l, lo, hi, gap, tol, end_tol, &hits);
    std::vector<int> sup;
    const Walk want = reference_walk(m, l, lo, hi, gap, tol, end_tol, &sup);
    ASSERT_EQ(got.first, want.first) << "trial " << trial;
    ASSERT_EQ(got.last, want.last) << "trial " << trial;
    for (const auto& h : hits) {  // each hit a supported pixel, the nearest to the line
      ASSERT_GT(sup[h.x], 0) << "trial " << trial;
      const double f = l.a + l.b * h.x;
      const bool on = l.horizontal ? m.at<uint8_t>(h.y, h.x) != 0 : m.at<uint8_t>(h.x, h.y) != 0;
      ASSERT_TRUE(on);
      ASSERT_LE(std::abs(h.y - f), tol + 1e-9);
    }
  }
}

// Known segments at angles all round, drawn with gaps (under the 15% rule,
// each under max_line_gap) among specks: each comes back once, both ends
// within 1 px, and nothing else does; segments with too many gaps do not.
TEST(Lines, GrowFindsSegmentsAtEveryAngleWithEndsWithinOnePixel) {
  Rng rng(31);
  for (int angle = 0; angle < 180; angle += 7) {
    SCOPED_TRACE(angle);
    cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
    const double t = angle * M_PI / 180.0, len = 150 + rng.range(0, 80);
    const cv::Point2d c(512 + rng.range(-200, 200), 128), u(std::cos(t), std::sin(t));
    const cv::Point2d a = c - u * (len / 2), b = c + u * (len / 2);
    // one digital line with gaps of 3-8 px every 30-50 px (about 10%), no end
    // piece shorter than 12 px (a speck of 4 px or less supports no line)
    std::vector<std::pair<double, double>> gaps;
    for (double s = rng.range(30, 50); s + 12 < len; s += rng.range(30, 50)) {
      const double e = s + rng.range(3, 8);
      if (e + 12 > len) break;
      gaps.emplace_back(s, e);
      s = e;
    }
    const cv::Point ia(cvRound(a.x), cvRound(a.y)), ib(cvRound(b.x), cvRound(b.y));
    cv::LineIterator it(m, ia, ib, 8);
    for (int k = 0; k < it.count; ++k, ++it) {
      const double along = (cv::Point2d(it.pos()) - a).dot(u);
      bool in_gap = false;
      for (const auto& [g0, g1] : gaps) in_gap = in_gap || (along >= g0 && along < g1);
      if (!in_gap) m.at<uint8_t>(it.pos()) = 255;
    }
    // a second segment at right angles with 40% gaps: dropped
    const cv::Point2d v(-u.y, u.x), c2 = c + u * (len / 2 + 80);
    for (double q = -70; q < 70; q += 10) cv::line(m, c2 + v * q, c2 + v * (q + 5), 255);
    for (int k = 0; k < 400; ++k) m.at<uint8_t>(rng.range(0, 255), rng.range(0, 1023)) = 255;
    LineParams p;
    p.method = LineMethod::Grow;
    std::vector<LineSegment> out;
    LineFinder(p).find(m, out);
    int matched = 0;
    for (const auto& l : out) {
      const cv::Point2d p1(l.x1, l.y1), p2(l.x2, l.y2);
      const bool fwd = cv::norm(p1 - a) + cv::norm(p2 - b) <= cv::norm(p1 - b) + cv::norm(p2 - a);
      const double e1 = cv::norm(p1 - (fwd ? a : b)), e2 = cv::norm(p2 - (fwd ? b : a));
      if (e1 <= 1.0 && e2 <= 1.0) {
        ++matched;
      } else {
        ADD_FAILURE() << "unexpected segment (" << l.x1 << "," << l.y1 << ")-(" << l.x2 << "," << l.y2 << "), want ("
                         << a.x << "," << a.y << ")-(" << b.x << "," << b.y << ")";
      }
    }
    EXPECT_EQ(matched, 1);
  }
}

// A gap longer than max_line_gap parts a line in two; the same mask gives the
// same segments from a fresh finder or a used one.
TEST(Lines, GrowSplitsAtLongGapsAndIsDeterministic) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  cv::line(m, {100, 60}, {400, 90}, 255);
  cv::line(m, {430, 93}, {700, 120}, 255);  // 30 px on along the same line
  LineParams p;
  p.method = LineMethod::Grow;
  LineFinder f(p);
  std::vector<LineSegment> out, again, fresh;
  f.find(m, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(found(out, seg(100, 60, 400, 90), 1));
  EXPECT_TRUE(found(out, seg(430, 93, 700, 120), 1));
  cv::Mat other = cv::Mat::zeros(256, 1024, CV_8U);
  cv::line(other, {10, 200}, {900, 10}, 255);
  f.find(other, again);
  f.find(m, again);
  LineFinder(p).find(m, fresh);
  ASSERT_EQ(again.size(), out.size());
  ASSERT_EQ(fresh.size(), out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(again[i].x1, out[i].x1); EXPECT_EQ(again[i].y1, out[i].y1);
    EXPECT_EQ(again[i].x2, out[i].x2); EXPECT_EQ(again[i].y2, out[i].y2);
    EXPECT_EQ(fresh[i].x1, out[i].x1); EXPECT_EQ(fresh[i].y2, out[i].y2);
  }
}

// Rendered streets (prepared size) of random buildings: window grids, crates
// on the roofs, gaps between buildings, a skyline behind, blurred a little as
// the resize does. Every roof top is found by the grown lines (within 2 px
// over 80% of its length), each end inside the frame within 2 px, and every
// top that OpenCV's probabilistic Hough finds is among them.
TEST(Lines, GrowFindsEveryRoofOfRenderedStreetsAndWhatHoughFinds) {
  Rng rng(41);
  int hough_tops = 0, grow_tops = 0, all_tops = 0;
  for (int street = 0; street < 6; ++street) {
    SCOPED_TRACE(street);
    cv::Mat g(256, 1024, CV_8U, cv::Scalar(176));
    const int sky = rng.range(60, 110);
    cv::rectangle(g, cv::Rect(0, sky, 1024, 256 - sky), cv::Scalar(150), cv::FILLED);  // skyline behind
    struct Roof { int x0, x1, y; };
    std::vector<Roof> roofs;
    for (int x = rng.range(-100, 0); x < 1024;) {
      const int w = rng.range(180, 420), y = rng.range(sky + 20, 200);
      roofs.push_back({x, x + w, y});
      x += w + rng.range(40, 120);
    }
    for (const Roof& r : roofs) {
      cv::rectangle(g, cv::Rect(r.x0, r.y, r.x1 - r.x0, 256 - r.y), cv::Scalar(90), cv::FILLED);
      for (int y = r.y + 14; y < 250; y += 28)
        for (int x = r.x0 + 8; x + 20 < r.x1; x += 34) cv::rectangle(g, cv::Rect(x, y, 20, 12), cv::Scalar(50), cv::FILLED);
      const int cx = r.x0 + rng.range(40, r.x1 - r.x0 - 60);  // a crate standing on the roof
      cv::rectangle(g, cv::Rect(cx, r.y - 24, 24, 24), cv::Scalar(120), cv::FILLED);
    }
    cv::GaussianBlur(g, g, cv::Size(3, 3), 0.6);
    cv::Mat rgb, mask;
    cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
    EdgeDetector().detect(rgb, mask);
    LineParams hp, gp;
    hp.method = LineMethod::Hough;
    gp.method = LineMethod::Grow;
    std::vector<LineSegment> hl, gl;
    LineFinder(hp).find(mask, hl);
    LineFinder(gp).find(mask, gl);
    auto match = [](const std::vector<LineSegment>& ls, float x0, float x1, int y) -> const LineSegment* {
      for (const auto& l : ls)
        if (std::abs(l.y1 - y) <= 2 && std::abs(l.y2 - y) <= 2 &&
            std::min(l.x2, x1) - std::max(l.x1, x0) >= 0.8f * (x1 - x0))
          return &l;
      return nullptr;
    };
    for (const Roof& r : roofs) {
      const float x0 = std::max(r.x0, 0), x1 = std::min(r.x1 - 1, 1023);
      if (x1 - x0 < 100) continue;
      ++all_tops;
      const LineSegment* h = match(hl, x0, x1, r.y);
      const LineSegment* l = match(gl, x0, x1, r.y);
      hough_tops += h != nullptr;
      grow_tops += l != nullptr;
      EXPECT_TRUE(l) << "roof " << r.x0 << ".." << r.x1 << " at y " << r.y;
      if (!l) continue;
      if (r.x0 > 2) {
        EXPECT_NEAR(l->x1, r.x0, 2.0f) << "roof at y " << r.y;
      }
      if (r.x1 < 1022) {
        EXPECT_NEAR(l->x2, r.x1 - 1, 2.0f) << "roof at y " << r.y;
      }
    }
  }
  EXPECT_GE(grow_tops, hough_tops);
  EXPECT_EQ(grow_tops, all_tops);
}

}  // namespace
}  // namespace star::vision
