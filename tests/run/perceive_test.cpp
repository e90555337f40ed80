// The perceive criteria on hand-built frames.
#include <gtest/gtest.h>

#include "run/perceive.h"

using namespace star;
using namespace star::run;

namespace {
vision::Detection det(int c, float x, float y) {
  vision::Detection d;
  d.class_id = c;
  d.x = x;
  d.y = y;
  return d;
}
}  // namespace

TEST(PerceiveScore, RunnerWithinAQuarterOfItsHeight) {
  std::vector<LabelBox> truth{{0, cv::Rect2f(100, 100, 50, 40)}};  // centre (125, 120), 1/4 height = 10
  PerceiveCounts c;
  score_frame(truth, {det(0, 131, 127)}, {1024, 256}, 3, c);  // distance 9.2: found
  score_frame(truth, {det(0, 125, 131)}, {1024, 256}, 3, c);  // distance 11: not found, and a false positive
  score_frame(truth, {det(3, 125, 120)}, {1024, 256}, 3, c);  // "other" never counts
  EXPECT_EQ(c.frames, 3);
  EXPECT_EQ(c.present[0], 3);
  EXPECT_EQ(c.found[0], 1);
  EXPECT_EQ(c.false_positives[0], 1);
}

TEST(PerceiveScore, ObjectsInsideTheirBoxAndOfTheirClass) {
  std::vector<LabelBox> truth{{1, cv::Rect2f(500, 200, 30, 22)}, {2, cv::Rect2f(700, 50, 40, 60)}};
  PerceiveCounts c;
  // Crate detected inside, bomb detected as a crate (wrong class): crate found, bomb missed, one FP.
  score_frame(truth, {det(1, 510, 210), det(1, 720, 80)}, {1024, 256}, 3, c);
  EXPECT_EQ(c.present[1], 1);
  EXPECT_EQ(c.found[1], 1);
  EXPECT_EQ(c.present[2], 1);
  EXPECT_EQ(c.found[2], 0);
  EXPECT_EQ(c.false_positives[1], 1);
  // Just outside the crate's box: missed and false.
  PerceiveCounts d;
  score_frame(truth, {det(1, 531, 210), det(2, 739, 109)}, {1024, 256}, 3, d);
  EXPECT_EQ(d.found[1], 0);
  EXPECT_EQ(d.found[2], 1);
  EXPECT_EQ(d.false_positives[1], 1);
  EXPECT_EQ(d.false_positives[2], 0);
}

TEST(PerceiveScore, ObjectsMostlyOffScreenAreNotCountedButNotFalseEither) {
  std::vector<LabelBox> truth{{1, cv::Rect2f(1010, 200, 30, 22)}};  // 14 of 30 px visible
  PerceiveCounts c;
  score_frame(truth, {det(1, 1015, 210)}, {1024, 256}, 3, c);
  EXPECT_EQ(c.present[1], 0);
  EXPECT_EQ(c.false_positives[1], 0);
}

// The agent's own perception on a short seeded stretch of oracle play: the
// shipped models see the runner in most frames, and the scroll-speed estimate
// is compared with the truth on every scored frame once it is valid.
TEST(PerceiveAgent, ScoresTheAgentsDetectionsAndItsSpeedEstimate) {
  PerceiveOptions o;
  o.frames = 30;
  o.frame_stride = 4;
  auto r = perceive(o);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const Json& j = r.value();
  EXPECT_EQ(j["attention"], "agent");
  EXPECT_EQ(j["frames"], 30);
  EXPECT_EQ(j["runner_present"], 30);
  EXPECT_GE(j["runner_rate"].get<double>(), 0.6);
  EXPECT_GT(j["speed_px_s"]["frames_valid"].get<int>(), 20);
  EXPECT_LT(j["speed_px_s"]["abs_error_median"].get<double>(), 100.0);
  PerceiveOptions bad = o;
  bad.attention = "gaze";
  auto e = perceive(bad);
  ASSERT_FALSE(e.is_ok());
  EXPECT_NE(e.status().message().find("--attention: 'gaze'"), std::string::npos) << e.status().message();
}

// With --player agent the agent plays its own game, and its scene speed is
// also scored on the 100 frames before each of its jump presses.
TEST(PerceiveAgent, TheAgentPlaysAndItsSpeedIsScoredBeforeEachJump) {
  PerceiveOptions o;
  o.player = "agent";
  o.frames = 150;  // 600 ticks of seed 5000: a few gaps jumped
  o.frame_stride = 4;
  auto r = perceive(o);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const Json& j = r.value();
  EXPECT_EQ(j["player"], "agent");
  EXPECT_EQ(j["frames"], 150);
  EXPECT_GE(j["runner_rate"].get<double>(), 0.8);
  const Json& bj = j["speed_agent_before_jumps_px_s"];
  const int jumps = bj["jumps"].get<int>();
  EXPECT_GE(jumps, 1);
  EXPECT_LE(bj["frames_valid"].get<int>(), 100 * jumps);
  // 0.76 here (the first seconds, while the speed tracker locks); 0.95 on 2000 frames.
  EXPECT_GE(bj["within_50"].get<double>(), 0.7);
  // The oracle's game is another game: no before-jump figure, and other frames.
  PerceiveOptions oracle = o;
  oracle.player = "oracle";
  auto ro = perceive(oracle);
  ASSERT_TRUE(ro.is_ok()) << ro.status().message();
  EXPECT_FALSE(ro.value().contains("speed_agent_before_jumps_px_s"));
  PerceiveOptions bad = o;
  bad.player = "human";
  auto e = perceive(bad);
  ASSERT_FALSE(e.is_ok());
  EXPECT_NE(e.status().message().find("--player: 'human' (expected oracle or agent)"), std::string::npos);
  bad.player = "agent";
  bad.attention = "program";
  e = perceive(bad);
  ASSERT_FALSE(e.is_ok());
  EXPECT_NE(e.status().message().find("--player agent: needs --attention agent"), std::string::npos);
}

TEST(PerceiveScore, PlayerIsMeasuredFromItsReferencePointWhenGiven) {
  // The unicorn's torso (the paper's reference): box centre (125, 120), 1/4 height = 10; the torso's centre 12 px lower.
  LabelBox b{0, cv::Rect2f(100, 100, 50, 40)};
  b.has_ref = true;
  b.ref = {125, 132};
  PerceiveCounts c;
  score_frame({b}, {det(0, 125, 120)}, {512, 512}, 3, c);  // at the box centre: 12 from the torso, missed
  score_frame({b}, {det(0, 130, 138)}, {512, 512}, 3, c);  // 7.8 from the torso: found
  EXPECT_EQ(c.present[0], 2);
  EXPECT_EQ(c.found[0], 1);
  EXPECT_EQ(c.false_positives[0], 1);
}
