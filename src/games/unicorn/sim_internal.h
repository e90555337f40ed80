// Shared between the simulation's files (sim.cpp, generation.cpp, effects.cpp);
// not part of the game's interface.
#pragma once
#include <cmath>
#include <cstring>

#include "games/unicorn/world.h"

namespace star::unicorn::detail {

// Zeroes a plain value including its padding, so saved bytes are deterministic.
template <typename T>
void zero(T& v) { std::memset(static_cast<void*>(&v), 0, sizeof(T)); }

inline constexpr double kStarR = 22;    // star hit radius, world px (the art is ~1.4x)
inline constexpr double kFairyR = 16;   // fairy pick-up radius
inline constexpr double kAnchorX = 110; // frame px from the left edge where the camera keeps the unicorn
inline constexpr double kPopupSeconds = 1.2;
inline constexpr double kRespawnMin = 1.0, kRespawnAuto = 3.5;  // s after a death: Z accepted / automatic

// Frame px per world px at running speed v: the camera pulls back as it rises.
double camera_scale(double speed);
// Pointers to the existing platforms' surfaces (for physics::tick); returns the count.
int surfaces(const World& w, const physics::Surface** out);
// A fresh particle (zeroed), or nullptr when all are in use.
Particle* add_particle(World& w);
void spawn_sparkles(World& w, double x, double y, int n, double speed);
void spawn_debris(World& w, double x, double y, double vx, int n, bool chrome);
void add_explosion(World& w, double x, double y, double vx, bool big, bool carried = false);
// An explosion's drawn radius now (world px) and its whole life (s).
double explosion_radius(const Explosion& e);
double explosion_life(const Explosion& e);
// The drawn unicorn's tilt, rad (y down): a dash leans it forward a little, a
// jump tips it along its flight (render_actors.cpp; the truth's torso box).
inline double body_angle(const physics::Body& b) {
  if (b.dashing()) return -0.08;
  if (!b.on_ground) return std::atan2(b.vy, b.vx()) * 0.45;
  return 0;
}
// Particles, explosions, dolphins and pop-ups: cosmetic only (fx_rng).
void update_effects(World& w, double dt);

}  // namespace star::unicorn::detail
