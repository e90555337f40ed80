// The oracle's ablations (truth_vision.h): only the chosen parts of perception
// come from the truth, the rest stays what the VH's pass wrote.
#include <gtest/gtest.h>

#include "core/image.h"
#include "run/truth_vision.h"

namespace star::run {
namespace {

TEST(TruthParts, ParsesNamesAndRefusesOthers) {
  auto all = parse_truth_parts("all");
  ASSERT_TRUE(all.is_ok());
  EXPECT_TRUE(all.value().all());
  EXPECT_EQ(all.value().name(), "all");
  auto some = parse_truth_parts("objects+lines");
  ASSERT_TRUE(some.is_ok());
  EXPECT_FALSE(some.value().player);
  EXPECT_TRUE(some.value().objects);
  EXPECT_TRUE(some.value().lines);
  EXPECT_EQ(some.value().name(), "objects+lines");
  auto runner = parse_truth_parts("runner");
  ASSERT_TRUE(runner.is_ok());
  EXPECT_EQ(runner.value().name(), "player");
  auto bad = parse_truth_parts("objects,walls");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("'walls'"), std::string::npos) << bad.status().message();
  EXPECT_FALSE(parse_truth_parts(",").is_ok());
}

// A 960x320 frame prepared to 1024x256: x * 16/15, y * 0.8.
GroundTruth one_crate_scene() {
  GroundTruth t;
  t.player = {150, 100, 30, 40};
  t.objects.push_back({"crate", 1, {450, 200, 30, 30}, {450, 200, 30, 30}, true});
  TruthSurface roof;
  roof.top = {{0, 230}, {900, 230}};
  t.surfaces.push_back(roof);
  return t;
}

TEST(TruthParts, ObjectsOnlyReplacesObjectsAndKeepsThePassRunnerAndLines) {
  RgbImage frame(960, 320);
  TruthVision tv(vision::FramePrepParams{}, 3, parse_truth_parts("objects").value());
  EXPECT_TRUE(tv.amends_pass());
  EXPECT_FALSE(tv.gives_lines());
  tv.set(one_crate_scene(), frame.view());
  vision::VisionOutput out;
  out.lines.push_back({10, 50, 300, 50});
  out.detections.push_back({0, 170, 95, 0.5f, 20});   // the pass's runner (kept)
  out.detections.push_back({1, 800, 150, 0.5f, 20});  // a false crate (dropped)
  out.detections.push_back({2, 600, 150, 0.5f, 20});  // a false bomb (dropped)
  tv.perceive(cv::Mat(), {0, 0}, out);
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_FLOAT_EQ(out.lines[0].y1, 50);
  ASSERT_EQ(out.detections.size(), 2u);
  EXPECT_EQ(out.detections[0].class_id, 0);
  EXPECT_FLOAT_EQ(out.detections[0].x, 170);
  EXPECT_EQ(out.detections[1].class_id, 1);
  EXPECT_NEAR(out.detections[1].x, 465 * 16.0 / 15, 0.5);
  EXPECT_NEAR(out.detections[1].y, 215 * 0.8, 0.5);
}

TEST(TruthParts, AllIsTheOracleWithoutThePass) {
  RgbImage frame(960, 320);
  TruthVision tv(vision::FramePrepParams{}, 3);
  EXPECT_FALSE(tv.amends_pass());
  tv.set(one_crate_scene(), frame.view());
  vision::VisionOutput out;
  out.detections.push_back({1, 800, 150, 0.5f, 20});
  out.lines.push_back({10, 50, 300, 50});
  tv.perceive(cv::Mat(), {0, 0}, out);
  ASSERT_EQ(out.detections.size(), 2u);  // the runner and the crate, from the truth
  EXPECT_EQ(out.detections[0].class_id, 0);
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_NEAR(out.lines[0].y1, 230 * 0.8, 0.5);
  EXPECT_NEAR(out.lines[0].x2 - out.lines[0].x1, 900 * 16.0 / 15, 1.5);
}

// Rooftop's oracle sees walls as the Hough stage does: each building's left
// wall from its roof down, and a hallway's window from its floor up to the
// ceiling's underside, both clipped to the frame.
TEST(TruthParts, RooftopWallsAndHallwayWindowsAreVerticalLines) {
  RgbImage frame(960, 320);
  GroundTruth t;
  t.player = {150, 100, 30, 40};
  TruthSurface roof, hall, ceiling, offscreen;
  roof.top = {{-40, 230}, {300, 230}};  // its wall is left of the frame: not seen
  hall.top = {{450, 150}, {960, 150}};
  hall.kind = "hallway";
  ceiling.top = {{450, -30}, {960, -30}};  // above the frame's top
  ceiling.kind = "ceiling";
  offscreen.top = {{1200, 100}, {1500, 100}};
  t.surfaces = {roof, hall, ceiling, offscreen};
  TruthVision walls(vision::FramePrepParams{}, 3, TruthParts{}, true);
  walls.set(t, frame.view());
  vision::VisionOutput out;
  walls.perceive(cv::Mat(), {0, 0}, out);
  std::vector<vision::LineSegment> vertical;
  for (const auto& l : out.lines)
    if (l.x1 == l.x2) vertical.push_back(l);
  ASSERT_EQ(vertical.size(), 2u);
  const float x = 450 * 16.0f / 15;
  EXPECT_NEAR(vertical[0].x1, x, 0.5);  // the wall: from the floor to the frame's bottom
  EXPECT_NEAR(vertical[0].y1, 150 * 0.8, 0.5);
  EXPECT_NEAR(vertical[0].y2, 255, 0.5);
  EXPECT_NEAR(vertical[1].x1, x, 0.5);  // the window: from the frame's top to the floor
  EXPECT_NEAR(vertical[1].y1, 0, 0.5);
  EXPECT_NEAR(vertical[1].y2, 150 * 0.8, 0.5);
  // Without walls (the unicorn's oracle) only the top edges.
  TruthVision tops(vision::FramePrepParams{}, 3);
  tops.set(t, frame.view());
  vision::VisionOutput out2;
  tops.perceive(cv::Mat(), {0, 0}, out2);
  for (const auto& l : out2.lines) EXPECT_NE(l.x1, l.x2);
}

}  // namespace
}  // namespace star::run
