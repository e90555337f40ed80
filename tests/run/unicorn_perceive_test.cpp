// perceive measures the unicorn as the paper does: from the centre of its
// torso (the paper: "within 1/4 of unicorn's height from the center of the
// unicorn's torso"), which the truth gives apart from the draw box (horn tip
// to hooves, tail to muzzle: its centre is at the top of the barrel).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "core/json.h"
#include "games/ground_truth.h"
#include "games/unicorn/unicorn.h"
#include "run/collect.h"
#include "run/perceive.h"
#include "run/unicorn_oracle.h"
#include "vision/frame_prep.h"

namespace star::run {
namespace {

TEST(UnicornPerceive, TorsoLiesInTheDrawBoxBelowItsCentre) {
  unicorn::Unicorn g;
  UnicornOracle o;
  GroundTruth t;
  RgbImage img(g.frame_width(), g.frame_height());
  const vision::FramePrep prep(vision::FramePrepParams{});
  g.reset(3);
  o.reset();
  int grounded = 0, visible = 0;
  for (int f = 0; f < 60 * 30 && !g.over(); ++f) {
    g.truth(t);
    g.step(o.act(t, f / 60.0));
    g.truth(t);
    if (!t.player_visible || t.player_state == "dead") continue;
    ++visible;
    ASSERT_GT(t.player_torso.w, 0);
    const double cx = t.player_torso.cx(), cy = t.player_torso.cy();
    EXPECT_TRUE(t.player.contains(cx, cy)) << "frame " << f;
    if (t.player_state != "run") continue;
    ++grounded;
    // Upright: the barrel's middle is 12 of the art's 78 px below the box centre.
    EXPECT_NEAR(cy - t.player.cy(), 12 * t.scale, 0.5) << "frame " << f;
    EXPECT_NEAR(cx, t.player.cx(), 0.5) << "frame " << f;
  }
  EXPECT_GT(visible, 600);
  EXPECT_GT(grounded, 200);
  // The prepared label box carries it as the player's reference point.
  std::vector<LabelBox> boxes;
  t.player_visible = true;
  g.render(img.view());
  prepared_label_boxes(t, prep, img.view(), 3, boxes);
  ASSERT_FALSE(boxes.empty());
  EXPECT_TRUE(boxes[0].has_ref);
}

// The agent's own unicorn (the notepad's tracked position) is scored beside
// the raw detections, in the frames an explosion hides it too; its speed (the
// scene's, which the program plays with) beside the estimator's.
TEST(UnicornPerceive, ScoresTheTrackedUnicornInVisibleAndHiddenFrames) {
  PerceiveOptions o;
  o.game = "unicorn";
  o.frames = 132;
  o.frame_stride = 16;  // past tick 2020 of seed 5000, where a dashed star's blast hides the unicorn
  o.events_path = ::testing::TempDir() + "unicorn_perceive_events.jsonl";
  auto r = perceive(o);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const Json& j = r.value();
  const Json& tr = j["unicorn_tracked"];
  const int hidden = j["unicorn_hidden_frames"].get<int>();
  EXPECT_GE(hidden, 2);
  EXPECT_EQ(tr["hidden_frames"].get<int>(), hidden);
  EXPECT_EQ(tr["frames"].get<int>(), j["unicorn_present"].get<int>() + hidden);
  EXPECT_GE(tr["rate"].get<double>(), 0.8);
  EXPECT_LE(tr["carried_found"].get<int>(), tr["carried_frames"].get<int>());
  EXPECT_GE(tr["carried_frames"].get<int>(), 1);
  const double with_hidden = tr["rate_with_hidden"].get<double>();
  EXPECT_NEAR(with_hidden * tr["frames"].get<int>(),
              tr["rate"].get<double>() * j["unicorn_present"].get<int>() + tr["rate_hidden"].get<double>() * hidden,
              1e-6);
  EXPECT_GT(j["speed_agent_px_s"]["frames_valid"].get<int>(), 100);
  EXPECT_LT(j["speed_agent_px_s"]["abs_error_median"].get<double>(), 50.0);
  // One "player" event per scored frame with the unicorn in the frame, hidden ones marked.
  std::ifstream in(o.events_path);
  int players = 0, hidden_events = 0;
  for (std::string line; std::getline(in, line);) {
    const Json e = Json::parse(line);
    if (e["event"] != "player") continue;
    ++players;
    hidden_events += e["hidden"].get<bool>();
    EXPECT_EQ(e["known"].get<bool>() && std::hypot(e["tx"].get<double>() - e["x"].get<double>(),
                                                   e["ty"].get<double>() - e["y"].get<double>()) <=
                                            0.25 * e["h"].get<double>(),
              e["found"].get<bool>());
  }
  EXPECT_EQ(players, tr["frames"].get<int>());
  EXPECT_EQ(hidden_events, hidden);
}

// The paper's speed measure in the agent's own game: the scroll it plays with
// on the 100 frames before each of its jump presses. Its dashes spike the
// camera's scroll (up to +400 px/s); the pull is predicted from its own dash
// presses (CameraPull) and shifts far from the prediction are not counted.
// Seeds 5000-5001 over 2000 frames: 0.76 within +-20 px/s (0.19 when the pull
// was read off the unicorn's detected offset alone); here the first 1200 ticks.
TEST(UnicornPerceive, TheAgentsSpeedBeforeItsJumpsIsMostlyWithin20PxS) {
  PerceiveOptions o;
  o.game = "unicorn";
  o.player = "agent";
  o.frames = 300;
  o.frame_stride = 4;
  auto r = perceive(o);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const Json& bj = r.value()["speed_agent_before_jumps_px_s"];
  EXPECT_GE(bj["jumps"].get<int>(), 10);
  EXPECT_GE(bj["within_20"].get<double>(), 0.7);  // 0.82 when written
  EXPECT_LE(bj["abs_error_median"].get<double>(), 15.0);
  // The same frames where the truth is measurable from the frames (a
  // platform's end in view in the frame and the one before): a part of them,
  // as the unicorn flies over long gaps with no end in view.
  const Json& bm = r.value()["speed_agent_before_jumps_measurable_px_s"];
  const int all = 100 * bj["jumps"].get<int>();
  EXPECT_GT(bm["frames"].get<int>(), 0);
  EXPECT_LT(bm["frames"].get<int>(), all);
  EXPECT_LE(bm["frames_valid"].get<int>(), bm["frames"].get<int>());
  EXPECT_NEAR(bm["share_of_before_jump_frames"].get<double>(), static_cast<double>(bm["frames"].get<int>()) / all, 1e-9);
}

}  // namespace
}  // namespace star::run
