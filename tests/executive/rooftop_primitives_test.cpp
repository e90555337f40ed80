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

}  // namespace
}  // namespace star::executive
