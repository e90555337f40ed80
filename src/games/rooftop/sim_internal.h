// Shared between the simulation's files (sim.cpp, generation.cpp,
// effects.cpp); not part of the game's interface.
#pragma once
#include <cstring>

#include "games/rooftop/physics.h"
#include "games/rooftop/world.h"

namespace star::rooftop {
void place_first_buildings(World& w);
}
namespace star::rooftop::detail {

// Zeroes a plain value including its padding, so saved bytes are deterministic.
template <typename T>
void zero(T& v) { std::memset(static_cast<void*>(&v), 0, sizeof(T)); }

// The solid blocks of both buildings now (at most 2 per building).
int solid_blocks(const World& w, physics::Block* out);

// Roof top of a building now (collapse buildings sink), world px.
inline double roof_top(const Building& b) { return b.y + b.sink; }

// A fresh particle slot (zeroed), or nullptr when all are in use.
Particle* add_particle(World& w);
void spawn_shards(World& w, double x, double top, double height);
void spawn_gibs(World& w, double x0, double x1, double y, int n, double vx_range, double vy_min, double gravity);
void spawn_crate(World& w, const Crate& c);
void spawn_doves(World& w, const Building& b);
void start_shake(World& w, double intensity, double seconds);
// Particles, doves, the jet and the shake: cosmetic only (fx_rng).
void update_effects(World& w, double dt);

}  // namespace star::rooftop::detail
