#include "games/unicorn/physics.h"

#include <algorithm>
#include <cmath>

namespace star::unicorn::physics {

bool edges_at(const Surface& s, double x, double* top, double* bottom) {
  if (s.n < 2 || x < s.x[0] || x > s.x[s.n - 1]) return false;
  // Binary search for the segment [x[i], x[i+1]] holding x.
  int lo = 0, hi = s.n - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (s.x[mid] <= x) lo = mid; else hi = mid;
  }
  const double span = s.x[hi] - s.x[lo];
  const double u = span > 0 ? (x - s.x[lo]) / span : 0;
  if (top) *top = s.top[lo] + u * (s.top[hi] - s.top[lo]);
  if (bottom) *bottom = s.bottom[lo] + u * (s.bottom[hi] - s.bottom[lo]);
  return true;
}

Contact tick(Body& b, KeySet keys, const Surface* const* surfaces, int n) {
  const bool z = keys.has(Key::Jump), xk = keys.has(Key::Dash);
  const bool z_press = z && !b.jump_was_down, x_press = xk && !b.dash_was_down;
  b.jump_was_down = z;
  b.dash_was_down = xk;
  b.speed = std::min(kMaxSpeed, b.speed + kSpeedGain * kDt);

  // The press that began a jump keeps counting until it is released.
  if (b.hold_t >= 0) b.hold_t = z ? b.hold_t + kDt : -1;
  if (x_press && b.dash_cd <= 0 && b.dash_t <= 0) {
    b.dash_t = kDashTime;
    b.dash_cd = kDashCooldown;
    if (b.jumps >= 2) b.jumps = 1;  // a dash gives back the air jump
    b.jump_t = -1;
    b.hold_t = -1;                  // and ends the hold: no float after a dash
    if (!b.on_ground) b.vy = 0;
  }
  if (z_press) {
    const bool ground = b.on_ground || (b.jumps == 0 && b.air_t < kCoyote);
    if (ground || b.jumps < 2) {
      b.jumps = ground ? 1 : 2;
      b.jump_t = 0;
      b.hold_t = 0;
      b.dash_t = 0;  // a jump ends a dash
      b.on_ground = false;
      b.air_t = kCoyote;
    }
  }

  // Vertical speed.
  if (b.dash_t > 0) {
    b.vy = 0;  // holds altitude
  } else if (b.rising()) {
    b.vy = -kJumpV;
  } else if (!b.on_ground) {
    b.vy = std::min(kMaxFall, b.vy + kGravity * kDt);
    if (b.floating()) b.vy = std::min(b.vy, kFloatVy);
  }
  if (b.jump_t >= 0) b.jump_t += kDt;
  b.dash_t = std::max(0.0, b.dash_t - kDt);
  b.dash_cd = std::max(0.0, b.dash_cd - kDt);

  const double dx = b.vx() * kDt;
  const double nx = b.x + dx;
  const double slope_tol = kMaxSlope * dx;
  Contact c = Contact::None;
  if (b.on_ground) {
    // Follow the highest top within reach of a running step.
    double best = 1e18;
    for (int i = 0; i < n; ++i) {
      double t, bot;
      if (!edges_at(*surfaces[i], nx, &t, &bot)) continue;
      if (t >= b.y - kStepUp - slope_tol && t <= b.y + slope_tol + 2) best = std::min(best, t);
    }
    for (int i = 0; i < n; ++i) {
      double t, bot;
      if (surfaces[i]->one_way || !edges_at(*surfaces[i], nx, &t, &bot)) continue;
      // A rock face rising above the step, beside the body: a wall.
      if (t < b.y - kStepUp - slope_tol && bot > b.y - kBodyH * 0.5 && t < best) {
        b.x = nx;
        return Contact::Wall;
      }
    }
    b.x = nx;
    if (best < 1e17) {
      b.y = best;
      b.vy = 0;
    } else {
      b.on_ground = false;
      b.air_t = 0;
      b.vy = 0;
    }
  } else {
    const double ny = b.y + b.vy * kDt;
    double land = 1e18;
    for (int i = 0; i < n; ++i) {
      const Surface& s = *surfaces[i];
      double t, bot;
      if (!edges_at(s, nx, &t, &bot)) continue;
      double t0 = t, bot0 = bot;
      const bool had = edges_at(s, b.x, &t0, &bot0);
      // Landing: the hooves went from above the top (allowing the slope
      // between the two x) to on or below it, while moving down.
      if (b.vy >= 0 && ny >= t && b.y <= (had ? t0 : t) + slope_tol + 1) {
        land = std::min(land, t);
        continue;
      }
      if (s.one_way) continue;
      const double head = ny - kBodyH;
      // Hitting the underside from below: a bonk, not a death.
      if (b.vy < 0 && head < bot && ny > bot && (!had || b.y - kBodyH >= bot0 - 1)) {
        b.x = nx;
        b.y = bot + kBodyH;
        b.vy = 0;
        b.jump_t = -1;
        b.hold_t = -1;
        return Contact::Bonk;
      }
      // The middle of the body inside the rock: ran into its side.
      if (ny - kBodyH * 0.5 > t && ny - kBodyH * 0.5 < bot) {
        b.x = nx;
        b.y = ny;
        return Contact::Wall;
      }
    }
    b.x = nx;
    if (land < 1e17) {
      b.y = land;
      b.vy = 0;
      b.on_ground = true;
      b.jumps = 0;
      b.jump_t = -1;
      b.air_t = 0;
      c = Contact::Landed;
    } else {
      b.y = ny;
      b.air_t += kDt;
    }
  }
  if (b.y > kDeathY) return Contact::Fell;
  return c;
}

}  // namespace star::unicorn::physics
