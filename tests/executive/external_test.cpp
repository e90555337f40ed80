// External functions, vAE priming and the FC against plain reference results.
#include <algorithm>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.h"
#include "executive/external.h"
#include "executive/fixation_control.h"
#include "executive/jump_model.h"
#include "executive/priming.h"
#include "primitive_fixture.h"

using namespace star::executive;
namespace mem = star::memory;
using Det = star::vision::Detection;
using Line = star::vision::LineSegment;

TEST(Displacement, RecoversAKnownScrollWithOutliers) {
  star::Rng rng(7);
  DisplacementVoteDef def;
  std::vector<float> cand;
  std::vector<int> hist;
  for (int trial = 0; trial < 50; ++trial) {
    const float true_dx = -static_cast<float>(rng.uniform(2, 30));
    mem::Blackboard prev, cur;
    // 4 crates (identical: only positions tell them apart), two roof edges, the runner (does not scroll).
    for (int i = 0; i < 4; ++i) {
      const float x = 200 + 150 * i + static_cast<float>(rng.uniform(-20, 20)), y = 180 + (i % 2) * 30;
      prev.detections.push_back(Det{1, x, y, 0.9f, 20});
      cur.detections.push_back(Det{1, x + true_dx + static_cast<float>(rng.uniform(-0.4, 0.4)), y, 0.9f, 20});
    }
    prev.lines.push_back(Line{0, 200, 700, 200});
    cur.lines.push_back(Line{0, 200, 700 + true_dx, 200});
    prev.lines.push_back(Line{780, 170, 960, 170});
    cur.lines.push_back(Line{780 + true_dx, 170, 960, 170});
    prev.detections.push_back(Det{0, 150, 186, 0.9f, 40});
    cur.detections.push_back(Det{0, 152, 180, 0.9f, 40});
    def.exclude_class = 0;
    // Outliers: false detections that appear in one frame only, at random places.
    for (int k = 0; k < 3; ++k) {
      cur.detections.push_back(Det{1, static_cast<float>(rng.uniform(100, 900)), 180, 0.5f, 5});
      prev.detections.push_back(Det{1, static_cast<float>(rng.uniform(100, 900)), 210, 0.5f, 5});
    }
    DisplacementVote v = vote_displacement(cur, prev, def, cand, hist);
    ASSERT_TRUE(v.valid);
    EXPECT_NEAR(v.dx, true_dx, 0.6) << "trial " << trial;
    EXPECT_GE(v.support, 3);  // the fastest move several features agree on
  }
}

TEST(Displacement, AllUniqueTakesTheSmallestMoveAndRightToLeftOnly) {
  DisplacementVoteDef def;
  std::vector<float> cand;
  std::vector<int> hist;
  mem::Blackboard prev, cur;
  prev.detections = {Det{1, 500, 180, 1, 1}, Det{2, 300, 100, 1, 1}};
  cur.detections = {Det{1, 480, 180, 1, 1}, Det{2, 295, 100, 1, 1}, Det{2, 340, 100, 1, 1}};  // +40 is rightward: never
  DisplacementVote v = vote_displacement(cur, prev, def, cand, hist);
  ASSERT_TRUE(v.valid);
  EXPECT_FLOAT_EQ(v.dx, -5);
  EXPECT_EQ(v.candidates, 2);
}

// Seed 1024 at frame 603: a foreground girder (scroll factor 2-5, the whole
// view's height) rushes past at twice the scroll, and its edges out-vote the
// roofs as the fastest agreed move. Its columns vote no more.
TEST(Displacement, AForegroundGirderSpanningTheViewDoesNotVote) {
  DisplacementVoteDef def;
  def.frame_width = 1024;
  def.frame_height = 256;
  std::vector<float> cand;
  std::vector<int> hist;
  const float scroll = -12.5f, rush = 3 * scroll;
  mem::Blackboard prev, cur;
  // Two roofs: a current one clipped at the left, a next one with both ends in view; a wall under its start.
  prev.lines = {Line{0, 153, 300, 153}, Line{500, 127, 900, 127}, Line{500, 127, 500, 256}};
  cur.lines = {Line{0, 153, 300 + scroll, 153}, Line{500 + scroll, 127, 900 + scroll, 127},
               Line{500 + scroll, 127, 500 + scroll, 256}};
  // The girder: its two full-height sides and four lattice bars, 68 px wide.
  for (float x : {640.0f, 708.0f}) {
    prev.lines.push_back(Line{x, 0, x, 256});
    cur.lines.push_back(Line{x + rush, 0, x + rush, 256});
  }
  for (float y : {20.0f, 70.0f, 120.0f, 200.0f}) {
    prev.lines.push_back(Line{640, y, 708, y});
    cur.lines.push_back(Line{640 + rush, y, 708 + rush, y});
  }
  DisplacementVote v = vote_displacement(cur, prev, def, cand, hist);
  ASSERT_TRUE(v.valid);
  EXPECT_NEAR(v.dx, rush, 0.6);  // without the rule: the girder's rush wins
  def.foreground_span = 0.9f;
  v = vote_displacement(cur, prev, def, cand, hist);
  ASSERT_TRUE(v.valid);
  EXPECT_NEAR(v.dx, scroll, 0.6);
  EXPECT_EQ(v.candidates, 5);  // the roofs' five real ends, nothing from the girder's column
  // A tall building's wall spanning the view (its roof above it) is one such
  // edge with no partner a girder's width away: it votes.
  cur.lines.resize(3);
  prev.lines.resize(3);
  prev.lines.push_back(Line{800, 0, 800, 256});
  cur.lines.push_back(Line{800 + scroll, 0, 800 + scroll, 256});
  v = vote_displacement(cur, prev, def, cand, hist);
  EXPECT_EQ(v.candidates, 7);
  EXPECT_NEAR(v.dx, scroll, 0.6);
}

TEST(Speed, MedianOverTheWindowIgnoresBadFrames) {
  SpeedEstimator s;
  s.init(15);
  for (int i = 0; i < 40; ++i) s.push(i % 7 == 3 ? -40.0f : -10.0f, 1.0 / 60);  // a bad vote now and then
  EXPECT_EQ(s.samples(), 15);
  EXPECT_NEAR(s.speed_px_s(), 600, 1e-6);
  // The window follows a speed change within 15 frames.
  for (int i = 0; i < 15; ++i) s.push(-12.0f, 1.0 / 60);
  EXPECT_NEAR(s.speed_px_s(), 720, 1e-6);
}

TEST(Speed, FollowsASuddenChangeWithinTheRecentFrames) {
  SpeedEstimator s;
  s.init(15);
  s.recent = 2;
  s.change_px_s = 40;
  double t = 0;
  for (int i = 0; i < 30; ++i) s.push(-10.0f, 1.0 / 60, t += 1.0 / 60);
  EXPECT_NEAR(s.speed_px_s(), 600, 1e-6);
  s.push(-7.0f, 1.0 / 60, t += 1.0 / 60);  // one slow frame is a bad vote: the median holds
  EXPECT_NEAR(s.speed_px_s(), 600, 1e-6);
  s.push(-7.0f, 1.0 / 60, t += 1.0 / 60);  // two in a row: the speed changed (a crate hit)
  EXPECT_NEAR(s.speed_px_s(), 420, 1e-6);
  // Within the threshold it stays the plain median.
  SpeedEstimator q;
  q.init(15);
  q.recent = 2;
  t = 0;
  for (int i = 0; i < 30; ++i) q.push(-10.0f, 1.0 / 60, t += 1.0 / 60);
  for (int i = 0; i < 2; ++i) q.push(-10.5f, 1.0 / 60, t += 1.0 / 60);
  EXPECT_NEAR(q.speed_px_s(), 600, 1e-6);
}

TEST(Speed, CarriesTheTrendOverFramesWithoutAVote) {
  // The speed grows by 60 px/s every second; then nothing moves for a second.
  SpeedEstimator s;
  s.init(15);
  double t = 0;
  for (int i = 0; i < 60; ++i) {
    t += 1.0 / 60;
    const double v = 500 + 60 * t;
    s.push(static_cast<float>(-v / 60), 1.0 / 60, t);
  }
  EXPECT_NEAR(s.speed_px_s(), 500 + 60 * t, 1.0);  // no lag of the median's 7 frames
  EXPECT_NEAR(s.speed_at(t + 1.0), 500 + 60 * (t + 1.0), 1.0);
  // The slope is clamped: a wild history does not run away.
  SpeedEstimator w;
  w.init(15);
  t = 0;
  for (int i = 0; i < 20; ++i) w.push(static_cast<float>(-(i * 100.0) / 60), 1.0 / 60, t += 1.0 / 60);
  EXPECT_LE(w.speed_at(t + 1.0) - w.speed_px_s(), w.max_trend_px_s2 + 1e-6);
}

TEST(Speed, AFlooredTrendKeepsAHeldSpeedRising) {
  // A level speed with noise whose slope reads as falling: with no floor the
  // trend carries it down; floored at 2 px/s^2 (a game whose speed only
  // rises), a second with no vote carries it up by at least 2 px/s.
  auto fill = [](SpeedEstimator& s) {
    s.init(45);
    s.max_trend_px_s2 = 3;
    double t = 0;
    for (int i = 0; i < 45; ++i) s.push(static_cast<float>(-(500 - 0.5 * i + (i % 2 ? 6 : -6)) / 60), 1.0 / 60, t += 1.0 / 60);
    return t;
  };
  SpeedEstimator s;
  const double t = fill(s);
  EXPECT_LT(s.speed_at(t + 1.0), s.speed_px_s());
  SpeedEstimator f;
  fill(f);
  f.min_trend_px_s2 = 2;
  EXPECT_NEAR(f.speed_at(t + 1.0) - f.speed_px_s(), 2.0, 1e-6);
  // With a single sample there is no slope: the floor alone carries it.
  SpeedEstimator one;
  one.init(45);
  one.max_trend_px_s2 = 3;
  one.min_trend_px_s2 = 2;
  one.push(-10, 1.0 / 60, 1.0);
  EXPECT_NEAR(one.speed_at(3.0), 600 + 2 * 2.0, 1e-6);
}

// A synthetic scroll for the tracker: roof lines of the playfield moving at
// v(t), skyline lines at 0.4 v (a parallax layer), positions in whole px as
// the lines stage gives them. Each frame runs the real vote, the median and
// the tracker, as external_functions does.
struct ScrollScene {
  int playfield = 3, skyline = 3;  // lines of each kind in view (both ends real)
  bool playfield_clipped = false;  // the playfield is one roof running off both frame edges
  double t = 0, world_x = 0, sky_x = 0;
  mem::Blackboard prev, cur;
  DisplacementVoteDef def;
  SpeedTrackDef track;
  SpeedEstimator median;
  SpeedTracker tracker;
  std::vector<float> cand;
  std::vector<int> hist;
  // Each playfield line end read up to this many px off (uniform), as the
  // lines stage reads a real frame; 0: exact to the whole px.
  double jitter_px = 0;
  // The tracker's longer baseline (frames back; 1: frame to frame only), from
  // a history of past blackboards as the tWM keeps them.
  int baseline = 1;
  std::vector<mem::Blackboard> history;  // newest last
  std::vector<float> cand_k;
  star::Rng rng{7};
  ScrollScene() { median.init(15); def.frame_width = 1024; }
  void fill(mem::Blackboard& b) {
    b.lines.clear();
    for (int i = 0; i < playfield; ++i) {
      const float x = static_cast<float>(std::round(300 + 260 * i - world_x + rng.uniform(-jitter_px, jitter_px)));
      const float x1 = static_cast<float>(std::fmod(x + 4000.0, 900.0)) + 40;
      b.lines.push_back(Line{x1, 150.0f + 12 * i, x1 + 120, 150.0f + 12 * i});
    }
    if (playfield_clipped) b.lines.push_back(Line{0, 200, 1024, 200});
    for (int i = 0; i < skyline; ++i) {
      const float x = static_cast<float>(std::round(100 + 300 * i - sky_x));
      const float x1 = static_cast<float>(std::fmod(x + 4000.0, 900.0)) + 40;
      b.lines.push_back(Line{x1, 40.0f + 10 * i, x1 + 110, 40.0f + 10 * i});
    }
  }
  // One frame at playfield speed v (px/s).
  void step(double v) {
    const double dt = 1.0 / 60;
    if (history.empty()) {
      fill(cur);
      history.push_back(cur);
    }
    prev = history.back();
    t += dt;
    world_x += v * dt;
    sky_x += 0.4 * v * dt;
    fill(cur);
    history.push_back(cur);
    if (history.size() > 10) history.erase(history.begin());
    DisplacementVote vote = vote_displacement(cur, prev, def, cand, hist);
    SpeedBaseline longer;
    const int k = std::min({baseline, static_cast<int>(history.size()) - 1, tracker.max_baseline_frames() + 1});
    if (k >= 2) {
      DisplacementVoteDef dk = def;
      dk.max_dx_px = def.max_dx_px * static_cast<float>(k);
      longer = {&cand_k, k, k * dt, vote_displacement(cur, history[history.size() - 1 - k], dk, cand_k, hist)};
    }
    if (vote.valid) median.push(vote.dx, dt, t);
    tracker.update(cand, dt, vote, median, track, longer);
  }
};

TEST(SpeedTracker, HoldsThePlayfieldWhenTheSkylineOutvotesItOrNothingOfItMoves) {
  ScrollScene s;
  double v = 600;
  for (int i = 0; i < 40; ++i) s.step(v += 0.2);  // both in view: the playfield is the fastest agreed move
  ASSERT_TRUE(s.tracker.locked());
  EXPECT_NEAR(s.tracker.speed_px_s(), v, 0.04 * v);
  // One roof of the playfield against four skyline edges: the vote, and soon
  // the median, are the skyline's; the tracker stays on the playfield.
  s.playfield = 1;
  s.skyline = 4;
  for (int i = 0; i < 60; ++i) {
    s.step(v += 0.2);
    EXPECT_NEAR(s.tracker.speed_px_s(), v, 0.05 * v) << "frame " << i;
  }
  EXPECT_LT(s.median.speed_px_s(), 0.6 * v);  // the plain median took the skyline's move
  // Nothing of the playfield moves in view (a long roof clipped by both
  // edges): the speed stays fixed at its last estimate, until lost_frames
  // without a candidate in the window relock it onto the median.
  s.playfield = 0;
  s.playfield_clipped = true;
  const double before = s.tracker.speed_px_s();
  for (int i = 0; i < s.track.lost_frames - 1; ++i) s.step(v += 0.2);
  EXPECT_NEAR(s.tracker.speed_px_s(), before, 1e-9);
  s.step(v += 0.2);
  EXPECT_NEAR(s.tracker.speed_px_s(), s.median.speed_px_s(), 1e-9);
  // The playfield back in view: it follows again.
  s.playfield = 3;
  s.playfield_clipped = false;
  for (int i = 0; i < 30; ++i) s.step(v += 0.2);
  EXPECT_NEAR(s.tracker.speed_px_s(), v, 0.04 * v);
}

TEST(SpeedTracker, FollowsACrateHitAndLeavesASlowerLayerItLockedOnto) {
  ScrollScene s;
  double v = 700;
  for (int i = 0; i < 40; ++i) s.step(v);
  ASSERT_NEAR(s.tracker.speed_px_s(), v, 0.04 * v);
  // A crate hit: 30% slower within 0.3 s.
  for (int i = 0; i < 18; ++i) s.step(v *= std::pow(0.7, 1.0 / 18));
  for (int i = 0; i < 20; ++i) s.step(v);
  EXPECT_NEAR(s.tracker.speed_px_s(), v, 0.05 * v);
  // Locked on the skyline from the start (it outvoted a lone roof for the
  // first window): once the playfield shows, the faster agreed move wins.
  ScrollScene w;
  w.playfield = 1;
  w.skyline = 5;
  v = 500;
  for (int i = 0; i < 20; ++i) w.step(v);
  ASSERT_TRUE(w.tracker.locked());
  EXPECT_NEAR(w.tracker.speed_px_s(), 0.4 * v, 0.1 * v);
  w.playfield = 4;
  w.skyline = 2;
  for (int i = 0; i < 40; ++i) w.step(v);
  EXPECT_NEAR(w.tracker.speed_px_s(), v, 0.04 * v);
}

// A crate hit the agent knows of (rooftop's crate_slow): the runner loses 30%
// of its speed at once and the camera follows within 0.2 s (rate 15/s). The
// lock and the median move to the new speed at once and keep it through the
// camera's follow (the runner's speed is what a jump flies at), where the
// gain alone follows the camera's scroll, late: 15-40% high for 8 frames.
TEST(SpeedTracker, SlowedForAKnownCrateHitItHoldsTheNewSpeedThroughTheCamerasFollow) {
  ScrollScene s;
  s.track.lost_frames = 4;  // as rooftop.yaml
  const double v0 = 700, v1 = 0.7 * v0;
  for (int i = 0; i < 40; ++i) s.step(v0);
  ASSERT_NEAR(s.tracker.speed_px_s(), v0, 0.04 * v0);
  const double median_before = s.median.speed_px_s();
  s.median.scale(0.7);
  EXPECT_NEAR(s.median.speed_px_s(), 0.7 * median_before, 1e-9);
  s.tracker.slow(0.7);
  EXPECT_NEAR(s.tracker.speed_px_s(), v1, 0.04 * v0);
  ScrollScene gain_only;  // the same hit, measured only
  gain_only.track.lost_frames = 4;
  for (int i = 0; i < 40; ++i) gain_only.step(v0);
  for (int i = 1; i <= 30; ++i) {
    const double v = v1 + (v0 - v1) * std::exp(-15.0 * i / 60);
    s.step(v);
    gain_only.step(v);
    if (i >= 12) {
      EXPECT_NEAR(s.tracker.speed_px_s(), v1, 0.06 * v1) << "frame " << i;
    }
    if (i <= 8) {
      EXPECT_NEAR(s.tracker.speed_px_s(), v1, 0.1 * v1) << "frame " << i;
      EXPECT_GT(gain_only.tracker.speed_px_s(), 1.15 * v1) << "frame " << i << ": the gain alone follows the camera, late";
    }
  }
}

// The same hit with the camera's follow known (rooftop.yaml's
// camera_settle_per_s: the game's camera closes 25% of its lag a 60 Hz tick):
// the runner's speed drops at once, the scroll the tracker predicts follows
// the camera, so its window keeps the playfield all through the follow.
TEST(SpeedTracker, WithTheCamerasFollowKnownTheScrollFollowsItAndTheRunnerSlowsAtOnce) {
  ScrollScene s;
  s.track.lost_frames = 4;
  s.track.camera_settle_per_s = -std::log(0.75) * 60;
  const double v0 = 700, v1 = 0.7 * v0;
  for (int i = 0; i < 40; ++i) s.step(v0);
  ASSERT_NEAR(s.tracker.speed_px_s(), v0, 0.04 * v0);
  s.tracker.slow(0.7, true);
  EXPECT_NEAR(s.tracker.run_speed_px_s(), v1, 0.04 * v0);
  EXPECT_NEAR(s.tracker.speed_px_s(), v0, 0.04 * v0) << "the camera has not slowed yet";
  int supported = 0;
  for (int i = 1; i <= 30; ++i) {
    const double cam = v1 + (v0 - v1) * std::pow(0.75, i);
    s.step(cam);
    supported += s.tracker.support() > 0;
    EXPECT_NEAR(s.tracker.speed_px_s(), cam, 0.05 * v1) << "frame " << i;
    EXPECT_NEAR(s.tracker.run_speed_px_s(), v1, 0.06 * v1) << "frame " << i;
  }
  EXPECT_EQ(supported, 30) << "the window lost the playfield during the follow";
}

// A slow scroll (250 px/s: 4 px a frame) whose line ends are read a px off
// at random: frame to frame, each move is off by up to 2 px (30 px/s a px);
// against the record 6 frames back, by a 6th of that.
TEST(SpeedTracker, ALongerBaselineMeasuresASlowScrollWithNoisyLineEnds) {
  auto worst = [](int baseline) {
    ScrollScene s;
    s.skyline = 0;
    s.jitter_px = 1;
    s.baseline = baseline;
    double v = 250, w = 0;
    for (int i = 0; i < 240; ++i) {
      s.step(v += 0.5);  // 30 px/s per s, the game's law below 250 game px/s
      if (i >= 60) w = std::max(w, std::fabs(s.tracker.speed_px_s() - v));
    }
    EXPECT_TRUE(s.tracker.locked());
    return w;
  };
  const double one = worst(1), six = worst(6);
  std::printf("worst |error| after the first second: frame to frame %.1f px/s, 6-frame baseline %.1f px/s\n", one, six);
  EXPECT_LT(six, 20);
  EXPECT_GT(one, 1.5 * six) << "frame to frame " << one << " px/s, 6 frames " << six;
}

// Nothing moves in view (a roof clipped by both frame edges, no skyline
// edge): the speed rises by the runner's law, and frames without a vote are
// not a lost lock (relocking onto the median would go back to a stale speed).
TEST(SpeedTracker, TheRunnersAccelerationCarriesTheSpeedThroughFramesWithNothingToMeasure) {
  for (bool law : {false, true}) {
    ScrollScene s;
    s.track.lost_frames = 4;
    if (law) ASSERT_TRUE(parse_accel_steps("500:60 inf:30", s.track));
    double v = 450;
    for (int i = 0; i < 40; ++i) s.step(v += law ? 1 : 0);
    ASSERT_NEAR(s.tracker.speed_px_s(), v, 0.03 * v);
    const double before = s.tracker.speed_px_s();
    s.playfield = 0;
    s.skyline = 0;
    s.playfield_clipped = true;
    for (int i = 0; i < 120; ++i) s.step(v += law ? (v < 500 ? 1 : 0.5) : 0);
    if (law) {
      EXPECT_NEAR(s.tracker.speed_px_s(), v, 6) << "two seconds by the law: 60 px/s per s below 500, 30 above";
    } else {
      EXPECT_NEAR(s.tracker.speed_px_s(), before, 1e-9) << "no law: fixed at the last estimate";
    }
  }
}

TEST(SpeedTracker, AccelStepsParseOrAreRefused) {
  SpeedTrackDef d;
  ASSERT_TRUE(parse_accel_steps("533.3:64 853.3:42.67 inf:8.5", d));
  EXPECT_EQ(d.accel_steps, 3);
  EXPECT_DOUBLE_EQ(d.accel_at(100), 64);
  EXPECT_DOUBLE_EQ(d.accel_at(600), 42.67);
  EXPECT_DOUBLE_EQ(d.accel_at(5000), 8.5);
  ASSERT_TRUE(parse_accel_steps("500:10", d));
  EXPECT_DOUBLE_EQ(d.accel_at(600), 0) << "past the last bound: no acceleration";
  ASSERT_TRUE(parse_accel_steps("", d));
  EXPECT_EQ(d.accel_steps, 0);
  for (const char* bad : {"500", "500:", ":10", "x:10", "500:10 400:5", "500:10 inf:y", "500:10,inf:5"})
    EXPECT_FALSE(parse_accel_steps(bad, d)) << bad;
}

TEST(SpeedTracker, NeverPassesTheGamesTopSpeedAndOffKeepsTheMedian) {
  ScrollScene s;
  s.track.max_px_s = 900;
  for (int i = 0; i < 60; ++i) s.step(1500);  // faster than the game can go: a pattern matched one period off
  ASSERT_TRUE(s.tracker.locked());
  EXPECT_LE(s.tracker.speed_px_s(), 900);
  ScrollScene off;
  off.track.enabled = false;
  for (int i = 0; i < 60; ++i) off.step(600);
  EXPECT_FALSE(off.tracker.locked());
}

// Pixel agent, seed 2014 at 20.2 s: the runner at x 68 missed for a frame, a
// prop voted "runner" 37 px to its left was taken, and the tracker followed
// it as it scrolled off to x 15; the runner at 68 was then too far away for
// the rest of the tracking window, and no jump was made.
TEST(Runner, TrackingFollowsTheRunnerNotAPatchScrollingPast) {
  mem::SceneEstimate s;
  update_runner(s, {Det{0, 73, 85, 0.6f, 30}}, 0, 200, 48, 30, 12);
  ASSERT_TRUE(s.runner_detected);
  update_runner(s, {Det{1, 375, 93, 0.4f, 18}}, 0, 200, 48, 30, 12);  // missed
  EXPECT_FALSE(s.runner_detected);
  EXPECT_FLOAT_EQ(s.runner_x, 73);  // assumed where it was
  // The patch 37 px to the left is beyond 2 frames x 12 px: not the runner.
  update_runner(s, {Det{0, 36, 82, 0.16f, 8}}, 0, 200, 48, 30, 12);
  EXPECT_FALSE(s.runner_detected);
  update_runner(s, {Det{0, 15, 88, 0.2f, 10}, Det{0, 68, 85, 0.5f, 24}}, 0, 200, 48, 30, 12);
  ASSERT_TRUE(s.runner_detected);
  EXPECT_FLOAT_EQ(s.runner_x, 68);
  // Without the x gate the patch is taken, and then the runner is lost.
  mem::SceneEstimate t;
  update_runner(t, {Det{0, 73, 85, 0.6f, 30}}, 0, 200, 48, 30);
  update_runner(t, {}, 0, 200, 48, 30);
  update_runner(t, {Det{0, 36, 82, 0.16f, 8}}, 0, 200, 48, 30);
  EXPECT_FLOAT_EQ(t.runner_x, 36);
  update_runner(t, {Det{0, 15, 88, 0.2f, 10}}, 0, 200, 48, 30);
  update_runner(t, {Det{0, 68, 85, 0.5f, 24}}, 0, 200, 48, 30);
  EXPECT_FALSE(t.runner_detected);
  EXPECT_FLOAT_EQ(t.runner_x, 15);
  // Vertical moves are not gated so (a jump, a fall): 40 px down in one frame.
  update_runner(s, {Det{0, 70, 125, 0.5f, 24}}, 0, 200, 48, 30, 12);
  EXPECT_TRUE(s.runner_detected);
  EXPECT_FLOAT_EQ(s.runner_y, 125);
}

TEST(Matching, DetectionsBecomeConsistentAfterTwoFrames) {
  std::vector<mem::TrackedObject> tracks;
  int next_id = 1;
  MatchDef def;
  def.exclude_class = 0;
  match_objects(tracks, next_id, {Det{1, 600, 186, 1, 1}, Det{0, 150, 186, 1, 1}}, 0, def);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_FALSE(consistent(tracks[0]));
  match_objects(tracks, next_id, {Det{1, 590, 186, 1, 1}}, -10, def);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_TRUE(consistent(tracks[0]));
  EXPECT_EQ(tracks[0].id, 1);
  // A missed frame: the track moves with the scroll and survives, then dies.
  for (int i = 0; i < def.max_missed; ++i) match_objects(tracks, next_id, {}, -10, def);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_FLOAT_EQ(tracks[0].x, 590 - 10 * def.max_missed);
  match_objects(tracks, next_id, {}, -10, def);
  EXPECT_TRUE(tracks.empty());
}

// The CNN's votes split on office furniture and roof clutter: such clusters
// vote for "crate" by a small share (seeds 2000-2003: false crates 0.16-0.40,
// real ones 0.45-0.8). Under its class's threshold a detection is no object.
TEST(Matching, DetectionsUnderTheirClassesConfidenceAreNoObjects) {
  std::vector<mem::TrackedObject> tracks;
  tracks.reserve(16);  // as the notepad does: no allocation per frame
  int next_id = 1;
  MatchDef def;
  def.min_confidence[1] = 0.45f;
  for (int i = 0; i < 3; ++i)
    match_objects(tracks, next_id, {Det{1, 300.0f - 10 * i, 90, 0.3f, 15}, Det{2, 500.0f - 10 * i, 90, 0.3f, 15}}, -10, def);
  ASSERT_EQ(tracks.size(), 1u);  // the weak crate started nothing; bombs have no threshold here
  EXPECT_EQ(tracks[0].class_id, 2);
  match_objects(tracks, next_id, {Det{1, 270, 90, 0.6f, 30}}, -10, def);
  match_objects(tracks, next_id, {Det{1, 260, 90, 0.6f, 30}}, -10, def);
  const auto crate = std::find_if(tracks.begin(), tracks.end(), [](const mem::TrackedObject& t) { return t.class_id == 1; });
  ASSERT_NE(crate, tracks.end());
  EXPECT_TRUE(consistent(*crate));
  // A weak detection does not keep a track alive either.
  match_objects(tracks, next_id, {Det{1, 250, 90, 0.3f, 15}}, -10, def);
  EXPECT_FALSE(consistent(*std::find_if(tracks.begin(), tracks.end(), [](const mem::TrackedObject& t) { return t.class_id == 1; })));
}

TEST(Platforms, CurrentIsUnderTheRunnerAndNextIsTheTopOneAfterIt) {
  mem::SceneEstimate s;
  s.runner_known = true;
  s.runner_x = 150;
  s.runner_y = 186;
  PlatformDef def;
  const std::vector<Line> lines = {
      {0, 260, 640, 260},    // a facade line under the roof
      {0, 200, 600, 200},    // the roof under the feet
      {900, 230, 960, 230},  // a lower roof further on
      {650, 150, 880, 150},  // a higher one after the gap: the top one wins
      {100, 40, 300, 120},   // steep: not a platform
  };
  find_platforms(s, lines, 200, def);
  ASSERT_TRUE(s.current.found);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 600);
  EXPECT_FALSE(s.current.extends_past_right);
  ASSERT_TRUE(s.next.found);
  EXPECT_FLOAT_EQ(s.next.edge.y1, 150);
  EXPECT_FALSE(s.next.has_ceiling);
  // Higher than a jump can rise: the reachable lower one.
  def.max_rise_px = 40;
  find_platforms(s, lines, 200, def);
  ASSERT_TRUE(s.next.found);
  EXPECT_FLOAT_EQ(s.next.edge.y1, 230);
  def.max_rise_px = 1e9f;
  // A hallway: two edges over the same extent, 100 px apart. The lower is the
  // floor one enters by its window, the upper its ceiling (not a platform).
  find_platforms(s, {{0, 200, 600, 200}, {700, 210, 960, 210}, {700, 110, 960, 110}}, 200, def);
  ASSERT_TRUE(s.next.found);
  EXPECT_FLOAT_EQ(s.next.edge.y1, 210);
  EXPECT_TRUE(s.next.has_ceiling);
  EXPECT_FLOAT_EQ(s.next.ceiling_y, 110);
  // A fence on the next roof, 20 px over it: higher, but a prop's top, and
  // the roof starts before it (pixel agent, seed 6002).
  {
    const std::vector<Line> fence = {{0, 200, 600, 200}, {650, 210, 960, 210}, {750, 190, 850, 190}};
    find_platforms(s, fence, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 190);  // prop_px off: the highest
    def.prop_px = 40;
    find_platforms(s, fence, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 210);
    EXPECT_FLOAT_EQ(s.next.edge.x1, 650);
    def.prop_px = 0;
  }
  // The VH's ground tag (vision/line_surface.h): a skyline top at the
  // next roof's place is no platform when skip_ground is on.
  {
    std::vector<Line> tagged = {{0, 200, 600, 200}, {650, 150, 880, 150}, {900, 190, 960, 190}};
    tagged[1].surface = -1;
    find_platforms(s, tagged, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 150);  // off: the higher one
    def.skip_ground = true;
    find_platforms(s, tagged, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 190);
    def.skip_ground = false;
  }
  // Seed 2024, 34.9 s: a fence on the next roof (its top 21 px above the
  // roof's, no wall under it) won as "the highest reachable" over the roof,
  // whose wall runs down the facade from its start.
  {
    const std::vector<Line> fenced = {{0, 200, 600, 200}, {700, 170, 960, 170}, {790, 149, 890, 149},
                                      {700, 171, 700, 300}};
    find_platforms(s, fenced, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 149);  // off: the fence
    def.walled_px = 80;
    find_platforms(s, fenced, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 170);
    // With no wall under either, the highest still wins.
    find_platforms(s, {{0, 200, 600, 200}, {700, 170, 960, 170}, {790, 149, 890, 149}}, 200, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 149);
    def.walled_px = 0;
  }
  // Seed 2003, 58.3 s: a prop standing on a girder roof broke its edge for
  // 38 px, read as a gap and hopped with the real gap still ahead. A break
  // narrower than bridge_px at the roof's height carries the roof on, piece
  // by piece; a wider one, or one to another height, is a gap.
  {
    const std::vector<Line> broken = {{0, 200, 320, 200}, {358, 201, 500, 201}, {530, 200, 630, 200},
                                      {800, 170, 960, 170}};
    find_platforms(s, broken, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 320);  // off: the break is a gap
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 170);     // (the highest after it)
    def.bridge_px = 40;
    find_platforms(s, broken, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 630);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.x1, 800);
    find_platforms(s, {{0, 200, 320, 200}, {370, 200, 500, 200}, {330, 190, 600, 190}}, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 320);  // 50 px is a gap; 10 px higher is another roof
    def.bridge_px = 0;
  }
  // Pixel agent, seed 2029, 17.0 s: falling onto a roof, the feet passed the
  // top of a fence standing on it (19 px above the roof's edge), taken for
  // the roof: it "ended" 400 px early, and the biggest jump from there fell
  // short of the next roof. A prop's top is never the platform under the runner.
  {
    s.runner_x = 60;
    const std::vector<Line> fenced_roof = {{3, 200, 115, 200}, {1, 219, 524, 219}, {700, 196, 1022, 196}};
    find_platforms(s, fenced_roof, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 115);  // off: the fence
    def.prop_px = 40;
    find_platforms(s, fenced_roof, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 524);
    EXPECT_FLOAT_EQ(s.current.edge.y1, 219);
    // A roof over a shorter edge, or over one farther down (a facade's), stays the roof.
    find_platforms(s, {{3, 200, 300, 200}, {1, 219, 524, 219}}, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 300);
    find_platforms(s, {{3, 200, 115, 200}, {1, 260, 524, 260}}, 200, def);
    EXPECT_FLOAT_EQ(s.current.edge.x2, 115);
    def.prop_px = 0;
    s.runner_x = 150;
  }
  // Pixel agent, seed 1017, 26 s: a hallway after the gap, its floor 24 px
  // over the roof, its ceiling's underside (a slab) 100 px higher and the
  // slab's top 24 px over that. The slab's top is the ceiling of nothing, so
  // it won as the highest reachable edge, 125 px over the roof; the jump
  // went into the block's face. At that speed the game raises a roof 4 tiles
  // at most (102 px): higher edges are no roof.
  {
    const std::vector<Line> hall = {{0, 153, 534, 153}, {779, 129, 1022, 129}, {779, 52, 1022, 52},
                                    {779, 28, 1022, 28}};
    find_platforms(s, hall, 153, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 28);  // off: the slab's top
    def.max_next_rise_px = 4 * 25.6f + 8;
    find_platforms(s, hall, 153, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 129);
    EXPECT_TRUE(s.next.has_ceiling);
    EXPECT_FLOAT_EQ(s.next.ceiling_y, 52);
    // A roof within the cap stays the highest one.
    find_platforms(s, {{0, 153, 534, 153}, {560, 230, 700, 230}, {779, 60, 1022, 60}}, 153, def);
    ASSERT_TRUE(s.next.found);
    EXPECT_FLOAT_EQ(s.next.edge.y1, 60);
    def.max_next_rise_px = 1e9f;
  }
  // In the air above the gap-side facade: the longest edge below.
  s.runner_y = 100;
  find_platforms(s, {{0, 260, 640, 260}, {0, 280, 300, 280}}, 114, def);
  ASSERT_TRUE(s.current.found);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 640);
}

TEST(Obstacle, ACrateOnTheNextRoofIsTheNearestConsistentOneStandingOnIt) {
  mem::SceneEstimate s;
  s.next.found = true;
  s.next.edge = Line{400, 240, 900, 240};
  std::vector<mem::TrackedObject> t(5);
  t[0] = {1, 1, 700, 226, 3, 0, true};
  t[1] = {2, 1, 550, 226, 3, 0, true};   // nearer: this one
  t[2] = {3, 1, 450, 226, 1, 0, true};   // seen once: not trusted yet
  t[3] = {4, 1, 500, 120, 5, 0, true};   // far above the roof: not on it
  t[4] = {5, 2, 420, 200, 5, 0, true};   // a bomb: another class
  EXPECT_FLOAT_EQ(object_on_next(s, t, 1, 42), 550);
  // All of them, nearest first, and only the nearest when fewer are asked for.
  t.push_back({6, 1, 610, 226, 4, 0, true});
  float xs[4] = {};
  ASSERT_EQ(objects_on_next(s, t, 1, 42, xs, 4), 3);
  EXPECT_FLOAT_EQ(xs[0], 550);
  EXPECT_FLOAT_EQ(xs[1], 610);
  EXPECT_FLOAT_EQ(xs[2], 700);
  ASSERT_EQ(objects_on_next(s, t, 1, 42, xs, 2), 2);
  EXPECT_FLOAT_EQ(xs[0], 550);
  EXPECT_FLOAT_EQ(xs[1], 610);
  t.pop_back();
  t[1].y = 260;  // below the roof's top
  EXPECT_FLOAT_EQ(object_on_next(s, t, 1, 42), 700);
  s.next.found = false;
  EXPECT_TRUE(std::isnan(object_on_next(s, t, 1, 42)));
}

TEST(Obstacle, NearestConsistentOneAheadOnThePlatform) {
  mem::SceneEstimate s;
  s.runner_known = true;
  s.runner_x = 150;
  s.current.found = true;
  s.current.edge = Line{0, 200, 900, 200};
  std::vector<mem::TrackedObject> t(4);
  t[0] = {1, 1, 600, 186, 3, 0, true};
  t[1] = {2, 2, 400, 170, 3, 0, true};   // bomb, nearer
  t[2] = {3, 1, 300, 186, 1, 0, true};   // seen once: not trusted yet
  t[3] = {4, 1, 100, 186, 5, 0, true};   // behind the runner
  const int classes[2] = {1, 2};
  find_obstacle(s, t, classes, 2, 700);
  ASSERT_TRUE(s.obstacle_found);
  EXPECT_EQ(s.obstacle_class, 2);
  EXPECT_FLOAT_EQ(s.obstacle_x, 400);
  // Objects scroll in from the right: one first detected just ahead of the
  // runner's centre is the runner's own pixels misread (or a crate it knocked
  // along), not an obstacle to jump.
  for (auto& o : t) o.first_x = 900;
  t[1].first_x = 190;
  find_obstacle(s, t, classes, 2, 700, 64);
  ASSERT_TRUE(s.obstacle_found);
  EXPECT_EQ(s.obstacle_class, 1);
  EXPECT_FLOAT_EQ(s.obstacle_x, 600);
  // match_objects keeps where a track was first seen.
  std::vector<mem::TrackedObject> tracks;
  int next_id = 1;
  MatchDef def;
  match_objects(tracks, next_id, {Det{1, 500, 186, 1, 1}}, 0, def);
  match_objects(tracks, next_id, {Det{1, 490, 186, 1, 1}}, -10, def);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_FLOAT_EQ(tracks[0].first_x, 500);
  EXPECT_FLOAT_EQ(tracks[0].x, 490);
}

TEST(Priming, RunnerThirdAndBandsAbovePlatforms) {
  Priming p;
  ASSERT_TRUE(p.init(960, 320).is_ok());
  EXPECT_FLOAT_EQ(p.at(900, 300), 1.0f);  // unprimed: neutral
  p.begin(0.2f);
  p.prime_rect(0, 0, 320, 320);
  p.prime_above_lines({{400, 200, 900, 200}, {400, 10, 500, 300}}, 60);
  EXPECT_FLOAT_EQ(p.at(100, 50), 1.0f);
  EXPECT_FLOAT_EQ(p.at(500, 170), 1.0f);   // just above the roof
  EXPECT_FLOAT_EQ(p.at(500, 100), 0.2f);   // above the band
  EXPECT_FLOAT_EQ(p.at(500, 250), 0.2f);   // below the roof
  EXPECT_FLOAT_EQ(p.at(930, 170), 0.2f);   // past the roof's end
  EXPECT_FLOAT_EQ(p.at(450, 60), 0.2f);    // the steep line primes nothing
}

TEST(FixationControl, PicksThePeripheralPeakMinusHistory) {
  FixationController fc;
  FixationControlDef def;
  ASSERT_TRUE(fc.init(def).is_ok());
  mem::FixationHistoryMap fhm;
  ASSERT_TRUE(fhm.init(mem::FixationHistoryDef{960, 320, 8, 40, 0.9f}).is_ok());
  cv::Mat sal(80, 240, CV_32F, cv::Scalar(0.01f));  // quarter resolution
  sal.at<float>(20, 200) = 1.0f;   // frame (800, 80)
  sal.at<float>(60, 120) = 0.8f;   // frame (480, 240)
  mem::Blackboard bb;
  Fixation f = fc.next(bb, sal, fhm, 200, 160, 72, 0, 960);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.x, 800, 8);
  EXPECT_NEAR(f.y, 80, 8);
  // Inhibition of return: having looked there, the second peak wins.
  fhm.add_fixation(f.x, f.y);
  f = fc.next(bb, sal, fhm, 200, 160, 72, 0, 960);
  EXPECT_NEAR(f.x, 480, 8);
  EXPECT_NEAR(f.y, 240, 8);
  // A detection in the fovea (central priority) beats a weaker peripheral peak; a region limit applies.
  bb.detections.push_back(Det{1, 230, 150, 0.9f, 20});
  f = fc.next(bb, sal, fhm, 200, 160, 72, 0, 400);
  EXPECT_NEAR(f.x, 230, 8);
  EXPECT_NEAR(f.y, 150, 8);
}

namespace {
using star::executive::testing::rooftop_like_model;
// Reference: tick-by-tick simulation of the same physics.
// Under a ceiling `cap` px up the head stops there: no upward speed left.
double simulate_height(const JumpModel& m, double t_end, double hold, double cap = 1e30) {
  const double dt = 1e-4;
  double y = 0, vy = 0;
  for (double t = 0; t < t_end - 1e-12; t += dt) {
    if (t < hold) { vy = t < m.early_s ? m.early_rise_px_s : m.rise_px_s; }
    else vy = std::max(vy - m.gravity_px_s2 * dt, -m.max_fall_px_s);
    y += vy * dt;
    if (y > cap) { y = cap; vy = 0; }
  }
  return y;
}
}  // namespace

namespace {
// The runner at 1000 px/s, its back at 138 and front at 162, on a roof at y 200.
JumpQuery runner_on_roof() {
  JumpQuery q;
  q.speed_px_s = 1000;
  q.back_x = 138;
  q.front_x = 162;
  q.ground_y = 200;
  return q;
}
}  // namespace

TEST(JumpModel, TrajectoryMatchesASimulation) {
  JumpModel m = rooftop_like_model();
  for (double hold : {0.03, 0.08, 0.2, 0.35})
    for (double t : {0.05, 0.1, 0.3, 0.6, 0.9}) EXPECT_NEAR(m.height(t, hold), simulate_height(m, t, hold), 0.5);
  EXPECT_NEAR(m.effective_hold(1.0, 2000), 0.35, 1e-12);  // the cap
  EXPECT_NEAR(m.effective_hold(1.0, 400), 0.1, 1e-12);    // the speed limit
  EXPECT_NEAR(m.effective_hold(0.05, 2000), 0.05, 1e-12);
}

TEST(JumpPlanner, WaitsJumpsAndFallsBackToTheBiggestJump) {
  JumpModel m = rooftop_like_model();
  JumpQuery q = runner_on_roof();
  q.x0 = 3000;  // far away: no press reaches
  q.x1 = 3200;
  q.top_y = 200;
  JumpPlan p = plan_jump(m, q);
  EXPECT_FALSE(p.jump);
  EXPECT_FALSE(p.reachable);
  EXPECT_STREQ(p.reason, "too far: later");
  q.x0 = 900;  // reachable, but only with a long press: wait until it is comfortable
  q.x1 = 1100;
  p = plan_jump(m, q);
  EXPECT_FALSE(p.jump);
  EXPECT_TRUE(p.reachable);
  q.x0 = 300;
  q.x1 = 500;
  p = plan_jump(m, q);
  ASSERT_TRUE(p.jump) << p.reason;
  EXPECT_GT(p.press_s, 0);
  EXPECT_LE(p.press_s, 0.35);
  // The shortest press that clears the wall: one tick less does not.
  const double t_wall = (q.x1 - q.front_x) / q.speed_px_s;
  EXPECT_GE(m.height(t_wall, m.effective_hold(p.press_s, 1000)), q.clearance_px);
  if (p.press_s > q.tick_s + 1e-9) {
    EXPECT_LT(m.height(t_wall, p.press_s - q.tick_s), q.clearance_px);
  }
  // A wall far too high and the edge right here: the biggest possible jump.
  q.top_y = 0;
  q.x0 = 170;
  q.x1 = 260;
  p = plan_jump(m, q);
  EXPECT_TRUE(p.jump);
  EXPECT_FALSE(p.reachable);
  EXPECT_NEAR(p.press_s, 0.35, 1e-9);
  // Past the edge: no jump.
  q.back_x = 200;
  q.front_x = 224;
  EXPECT_FALSE(plan_jump(m, q).jump);
}

// Seed 2001: on a collapsing roof (sinking 180 px/s) the next roof was
// reachable with a long press, so the planner waited for the last moment,
// and the roof sank out of the frame first. Hurried, it jumps at once.
TEST(JumpPlanner, OnASinkingRoofAGapIsJumpedAtTheFirstChance) {
  JumpModel m = rooftop_like_model();
  JumpQuery q = runner_on_roof();
  q.x0 = 900;  // reachable, but only with a long press
  q.x1 = 1100;
  q.top_y = 200;
  q.comfort = 0;
  q.sink_px_s = 180;
  JumpPlan p = plan_jump(m, q);
  ASSERT_TRUE(p.reachable);
  EXPECT_FALSE(p.jump) << "no hurry: waits";
  q.hurry_sink_px_s = 60;
  p = plan_jump(m, q);
  EXPECT_TRUE(p.jump) << p.reason;
  EXPECT_GT(p.press_s, 0);
  q.sink_px_s = 30;  // a roof that hardly sinks: wait as before
  EXPECT_FALSE(plan_jump(m, q).jump);
  q.sink_px_s = 180;
  q.x0 = 3000;  // out of reach: nothing to hurry
  q.x1 = 3200;
  EXPECT_FALSE(plan_jump(m, q).jump);
  // The program's own hurry (should_jump's low_hurry_px: the oracle's seeds
  // 2010, 2001, 2021 and 2000, a roof sinking out of the view's bottom).
  q.x0 = 900;
  q.x1 = 1100;
  q.hurry_sink_px_s = 0;
  EXPECT_FALSE(plan_jump(m, q).jump);
  q.hurry = true;
  EXPECT_TRUE(plan_jump(m, q).jump);
}

// Seed 1003: the runner landed 80 px before a crate on the next roof, too
// close to jump it, and lost 30% of its speed (the gaps after were too wide).
// A crate on the next roof makes the planner press long enough to come down
// past it, or land with runway_s of run before it.
TEST(JumpPlanner, AGapJumpLandsPastACrateOnTheNextRoofOrWellBeforeIt) {
  JumpModel m = rooftop_like_model();
  JumpQuery q = runner_on_roof();
  q.comfort = 0;
  q.x0 = 200;  // the edge right here: the last moment
  q.x1 = 330;
  q.top_y = 200;
  const JumpPlan plain = plan_jump(m, q);
  ASSERT_TRUE(plain.jump) << plain.reason;
  // Where the plain jump comes down (front), by the model.
  auto lands_at = [&](double press) {
    const double hold = m.effective_hold(press, q.speed_px_s);
    double t = (q.x1 - q.front_x) / q.speed_px_s;
    while (m.height(t, hold) > 0) t += 1e-3;
    return q.front_x + q.speed_px_s * t;
  };
  const double front_plain = lands_at(plain.press_s);
  // A crate 60 px past that landing: too close to jump from there.
  q.land_crates = 1;
  q.land_crate_x0[0] = front_plain + 60;
  q.land_crate_x1[0] = q.land_crate_x0[0] + 28;
  q.land_runway_s = 0.25;
  const JumpPlan longer = plan_jump(m, q);
  ASSERT_TRUE(longer.jump) << longer.reason;
  EXPECT_GT(longer.press_s, plain.press_s);
  EXPECT_GE(lands_at(longer.press_s) - (q.front_x - q.back_x), q.land_crate_x1[0]) << "the back comes down past the crate";
  // Seed 1015: past the crate is past the next roof's end (or all of it in
  // view): no press lands safely, and the last moment takes the shortest one
  // that clears the gap rather than one that flies over the whole roof.
  q.land_end_x = lands_at(longer.press_s) - 1;
  const JumpPlan short_roof = plan_jump(m, q);
  EXPECT_TRUE(short_roof.jump);
  EXPECT_FALSE(short_roof.reachable);
  EXPECT_NEAR(short_roof.press_s, plain.press_s, 1e-9);
  q.land_end_x = lands_at(longer.press_s) + 12;  // the planner steps its landing time by half a tick
  EXPECT_NEAR(plan_jump(m, q).press_s, longer.press_s, 1e-9);
  q.land_end_x = std::numeric_limits<double>::quiet_NaN();
  // A crate far beyond the landing leaves the runway: the plain press.
  q.land_crate_x0[0] = front_plain + q.speed_px_s * 0.25 + 10;
  q.land_crate_x1[0] = q.land_crate_x0[0] + 28;
  EXPECT_NEAR(plan_jump(m, q).press_s, plain.press_s, 1e-9);
  // No press passes a crate too far for the longest jump: at the last moment
  // the shortest press that clears the gap, as without it.
  q.land_crate_x0[0] = front_plain + 60;
  q.land_crate_x1[0] = q.land_crate_x0[0] + 2000;
  const JumpPlan none = plan_jump(m, q);
  EXPECT_TRUE(none.jump);
  EXPECT_FALSE(none.reachable);
  EXPECT_NEAR(none.press_s, plain.press_s, 1e-9);
  // Seed 1002: a second crate just past where the back comes down over the
  // first (30 px of run, not the runway's). That landing ran into it; the
  // press must come down past both, or leave the runway before the first.
  q.land_crate_x1[0] = q.land_crate_x0[0] + 28;
  const double between = lands_at(longer.press_s);
  q.land_crates = 2;
  q.land_crate_x0[1] = between + 30;
  q.land_crate_x1[1] = q.land_crate_x0[1] + 28;
  const JumpPlan two = plan_jump(m, q);
  ASSERT_TRUE(two.jump) << two.reason;
  ASSERT_TRUE(two.reachable) << two.reason;
  EXPECT_GT(two.press_s, longer.press_s);
  EXPECT_GE(lands_at(two.press_s) - (q.front_x - q.back_x), q.land_crate_x1[1]) << "the back comes down past both";
  // Oracle seed 1012: such a press took the head far above the view's top as
  // the front met the next roof, a hallway whose ceiling was just out of
  // view. With the head bounded there, no press lands safely: the shortest.
  q.land_head_min_y = q.ground_y - q.runner_h - 1;
  const JumpPlan bounded = plan_jump(m, q);
  EXPECT_TRUE(bounded.jump);
  EXPECT_FALSE(bounded.reachable);
  EXPECT_NEAR(bounded.press_s, plain.press_s, 1e-9);
}

TEST(JumpModel, UnderACeilingTheRiseStopsThereAndFallsFromRest) {
  JumpModel m = rooftop_like_model();
  for (double cap : {20.0, 45.0, 80.0})
    for (double hold : {0.02, 0.08, 0.2, 0.35})
      for (double t : {0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.9})
        EXPECT_NEAR(m.height_under(t, hold, cap), simulate_height(m, t, hold, cap), 0.5)
            << "cap " << cap << " hold " << hold << " t " << t;
  // A ceiling above the apex changes nothing.
  EXPECT_NEAR(m.height_under(0.4, 0.1, m.apex(0.1) + 1), m.height(0.4, 0.1), 1e-9);
}

TEST(JumpPlanner, ACrateUnderALowHallwayCeilingIsHoppedCappedUnderItWhenABumpIsHarmless) {
  JumpModel m = rooftop_like_model();
  JumpQuery q = runner_on_roof();
  q.speed_px_s = 1000;
  q.target = JumpQuery::Target::Obstacle;
  q.top_y = q.ground_y - 6;  // a crate's low hitbox
  q.deadly = false;
  q.comfort = 0;
  q.runner_h = 28;
  q.over_ceiling_y = q.ground_y - 60;  // a hallway so low that every press meets its ceiling
  q.over_ceiling_end_x = 1400;
  const double cap = 60 - q.runner_h;
  ASSERT_GT(m.apex(1.0 / 60), cap) << "the shortest hop must meet this ceiling";
  auto first_jump = [&](double* x0_out) {
    for (double x0 = 700; x0 > 170; x0 -= 5) {
      q.x0 = x0;
      q.x1 = x0 + 28;
      JumpPlan p = plan_jump(m, q);
      if (p.jump) { *x0_out = x0; return p; }
    }
    return JumpPlan{};
  };
  double x0 = 0;
  EXPECT_FALSE(first_jump(&x0).jump) << "a jump that meets the ceiling is refused";
  q.bump_ok = true;
  JumpPlan p = first_jump(&x0);
  ASSERT_TRUE(p.jump) << "with a harmless bump the crate is hopped";
  // Flown capped under the ceiling (the game's tick simulation), it is over the crate all the way.
  const double hold = m.effective_hold(p.press_s, q.speed_px_s);
  const double need = q.ground_y - q.top_y + q.clearance_px;
  for (double t = (x0 - q.front_x) / 1000; t <= (x0 + 28 - q.back_x) / 1000; t += 0.002)
    EXPECT_GE(simulate_height(m, t, hold, cap), need - 0.5) << "t " << t;
  // A bomb is planned as without the option: it is for crates only.
  q.deadly = true;
  for (double bx = 700; bx > 170; bx -= 5) {
    q.x0 = bx;
    q.x1 = bx + 28;
    q.bump_ok = true;
    JumpPlan with = plan_jump(m, q);
    q.bump_ok = false;
    JumpPlan without = plan_jump(m, q);
    EXPECT_EQ(with.jump, without.jump) << "x0 " << bx;
    EXPECT_STREQ(with.reason, without.reason) << "x0 " << bx;
  }
}

TEST(JumpPlanner, ObstacleNeedsHeightOverItsWholeWidth) {
  JumpModel m = rooftop_like_model();
  JumpQuery q;
  q.target = JumpQuery::Target::Obstacle;
  q.speed_px_s = 600;
  q.back_x = 138;
  q.front_x = 162;
  q.ground_y = 200;
  q.top_y = 172;
  for (double x0 = 600; x0 > 162; x0 -= 10) {
    q.x0 = x0;
    q.x1 = x0 + 28;
    JumpPlan p = plan_jump(m, q);
    if (!p.jump) continue;
    const double hold = m.effective_hold(p.press_s, 600);
    for (double t = (q.x0 - q.front_x) / 600; t <= (q.x1 - q.back_x) / 600; t += 0.005)
      EXPECT_GE(m.height(t, hold), q.ground_y - q.top_y + q.clearance_px - 0.5) << "x0 " << x0;
    return;
  }
  FAIL() << "never jumped";
}

TEST(JumpPlanner, ACrateWithNoSafeJumpIsRunIntoABombIsJumped) {
  JumpModel m = rooftop_like_model();
  JumpQuery q;
  q.target = JumpQuery::Target::Obstacle;
  q.speed_px_s = 1000;
  q.back_x = 138;
  q.front_x = 162;
  q.ground_y = 200;
  q.x0 = 166;  // right in front: no press rises 36 px in 4 ms
  q.x1 = 194;
  q.top_y = 172;
  q.deadly = false;
  JumpPlan p = plan_jump(m, q);
  EXPECT_FALSE(p.jump) << p.reason;  // a crate costs speed, a blind biggest jump can cost the run
  EXPECT_STREQ(p.reason, "no safe jump over it: runs into it");
  q.deadly = true;
  p = plan_jump(m, q);
  EXPECT_TRUE(p.jump) << p.reason;
  EXPECT_NEAR(p.press_s, 0.35, 1e-9);
}

TEST(JumpPlanner, AJumpOverAnObstacleMustNotLandInTheGapAfterIt) {
  JumpModel m = rooftop_like_model();
  JumpQuery q;
  q.target = JumpQuery::Target::Obstacle;
  q.speed_px_s = 1000;
  q.back_x = 138;
  q.front_x = 162;
  q.ground_y = 200;
  q.x0 = 400;
  q.x1 = 428;
  q.top_y = 172;
  q.deadly = false;
  q.comfort = 1;  // jump as soon as some press clears it
  JumpPlan free_roof = plan_jump(m, q);
  ASSERT_TRUE(free_roof.jump) << free_roof.reason;
  const double hold = m.effective_hold(free_roof.press_s, q.speed_px_s);
  // Where does that jump come down? Put the roof's end just before it, the next roof out of sight.
  double t_land = hold;
  while (m.height(t_land, hold) > 0) t_land += 0.001;
  q.land_x_max = q.back_x + q.speed_px_s * t_land - 20;
  JumpPlan p = plan_jump(m, q);
  if (p.jump) {  // a longer press that still lands in time is fine; one that does not, is not
    const double h = m.effective_hold(p.press_s, q.speed_px_s);
    const double t_edge = (q.land_x_max - q.back_x) / q.speed_px_s;
    EXPECT_LE(m.height(t_edge - q.land_margin_s, h), 0) << p.reason;
  }
  // With the roof long enough for the landing plus the margin, the first jump is fine again.
  q.land_x_max = q.back_x + q.speed_px_s * (t_land + q.land_margin_s) + 20;
  p = plan_jump(m, q);
  EXPECT_TRUE(p.jump) << p.reason;
  EXPECT_NEAR(p.press_s, free_roof.press_s, 1e-9);
}

TEST(JumpPlanner, JumpsAtTheLastMomentAJumpStillClearsAHigherRoof) {
  JumpModel m = rooftop_like_model();
  JumpQuery q;
  q.speed_px_s = 1000;
  q.back_x = 138;
  q.front_x = 162;
  q.ground_y = 200;
  q.top_y = 120;  // 80 px higher: the runner needs run-up in the air, not just the edge
  q.comfort = 0;  // a gap: wait for the last moment
  q.lead_s = 0.05;
  q.decide_s = 1.0 / 60;
  // Slide the gap towards the runner one frame at a time: the first jump must
  // come while it still clears, and from one frame later it must not.
  bool jumped = false;
  for (double x0 = 900; x0 > 150 && !jumped; x0 -= q.speed_px_s / 60) {
    q.x0 = x0;
    q.x1 = x0 + 150;
    JumpPlan p = plan_jump(m, q);
    if (!p.jump) continue;
    jumped = true;
    EXPECT_TRUE(p.reachable) << p.reason;
    JumpQuery later = q;
    later.front_x += q.speed_px_s * q.decide_s;
    later.back_x += q.speed_px_s * q.decide_s;
    later.decide_s = 0;
    EXPECT_FALSE(plan_jump(m, later).reachable) << "jumped at x0 " << x0 << " though a frame later still clears";
  }
  EXPECT_TRUE(jumped);
}

TEST(JumpPlanner, ASinkingRoofMakesTheLastMomentEarlier) {
  JumpModel m = rooftop_like_model();
  JumpQuery q;
  q.speed_px_s = 1000;
  q.back_x = 138;
  q.front_x = 162;
  q.ground_y = 200;
  q.top_y = 130;
  q.comfort = 0;
  q.lead_s = 0.05;
  q.decide_s = 1.0 / 60;
  auto first_jump_x0 = [&](double sink) {
    q.sink_px_s = sink;
    for (double x0 = 900; x0 > 150; x0 -= q.speed_px_s / 60) {
      q.x0 = x0;
      q.x1 = x0 + 150;
      if (plan_jump(m, q).jump) return x0;
    }
    return -1.0;
  };
  const double still = first_jump_x0(0), sinking = first_jump_x0(2000);
  ASSERT_GT(still, 0);
  EXPECT_GT(sinking, still);  // farther from the edge: earlier
}

// The oracle, seed 2029 and 13 more of its 33 wall deaths: the next building
// is taller than the view, so only its wall shows. Taken to be at the
// runner's height, it was jumped with a short press. Now the biggest jump,
// made when the wall is as far as the runner flies until its apex.
TEST(JumpPlanner, AWallUpOutOfViewGetsTheBiggestJumpWithItsApexAtTheWall) {
  JumpModel m = rooftop_like_model();
  JumpQuery q = runner_on_roof();
  q.speed_px_s = 1000;
  q.comfort = 0;
  q.top_unseen = true;
  q.x0 = 700;
  const double longest = m.effective_hold(m.press_cap_s, 1000);
  const double reach = m.apex_time(longest) * 1000;  // px flown until the apex
  ASSERT_GT(reach, 300);
  q.x1 = q.front_x + reach + 40;  // farther than that: wait, the height at it still grows
  JumpPlan p = plan_jump(m, q);
  EXPECT_FALSE(p.jump) << p.reason;
  q.x1 = q.front_x + reach - 5;  // now the apex meets it
  p = plan_jump(m, q);
  ASSERT_TRUE(p.jump) << p.reason;
  EXPECT_NEAR(p.press_s, 0.35, 1e-9);
  // The apex is the highest the runner gets at the wall: a frame later it is lower there.
  const double t = (q.x1 - q.front_x) / 1000;
  EXPECT_GE(m.height(t, longest) + 1e-9, m.height(t - 1.0 / 60, longest));
  // Far from the wall but at the roof's end: the last moment, the biggest jump.
  q.x1 = q.front_x + reach + 200;
  q.x0 = q.back_x - 10;
  p = plan_jump(m, q);
  EXPECT_TRUE(p.jump) << p.reason;
}

// The oracle, seed 2031: inside a hallway a 200 ms press over a crate met the
// ceiling, stopped rising, and the runner came out of the hallway's end too
// low for the next roof. Under a ceiling no press may rise into it.
TEST(JumpPlanner, UnderAHallwayCeilingNoJumpRisesIntoIt) {
  JumpModel m = rooftop_like_model();
  JumpQuery q = runner_on_roof();
  q.speed_px_s = 1000;
  q.target = JumpQuery::Target::Obstacle;
  q.x0 = 400;
  q.x1 = 428;
  q.top_y = 172;  // a crate, 28 px
  q.deadly = false;
  q.comfort = 0;
  q.runner_h = 28;
  q.over_ceiling_y = q.ground_y - 100;  // a hallway 100 px high
  q.over_ceiling_end_x = 1200;
  const double room = 100 - q.runner_h - q.clearance_px;
  int jumps = 0;
  for (double x0 = 600; x0 > 170; x0 -= 5) {
    q.x0 = x0;
    q.x1 = x0 + 28;
    JumpPlan p = plan_jump(m, q);
    if (!p.jump) continue;
    ++jumps;
    const double hold = m.effective_hold(p.press_s, 1000);
    EXPECT_LE(m.apex(hold), room + 1e-6) << "x0 " << x0 << ": " << p.reason;
  }
  EXPECT_GT(jumps, 0) << "a low hop still clears the crate";
  // A ceiling so low that nothing clears the crate under it: run into the crate.
  auto any_jump = [&] {
    for (double x0 = 600; x0 > 170; x0 -= 5) {
      q.x0 = x0;
      q.x1 = x0 + 28;
      if (plan_jump(m, q).jump) return true;
    }
    return false;
  };
  q.over_ceiling_y = q.ground_y - 60;
  EXPECT_FALSE(any_jump());
  // Out of the hallway (its end behind the runner's back) the ceiling no longer counts.
  q.over_ceiling_end_x = q.back_x - 1;
  EXPECT_TRUE(any_jump());
}
