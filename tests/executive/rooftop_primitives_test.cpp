// The rooftop program's should_jump predicate (executive/rooftop_primitives.cpp)
// on a hand-made scene, through the registry as the vTE calls it: what the
// notepad's memory of earlier frames changes in the planner's query.
#include <gtest/gtest.h>

#include "primitive_fixture.h"

namespace star::executive {
namespace {

using V = Value;

class RooftopPrimitives : public testing::PrimitiveFixture {
 protected:
  void SetUp() override { init("rooftop", 1024, 256, testing::rooftop_like_model()); }
  // The runner at x 150 on a roof at y 200 that ends at x0; the next roof
  // starts gap_px after it, rise_px higher; the world scrolls at 1000 px/s.
  void scene(float x0, float gap_px, float rise_px) {
    auto& sc = mem_.notepad.scene;
    sc.runner_known = sc.runner_detected = true;
    sc.runner_x = 150;
    sc.runner_y = 200 - 14;
    sc.speed_valid = true;
    sc.speed_px_s = 1000;
    sc.current.found = true;
    sc.current.extends_past_right = false;
    sc.current.edge = {0, 200, x0, 200};
    sc.next.found = true;
    sc.next.extends_past_right = true;
    sc.next.edge = {x0 + gap_px, 200 - rise_px, 1024, 200 - rise_px};
  }
  // Frames in a row the next roof's height has held (update_sink's count).
  void steady_frames(int n) {
    auto& np = mem_.notepad;
    int s = np.find("rooftop.next_steady_frames");
    if (s < 0) s = np.define("rooftop.next_steady_frames", V::integer(0));
    np.var(s) = V::integer(n);
  }
  // should_jump {target: gap, comfort: 0, lead_s: 0.05} (the program waits for the last moment).
  bool should_jump_gap(ExecutionContext& c) {
    return pred_named("should_jump", c, {{"target", V::string("gap")}, {"lead_s", V::number(0.05)}, {"comfort", V::number(0)}});
  }
};

// A next roof read in this frame only is no reason to jump before the last
// moment (pixel seed 2029 at 54.5 s: a roof misread 100 px low for one frame
// was jumped 400 px early). Held for a frame, the same reading is jumped at
// the last frame a jump still clears it.
TEST_F(RooftopPrimitives, ANextRoofReadInOneFrameOnlyGivesNoEarlyJump) {
  ExecutionContext c = ctx(5.0);
  // Slide a gap 150 px wide to a roof 80 px higher towards the runner, a
  // frame at a time, until the held reading jumps: the higher roof needs run
  // in the air, so it jumps before its back reaches the edge.
  float jumped_at = -1;
  for (float x0 = 900; x0 > 150 && jumped_at < 0; x0 -= 1000.0f / 60) {
    scene(x0, 150, 80);
    steady_frames(1);
    if (should_jump_gap(c)) jumped_at = x0;
  }
  ASSERT_GT(jumped_at, 0) << "the held reading never jumped";
  EXPECT_GT(jumped_at - 150 - 12, 1000 * 0.05) << "jumped only at the last moment of the edge";
  EXPECT_GT(mem_.notepad.planned_press_s, 0);
  // The same frame with the reading new: no jump yet.
  scene(jumped_at, 150, 80);
  steady_frames(0);
  EXPECT_FALSE(should_jump_gap(c));
  EXPECT_EQ(mem_.notepad.planned_press_s, 0);
  // At the edge itself it jumps all the same, held or not.
  scene(150 + 12 + 20, 150, 80);
  EXPECT_TRUE(should_jump_gap(c));
}

// Oracle seed 1002 at 33.1 s: landed 66 px before a crate, the planner held
// the jump to clear the crate's art (28 px, plus clearance) and found no
// press that rises so high in time, so it ran into it (30% of the speed
// lost). The crate's hitbox is its bottom 2 game px: with crate_h_px the jump
// holds clearance over that height only, and a hop clears it.
TEST_F(RooftopPrimitives, ACrateJustAheadIsHoppedWhenOnlyItsBottomMustBeCleared) {
  ExecutionContext c = ctx(5.0);
  scene(1000, 100, 0);
  mem_.notepad.scene.current.extends_past_right = true;
  auto& sc = mem_.notepad.scene;
  sc.obstacle_found = true;
  sc.obstacle_class = 1;
  sc.obstacle_x = 150 + 12 + 66 + 14;  // its left edge 66 px ahead of the front
  sc.obstacle_y = 200 - 14;
  const std::map<std::string, V> obstacle = {{"target", V::string("obstacle")}, {"lead_s", V::number(0.12)},
                                             {"comfort", V::number(0.7)}, {"runner_half_h", V::number(20)}};
  EXPECT_FALSE(pred_named("should_jump", c, obstacle)) << "the art's 28 px: no press rises so high in time";
  auto low = obstacle;
  low["crate_h_px"] = V::number(4);
  ASSERT_TRUE(pred_named("should_jump", c, low)) << "4 px: a hop clears it";
  EXPECT_GT(mem_.notepad.planned_press_s, 0);
  EXPECT_LE(mem_.notepad.planned_press_s, 0.05) << "the shortest press";
  // The same crate 40 px farther: the art's height is cleared then.
  sc.obstacle_x += 40;
  EXPECT_TRUE(pred_named("should_jump", c, obstacle));
}

// Pixel agent, seeds 1012 and 1029: in a hallway, the ceiling block ends
// 8 game px (17 px here) past the floor, and its right side, a wall up out of
// view just past the roof's end, was read as the next building's. The
// biggest jump, its apex at that wall 400-700 px early, fell short of the
// real roof. A next building's wall lies at least the game's shortest gap
// (0.11 s) past the end: with wall_gap_s nearer walls are not it.
TEST_F(RooftopPrimitives, AWallUpOutOfViewJustPastTheRoofEndIsNotTheNextBuilding) {
  ExecutionContext c = ctx(5.0);
  // The runner's front at 162; no next roof in view; the world at 1000 px/s.
  // The first frame, sliding the roof's end towards the runner, that jumps:
  // how far ahead of the front the end was then.
  auto first_jump = [&](float wall_past_end, double wall_gap_s) {
    for (float x0 = 900; x0 > 150; x0 -= 1000.0f / 60) {
      scene(x0, 0, 0);
      mem_.notepad.scene.next.found = false;
      mem_.blackboard.lines = {vision::LineSegment{x0 + wall_past_end, 0, x0 + wall_past_end, 255}};
      steady_frames(1);
      if (pred_named("should_jump", c, {{"target", V::string("gap")}, {"lead_s", V::number(0.05)},
                                         {"comfort", V::number(0)}, {"tall_wall_px", V::number(4)},
                                         {"wall_gap_s", V::number(wall_gap_s)}}))
        return x0 - 162;
    }
    return -1.0f;
  };
  const float hall_end = first_jump(20, 0);
  ASSERT_GT(hall_end, 0);
  EXPECT_GT(hall_end, 250) << "without wall_gap_s: the biggest jump, timed for its apex at the wall, goes early";
  const float ignored = first_jump(20, 0.08);
  ASSERT_GT(ignored, 0);
  EXPECT_LT(ignored, 100) << "20 px is nearer than 0.08 s at 1000 px/s: no wall, a jump near the end";
  // A real wall 300 px on (0.3 s) still counts: the same jump as without the rule.
  EXPECT_FLOAT_EQ(first_jump(300, 0.08), first_jump(300, 0));
}

// Oracle, seeds 1010, 1019, 1029, 1042: a hallway's window (its start, from
// the floor up to a ceiling above the view) came in at the frame's right
// edge before its floor had scrolled in far enough to be seen: a wall up out
// of view, the biggest jump, into the ceiling's face. With wall_edge_px a wall
// that near the edge waits a frame; one farther in is the same wall as before.
TEST_F(RooftopPrimitives, AWallUpOutOfViewAtTheFramesEdgeWaitsAFrame) {
  ExecutionContext c = ctx(5.0);
  auto jumps = [&](float wall_x, double wall_edge_px) {
    scene(700, 0, 0);
    mem_.notepad.scene.speed_px_s = 1700;
    mem_.notepad.scene.next.found = false;
    mem_.blackboard.lines = {vision::LineSegment{wall_x, 0, wall_x, 200}};
    steady_frames(1);
    return pred_named("should_jump", c, {{"target", V::string("gap")}, {"lead_s", V::number(0.05)},
                                         {"comfort", V::number(0)}, {"tall_wall_px", V::number(4)},
                                         {"wall_edge_px", V::number(wall_edge_px)}});
  };
  EXPECT_TRUE(jumps(1015, 0)) << "without the rule: 0.5 s off, the biggest jump at once";
  EXPECT_GT(mem_.notepad.planned_press_s, 0.3);
  EXPECT_FALSE(jumps(1015, 32)) << "9 px from the edge: not yet a wall";
  EXPECT_TRUE(jumps(1015 - 1700.0f / 60, 32)) << "a frame later, 37 px in: the wall";
  EXPECT_GT(mem_.notepad.planned_press_s, 0.3);
}

// Oracle, seeds 1000-1049 at fixed 16 ms: a hop over a crate came down onto
// the next crate on the roof, or just before it (75 of 411 crate hits).
// With land_runway_s the hop must leave that much run before the next crate
// or pass it; a hop that cannot is still better than running into this one.
TEST_F(RooftopPrimitives, AHopOverACrateDoesNotComeDownOntoTheNextOne) {
  ExecutionContext c = ctx(5.0);
  const double v = 1000;
  auto setup = [&](float next_crate_x) {
    scene(1000, 100, 0);
    auto& sc = mem_.notepad.scene;
    sc.current.extends_past_right = true;
    sc.current.edge = {0, 200, 1024, 200};
    sc.obstacle_found = true;
    sc.obstacle_class = 1;
    sc.obstacle_x = 150 + 12 + 60 + 14;  // its left edge 60 px ahead of the front
    sc.obstacle_y = 200 - 14;
    auto& objs = mem_.notepad.objects;
    objs.clear();
    objs.push_back(memory::TrackedObject{1, 1, sc.obstacle_x, sc.obstacle_y, 5, 0, true, 900});
    if (next_crate_x > 0) objs.push_back(memory::TrackedObject{2, 1, next_crate_x, 186, 5, 0, true, 950});
  };
  auto plan = [&](double runway) {
    std::map<std::string, V> args = {{"target", V::string("obstacle")}, {"lead_s", V::number(0.12)},
                                     {"comfort", V::number(0.7)}, {"crate_h_px", V::number(2)},
                                     {"land_runway_s", V::number(runway)}};
    const bool j = pred_named("should_jump", c, args);
    return j ? mem_.notepad.planned_press_s : 0.0;
  };
  // Where the shortest hop comes down (its back's x), with no crate behind.
  setup(0);
  const double press = plan(0.1);
  ASSERT_GT(press, 0);
  const auto& m = jm_;
  const double hold = m.effective_hold(press, v);
  double t = m.apex_time(hold);
  while (m.height(t, hold) > 0) t += 0.001;
  const double land_front = 162 + v * t;
  // A second crate just past that landing: off, the same hop comes down onto it.
  const float next_x = static_cast<float>(land_front + 20);
  setup(next_x);
  EXPECT_NEAR(plan(0), press, 1e-9) << "without the rule the crate behind is not looked at";
  setup(next_x);
  const double p2 = plan(0.1);
  ASSERT_GT(p2, 0) << "a longer hop passes both";
  const double h2 = m.effective_hold(p2, v);
  double t2 = m.apex_time(h2);
  while (m.height(t2, h2) > 0) t2 += 0.001;
  EXPECT_GT(138 + v * t2, next_x + 14) << "it comes down past the second crate";
  // Too far behind for any hop to pass, with room to land before it: the shortest hop.
  setup(static_cast<float>(land_front + v * 0.1 + 40));
  EXPECT_NEAR(plan(0.1), press, 1e-9);
}

// Pixel agent, seeds 1000, 1005, 1007, 1043: landed on a crate, lost 30% of
// the speed, and jumped the next gap 0.1-1 s later with the speed measured
// before (25-80% high), short into its wall. With crate_slow the external
// functions know the hit (a consistent crate track reaching the runner on the
// roof) and the speed drops at once, once per crate.
TEST_F(RooftopPrimitives, ACrateReachingTheRunnerOnTheRoofSlowsTheSpeedAtOnce) {
  // The world at 600 px/s: the roof under the runner runs off both edges,
  // three short edges of the playfield move with it, and a crate comes in.
  auto run = [&](double crate_slow, float crate_y = 190) {
    mem_ = ExecutiveMemory{};
    EXPECT_TRUE(mem_.init(1024, 256).is_ok());
    const double v = 600, dt = 1.0 / 60;
    std::vector<double> speeds;
    for (int i = 0; i < 120; ++i) {
      const double t = i * dt, world = v * t;
      auto& bb = mem_.blackboard;
      bb.time_s = t;
      bb.lines = {vision::LineSegment{0, 200, 1024, 200}};
      for (int k = 0; k < 3; ++k) {
        const float x = static_cast<float>(std::round(std::fmod(300 + 260 * k - world + 4000, 900.0)) + 40);
        bb.lines.push_back(vision::LineSegment{x, 120.0f + 12 * k, x + 120, 120.0f + 12 * k});
      }
      bb.detections.clear();
      bb.detections.push_back(vision::Detection{0, 150, 186, 1, 50});
      const float crate_x = static_cast<float>(1000 - world);
      if (crate_x > 100) bb.detections.push_back(vision::Detection{1, crate_x, crate_y, 0.7f, 30});
      mem_.twm.push(bb);
      ExecutionContext c = ctx(t);
      EXPECT_TRUE(act("external_functions", c, {{"crate_slow", V::number(crate_slow)}, {"speed_lost_frames", V::integer(4)}})
                      .is_ok());
      speeds.push_back(mem_.notepad.scene.speed_valid ? mem_.notepad.scene.speed_px_s : 0);
    }
    return speeds;
  };
  const std::vector<double> off = run(0), on = run(0.7);
  // The crate's centre reaches the runner's hitbox (14 px) at 836/600 s: frame 84.
  const int hit = 84;
  ASSERT_NEAR(off[hit - 5], 600, 30) << "the speed was locked before the hit";
  EXPECT_NEAR(on[hit - 1], off[hit - 1], 1e-9) << "nothing before the hit";
  EXPECT_NEAR(on[hit], 0.7 * off[hit], 0.03 * 600) << "the hit takes 30% at once";
  EXPECT_NEAR(off[hit], 600, 30) << "measured only, the speed stays until the world slows";
  // Once per crate: the frames after it, the crate's track still on the runner, do not slow it again.
  for (int i = hit + 1; i <= hit + 3; ++i) EXPECT_NEAR(on[i], on[hit], 1.0) << "frame " << i;
  // A crate whose centre lies under the runner's feet (at 200) stands on a
  // lower roof the runner passes over: no hit (pixel agent, seed 1003).
  const std::vector<double> below = run(0.7, 210);
  EXPECT_NEAR(below[hit], off[hit], 1e-9) << "a crate under the feet is no hit";
}

}  // namespace
}  // namespace star::executive
