// track_player (external.h): the unicorn program's player tracking. The
// strongest detection near the tracked place is the player; weak ones and far
// ones (until the takeover) are not; unseen, its x is carried back to home at
// the camera's rate, pushed on first when it was moving ahead at the loss (a
// dash into a star, whose explosion hides it). Frame px, seconds, 60 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "executive/external.h"

namespace star::executive {
namespace {

constexpr double kDt = 1.0 / 60;

vision::Detection det(float x, float y, int votes, float conf, int cls = 0) {
  vision::Detection d;
  d.class_id = cls;
  d.x = x;
  d.y = y;
  d.votes = votes;
  d.confidence = conf;
  return d;
}

PlayerTrackDef def() {
  PlayerTrackDef d;
  d.min_strength = 40;
  d.track_px = 60;
  d.takeover_frames = 10;
  d.return_per_s = 4;
  d.push_s = 0.35;
  return d;
}

// Frames of a player standing at (x, y), from t; returns the time after.
double stand(memory::SceneEstimate& s, float x, float y, int frames, double t, const PlayerTrackDef& d) {
  for (int i = 0; i < frames; ++i, t += kDt) track_player(s, {det(x, y, 48, 0.98f)}, d, t, kDt);
  return t;
}

TEST(UnicornPlayerTrack, TheStrongestNearDetectionWinsAndWeakOnesAreNotThePlayer) {
  memory::SceneEstimate s;
  const PlayerTrackDef d = def();
  double t = stand(s, 110, 300, 5, 0, d);
  // A weak patch nearer to the last place (a sparkle voted "unicorn") and the real one 12 px off.
  track_player(s, {det(111, 301, 30, 0.6f), det(122, 300, 48, 0.98f), det(300, 300, 48, 0.98f, 1)}, d, t, kDt);
  EXPECT_TRUE(s.runner_detected);
  EXPECT_FLOAT_EQ(s.runner_x, 122);
  // Only weak ones: not detected, the position is carried.
  t += kDt;
  track_player(s, {det(122, 300, 20, 0.5f)}, d, t, kDt);
  EXPECT_FALSE(s.runner_detected);
  EXPECT_TRUE(s.runner_known);
  EXPECT_EQ(s.frames_since_runner, 1);
}

TEST(UnicornPlayerTrack, AFarDetectionTakesOverOnlyAfterTheTakeoverFrames) {
  memory::SceneEstimate s;
  const PlayerTrackDef d = def();
  double t = stand(s, 110, 300, 30, 0, d);
  int frames = 0;
  while (!s.runner_detected || s.runner_y > 200) {
    track_player(s, {det(120, 120, 48, 0.98f)}, d, t, kDt);  // 180 px above: not the tracked player at first
    t += kDt;
    ASSERT_LT(++frames, 30);
  }
  EXPECT_EQ(frames, d.takeover_frames + 1);  // frames_since_runner counted up to the takeover, then it switched
  EXPECT_FLOAT_EQ(s.runner_y, 120);
}

TEST(UnicornPlayerTrack, UnseenItReturnsHomeAtTheCameraRate) {
  // A player standing still when lost (no push) is only pulled back.
  const PlayerTrackDef d = def();
  memory::SceneEstimate still;
  double t = stand(still, 110, 300, 120, 0, d);  // home: 110
  t = stand(still, 140, 300, 6, t, d);  // it has stood at 140 for 6 frames: no velocity at the loss
  const double off0 = still.runner_x - still.runner_motion.home_x;  // ~27 px (the home crept 2% a frame towards 140)
  EXPECT_GT(off0, 25);
  for (int i = 0; i < 15; ++i, t += kDt) track_player(still, {}, d, t, kDt);
  // x' = -4 (x - home) in 1/60 s steps: after 0.25 s, (1 - 4/60)^15 = 0.35 of the offset (exp(-1) = 0.37).
  EXPECT_NEAR(still.runner_x - still.runner_motion.home_x, off0 * std::pow(1 - 4 * kDt, 15), 0.01);
  EXPECT_FLOAT_EQ(still.runner_y, 300);
  EXPECT_EQ(still.frames_since_runner, 15);
}

TEST(UnicornPlayerTrack, APushSeenAtTheLossCarriesItAheadThenBack) {
  memory::SceneEstimate s;
  const PlayerTrackDef d = def();
  double t = stand(s, 110, 300, 120, 0, d);
  // A dash: the screen x obeys x' = 390 - 4 (x - home) for 0.35 s; seen for 4 frames, then hidden.
  double x = 110;
  auto step = [&](double push) { x += (push - 4 * (x - 110)) * kDt; };
  for (int i = 0; i < 4; ++i, t += kDt) {
    step(390);
    track_player(s, {det(static_cast<float>(x), 300, 48, 0.98f)}, d, t, kDt);
  }
  double worst = 0, peak = 0;
  for (int i = 4; i < 50; ++i, t += kDt) {
    step(i < 21 ? 390 : 0);
    track_player(s, {}, d, t, kDt);
    worst = std::max(worst, std::fabs(s.runner_x - x));
    peak = std::max(peak, static_cast<double>(s.runner_x));
  }
  EXPECT_GT(peak, 160);    // carried ahead as the dash went on (the truth peaks near 183)
  EXPECT_LT(worst, 12.0);  // and back, within a quarter of the unicorn's height of the truth
}

TEST(UnicornPlayerTrack, HomeOffsetIsTheMeanOverTheWindow) {
  memory::SceneEstimate s;
  const PlayerTrackDef d = def();
  double t = stand(s, 100, 300, 200, 0, d);
  EXPECT_NEAR(player_home_offset(s.runner_motion, t - 0.1, t), 0, 1e-3);
  const double t0 = t - kDt / 2;
  t = stand(s, 130, 300, 3, t, d);
  // The home moves 2% of the way per detection; the last 3 frames sit ~29 px past it.
  const double off = player_home_offset(s.runner_motion, t0, t);
  EXPECT_GT(off, 27);
  EXPECT_LT(off, 30);
  EXPECT_EQ(player_home_offset(memory::PlayerMotion{}, 0, 10), 0);
}

}  // namespace
}  // namespace star::executive
