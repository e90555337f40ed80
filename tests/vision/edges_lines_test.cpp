// Edges against a plain per-pixel Sobel; lines on synthetic masks with known segments.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/rng.h"
#include "vision/edges.h"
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
  LineFinder f;
  std::vector<LineSegment> out;
  f.find(m, out);
  EXPECT_TRUE(found(out, seg(50, 40, 650, 40)));
  EXPECT_TRUE(found(out, seg(100, 230, 300, 150)));
  EXPECT_TRUE(found(out, seg(400, 120, 894, 120)));
  for (const auto& l : out) {
    EXPECT_GE(l.length(), 100.f);
    EXPECT_FALSE(std::abs(l.y1 - 80) < 2 && std::abs(l.y2 - 80) < 2) << "dashed 33% line kept";
    EXPECT_LE(l.x1, l.x2);
  }
  EXPECT_EQ(out.size(), 3u);
}

TEST(Lines, SmallEdgeComponentsNeverMakeLines) {
  cv::Mat m = cv::Mat::zeros(256, 1024, CV_8U);
  // a facade of 16x10 window outlines in rows: collinear window edges line up
  // every 24 px with 8 px gaps (33%), which is not a line
  for (int y = 20; y < 240; y += 20)
    for (int x = 10; x < 1000; x += 24) cv::rectangle(m, cv::Rect(x, y, 16, 10), 255, 1);
  cv::line(m, {0, 250}, {900, 250}, 255);  // the one real line
  for (int extent : {0, 25}) {
    LineParams p;
    p.min_component_extent = extent;
    LineFinder f(p);
    std::vector<LineSegment> out;
    f.find(m, out);
    ASSERT_EQ(out.size(), 1u) << "extent " << extent;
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
  LineFinder f;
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

TEST(Lines, RoofOfARenderedBuildingThroughEdges) {
  cv::Mat g(256, 1024, CV_8U, cv::Scalar(180));  // sky
  cv::rectangle(g, cv::Rect(120, 150, 500, 106), cv::Scalar(70), cv::FILLED);  // building, roof at y = 150
  cv::Mat rgb, mask;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
  EdgeDetector().detect(rgb, mask);
  std::vector<LineSegment> out;
  LineFinder().find(mask, out);
  bool roof = false;
  for (const auto& l : out)
    roof = roof || (std::abs(l.y1 - 150) <= 1.5f && std::abs(l.y2 - 150) <= 1.5f && l.length() > 480);
  EXPECT_TRUE(roof);
}

}  // namespace
}  // namespace star::vision
