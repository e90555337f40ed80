// Determinism, save/restore, the speed curve, cosmetic independence and the
// ground truth of the `rooftop` simulation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/hash.h"
#include "games/ground_truth.h"
#include "rooftop_sim_scene.h"

namespace star::rooftop {
namespace {

using testing::flat_scene;
using testing::jump_key;

// A fixed rhythm: 0.2 s presses every 0.9 s. After a death, a press retries.
bool scripted(int64_t tick) { return tick % 54 >= 30 && tick % 54 < 42; }

uint64_t state_hash(const Rooftop& g) {
  auto bytes = g.save();
  return fnv1a(bytes.data(), bytes.size());
}

uint64_t play(uint64_t seed, int ticks) {
  Rooftop g;
  g.reset(seed);
  for (int t = 0; t < ticks; ++t) g.step(jump_key(scripted(t)));
  return state_hash(g);
}

// Update when the simulation changes on purpose (the test prints the new value).
constexpr uint64_t kGoldenHash = 0x0970794addc17345ull;

TEST(RooftopSim, GoldenStateHash) {
  uint64_t h = play(42, 3000);
  EXPECT_EQ(h, kGoldenHash) << "actual state hash after 3000 ticks of seed 42: " << hex64(h);
}

TEST(RooftopSim, SameSeedSameStateDifferentSeedDifferentState) {
  EXPECT_EQ(play(7, 2000), play(7, 2000));
  EXPECT_NE(play(7, 2000), play(8, 2000));
}

TEST(RooftopSim, ResetZeroesEverythingSoSavedBytesDependOnlyOnTheSeed) {
  Rooftop a, b;
  a.reset(3);
  for (int t = 0; t < 500; ++t) a.step(jump_key(scripted(t)));
  a.reset(9);
  b.reset(9);
  EXPECT_EQ(a.save(), b.save());
}

TEST(RooftopSim, RestoreThenContinueGivesTheSameFuture) {
  Rooftop g;
  g.reset(11);
  for (int t = 0; t < 900; ++t) g.step(jump_key(scripted(t)));
  auto saved = g.save();
  for (int t = 900; t < 1800; ++t) g.step(jump_key(scripted(t)));
  uint64_t first = state_hash(g);
  Rooftop h;
  ASSERT_TRUE(h.restore(saved).is_ok());
  for (int t = 900; t < 1800; ++t) h.step(jump_key(scripted(t)));
  EXPECT_EQ(state_hash(h), first);
}

TEST(RooftopSim, RestoreRejectsForeignBytes) {
  Rooftop g;
  auto s = g.restore(std::vector<uint8_t>(10, 0));
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("rooftop save state"), std::string::npos);
}

TEST(RooftopSim, CosmeticRandomnessNeverChangesPlay) {
  Rooftop a, b;
  a.reset(5);
  b.reset(5);
  b.mutable_world().fx_rng = Rng(12345);  // different doves, shards, gibs, shake
  for (int t = 0; t < 4000; ++t) {
    a.step(jump_key(scripted(t)));
    b.step(jump_key(scripted(t)));
  }
  const World &wa = a.world(), &wb = b.world();
  EXPECT_EQ(wa.runner.x, wb.runner.x);
  EXPECT_EQ(wa.runner.y, wb.runner.y);
  EXPECT_EQ(wa.over, wb.over);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(wa.buildings[i].x, wb.buildings[i].x);
    EXPECT_EQ(wa.buildings[i].y, wb.buildings[i].y);
    EXPECT_EQ(wa.buildings[i].n_crates, wb.buildings[i].n_crates);
  }
}

TEST(RooftopSim, SpeedReaches800AtAbout82Seconds) {
  Rooftop g;
  flat_scene(g, 200, 1e7, physics::kStartVx);
  int t = 0;
  while (g.world().runner.vx < physics::kMaxVx && t < 60 * 120) {
    g.step(jump_key(false));
    ++t;
  }
  // Flash steps 30/20/10/4 px/s^2: 5 + 7.5 + 20 + 50 = 82.5 s.
  EXPECT_NEAR(t * kTick, 82.5, 0.5);
  EXPECT_FALSE(g.over());
  EXPECT_NEAR(g.world().distance_m, std::floor(g.world().runner.x / 10), 1e-9);
}

TEST(RooftopSim, JumpHoldIsCappedAndReArmsOnlyWithTheKeyUp) {
  Rooftop g;
  flat_scene(g, 200, 1e6, physics::kMaxVx);
  double top = 1e9;
  int airborne = 0;
  for (int t = 0; t < 200; ++t) {  // hold the key the whole time
    g.step(jump_key(true));
    top = std::min(top, g.world().runner.y);
    airborne += !g.world().runner.on_floor;
  }
  double rise = (200 - physics::kHitH) - top;
  EXPECT_NEAR(rise, 134, 8);                         // Flash full hold (see the physics test)
  EXPECT_NEAR(rise, physics::apex_height(800, 1), 1e-9);
  EXPECT_TRUE(g.world().runner.on_floor);            // landed, key still down: no second jump
  EXPECT_LT(airborne, 100);
  g.step(jump_key(false));
  g.step(jump_key(true));
  g.step(jump_key(true));
  EXPECT_FALSE(g.world().runner.on_floor);           // released and pressed again: jumps
}

TEST(RooftopSim, CameraKeepsTheRunnerAtTheLeftAndInsideTheWorld) {
  Rooftop g;
  g.reset(2);
  for (int t = 0; t < 600 && !g.over(); ++t) {
    g.step(jump_key(scripted(t)));
    const World& w = g.world();
    EXPECT_GE(w.cam_y, 0);
    EXPECT_LE(w.cam_y, physics::kWorldBottom - kViewH);
    double sx = w.runner.x - w.cam_x;
    EXPECT_GE(sx, -1);
    EXPECT_LT(sx, 120);
  }
}

TEST(RooftopTruth, BoxesAreFramePixelsOfTheWorld) {
  Rooftop g;
  g.reset(4);
  for (int t = 0; t < 200; ++t) g.step(jump_key(scripted(t)));
  GroundTruth gt;
  g.truth(gt);
  const World& w = g.world();
  const Runner& r = w.runner;
  EXPECT_DOUBLE_EQ(gt.player_hitbox.x, (r.x - w.cam_x) * 2);
  EXPECT_DOUBLE_EQ(gt.player_hitbox.y, (r.y - w.cam_y + w.shake_y) * 2);
  EXPECT_DOUBLE_EQ(gt.player_hitbox.w, 24);
  EXPECT_DOUBLE_EQ(gt.player_hitbox.h, 28);
  EXPECT_DOUBLE_EQ(gt.player.x, gt.player_hitbox.x - 8);
  EXPECT_DOUBLE_EQ(gt.player.y, gt.player_hitbox.y - 20);
  EXPECT_DOUBLE_EQ(gt.player.w, 48);
  EXPECT_DOUBLE_EQ(gt.scale, 2);
  EXPECT_NEAR(gt.scroll_speed, w.cam_vx * 2, 1e-9);
  int crates = 0;
  for (const Building& b : w.buildings)
    for (int i = 0; i < b.n_crates; ++i) crates += !b.crates[i].hit;
  int truth_crates = 0;
  for (const TruthObject& o : gt.objects)
    if (o.kind == "crate" && o.active) {
      ++truth_crates;
      EXPECT_EQ(o.class_id, 1);
      EXPECT_DOUBLE_EQ(o.hitbox.h, 4);
      EXPECT_DOUBLE_EQ(o.box.h, 28);
      EXPECT_DOUBLE_EQ(o.box.y + o.box.h, o.hitbox.y + o.hitbox.h);  // art sits on the hitbox
    }
  EXPECT_EQ(truth_crates, crates);
  int roofs = 0;
  for (const TruthSurface& s : gt.surfaces) roofs += s.kind != "ceiling";
  EXPECT_EQ(roofs, 2);
}

TEST(RooftopTruth, BombIsClassTwoAndHallwaysHaveACeiling) {
  Rooftop g;
  flat_scene(g, 200, 3000, 300);
  World& w = g.mutable_world();
  w.bomb.active = true;
  w.bomb.x = 400;
  w.bomb.y = -64;
  w.bomb.roof_y = 200;
  w.buildings[1].type = BuildingType::Hallway;
  w.buildings[1].hall_tiles = 4;
  GroundTruth gt;
  g.truth(gt);
  bool bomb = false, ceiling = false;
  for (const TruthObject& o : gt.objects)
    if (o.kind == "bomb") {
      bomb = true;
      EXPECT_EQ(o.class_id, 2);
      EXPECT_DOUBLE_EQ(o.hitbox.w, 96);
      EXPECT_DOUBLE_EQ(o.hitbox.y + o.hitbox.h, (200 - w.cam_y + w.shake_y) * 2);
    }
  for (const TruthSurface& s : gt.surfaces)
    if (s.kind == "ceiling") {
      ceiling = true;
      EXPECT_DOUBLE_EQ(s.top[0].second, (200 - 64 - w.cam_y + w.shake_y) * 2);
    }
  EXPECT_TRUE(bomb);
  EXPECT_TRUE(ceiling);
}

}  // namespace
}  // namespace star::rooftop
