// Level generation: every gap the generator makes can be cleared by a jump
// at the speed it was made for (checked with the game's own physics), and
// the specials follow the fact sheet's schedule.
#include <gtest/gtest.h>

#include <algorithm>

#include "games/rooftop/physics.h"
#include "games/rooftop/rooftop.h"

namespace star::rooftop {
namespace {

using namespace physics;

// Solid blocks of a building as the simulation builds them (sim.cpp), at
// the height the generator planned for (a collapse roof as if it had sunk).
int blocks_of(const Building& b, double top, Block* out) {
  double x1 = b.x + b.w + kLedge;
  if (b.type == BuildingType::Crane) {
    out[0] = Block{b.x, top, x1, top + kCraneBeamH, false, 0};
    return 1;
  }
  out[0] = Block{b.x, top, x1, kWorldBottom + 64, false, 0};
  if (b.type != BuildingType::Hallway) return 1;
  out[1] = Block{b.x, kCeilingTop, x1, top - b.hall_tiles * kTile, true, 0};
  return 2;
}

double planned_top(const Building& b) {
  if (b.type != BuildingType::Collapse) return b.y;
  int w_tiles = static_cast<int>(b.w) / kTile, h_tiles = static_cast<int>(kWorldBottom - b.y) / kTile;
  return b.y + std::max(0, std::min(w_tiles / 2, h_tiles - 1)) * kTile;
}

// Can a runner at speed vx, running on `from`, jump (some hold, some
// take-off point) and land on `to` without hitting a wall or a ceiling?
bool clearable(const Building& from, const Building& to, double vx) {
  Block blocks[4];
  double from_top = planned_top(from);
  int n = blocks_of(from, from_top, blocks);
  n += blocks_of(to, to.y, blocks + n);
  const double edge = from.x + from.w + kLedge;  // last take-off point (left edge of the hitbox)
  for (double back = 0.5; back < std::min(from.w, 600.0); back += 4) {
    for (int hold = 0; hold <= 22; ++hold) {
      Body b;
      b.x = edge - back;
      b.y = from_top - kHitH;
      b.vx = vx;
      b.on_floor = true;
      for (int t = 0; t < 400; ++t) {
        Contact c = runner_tick(b, t < hold, blocks, n);
        if (c == Contact::Wall || c == Contact::Ceiling || b.y > kFallDeathY) break;
        if (b.on_floor && b.x + kHitW > to.x && t > 0) return true;
        if (b.x > to.x + to.w) break;
      }
    }
  }
  return false;
}

TEST(RooftopGeneration, EveryGapIsClearableAtTheSpeedItWasMadeFor) {
  int checked = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    for (double vx : {100.0, 180.0, 260.0, 350.0, 450.0, 550.0, 650.0, 720.0, 800.0}) {
      Rooftop g;
      g.reset(seed * 1000 + static_cast<uint64_t>(vx));
      World& w = g.mutable_world();
      for (int i = 0; i < 60; ++i) {
        int slot = i % 2;  // building 1 first: it follows the start hallway
        generate_building(w, 1 - slot, vx);
        const Building& from = w.buildings[slot];
        const Building& to = w.buildings[1 - slot];
        ASSERT_TRUE(clearable(from, to, vx))
            << "seed " << seed << " vx " << vx << " building " << to.index << " type " << int(to.type)
            << ": gap " << to.x - (from.x + from.w) << " px, from y " << planned_top(from) << " to y " << to.y
            << " hall " << to.hall_tiles;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 8 * 9 * 60);
}

TEST(RooftopGeneration, GapsAndWidthsFollowTheFlashRules) {
  for (double vx : {200.0, 500.0, 800.0}) {
    Rooftop g;
    g.reset(77);
    World& w = g.mutable_world();
    int max_gap = static_cast<int>(0.75 * (0.75 * vx / 16));
    for (int i = 0; i < 200; ++i) {
      int slot = i % 2;
      generate_building(w, 1 - slot, vx);
      const Building& from = w.buildings[slot];
      const Building& to = w.buildings[1 - slot];
      double gap_tiles = (to.x - (from.x + from.w)) / kTile;
      EXPECT_LE(gap_tiles, max_gap);
      EXPECT_GE(gap_tiles, static_cast<int>(0.4 * max_gap));
      if (to.type == BuildingType::Hallway) {
        EXPECT_LE(gap_tiles, 12);
      }
      EXPECT_GE(to.w, 6 * kTile);
      EXPECT_NE(to.y, planned_top(from)) << "consecutive roofs never share a height";
      EXPECT_GE(to.y, 2 * kTile);
      EXPECT_LE(to.y, kWorldBottom - kTile);
    }
  }
}

TEST(RooftopGeneration, FirstSpecialIsACollapseBetweenThreeAndSix) {
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    Rooftop g;
    g.reset(seed);
    World& w = g.mutable_world();
    int first_special = -1;
    BuildingType type = BuildingType::Roof;
    for (int i = 0; i < 40 && first_special < 0; ++i) {
      int slot = i % 2;
      generate_building(w, 1 - slot, 300 + 10 * i);  // speeding up, as in play
      const Building& b = w.buildings[1 - slot];
      if (b.type != BuildingType::Roof) { first_special = b.index; type = b.type; }
    }
    ASSERT_GE(first_special, 3) << "seed " << seed;
    // Demoted specials retry on the next building, so only the type is fixed.
    EXPECT_EQ(type, BuildingType::Collapse) << "seed " << seed;
  }
}

TEST(RooftopGeneration, AllFourSpecialsAppear) {
  int seen[5] = {};
  Rooftop g;
  g.reset(3);
  World& w = g.mutable_world();
  for (int i = 0; i < 400; ++i) {
    generate_building(w, 1 - i % 2, 300 + i);
    seen[static_cast<int>(w.buildings[1 - i % 2].type)]++;
  }
  for (int t = 1; t <= 4; ++t) EXPECT_GT(seen[t], 0) << "type " << t;
}

}  // namespace
}  // namespace star::rooftop
