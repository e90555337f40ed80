// The `unicorn` oracle plays long on ground truth (the game is playable),
// and its shadow of the unicorn's hidden state follows the game's.
#include <gtest/gtest.h>

#include "core/hash.h"
#include "games/ground_truth.h"
#include "games/unicorn/unicorn.h"
#include "run/episode.h"
#include "run/unicorn_oracle.h"

namespace star::run {
namespace {

TEST(UnicornOracle, SurvivesTwoMinutesOnMostSeeds) {
  unicorn::Unicorn g;
  int long_runs = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    UnicornOracle o;
    EpisodeOptions eo;
    eo.seed = seed;
    eo.max_seconds = 120;
    EpisodeResult r = run_truth_episode(g, o, eo);
    // Two minutes without losing the first wish.
    if (g.world().wish == 0 && !g.world().dead) ++long_runs;
    EXPECT_GT(r.score, 20000) << "seed " << seed;
  }
  EXPECT_GE(long_runs, 3);
}

TEST(UnicornOracle, RenderingBetweenStepsChangesNothing) {
  auto play = [](bool render) {
    unicorn::Unicorn g;
    g.reset(3);
    UnicornOracle o;
    o.reset();
    GroundTruth t;
    RgbImage img(g.frame_width(), g.frame_height());
    for (int i = 0; i < 3000 && !g.over(); ++i) {
      g.truth(t);
      g.step(o.act(t, i * g.tick_seconds()));
      if (render) g.render(img.view());
    }
    auto b = g.save();
    return fnv1a(b.data(), b.size());
  };
  EXPECT_EQ(play(false), play(true));
}

TEST(UnicornOracle, ModelRebuildsThePlatformsInWorldPixels) {
  unicorn::Unicorn g;
  g.reset(5);
  for (int i = 0; i < 100; ++i) g.step(KeySet());
  GroundTruth t;
  g.truth(t);
  UnicornOracle::Model m;
  UnicornOracle::build_model(t, m);
  ASSERT_FALSE(m.surfaces.empty());
  const auto& w = g.world();
  // The unicorn stands on the first surface at its own world position.
  double top = 0;
  bool found = false;
  for (const auto& s : m.surfaces)
    if (unicorn::physics::edges_at(s, w.body.x, &top, nullptr) && std::abs(top - w.body.y) < 0.5) found = true;
  EXPECT_TRUE(found);
  EXPECT_NEAR(m.known_x1, w.cam_x + 512 / w.scale, 1e-6);
}

}  // namespace
}  // namespace star::run
