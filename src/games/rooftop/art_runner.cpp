// The runner: a man in a dark suit, 24x24 logical frames, posed from a small
// skeleton (hip, torso, head, two arms, two legs) so that every one of the
// 38 frames is a proper drawing rather than a transformed copy.
#include <algorithm>
#include <cmath>

#include "games/rooftop/art.h"

namespace star::rooftop {

namespace {
constexpr float kPi = 3.14159265f;

// Joint angles in radians; limbs measured from straight down, + = forward (+x).
struct Pose {
  float lean = 0.25f;          // torso from vertical, + = forward
  float thigh[2] = {0, 0}, shin[2] = {0, 0};
  float upper[2] = {0, 0}, fore[2] = {0, 0};
  float spin = 0;              // whole-body rotation (tumbles), about the hip
  bool ground = true;          // shift so the lowest foot touches the frame floor
  float rise = 0;              // extra upward shift in px (airborne poses)
};

struct P { float x, y; };
P from(P a, float ang, float len) { return {a.x + len * std::sin(ang), a.y + len * std::cos(ang)}; }

kit::Bitmap draw_pose(const Pose& p) {
  constexpr float kTorso = 7, kThigh = 5, kShin = 5, kUpper = 4, kFore = 4;
  P hip{11, 14};
  P sh{hip.x + kTorso * std::sin(p.lean), hip.y - kTorso * std::cos(p.lean)};
  P head{sh.x + 3.2f * std::sin(p.lean * 1.2f), sh.y - 3.2f * std::cos(p.lean * 1.2f)};
  P knee[2], foot[2], elbow[2], hand[2];
  for (int i = 0; i < 2; ++i) {
    knee[i] = from(hip, p.thigh[i], kThigh);
    foot[i] = from(knee[i], p.shin[i], kShin);
    elbow[i] = from(sh, p.upper[i], kUpper);
    hand[i] = from(elbow[i], p.fore[i], kFore);
  }
  // Rotate everything about the hip for tumbles.
  P all[12] = {hip, sh, head, knee[0], knee[1], foot[0], foot[1], elbow[0], elbow[1], hand[0], hand[1], {0, 0}};
  float c = std::cos(p.spin), s = std::sin(p.spin);
  for (int i = 0; i < 11; ++i) {
    float dx = all[i].x - hip.x, dy = all[i].y - hip.y;
    all[i] = {hip.x + c * dx - s * dy, hip.y + s * dx + c * dy};
  }
  float low = -1e9f;
  for (int i = 0; i < 11; ++i) low = std::max(low, all[i].y + (i == 2 ? 2.5f : 0.f));
  float dy = p.ground ? 22.6f - low : -p.rise;
  if (!p.ground && low + dy > 23.f) dy = 23.f - low;
  for (int i = 0; i < 11; ++i) all[i].y += dy;
  hip = all[0]; sh = all[1]; head = all[2];
  knee[0] = all[3]; knee[1] = all[4]; foot[0] = all[5]; foot[1] = all[6];
  elbow[0] = all[7]; elbow[1] = all[8]; hand[0] = all[9]; hand[1] = all[10];

  kit::Bitmap b(kRunnerArt, kRunnerArt);
  uint8_t ink = kProp;  // the far-side limbs a shade lighter, for depth
  auto L = [&](P a, P z, int t) {
    kit::line(b, static_cast<int>(std::lround(a.x)), static_cast<int>(std::lround(a.y)),
              static_cast<int>(std::lround(z.x)), static_cast<int>(std::lround(z.y)), ink, t);
  };
  // Back limbs first (index 1), then the body, then the front limbs (index 0).
  L(hip, knee[1], 2); L(knee[1], foot[1], 2);
  L(sh, elbow[1], 2); L(elbow[1], hand[1], 1);
  ink = kDark;
  // Torso: a 3 px wide jacket.
  L(hip, sh, 3);
  // Head and a hint of white shirt collar under it.
  kit::fill_circle(b, static_cast<int>(std::lround(head.x)), static_cast<int>(std::lround(head.y)), 2, kDark);
  P collar = from(sh, p.lean + kPi + p.spin, -0.5f);
  b.set(static_cast<int>(std::lround(collar.x + std::cos(p.lean + p.spin))),
        static_cast<int>(std::lround(collar.y + 1 + std::sin(p.lean + p.spin))), kWhite);
  L(hip, knee[0], 2); L(knee[0], foot[0], 2);
  // Shoes: one pixel forward of each foot.
  for (int i = 0; i < 2; ++i) {
    P toe = from(foot[i], p.shin[i] + kPi / 2 + p.spin, 1.5f);
    L(foot[i], toe, 1);
  }
  L(sh, elbow[0], 2); L(elbow[0], hand[0], 1);
  return b;
}

Pose run_pose(float phase) {
  Pose p;
  const float w = 2 * kPi * phase;
  for (int i = 0; i < 2; ++i) {
    float a = w + i * kPi;
    p.thigh[i] = 0.8f * std::sin(a);
    // The knee folds while the leg swings forward, straightens in stance.
    float bend = 0.25f + 1.5f * std::max(0.f, std::cos(a));
    p.shin[i] = p.thigh[i] - bend;
    p.upper[i] = -0.9f * std::sin(a);
    p.fore[i] = p.upper[i] + 1.3f;
  }
  p.lean = 0.3f;
  return p;
}

Pose jump_pose(int i) {  // 4 frames: take-off to tuck
  Pose p;
  float t = i / 3.f;
  p.ground = false;
  p.rise = 2;
  p.lean = 0.2f;
  p.thigh[0] = 0.9f + 0.6f * t; p.shin[0] = p.thigh[0] - 1.6f - 0.4f * t;
  p.thigh[1] = -0.4f + 0.5f * t; p.shin[1] = p.thigh[1] - 1.2f - 0.3f * t;
  p.upper[0] = 2.3f - 0.3f * t; p.fore[0] = p.upper[0] + 0.4f;
  p.upper[1] = -1.4f + 0.3f * t; p.fore[1] = p.upper[1] + 0.8f;
  return p;
}

Pose fall_pose(int i) {  // 7 frames: legs paddling, arms windmilling
  Pose p;
  float a = 2 * kPi * i / kFallFrames;
  p.ground = false;
  p.lean = 0.1f;
  p.thigh[0] = 0.6f + 0.4f * std::sin(a); p.shin[0] = p.thigh[0] - 0.8f - 0.3f * std::cos(a);
  p.thigh[1] = -0.2f - 0.4f * std::sin(a); p.shin[1] = p.thigh[1] - 0.5f + 0.3f * std::cos(a);
  p.upper[0] = 2.4f + 0.5f * std::sin(a); p.fore[0] = p.upper[0] + 0.5f;
  p.upper[1] = -2.3f + 0.5f * std::cos(a); p.fore[1] = p.upper[1] - 0.5f;
  return p;
}

Pose stumble_pose(int i) {  // 11 frames: trip, forward roll, back on the feet
  Pose p;
  if (i < 2) {  // tripping: torso pitches forward, arms thrown out
    p = run_pose(0.25f);
    p.lean = 0.7f + 0.4f * i;
    p.upper[0] = p.upper[1] = 1.8f; p.fore[0] = p.fore[1] = 2.0f;
    return p;
  }
  if (i < 9) {  // tucked ball rolling once around
    float t = (i - 2) / 7.f;
    p.lean = 0.9f;
    p.thigh[0] = p.thigh[1] = 2.2f; p.shin[0] = 0.3f; p.shin[1] = 0.5f;
    p.upper[0] = p.upper[1] = 1.6f; p.fore[0] = 2.6f; p.fore[1] = 2.4f;
    p.spin = 2 * kPi * t;
    return p;
  }
  p = run_pose(i == 9 ? 0.1f : 0.35f);  // rising back into the run
  p.lean = i == 9 ? 0.8f : 0.5f;
  return p;
}
}  // namespace

void build_runner_frames(Art& a) {
  for (int i = 0; i < kRunFrames; ++i) a.runner[kRunFirst + i] = draw_pose(run_pose(i / float(kRunFrames)));
  for (int i = 0; i < kJumpFrames; ++i) a.runner[kJumpFirst + i] = draw_pose(jump_pose(i));
  for (int i = 0; i < kFallFrames; ++i) a.runner[kFallFirst + i] = draw_pose(fall_pose(i));
  for (int i = 0; i < kStumbleFrames; ++i) a.runner[kStumbleFirst + i] = draw_pose(stumble_pose(i));
}

}  // namespace star::rooftop
