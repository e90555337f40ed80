// Curve tracing against known curves: synthetic dark shapes on a light sky,
// traced by the paper's recipe, compared with the true top edges; and the
// top-chain rule on hand-made polygons.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "vision/curves.h"

namespace star::vision {
namespace {

// A 512x512 light sky with a dark shape between top(x) and bottom(x) for x in [x0, x1].
RgbImage scene(const std::vector<std::tuple<int, int, std::function<double(double)>, std::function<double(double)>>>& shapes) {
  RgbImage img(512, 512);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      uint8_t* p = img.view().row(y) + 3 * x;
      p[0] = static_cast<uint8_t>(170 + y / 8);  // a gradient sky, brighter than 60%
      p[1] = 200;
      p[2] = 250;
    }
  for (const auto& [x0, x1, top, bottom] : shapes)
    for (int x = x0; x <= x1; ++x)
      for (int y = std::max(0, static_cast<int>(std::ceil(top(x)))); y < std::min(512.0, bottom(x)); ++y) {
        uint8_t* p = img.view().row(y) + 3 * x;
        p[0] = 140; p[1] = 70; p[2] = 110;  // purple-brown rock
      }
  return img;
}

// Mean |traced - true| of the top over the columns the curve covers (px), and the share covered.
double mean_error(const TracedCurve& c, int x0, int x1, const std::function<double(double)>& top, double* covered) {
  double sum = 0;
  int n = 0, inside = 0;
  for (int x = x0; x <= x1; ++x) {
    float y;
    ++n;
    if (!c.top_at(static_cast<float>(x), &y)) continue;
    ++inside;
    sum += std::abs(y - top(x));
  }
  *covered = n ? static_cast<double>(inside) / n : 0;
  return inside ? sum / inside : 1e9;
}

TEST(TopChain, PicksTheUpperSideFromLeftmostToRightmost) {
  // A clockwise-listed arch: top from (0,10) over (5,0) to (10,10), underside at y 20.
  std::vector<cv::Point2f> poly = {{0, 10}, {5, 0}, {10, 10}, {10, 20}, {0, 20}};
  auto top = top_chain(poly);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_EQ(top[0], cv::Point2f(0, 10));
  EXPECT_EQ(top[1], cv::Point2f(5, 0));
  EXPECT_EQ(top[2], cv::Point2f(10, 10));
  // The same polygon listed the other way round gives the same top.
  std::reverse(poly.begin(), poly.end());
  EXPECT_EQ(top_chain(poly), top);
}

TEST(CurveTracer, FlatSlabArchAndRampMatchTheirTrueTops) {
  auto flat_top = [](double) { return 300.0; };
  auto flat_bot = [](double) { return 380.0; };
  auto arch_top = [](double x) { return 200 - 60 * std::sin(3.14159265 * (x - 260) / 240); };
  auto arch_bot = [&](double x) { return arch_top(x) + 50; };
  auto ramp_top = [](double x) { return x < 60 ? 420.0 : x > 140 ? 470.0 : 420 + 50 * (x - 60) / 80; };
  auto ramp_bot = [](double) { return 512.0; };
  RgbImage img = scene({{20, 220, flat_top, flat_bot}, {260, 500, arch_top, arch_bot}});
  CurveTracer tracer;
  std::vector<TracedCurve> curves;
  tracer.trace(img.view(), curves);
  ASSERT_EQ(curves.size(), 2u);
  double cov = 0;
  EXPECT_LT(mean_error(curves[0], 20, 220, flat_top, &cov), 4.0);
  EXPECT_GT(cov, 0.95);
  EXPECT_LT(mean_error(curves[1], 260, 500, arch_top, &cov), 6.0);
  EXPECT_GT(cov, 0.95);
  // The arch's top rises in the middle: the traced peak is near the true one.
  float peak = 1e9f;
  for (const auto& p : curves[1].top) peak = std::min(peak, p.y);
  EXPECT_NEAR(peak, 140, 8);
  // Douglas-Peucker keeps far fewer points than the contour's cells.
  EXPECT_LT(curves[1].contour.size(), 30u);

  RgbImage ramp = scene({{0, 250, ramp_top, ramp_bot}});
  tracer.trace(ramp.view(), curves);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_LT(mean_error(curves[0], 0, 250, ramp_top, &cov), 5.0);
}

TEST(CurveTracer, SmallBlobsAndTheBrightBackgroundAreIgnored) {
  auto t = [](double) { return 100.0; };
  auto b = [](double) { return 112.0; };  // 40 x 12 px: about 5 x 1.5 grid cells, under 20
  RgbImage img = scene({{300, 340, t, b}});
  CurveTracer tracer;
  std::vector<TracedCurve> curves;
  tracer.trace(img.view(), curves);
  EXPECT_TRUE(curves.empty());
  // The small shape is in the mask (a few cells), the sky is not.
  EXPECT_GT(cv::countNonZero(tracer.mask()), 0);
  EXPECT_LE(cv::countNonZero(tracer.mask()), 20);
  EXPECT_EQ(tracer.mask().rows, 64);
  EXPECT_EQ(tracer.mask().cols, 64);
}

}  // namespace
}  // namespace star::vision
