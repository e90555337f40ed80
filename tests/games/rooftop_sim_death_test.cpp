// Each way to die (and a crate hit) reproduced by a scripted input in a
// hand-built scene.
#include <gtest/gtest.h>

#include "games/ground_truth.h"
#include "rooftop_sim_scene.h"

namespace star::rooftop {
namespace {

using testing::flat_scene;
using testing::jump_key;

// Steps with `key(tick)` until the run is over or `max_ticks` pass.
template <typename F>
int run_until_over(Rooftop& g, int max_ticks, F key) {
  for (int t = 0; t < max_ticks; ++t) {
    if (g.over()) return t;
    g.step(jump_key(key(t)));
  }
  return max_ticks;
}

TEST(RooftopDeath, RunningOffTheRoofIsAFall) {
  Rooftop g;
  flat_scene(g, 200, 300, 300);
  run_until_over(g, 600, [](int) { return false; });
  ASSERT_TRUE(g.over());
  EXPECT_EQ(g.cause(), "fall");
  EXPECT_GT(g.world().runner.y, physics::kFallDeathY);
}

TEST(RooftopDeath, HigherRoofAheadIsAWall) {
  Rooftop g;
  flat_scene(g, 200, 300, 300);
  Building& b = g.mutable_world().buildings[1];
  b.x = -64 + 300 + 40;
  b.y = 120;  // 80 px higher: a wall without a jump
  run_until_over(g, 600, [](int) { return false; });
  ASSERT_TRUE(g.over());
  EXPECT_EQ(g.cause(), "wall");
  EXPECT_EQ(g.world().runner.vx, 0);
  EXPECT_NEAR(g.world().runner.x, b.x - physics::kHitW, 1e-9);
}

TEST(RooftopDeath, JumpingIntoAHallwayTooHighHitsTheCeiling) {
  Rooftop g;
  flat_scene(g, 200, 300, 300);
  Building& b = g.mutable_world().buildings[1];
  b.type = BuildingType::Hallway;
  b.x = -64 + 300 + 24;
  b.y = 200;
  b.hall_tiles = 3;  // ceiling ends 48 px above the floor
  // A full jump just before the entrance: far too high for the hall.
  run_until_over(g, 600, [&](int) { return g.world().runner.x > 150; });
  ASSERT_TRUE(g.over());
  EXPECT_EQ(g.cause(), "ceiling");
}

TEST(RooftopDeath, SameSceneWithoutJumpEntersTheHallway) {
  Rooftop g;
  flat_scene(g, 200, 300, 300);
  Building& b = g.mutable_world().buildings[1];
  b.type = BuildingType::Hallway;
  b.x = -64 + 300 + 24;
  b.y = 210;  // a little lower: running in drops onto the hall floor
  b.w = 2000;
  b.hall_tiles = 3;
  run_until_over(g, 120, [](int) { return false; });
  EXPECT_FALSE(g.over()) << g.cause();
  EXPECT_GT(g.world().runner.x, b.x);
  EXPECT_TRUE(g.world().runner.on_floor);
}

TEST(RooftopDeath, RunningIntoALandedBombKills) {
  Rooftop g;
  flat_scene(g, 200, 3000, 300);
  World& w = g.mutable_world();
  w.bomb.active = true;
  w.bomb.x = 400;
  w.bomb.y = physics::kBombStartY;
  w.bomb.roof_y = 200;
  w.bomb.building = 0;
  int t = run_until_over(g, 600, [](int) { return false; });
  ASSERT_TRUE(g.over());
  EXPECT_EQ(g.cause(), "bomb");
  EXPECT_TRUE(g.world().bomb.landed);
  EXPECT_DOUBLE_EQ(g.world().bomb.y, 200 - physics::kBombStop);
  EXPECT_GT(t, 30);  // it had to run there first
}

TEST(RooftopDeath, JumpingOverTheBombSurvives) {
  Rooftop g;
  flat_scene(g, 200, 3000, 300);
  World& w = g.mutable_world();
  w.bomb.active = true;
  w.bomb.x = 400;
  w.bomb.y = physics::kBombStartY;
  w.bomb.roof_y = 200;
  // Full hold, taking off 90 px before the bomb's 48 px danger box.
  run_until_over(g, 300, [&](int) { double x = g.world().runner.x; return x > 386 - 90 && x < 386; });
  EXPECT_FALSE(g.over()) << g.cause();
  EXPECT_GT(g.world().runner.x, 500);
}

TEST(RooftopCrate, HitSlowsTheRunnerAndTheCrateFliesOff) {
  Rooftop g;
  flat_scene(g, 200, 3000, 300);
  World& w = g.mutable_world();
  Building& a = w.buildings[0];
  a.n_crates = 1;
  a.crates[0] = Crate{};
  a.crates[0].x = 200;
  a.crates[0].y = 200 - physics::kCrateH;
  w.n_particles = 0;
  GroundTruth truth;
  g.truth(truth);
  EXPECT_EQ(truth.obstacle_hits, 0);
  double vx_before = 0;
  for (int t = 0; t < 120 && !a.crates[0].hit; ++t) {
    vx_before = w.runner.vx;
    g.step(jump_key(false));
  }
  ASSERT_TRUE(a.crates[0].hit);
  EXPECT_FALSE(g.over());
  // One tick of acceleration, then x0.7.
  EXPECT_NEAR(w.runner.vx, (vx_before + physics::acceleration(vx_before) * kTick) * physics::kCrateSlow, 1e-6);
  EXPECT_EQ(w.runner.anim, RunnerAnim::Stumble);
  int crates_flying = 0;
  for (int i = 0; i < w.n_particles; ++i) crates_flying += w.particles[i].kind == ParticleKind::Crate;
  EXPECT_EQ(crates_flying, 1);
  // The truth counts the hit (eval's obstacle_hits), and only once.
  for (int t = 0; t < 30; ++t) g.step(jump_key(false));
  g.truth(truth);
  EXPECT_EQ(truth.obstacle_hits, 1);
}

TEST(RooftopCrate, AHopClearsTheTwoPixelHitbox) {
  Rooftop g;
  flat_scene(g, 200, 3000, 300);
  Building& a = g.mutable_world().buildings[0];
  a.n_crates = 1;
  a.crates[0] = Crate{};
  a.crates[0].x = 200;
  a.crates[0].y = 200 - physics::kCrateH;
  run_until_over(g, 120, [&](int) { double x = g.world().runner.x; return x > 170 && x < 180; });
  EXPECT_FALSE(a.crates[0].hit);
  EXPECT_GT(g.world().runner.x, 250);
  GroundTruth truth;
  g.truth(truth);
  EXPECT_EQ(truth.obstacle_hits, 0);
}

TEST(RooftopRetry, AFreshPressAfterTheDelayStartsTheNextRun) {
  Rooftop g;
  flat_scene(g, 200, 300, 300);
  run_until_over(g, 600, [](int) { return false; });
  ASSERT_TRUE(g.over());
  uint64_t seed = g.world().seed;
  g.step(jump_key(true));  // too early: ignored
  EXPECT_TRUE(g.over());
  for (int i = 0; i < 30; ++i) g.step(jump_key(false));  // 0.5 s later
  g.step(jump_key(true));
  EXPECT_FALSE(g.over());
  EXPECT_EQ(g.world().seed, next_run_seed(seed));
  EXPECT_EQ(g.world().runs, 1);
}

TEST(RooftopCollapse, TriggersWhenTheRunnerArrivesAndSinks) {
  Rooftop g;
  flat_scene(g, 200, 300, 300);
  Building& b = g.mutable_world().buildings[1];
  b.type = BuildingType::Collapse;
  b.x = -64 + 300;  // no gap: the runner walks onto it
  b.y = 200;
  b.w = 400;
  for (int t = 0; t < 60; ++t) g.step(jump_key(false));
  EXPECT_TRUE(b.collapsing);
  EXPECT_GT(b.sink, 0);
  EXPECT_LE(b.sink_vy, physics::kCollapseMaxVy);
  EXPECT_FALSE(g.over());
  EXPECT_TRUE(g.world().runner.on_floor);  // it rides the sinking roof
}

}  // namespace
}  // namespace star::rooftop
