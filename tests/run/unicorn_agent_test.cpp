// End to end: STAR-RT plays seeded `unicorn` games through the pixels at a
// fixed latency (bit-for-bit repeatable on one machine), with the shipped program
// (data/programs/unicorn.yaml) and models (data/models/unicorn/). The score is
// committed: a change to the agent, the program, the models or the game that
// moves it must update it here knowingly.
#include <gtest/gtest.h>

#include "agent/star_rt.h"
#include "core/paths.h"
#include "games/unicorn/unicorn.h"
#include "run/agent_runner.h"
#include "run/truth_vision.h"

namespace star::run {
namespace {

struct Played {
  double score = 0;
  int64_t steps = 0;
  int wish = 0;
};

Played play(FrameAgent& agent, unicorn::Unicorn& g, double seconds) {
  AgentRunOptions o;
  o.seed = 1;
  o.timing = Timing::Fixed;
  o.fixed_latency_s = 1.0 / 30;  // two ticks per step, as the pixel agent takes on this CPU
  o.max_seconds = seconds;
  AgentRunResult r = run_agent_episode(g, agent, o);
  return {r.episode.score, r.agent_steps, g.world().wish};
}

TEST(UnicornAgent, SeededGameAtFixedLatencyScoresTheCommittedScore) {
  agent::StarRtConfig c;
  c.game = "unicorn";
  auto a = agent::make_star_rt(c);
  ASSERT_TRUE(a.is_ok()) << a.status().message();
  unicorn::Unicorn g;
  const Played p = play(*a.value(), g, 40);
  EXPECT_EQ(a.value()->config().vision.prep.output, cv::Size(512, 512));
  EXPECT_GT(p.steps, 500);
  // The committed score of seed 1 over 40 game seconds (all wishes so far),
  // measured on the development machine. Within 5%, not exactly: OpenCV picks
  // its SIMD kernels by the CPU at run time, and a CI machine with other
  // features may round a resize differently; a change to the play moves it more.
  constexpr double kExpected = 4114;
  EXPECT_NEAR(p.score, kExpected, 0.05 * kExpected);
  // Repeatable: the same game again from a reset agent.
  a.value()->reset();
  unicorn::Unicorn g2;
  EXPECT_DOUBLE_EQ(play(*a.value(), g2, 40).score, p.score);
}

TEST(UnicornAgent, TheSameProgramOnGroundTruthKeepsTheFirstWishGoing) {
  auto o = make_oracle_star_rt("unicorn", default_data_dir());
  ASSERT_TRUE(o.is_ok()) << o.status().message();
  unicorn::Unicorn g;
  o.value()->bind(g);
  const Played p = play(*o.value(), g, 40);
  // On truth (the --oracle player) the program survives the first 40 s in one wish.
  EXPECT_EQ(p.wish, 0);
  EXPECT_GT(p.score, 2000);
}

}  // namespace
}  // namespace star::run
