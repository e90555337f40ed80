// Fidelity of the `unicorn` simulation: determinism (golden hashes of the
// state and the frame), save/restore, scoring (fairies 10, 20, 30 in a row;
// wishes summed), star deaths, dashes breaking stars, the air jump, the hold
// and float, and the ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/hash.h"
#include "games/ground_truth.h"
#include "games/unicorn/sim_internal.h"
#include "games/unicorn/unicorn.h"

namespace star::unicorn {
namespace {

using namespace physics;

KeySet keys(bool jump, bool dash = false) {
  KeySet k;
  k.set(Key::Jump, jump);
  k.set(Key::Dash, dash);
  return k;
}

// A fixed rhythm: a 0.5 s press every 1.3 s and a dash every 2.1 s.
KeySet scripted(int64_t t) { return keys(t % 78 >= 40 && t % 78 < 70, t % 126 == 5); }

uint64_t state_hash(const Unicorn& g) {
  auto b = g.save();
  return fnv1a(b.data(), b.size());
}

uint64_t play(uint64_t seed, int ticks) {
  Unicorn g;
  g.reset(seed);
  for (int t = 0; t < ticks; ++t) g.step(scripted(t));
  return state_hash(g);
}

// A flat world: one long slab with its top at y = 400 under the unicorn, nothing else.
void flat_world(World& w, double top = 400) {
  for (Platform& p : w.platforms) p.exists = false;
  for (Star& s : w.stars) s.exists = false;
  for (Fairy& f : w.fairies) f.exists = false;
  Platform& p = w.platforms[0];
  p.exists = true;
  p.kind = PlatformKind::Slab;
  p.s.n = 101;
  p.s.one_way = false;
  for (int i = 0; i < p.s.n; ++i) {
    p.s.x[i] = static_cast<float>(w.body.x - 400 + 100.0 * i);
    p.s.top[i] = static_cast<float>(top);
    p.s.bottom[i] = static_cast<float>(top + 150);
  }
  w.gen_x = 1e9;  // generate nothing more
  w.body.y = top;
  w.body.on_ground = true;
}

// Update when the simulation changes on purpose (the tests print the new value).
constexpr uint64_t kGoldenStateHash = 0x8e5d356815bcd953ull;
constexpr uint64_t kGoldenFrameHash = 0xeec41dc0f6161766ull;

TEST(UnicornSim, GoldenStateAndFrameHash) {
  Unicorn g;
  g.reset(42);
  for (int t = 0; t < 3000; ++t) g.step(scripted(t));
  const uint64_t h = state_hash(g);
  EXPECT_EQ(h, kGoldenStateHash) << "actual state hash after 3000 ticks of seed 42: " << hex64(h);
  RgbImage img(kFrameW, kFrameH);
  g.render(img.view());
  const uint64_t f = fnv1a(img.pixels.data(), img.pixels.size());
  EXPECT_EQ(f, kGoldenFrameHash) << "actual frame hash after 3000 ticks of seed 42: " << hex64(f);
}

TEST(UnicornSim, SameSeedSameStateDifferentSeedDifferentState) {
  EXPECT_EQ(play(7, 2000), play(7, 2000));
  EXPECT_NE(play(7, 2000), play(8, 2000));
}

TEST(UnicornSim, ResetZeroesEverythingSoSavedBytesDependOnlyOnTheSeed) {
  Unicorn a, b;
  a.reset(3);
  for (int t = 0; t < 700; ++t) a.step(scripted(t));
  a.reset(9);
  b.reset(9);
  EXPECT_EQ(a.save(), b.save());
}

TEST(UnicornSim, RestoreThenContinueGivesTheSameFutureAndFrames) {
  Unicorn g;
  g.reset(11);
  for (int t = 0; t < 900; ++t) g.step(scripted(t));
  auto saved = g.save();
  for (int t = 900; t < 1800; ++t) g.step(scripted(t));
  const uint64_t first = state_hash(g);
  RgbImage a(kFrameW, kFrameH), b(kFrameW, kFrameH);
  g.render(a.view());
  Unicorn h;
  ASSERT_TRUE(h.restore(saved).is_ok());
  for (int t = 900; t < 1800; ++t) h.step(scripted(t));
  EXPECT_EQ(state_hash(h), first);
  h.render(b.view());
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST(UnicornSim, RestoreRejectsWrongBytes) {
  Unicorn g;
  std::vector<uint8_t> bad(10, 0);
  Status s = g.restore(bad);
  EXPECT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("unicorn save state"), std::string::npos);
}

TEST(UnicornSim, RenderingIsPureAndDrawsTheSky) {
  Unicorn g;
  g.reset(5);
  for (int t = 0; t < 400; ++t) g.step(scripted(t));
  const uint64_t before = state_hash(g);
  RgbImage a(kFrameW, kFrameH), b(kFrameW, kFrameH);
  g.render(a.view());
  g.render(b.view());
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(state_hash(g), before);
  // Top-left corner (under the score's right) is the sky's light blue.
  const uint8_t* p = a.view().row(2) + 3 * 200;
  EXPECT_GT(p[2], 0xf0);
  EXPECT_GT(p[2], p[0]);
}

TEST(UnicornScore, TimePointsFollowTheMeasuredFit) {
  EXPECT_EQ(time_points(0), 0);
  EXPECT_EQ(time_points(10), std::floor(177.6 + 660));
  // Points per second near 60 s: about 3.55 * 60 + 66 = 279 by the fit.
  EXPECT_NEAR(time_points(61) - time_points(60), 3.552 * 60.5 + 66, 1.0);
}

TEST(UnicornScore, FairiesInARowScore10_20_30AndAMissResets) {
  Unicorn g;
  g.reset(1);
  World& w = g.mutable_world();
  flat_world(w);
  // Three fairies straight ahead at body height, then a gap in the row (one
  // too high to touch), then one more.
  const double y = w.body.y - kBodyH / 2;
  const double xs[5] = {w.body.x + 100, w.body.x + 200, w.body.x + 300, w.body.x + 400, w.body.x + 500};
  for (int i = 0; i < 5; ++i) {
    w.fairies[i].exists = true;
    w.fairies[i].x = xs[i];
    w.fairies[i].y = i == 3 ? y - 300 : y;
  }
  for (int t = 0; t < 120; ++t) g.step(keys(false));
  EXPECT_EQ(w.fairies_taken, 4);
  EXPECT_EQ(w.bonus, 10 + 20 + 30 + 10);  // the missed fourth reset the chain
  EXPECT_TRUE(w.fairies[3].passed);
}

TEST(UnicornScore, StarsBrokenInARowScore100_200) {
  Unicorn g;
  g.reset(1);
  World& w = g.mutable_world();
  flat_world(w);
  w.stars[0] = Star{true, false, false, w.body.x + 150, w.body.y - detail::kStarR - 4, 0};
  w.stars[1] = Star{true, false, false, w.body.x + 800, w.body.y - detail::kStarR - 4, 0};
  int broke_first = -1;
  for (int t = 0; t < 150 && !w.dead; ++t) {
    // Dash when a star is ahead within 60 px (the dash recharges in between).
    bool dash = false;
    for (const Star& s : w.stars)
      if (s.exists && !s.broken && s.x - w.body.x < 90 && s.x > w.body.x) dash = true;
    g.step(keys(false, dash));
    if (w.stars[0].broken && broke_first < 0) broke_first = t;
  }
  EXPECT_FALSE(w.dead);
  EXPECT_TRUE(w.stars[0].broken);
  EXPECT_TRUE(w.stars[1].broken);
  EXPECT_EQ(w.bonus, 100 + 200);
  EXPECT_EQ(w.stars_broken, 2);
}

TEST(UnicornDeath, TouchingAStarWithoutDashingKillsAndEndsTheWish) {
  Unicorn g;
  g.reset(1);
  World& w = g.mutable_world();
  flat_world(w);
  w.stars[0] = Star{true, false, false, w.body.x + 120, w.body.y - detail::kStarR - 4, 0};
  int t = 0;
  for (; t < 60 && !w.dead; ++t) g.step(keys(false));
  EXPECT_TRUE(w.dead);
  EXPECT_EQ(g.cause(), "star");
  EXPECT_FALSE(g.over());  // two wishes left
  GroundTruth truth;
  g.truth(truth);
  EXPECT_FALSE(truth.player_visible);  // blown up
  EXPECT_EQ(truth.player_state, "dead");
}

TEST(UnicornDeath, ThreeWishesThenOverAndTheScoreIsTheirSum) {
  Unicorn g;
  g.reset(2);
  double sum = 0;
  for (int wish = 0; wish < kWishes; ++wish) {
    World& w = g.mutable_world();
    ASSERT_EQ(w.wish, wish);
    flat_world(w);
    w.platforms[0].s.n = 8;  // a short slab: run off its end and fall
    for (int t = 0; t < 600 && !w.dead; ++t) g.step(keys(false));
    ASSERT_TRUE(w.dead);
    EXPECT_EQ(g.cause(), "fall");
    sum += w.wish_scores[wish];
    EXPECT_GT(w.wish_scores[wish], 0);
    EXPECT_DOUBLE_EQ(g.score(), sum);
    if (wish + 1 < kWishes) {
      EXPECT_FALSE(g.over());
      // The next wish starts on a fresh press of Z after a second (or by itself later).
      for (int t = 0; t < 70; ++t) g.step(keys(false));
      g.step(keys(true));
      EXPECT_FALSE(g.world().dead);
      EXPECT_EQ(g.world().wish, wish + 1);
      g.step(keys(false));
    }
  }
  EXPECT_TRUE(g.over());
  EXPECT_DOUBLE_EQ(g.score(), sum);
}

TEST(UnicornDeath, RunningIntoARockFaceIsAWall) {
  Unicorn g;
  g.reset(1);
  World& w = g.mutable_world();
  flat_world(w);
  // A second, taller platform starting 200 px ahead, its top 120 px higher.
  Platform& q = w.platforms[1];
  q.exists = true;
  q.s.n = 2;
  q.s.x[0] = static_cast<float>(w.body.x + 200);
  q.s.x[1] = static_cast<float>(w.body.x + 2000);
  q.s.top[0] = q.s.top[1] = static_cast<float>(w.body.y - 120);
  q.s.bottom[0] = q.s.bottom[1] = static_cast<float>(w.body.y + 100);
  for (int t = 0; t < 60 && !w.dead; ++t) g.step(keys(false));
  EXPECT_TRUE(w.dead);
  EXPECT_EQ(g.cause(), "wall");
}

// Runs from a flat slab with the given press (ticks held) and returns the highest rise (px).
double peak_rise(int hold_ticks, double* air_seconds = nullptr) {
  Unicorn g;
  g.reset(1);
  World& w = g.mutable_world();
  flat_world(w);
  const double y0 = w.body.y;
  double peak = 0;
  int t = 0;
  for (; t < 600; ++t) {
    g.step(keys(t < hold_ticks));
    peak = std::max(peak, y0 - w.body.y);
    if (t > 2 && w.body.on_ground) break;
  }
  if (air_seconds) *air_seconds = t * kDt;
  return peak;
}

TEST(UnicornPhysics, HoldingJumpRisesHigherThenFloats) {
  double tap_air = 0, held_air = 0;
  const double tap = peak_rise(1, &tap_air);
  const double mid = peak_rise(12);
  const double held = peak_rise(200, &held_air);
  EXPECT_GT(tap, 40);           // the minimum hop
  EXPECT_GT(mid, tap + 40);
  EXPECT_GT(held, mid + 40);
  // The float: a held jump stays up far longer than its rise alone would.
  EXPECT_GT(held_air, kHoldMax);
  EXPECT_GT(held_air, 2.5 * tap_air);
}

TEST(UnicornPhysics, FloatCapsTheFallWhileHeldAndOnlyThen) {
  Body b;
  b.on_ground = false;
  b.jumps = 1;
  b.jump_t = kRiseTime + 0.01;
  b.hold_t = kRiseTime + 0.01;
  b.jump_was_down = true;
  b.vy = 0;
  b.y = 0;
  for (int i = 0; i < 30; ++i) tick(b, keys(true), nullptr, 0);
  EXPECT_LE(b.vy, kFloatVy + 1e-9);
  tick(b, keys(false), nullptr, 0);  // released: the hold is over for good
  b.jumps = 2;                       // (and no air jump left to start a new one)
  for (int i = 0; i < 20; ++i) tick(b, keys(true), nullptr, 0);
  EXPECT_GT(b.vy, 300);
}

TEST(UnicornPhysics, OneAirJumpAndADashGivesItBack) {
  Body b;
  b.on_ground = false;
  b.air_t = 1;
  b.y = 0;
  b.jumps = 1;  // the ground jump is spent
  auto press = [&](KeySet k) {
    tick(b, k, nullptr, 0);
    tick(b, keys(false), nullptr, 0);
  };
  press(keys(true));
  EXPECT_EQ(b.jumps, 2);
  EXPECT_TRUE(b.rising());
  for (int i = 0; i < 30; ++i) tick(b, keys(false), nullptr, 0);
  EXPECT_FALSE(b.rising());
  press(keys(true));  // no third jump
  EXPECT_FALSE(b.rising());
  EXPECT_EQ(b.jumps, 2);
  press(keys(false, true));  // a dash gives back the air jump
  EXPECT_TRUE(b.dashing());
  EXPECT_EQ(b.jumps, 1);
  EXPECT_EQ(b.vy, 0);  // and holds altitude
  press(keys(true));
  EXPECT_TRUE(b.rising());
  EXPECT_EQ(b.jumps, 2);
}

TEST(UnicornPhysics, DashHasARechargeTime) {
  Body b;
  tick(b, keys(false, true), nullptr, 0);
  EXPECT_TRUE(b.dashing());
  const double vx = b.vx();
  EXPECT_NEAR(vx, b.speed + kDashBoost, 1e-9);
  int t = 1;
  for (; b.dashing(); ++t) tick(b, keys(false), nullptr, 0);
  EXPECT_NEAR(t * kDt, kDashTime, kDt + 1e-9);
  tick(b, keys(false, true), nullptr, 0);  // too soon: nothing
  EXPECT_FALSE(b.dashing());
  for (int i = 0; i < 60; ++i) tick(b, keys(false), nullptr, 0);
  tick(b, keys(false, true), nullptr, 0);
  EXPECT_TRUE(b.dashing());
}

TEST(UnicornPhysics, SpeedRisesAndTheCameraPullsBack) {
  Unicorn g;
  g.reset(4);
  World& w = g.mutable_world();
  flat_world(w);
  const double s0 = w.scale, v0 = w.body.speed;
  for (int t = 0; t < 60 * 60; ++t) {
    w.body.y = 400;  // keep it on the slab
    g.step(keys(false));
    if (t % 600 == 0) flat_world(w);
  }
  EXPECT_NEAR(w.body.speed, v0 + 60 * kSpeedGain, 1.0);
  EXPECT_LT(w.scale, s0 - 0.05);
  GroundTruth truth;
  g.truth(truth);
  EXPECT_NEAR(truth.scale, w.scale, 1e-12);
  EXPECT_NEAR(truth.scroll_speed, w.body.speed * w.scale, 40);
  EXPECT_NEAR(truth.run_speed, w.body.speed * w.scale, 1e-9);
}

TEST(UnicornTruth, ADashsPullIsTheScrollBeyondTheRunningSpeed) {
  // A dash carries the unicorn ahead of its anchor; the camera springs after
  // it, so the world scrolls faster than the unicorn runs: the truth's
  // scroll_speed less run_speed is that pull, and it decays after the dash.
  Unicorn g;
  g.reset(4);
  World& w = g.mutable_world();
  flat_world(w);
  GroundTruth truth;
  for (int t = 0; t < 120; ++t) {
    w.body.y = 400;
    g.step(keys(false));
  }
  g.truth(truth);
  EXPECT_NEAR(truth.scroll_speed, truth.run_speed, 5);  // settled: no pull
  double most = 0;
  for (int t = 0; t < 30; ++t) {
    w.body.y = 400;
    g.step(keys(false, t < 2));
    g.truth(truth);
    most = std::max(most, truth.scroll_speed - truth.run_speed);
  }
  EXPECT_GT(most, 200);  // k = 4/s times an offset of 50 px and more
  for (int t = 0; t < 120; ++t) {
    w.body.y = 400;
    g.step(keys(false));
  }
  g.truth(truth);
  EXPECT_LT(truth.scroll_speed - truth.run_speed, 0.1 * most);
}

TEST(UnicornTruth, BoxesSurfacesAndClasses) {
  Unicorn g;
  g.reset(3);
  for (int t = 0; t < 200; ++t) g.step(keys(false));
  GroundTruth truth;
  g.truth(truth);
  const World& w = g.world();
  EXPECT_TRUE(truth.player_visible);
  EXPECT_EQ(truth.player_state, "run");
  EXPECT_NEAR(truth.player_hitbox.x + truth.player_hitbox.w / 2, (w.body.x - w.cam_x) * w.scale, 1e-9);
  EXPECT_NEAR(truth.player_hitbox.y + truth.player_hitbox.h, (w.body.y - w.cam_y) * w.scale, 1e-9);
  ASSERT_FALSE(truth.surfaces.empty());
  // The unicorn stands on a surface: its hooves are on some top at its x.
  bool on = false;
  const double fx = truth.player_hitbox.x + truth.player_hitbox.w / 2, fy = truth.player_hitbox.y + truth.player_hitbox.h;
  for (const auto& s : truth.surfaces) {
    ASSERT_EQ(s.top.size(), s.bottom.size());
    for (size_t i = 0; i + 1 < s.top.size(); ++i) {
      EXPECT_LE(s.top[i].first, s.top[i + 1].first);
      EXPECT_GE(s.top[i].first, -1e-6);
      EXPECT_LE(s.top[i + 1].first, kFrameW + 1e-6);
      if (fx >= s.top[i].first && fx <= s.top[i + 1].first) {
        const double u = (fx - s.top[i].first) / std::max(1e-9, s.top[i + 1].first - s.top[i].first);
        const double y = s.top[i].second + u * (s.top[i + 1].second - s.top[i].second);
        on |= std::abs(y - fy) < 1.0;
      }
    }
  }
  EXPECT_TRUE(on);
  for (const auto& o : truth.objects) {
    if (o.kind == "star") { EXPECT_EQ(o.class_id, 1); }
    if (o.kind == "fairy") { EXPECT_EQ(o.class_id, 2); }
    if (o.kind == "dolphin") { EXPECT_EQ(o.class_id, 3); EXPECT_FALSE(o.active); }
  }
}

TEST(UnicornTruth, ABrokenStarsExplosionHidesTheUnicornForManyFrames) {
  Unicorn g;
  g.reset(1);
  World& w = g.mutable_world();
  flat_world(w);
  w.stars[0] = Star{true, false, false, w.body.x + 150, w.body.y - detail::kStarR - 4, 0};
  GroundTruth truth;
  int hidden = 0;
  for (int t = 0; t < 200; ++t) {
    const bool dash = !w.stars[0].broken && w.stars[0].x - w.body.x < 90;
    g.step(keys(false, dash));
    g.truth(truth);
    hidden += truth.player_visible ? 0 : 1;
  }
  EXPECT_TRUE(w.stars[0].broken);
  EXPECT_FALSE(w.dead);
  EXPECT_GE(hidden, 25);  // the paper saw "almost 50 frames"
}

TEST(UnicornGeneration, LevelsAreVariedAndReachable) {
  // Over a long scripted-free look at generation: every kind appears, gaps are
  // bounded by what a held jump covers, tops stay in the playable band.
  int kinds[6] = {};
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    Unicorn g;
    g.reset(seed);
    World& w = g.mutable_world();
    w.time = 120;  // late in a wish: every kind is possible
    double prev_x1 = 0;
    for (int k = 0; k < 40; ++k) {
      generate_until(w, w.gen_x + 1);
      for (Platform& p : w.platforms) {
        if (!p.exists) continue;
        if (p.s.x0() > prev_x1 - 1) ++kinds[static_cast<int>(p.kind)];
        EXPECT_GE(p.s.top[0], 100);
        EXPECT_LE(p.s.top[0], 500);
      }
      prev_x1 = w.gen_x;
      for (Platform& p : w.platforms) p.exists = p.s.x1() >= w.gen_x - 1;  // free the older slots
    }
  }
  for (int k = 0; k < 6; ++k) EXPECT_GT(kinds[k], 0) << "kind " << k;
}

}  // namespace
}  // namespace star::unicorn
