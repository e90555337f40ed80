// End to end: STAR-RT plays a seeded `rooftop` game through the pixels at a
// fixed latency (bit-for-bit repeatable on one machine), with the shipped
// program (data/programs/rooftop.yaml) and models (data/models/rooftop/). The
// distance is committed: a change to the agent, the program, the models or
// the game that moves it must update it here knowingly.
#include <gtest/gtest.h>

#include "agent/star_rt.h"
#include "games/rooftop/rooftop.h"
#include "run/agent_runner.h"

namespace star::run {
namespace {

struct Played {
  double distance = 0;
  int64_t steps = 0;
  std::string cause;
};

Played play(FrameAgent& agent, uint64_t seed, double seconds) {
  rooftop::Rooftop g;
  AgentRunOptions o;
  o.seed = seed;
  o.timing = Timing::Fixed;
  o.fixed_latency_s = 0.016;
  o.max_seconds = seconds;
  AgentRunResult r = run_agent_episode(g, agent, o);
  return {r.episode.distance_m, r.agent_steps, r.episode.cause};
}

TEST(RooftopAgent, SeededGameAtFixedLatencyRunsTheCommittedDistance) {
  auto a = agent::make_star_rt(agent::StarRtConfig{});
  ASSERT_TRUE(a.is_ok()) << a.status().message();
  const Played p = play(*a.value(), 1000, 20);
  EXPECT_GT(p.steps, 300);
  // Measured on the development machine. Within 5%, not exactly: OpenCV picks
  // its SIMD kernels by the CPU at run time, and a CI machine with other
  // features may round a resize differently; a change to the play moves it more.
  constexpr double kExpected = 632;  // seed 1000 is still running at 20 s (cause "truncated")
  EXPECT_NEAR(p.distance, kExpected, 0.05 * kExpected) << "cause " << p.cause << ", " << p.steps << " steps";
  // Repeatable: the same game again from a reset agent.
  a.value()->reset();
  const Played q = play(*a.value(), 1000, 20);
  EXPECT_EQ(q.distance, p.distance);
  EXPECT_EQ(q.steps, p.steps);
}

}  // namespace
}  // namespace star::run
