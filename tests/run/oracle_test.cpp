// The oracle (ground truth + physics) and the scripted jumper on real levels.
#include <gtest/gtest.h>

#include "games/game.h"
#include "games/rooftop/rooftop.h"
#include "run/episode.h"
#include "run/oracle.h"
#include "run/scripted.h"

namespace star::run {
namespace {

TEST(Oracle, Survives5000MetresOnTwentySeeds) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    rooftop::Rooftop game;
    RooftopOracle oracle;
    EpisodeOptions o;
    o.seed = seed;
    o.max_distance_m = 5000;
    o.max_seconds = 600;
    EpisodeResult r = run_truth_episode(game, oracle, o);
    EXPECT_GE(r.distance_m, 5000) << "seed " << seed << " died: " << r.cause << " at " << r.distance_m << " m";
    EXPECT_TRUE(r.truncated) << "seed " << seed;
    EXPECT_FALSE(r.press_ms.empty());
    for (double ms : r.press_ms) EXPECT_LE(ms, 400) << "holds past the 350 ms cap do nothing";
  }
}

TEST(Oracle, ModelOfATruthFrameMatchesTheWorld) {
  rooftop::Rooftop game;
  game.reset(3);
  for (int t = 0; t < 300; ++t) game.step(KeySet{});
  GroundTruth gt;
  game.truth(gt);
  RooftopOracle::Model m;
  RooftopOracle::build_model(gt, m);
  const rooftop::World& w = game.world();
  // One block per roof plus one per hallway ceiling; roof blocks carry the 8 px ledge.
  size_t expected = 0;
  for (const rooftop::Building& b : w.buildings) expected += 1 + (b.type == rooftop::BuildingType::Hallway);
  ASSERT_EQ(m.blocks.size(), expected);
  bool found = false;
  for (const auto& k : m.blocks)
    for (const rooftop::Building& b : w.buildings)
      if (!k.ceiling && std::abs(k.x0 - b.x) < 1e-6) {
        found = true;
        EXPECT_NEAR(k.x1, b.x + b.w + rooftop::physics::kLedge, 1e-6);
        EXPECT_NEAR(k.y0, b.y + b.sink, 1e-6);
      }
  EXPECT_TRUE(found);
}

TEST(Oracle, RolloutPredictsTheGameExactly) {
  // With the scene frozen (no collapse), the oracle's rollout of a jump is the game's own future.
  rooftop::Rooftop game;
  game.reset(6);
  for (int t = 0; t < 120; ++t) game.step(KeySet{});
  ASSERT_TRUE(game.world().runner.on_floor);
  GroundTruth gt;
  game.truth(gt);
  RooftopOracle::Model m;
  RooftopOracle::build_model(gt, m);
  const rooftop::Runner& r = game.world().runner;
  rooftop::physics::Body b;
  b.x = r.x; b.y = r.y; b.vx = r.vx; b.vy = r.vy; b.jump = r.jump; b.on_floor = true;
  auto p = RooftopOracle::rollout(m, b, 0, 8, 40, false);
  for (int t = 0; t < 40; ++t) {
    KeySet k;
    k.set(Key::Jump, t < 8);
    game.step(k);
  }
  EXPECT_NEAR(p.end.x, game.world().runner.x, 1e-9);
  EXPECT_NEAR(p.end.y, game.world().runner.y, 1e-9);
}

TEST(Scripted, PressesOnItsRhythmAndEndsWithACause) {
  rooftop::Rooftop game;
  ScriptedJumper jumper({1.0, 0.2, 0.5});
  EpisodeOptions o;
  o.seed = 2;
  o.max_seconds = 300;
  EpisodeResult r = run_truth_episode(game, jumper, o);
  EXPECT_GT(r.frames, 60);
  EXPECT_NEAR(r.game_seconds, r.frames / 60.0, 1e-9);
  ASSERT_FALSE(r.press_ms.empty());
  EXPECT_NEAR(r.press_ms.front(), 200, 17);
  if (!r.truncated) {
    EXPECT_FALSE(r.cause.empty());
  }
  EXPECT_TRUE(jumper.pressed_at(0.55));
  EXPECT_FALSE(jumper.pressed_at(0.75));
  EXPECT_FALSE(jumper.pressed_at(0.1));
}

TEST(Episode, JsonHasTheFiguresThePlayCommandPrints) {
  EpisodeResult r;
  r.seed = 4;
  r.score = r.distance_m = 123;
  r.frames = 600;
  r.game_seconds = 10;
  r.cause = "fall";
  r.press_ms = {100, 300, 200};
  Json j = to_json(r);
  EXPECT_EQ(j["cause"], "fall");
  EXPECT_EQ(j["presses"], 3);
  EXPECT_EQ(j["press_ms_median"], 200);
  EXPECT_EQ(j["distance_m"], 123);
}

}  // namespace
}  // namespace star::run
