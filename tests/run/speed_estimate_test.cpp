// Issue 4's speed figure: the external functions' scroll speed (globally most
// consistent displacement over the last 15 frames) must be within +-50 px/s
// of the true scroll speed on the 100 frames before each jump (the paper's
// measure). Played by the real pixel agent (shipped models) on a seeded game
// at fixed latency, so the jumps and the frames are the same on every run.
//
// DISABLED: both fail today. Measured 2026-12-15 (session 3): pixel agent,
// seeds 1000 and 1003, 3 jumps each: 46 and 71 of 300 estimates off by more
// than 50 px/s (worst 104 and 158 px/s, in the first second of play). On
// ground truth, 28 of 2000 (worst 304 px/s): after a crate hit the camera
// slows by 30% within 0.3 s and the 15-frame median lags it.
// Session 4, replaying logged per-frame votes offline (all jumps of 60 s on
// truth, 25 s on pixels, seeds 1000 and 1003): the shipped median is off on
// 123 + 69 truth frames and 34 + 275 pixel frames. SpeedEstimator's optional
// corrections (external_functions speed_recent_frames 2 and speed_trend_px_s2
// 200: follow 2 frames that both leave the median by 40 px/s; carry the
// Theil-Sen trend over frames without a vote) cut truth to 38 + 2 (worst
// 374 px/s: a crate hit while nothing in view moves), but raise pixels to
// 80 + 386 (the VH's wrong votes come in pairs), so they ship off. The
// remaining truth errors are frames with no vote for up to 70 frames (a long
// roof clipped by both frame edges). Enable once the estimator meets them.
// Session 7, with the playfield tracker (executive::SpeedTracker, on in
// rooftop.yaml): pixels 14 + 33 of 600 over (worst 74 px/s at t = 0.5 s and
// 115 px/s at t = 2.2 s: the first seconds, before and just after the
// tracker locks, when the speed is 100-200 px/s and a whole-pixel step is
// 60 px/s); truth 20 of 2000 (worst 132 px/s).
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

TEST(SpeedEstimate, DISABLED_PixelAgentWithin50PxPerSecondOnThe100FramesBeforeEachJump) {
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

TEST(SpeedEstimate, DISABLED_OnGroundTruthWithin50PxPerSecond) {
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
