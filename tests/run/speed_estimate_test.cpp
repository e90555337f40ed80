// Issue 4's speed figure: the external functions' scroll speed (globally most
// consistent displacement over the last 15 frames) must be within +-50 px/s
// of the true scroll speed on the 100 frames before each jump (the paper's
// measure). Played by the real pixel agent (shipped models) on a seeded game
// at fixed latency, so the jumps and the frames are the same on every run.
//
// History: disabled from session 3 to 24 (pixel agent 33 of 600 estimates
// off by more than 50 px/s in session 24, worst 132 px/s; truth 8 of 2000,
// worst 55 px/s). Enabled in session 25, once the tracker (1) measures the
// playfield's move against the tWM record 6 frames back first (a line end
// is good to a px or two: frame to frame that is 60-120 px/s at these
// speeds), (2) predicts the runner's speed from frame to frame with the
// game's acceleration law, so that it keeps rising through frames with
// nothing to measure (the truth's errors: up to 1.2 s of a long roof clipped
// by both frame edges), and counts only frames where something moved as a
// lost lock, (3) lets the scroll follow a known crate hit at the camera's
// rate while the runner's speed drops at once, and (4) the agent takes no
// crate under the runner's feet for a hit (seed 1003 at 4.5 s: a runner
// about to land over a crate on a lower roof). Session 25: pixel agent worst
// 32 and 16 px/s (seeds 1000, 1003), truth worst 2.5 px/s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <vector>

#include "agent/star_rt.h"
#include "core/paths.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "run/agent_runner.h"
#include "run/truth_vision.h"

namespace star {
namespace {

struct SpeedCheck {
  int jumps = 0;           // jumps with 100 frames of estimates before them
  int frames = 0;          // estimates checked
  double worst = 0;        // largest |error|, frame px/s
  double worst_at = -1;    // its game time
  int over = 0;            // frames beyond the tolerance
};

// Plays one game and checks the 100 frames before each of the first
// `max_jumps` jumps that have them.
SpeedCheck check_speed(FrameAgent& fa, const agent::StarRt& ag, uint64_t seed, double tol, int max_jumps,
                       double max_seconds, Game& game, run::OracleStarRt* oracle) {
  struct Sample {
    bool valid;
    double err, t;
  };
  std::deque<Sample> window;
  SpeedCheck c;
  const vision::FramePrep prep(ag.config().vision.prep);
  GroundTruth truth;
  run::AgentRunOptions o;
  o.seed = seed;
  o.timing = run::Timing::Fixed;
  o.fixed_latency_s = 0.016;
  o.max_seconds = max_seconds;
  o.on_frame = [&](const Game& g, const Frame& frame, const AgentDecision&) {
    if (c.jumps >= max_jumps) return;
    g.truth(truth);
    const auto& speed = ag.executive_memory().external;
    // The estimate is in prepared px/s; the truth in frame px/s (both leftward).
    const double sx = (prep.to_prepared({100, 0}, frame.image).x - prep.to_prepared({0, 0}, frame.image).x) / 100.0;
    Sample s{speed.speed_valid() && truth.player_state != "dead", 0, frame.time_s};
    if (s.valid) s.err = speed.speed_px_s() / sx - truth.scroll_speed;
    if (ag.last_frame_decision().jumped && window.size() == 100) {
      bool all_valid = true;
      for (const auto& w : window) all_valid &= w.valid;
      if (all_valid) {
        ++c.jumps;
        for (const auto& w : window) {
          ++c.frames;
          if (std::fabs(w.err) > tol) ++c.over;
          if (std::fabs(w.err) > c.worst) { c.worst = std::fabs(w.err); c.worst_at = w.t; }
        }
      }
    }
    window.push_back(s);
    if (window.size() > 100) window.pop_front();
  };
  if (oracle) oracle->bind(game);
  run::run_agent_episode(game, fa, o);
  return c;
}

TEST(SpeedEstimate, PixelAgentWithin50PxPerSecondOnThe100FramesBeforeEachJump) {
  agent::StarRtConfig cfg;
  auto a = agent::make_star_rt(cfg);
  if (!a && !std::filesystem::exists(default_data_dir() + "/models/rooftop/classifier.bin"))
    GTEST_SKIP() << "no shipped rooftop models";
  ASSERT_TRUE(a) << a.status().message();
  auto g = make_game("rooftop");
  ASSERT_TRUE(g);
  // A few jumps of two seeds: each a run of 100 consecutive estimates (~1.7 s of play).
  int jumps = 0, frames = 0, over = 0;
  double worst = 0;
  for (uint64_t seed : {1000u, 1003u}) {
    a.value()->reset();
    SpeedCheck c = check_speed(*a.value(), *a.value(), seed, 50, 3, 25, *g.value(), nullptr);
    std::printf("seed %llu: %d jumps, %d frames, worst |error| %.1f px/s at t=%.2f s, %d over 50\n",
                static_cast<unsigned long long>(seed), c.jumps, c.frames, c.worst, c.worst_at, c.over);
    jumps += c.jumps;
    frames += c.frames;
    over += c.over;
    worst = std::max(worst, c.worst);
  }
  ASSERT_GE(jumps, 3) << "too few jumps with 100 frames of estimates before them";
  EXPECT_EQ(over, 0) << over << " of " << frames << " estimates off by more than 50 px/s (worst " << worst << ")";
}

TEST(SpeedEstimate, OnGroundTruthWithin50PxPerSecond) {
  auto o = run::make_oracle_star_rt("rooftop", "");
  if (!o) GTEST_SKIP() << o.status().message();
  auto g = make_game("rooftop");
  ASSERT_TRUE(g);
  SpeedCheck c = check_speed(*o.value(), o.value()->star_rt(), 1000, 50, 20, 60, *g.value(), o.value().get());
  std::printf("oracle: %d jumps, %d frames, worst |error| %.1f px/s\n", c.jumps, c.frames, c.worst);
  ASSERT_GE(c.jumps, 10);
  EXPECT_EQ(c.over, 0) << c.over << " over; worst " << c.worst << " at t=" << c.worst_at;
}

}  // namespace
}  // namespace star
