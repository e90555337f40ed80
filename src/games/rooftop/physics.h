// The runner's physics for `rooftop` (Flash column of the Canabalt fact
// sheet, section 2) as constants and pure functions. The simulation, the
// oracle player and the tests all step the runner through runner_tick(), so
// a planner that predicts with it agrees with the game tick for tick.
// Units: world px (480x160 logical view, y down), seconds.
#pragma once
#include <algorithm>
#include <cmath>

namespace star::rooftop::physics {

inline constexpr double kDt = 1.0 / 60.0;
inline constexpr double kStartVx = 100, kMaxVx = 800;
inline constexpr double kGravity = 1200;
inline constexpr double kMaxFallVy = 300;      // maxVelocity.y: terminal fall and full jump speed
inline constexpr double kWallMaxVy = 1000;     // after a wall hit the runner drops fast
inline constexpr double kDrag = 640;           // x drag, only while acceleration is 0 (dead)
inline constexpr double kBoostTime = 0.08;     // first part of a jump: vy = -0.65 maxVy
inline constexpr double kBoostFactor = 0.65;
inline constexpr double kJumpCap = 0.35;       // hold limit never exceeds this
inline constexpr double kCrateSlow = 0.7;      // vx factor on a crate hit
inline constexpr double kFallDeathY = 340;     // runner.y beyond this: dead
inline constexpr double kWorldBottom = 320;    // building bottoms
inline constexpr double kLedge = 8;            // collision blocks are 8 px wider than the art (right side)
inline constexpr double kHitW = 12, kHitH = 14;          // runner hitbox
inline constexpr double kArtW = 24, kArtH = 24;          // runner art
inline constexpr double kArtOffX = 4, kArtOffY = 10;     // hitbox offset inside the art
inline constexpr double kHardLanding = 0.235;  // s at terminal speed before a landing stumbles
inline constexpr double kRetryDelay = 0.35;    // s after game over before a jump restarts
inline constexpr double kCrateW = 12, kCrateH = 2, kCrateArt = 14;
inline constexpr double kCraneBeamH = 32;
inline constexpr double kCollapseVy = 60, kCollapseAy = 40, kCollapseMaxVy = 300;  // a collapsing roof sinks
inline constexpr double kCeilingTop = -128;    // hallway ceilings reach up to here
// Bomb (Flash): a 20x40 sprite falling at 800 px/s from y -64, it stops with
// its top at roof - 24 (the drill's tip sits in the roof). What kills is a
// 48 px wide (the tilted bomb and its blast), 24 px tall box above the roof.
inline constexpr double kBombW = 20, kBombH = 40, kBombStartY = -64, kBombVy = 800;
inline constexpr double kBombStop = 24, kBombHitW = 48, kBombTrigger = 480;

// Acceleration by current speed (Flash: 30/20/10/4 px/s^2).
inline double acceleration(double vx) {
  if (vx < 250) return 30;
  if (vx < 400) return 20;
  if (vx < 600) return 10;
  return 4;
}

// How long a jump may be held at speed vx, seconds.
inline double jump_limit(double vx) { return std::min(vx / (2.5 * kMaxVx), kJumpCap); }

// Flixel's computeVelocity: v + a*dt (or drag towards 0 when a == 0), clamped to +-max.
inline double compute_velocity(double v, double a, double drag, double max, double dt) {
  if (a != 0) {
    v += a * dt;
  } else if (drag != 0) {
    double d = drag * dt;
    v = (v - d > 0) ? v - d : (v + d < 0 ? v + d : 0);
  }
  return std::clamp(v, -max, max);
}

// Flixel's updateMotion: half of the velocity change before the position
// step, half after. Returns the position change.
inline double integrate(double& v, double a, double drag, double max, double dt) {
  double half = (compute_velocity(v, a, drag, max, dt) - v) / 2;
  v += half;
  double delta = v * dt;
  v += half;
  return delta;
}

// An axis-aligned solid block of the level (world px, y1 > y0).
struct Block {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool ceiling = false;  // a hallway ceiling: running into its face is Cause::Ceiling
  double vy = 0;         // px/s downward (a collapsing roof); a runner landing on it rides along
};

// The part of the runner that physics moves.
struct Body {
  double x = 0, y = 0;        // hitbox top-left
  double vx = 0, vy = 0;
  double max_vy = kMaxFallVy;
  double jump = 0;            // s the jump has been held; < 0: no hold possible
  bool on_floor = false;
  bool alive = true;          // false after a wall hit: no acceleration, drag only
};

enum class Contact { None, Landed, Wall, Ceiling };

// One tick: speed, jump hold, motion, then collision with the blocks.
// Returns what the runner ran into (a wall or ceiling face is a death).
inline Contact runner_tick(Body& b, bool key, const Block* blocks, int n_blocks, double dt = kDt) {
  double ax = b.alive ? acceleration(b.vx) : 0;
  double limit = jump_limit(b.vx);
  if (b.alive && b.jump >= 0 && key) {
    b.jump += dt;
    if (b.jump > limit) b.jump = -1;
  } else {
    b.jump = -1;
  }
  if (b.jump > 0) b.vy = b.jump < kBoostTime ? -kBoostFactor * b.max_vy : -b.max_vy;

  double px = b.x, py = b.y;
  b.x += integrate(b.vx, ax, ax == 0 ? kDrag : 0, kMaxVx, dt);
  b.y += integrate(b.vy, kGravity, 0, b.max_vy, dt);
  b.on_floor = false;

  // Swept test against each block: the earliest face crossed wins. Two
  // passes so that landing and then running into a wall in one tick works.
  Contact result = Contact::None;
  constexpr double kEps = 0.01;
  for (int pass = 0; pass < 2; ++pass) {
    double dx = b.x - px, dy = b.y - py;
    double best_t = 2;
    int best = -1;
    Contact kind = Contact::None;
    for (int i = 0; i < n_blocks; ++i) {
      const Block& k = blocks[i];
      // A sinking block moved down this tick: compare with where its top was.
      if (dy > 0 && py + kHitH <= k.y0 + kEps + std::max(0.0, k.vy * dt) && b.y + kHitH > k.y0) {
        double t = (k.y0 - (py + kHitH)) / dy;
        double xa = px + dx * std::max(t, 0.0);
        if (xa + kHitW > k.x0 && xa < k.x1 && t < best_t) { best_t = t; best = i; kind = Contact::Landed; }
      }
      if (dy < 0 && py >= k.y1 - kEps && b.y < k.y1) {
        double t = (py - k.y1) / -dy;
        double xa = px + dx * std::max(t, 0.0);
        if (xa + kHitW > k.x0 && xa < k.x1 && t < best_t) { best_t = t; best = i; kind = Contact::None; }
      }
      if (dx > 0 && px + kHitW <= k.x0 + kEps && b.x + kHitW > k.x0) {
        double t = (k.x0 - (px + kHitW)) / dx;
        double ya = py + dy * std::max(t, 0.0);
        if (ya + kHitH > k.y0 + kEps && ya < k.y1 && t < best_t) {
          best_t = t; best = i; kind = k.ceiling ? Contact::Ceiling : Contact::Wall;
        }
      }
    }
    if (best < 0) break;
    const Block& k = blocks[best];
    if (kind == Contact::Landed) {
      b.y = k.y0 - kHitH;
      b.vy = k.vy;
      b.on_floor = true;
      if (!key) b.jump = 0;  // re-arm only on the floor with the key up
      py = b.y;              // the vertical move is used up
      if (result == Contact::None) result = Contact::Landed;
    } else if (kind == Contact::None) {  // head against a ceiling from below
      b.y = k.y1;
      b.vy = 0;
      py = b.y;
    } else {
      b.x = k.x0 - kHitW;
      b.vx = 0;
      b.alive = false;
      b.max_vy = kWallMaxVy;
      px = b.x;
      result = kind;
    }
  }
  return result;
}

// Rise of the hitbox above its take-off point at the apex of a jump held
// `hold_s` seconds at speed vx (no ceiling), px.
inline double apex_height(double vx, double hold_s) {
  Body b;
  b.vx = vx;
  b.on_floor = true;
  double top = 0;
  for (int t = 0; t < 600; ++t) {
    bool key = (t + 0.5) * kDt < hold_s;
    runner_tick(b, key, nullptr, 0);
    top = std::min(top, b.y);
    if (b.vy > 0 && t > 0) break;
  }
  return -top;
}

// Horizontal distance the hitbox's left edge travels from take-off until the
// hitbox bottom comes down through take-off level + drop (drop > 0: lower),
// for a jump held `hold_s` s starting at speed vx. Negative if the apex never
// reaches a raised landing.
inline double jump_reach(double vx, double hold_s, double drop) {
  Body b;
  b.vx = vx;
  b.on_floor = true;
  for (int t = 0; t < 600; ++t) {
    bool key = (t + 0.5) * kDt < hold_s;
    double py = b.y, px = b.x;
    runner_tick(b, key, nullptr, 0);
    if (b.vy > 0 && py <= drop && b.y > drop) {
      double f = (drop - py) / (b.y - py);
      return px + (b.x - px) * f;
    }
    if (b.y > drop + 1000) break;
  }
  return -1;
}

// The best reach over all holds (whole ticks up to the limit) at speed vx.
inline double max_reach(double vx, double drop) {
  double best = -1;
  for (int ticks = 1; ticks <= 22; ++ticks) best = std::max(best, jump_reach(vx, ticks * kDt, drop));
  return best;
}

}  // namespace star::rooftop::physics
