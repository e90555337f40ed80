// Figure and ground along a line, on hand-drawn frames in rooftop's greys.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vision/line_surface.h"

namespace star::vision {
namespace {

const cv::Scalar kSky(176, 176, 191), kFar(134, 134, 150), kMid(100, 106, 125), kProp(77, 77, 89), kDark(53, 53, 61);

// Sky; a midground building from x=100 to 400 whose top is at y=110; a
// foreground roof from x=400 on whose cap (4 px, prop grey) is at y=110 too,
// its facade light with dark windows from y=124 and a dark left wall.
cv::Mat skyline_meets_roof() {
  cv::Mat f(256, 1024, CV_8UC3, kSky);
  cv::rectangle(f, cv::Rect(100, 110, 300, 146), kMid, cv::FILLED);
  cv::rectangle(f, cv::Rect(400, 110, 624, 146), kSky, cv::FILLED);
  cv::rectangle(f, cv::Rect(400, 110, 624, 4), kProp, cv::FILLED);
  cv::rectangle(f, cv::Rect(400, 110, 4, 146), kProp, cv::FILLED);
  for (int x = 410; x < 1024; x += 24) cv::rectangle(f, cv::Rect(x, 124, 12, 16), kDark, cv::FILLED);
  return f;
}

// The splitter with rooftop's parameters (on) over `lines`.
std::vector<LineSegment> split(const cv::Mat& f, std::vector<LineSegment> lines) {
  SurfaceParams p;
  p.on = true;
  SurfaceSplitter(p).split(f, lines);
  return lines;
}

TEST(LineSurface, AMergedSkylineAndRoofTopIsCutWhereTheFacadeBegins) {
  cv::Mat f = skyline_meets_roof();
  const std::vector<LineSegment> lines = split(f, {{100, 110, 1023, 110}});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].surface, -1);
  EXPECT_FLOAT_EQ(lines[0].x1, 100);
  EXPECT_EQ(lines[1].surface, 1);
  EXPECT_FLOAT_EQ(lines[1].x1, 400);  // the wall's 4 dark columns are figure
  EXPECT_FLOAT_EQ(lines[1].x2, 1023);
  EXPECT_FLOAT_EQ(lines[1].y1, 110);
}

TEST(LineSurface, TheFarCitysLightWindowsAreGround) {
  cv::Mat f(256, 1024, CV_8UC3, kSky);
  cv::rectangle(f, cv::Rect(0, 120, 1024, 136), kFar, cv::FILLED);
  for (int x = 3; x < 1024; x += 8) cv::rectangle(f, cv::Rect(x, 126, 2, 2), kSky, cv::FILLED);
  const std::vector<LineSegment> lines = split(f, {{0, 120, 1023, 120}});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].surface, -1);
  EXPECT_FLOAT_EQ(lines[0].x1, 0);
  EXPECT_FLOAT_EQ(lines[0].x2, 1023);
}

TEST(LineSurface, TheSkyInAGapBetweenTheCitysBuildingsIsNoFigure) {
  // The far city's tops at y=100 with a 40 px gap of sky between two
  // buildings, bridged by the line finder: sky under the line there, and
  // sky on the line too.
  cv::Mat f(256, 1024, CV_8UC3, kSky);
  cv::rectangle(f, cv::Rect(200, 100, 300, 156), kFar, cv::FILLED);
  cv::rectangle(f, cv::Rect(540, 100, 300, 156), kFar, cv::FILLED);
  const std::vector<LineSegment> lines = split(f, {{200, 100, 839, 100}});
  for (const auto& l : lines) EXPECT_EQ(l.surface, -1) << l.x1 << ".." << l.x2;
}

TEST(LineSurface, ProfileAgainstAPlainColumnScan) {
  cv::Mat f = skyline_meets_roof();
  SurfaceParams p;
  p.min_figure_run_px = 1;  // no run rules: the raw column test
  p.max_gap_px = 0;
  const LineSegment l{50, 108, 900, 112};
  std::vector<uint8_t> figure;
  surface_profile(f, l, p, figure);
  ASSERT_EQ(figure.size(), 851u);
  for (int x = 50; x <= 900; ++x) {
    const int y = static_cast<int>(std::lround(108 + 4.0 * (x - 50) / 850));
    bool ink = false;
    for (int r = y + p.rows_from; r <= y + p.rows_to; ++r) ink |= f.at<cv::Vec3b>(r, x)[1] < p.ink_level;
    ASSERT_EQ(figure[x - 50], ink) << "x=" << x;
  }
}

TEST(LineSurface, ACranesTopChordOverTheCityIsFigure) {
  // The jib's top chord (4 px of dark) with the midground city seen through
  // the lattice under it and the far city above: figure, all of it.
  cv::Mat f(256, 1024, CV_8UC3, kFar);
  cv::rectangle(f, cv::Rect(0, 106, 1024, 150), kMid, cv::FILLED);
  cv::rectangle(f, cv::Rect(0, 106, 500, 4), kDark, cv::FILLED);
  for (int x = 0; x < 500; x += 20) cv::line(f, {x, 150}, {x + 10, 110}, kDark);
  const std::vector<LineSegment> lines = split(f, {{0, 105, 900, 105}});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].surface, 1);
  EXPECT_FLOAT_EQ(lines[0].x1, 0);
  EXPECT_FLOAT_EQ(lines[0].x2, 499);
  EXPECT_EQ(lines[1].surface, -1);
}

TEST(LineSurface, SteepLinesAndAnOffSplitterAreLeftAlone) {
  cv::Mat f = skyline_meets_roof();
  const std::vector<LineSegment> lines = split(f, {{400, 110, 400, 255}, {100, 60, 900, 200}});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].surface, 0);
  EXPECT_EQ(lines[1].surface, 0);
  std::vector<LineSegment> merged{{100, 110, 1023, 110}};
  SurfaceSplitter(SurfaceParams{}).split(f, merged);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].surface, 0);
}

}  // namespace
}  // namespace star::vision
