// The unicorn's movement and its contacts with platforms, shared by the game
// (sim.cpp) and by the ground-truth oracle (run/unicorn_oracle), which rolls
// the same rules forward on platforms rebuilt from the truth.
// Units: world px (scale-1 frame px), seconds, y down. Numbers are our own
// choices: the fact sheet has none for the original (section "Controls").
#pragma once
#include <cstdint>

#include "core/keys.h"

namespace star::unicorn::physics {

inline constexpr double kDt = 1.0 / 60.0;
// Running speed: starts slow and rises with time (fact sheet: "speeds up continuously").
inline constexpr double kStartSpeed = 420, kSpeedGain = 4.0, kMaxSpeed = 1100;  // px/s, px/s^2, px/s
inline constexpr double kGravity = 2200, kMaxFall = 1000;                       // px/s^2, px/s
// Jump: a fixed-speed rise while Z is held (at least kMinRise, at most
// kRiseTime), then, while the same press lasts (up to kHoldMax in all), the
// fall is capped at kFloatVy: the float that lets a player cross a gap whose
// far side is not yet on the screen (the paper's section on this game).
inline constexpr double kJumpV = 520, kRiseTime = 0.30, kMinRise = 0.10, kHoldMax = 1.6, kFloatVy = 70;
inline constexpr double kCoyote = 0.08;  // s after running off an edge that still count as on the ground
// Dash: a short burst forward that holds altitude, breaks stars and gives back the air jump.
inline constexpr double kDashTime = 0.35, kDashBoost = 520, kDashCooldown = 1.0;  // s, px/s, s from its start
// The unicorn's hitbox: kBodyW x kBodyH with (x, y) at the middle of its bottom edge (the hooves).
inline constexpr double kBodyW = 40, kBodyH = 30;
inline constexpr double kMaxSlope = 1.6;  // |dy/dx| a running unicorn follows; steeper is a wall
inline constexpr double kStepUp = 6;      // px it steps up without a slope
inline constexpr double kDeathY = 760;    // hooves below this: fell
inline constexpr int kMaxSamples = 128;

// A platform's edges sampled at increasing x: the walkable top and the rock's
// underside. A one-way platform (a thin ledge stacked above another) is solid
// only from above: its sides and underside do not kill.
struct Surface {
  int n = 0;
  bool one_way = false;
  float x[kMaxSamples] = {}, top[kMaxSamples] = {}, bottom[kMaxSamples] = {};
  double x0() const { return n > 0 ? x[0] : 0; }
  double x1() const { return n > 0 ? x[n - 1] : 0; }
};

// Top and bottom at world x, linearly interpolated; false outside [x0, x1].
bool edges_at(const Surface& s, double x, double* top, double* bottom);

struct Body {
  double x = 0, y = 0;       // middle of the hitbox's bottom edge
  double speed = kStartSpeed;  // running speed now, px/s (a dash adds kDashBoost)
  double vy = 0;
  bool on_ground = true;
  int jumps = 0;             // jumps used since the ground (2: none left)
  double air_t = 0;          // s since leaving the ground
  double jump_t = -1;        // s since the current jump began; < 0: none
  double hold_t = -1;        // s the press that began the jump has lasted; < 0: released
  double dash_t = 0;         // s of dash left
  double dash_cd = 0;        // s until a dash is possible again
  bool jump_was_down = false, dash_was_down = false;
  bool rising() const { return jump_t >= 0 && jump_t < kRiseTime && (jump_t < kMinRise || hold_t >= 0); }
  bool floating() const { return hold_t >= 0 && hold_t < kHoldMax && !rising(); }
  bool dashing() const { return dash_t > 0; }
  double vx() const { return speed + (dash_t > 0 ? kDashBoost : 0); }
};

enum class Contact : uint8_t { None, Landed, Wall, Bonk, Fell };

// One tick with `keys` held. Contact::Wall and Contact::Fell are deaths.
Contact tick(Body& b, KeySet keys, const Surface* const* surfaces, int n);

}  // namespace star::unicorn::physics
