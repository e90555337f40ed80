// Hand-built `rooftop` scenes for the simulation tests: a reset world whose
// buildings, crates and bomb are replaced through mutable_world().
#pragma once
#include "games/rooftop/physics.h"
#include "games/rooftop/rooftop.h"

namespace star::rooftop::testing {

// Runner on a plain roof at height `roof_y` from x -64 to -64 + w, at speed vx;
// building 1 is far away unless the test places it. No crates, no bomb, no shake.
inline void flat_scene(Rooftop& g, double roof_y, double w, double vx) {
  g.reset(1);
  World& s = g.mutable_world();
  for (Building& b : s.buildings) b = Building{};
  Building& a = s.buildings[0];
  a.exists = true;
  a.index = 10;
  a.type = BuildingType::Roof;
  a.x = -64;
  a.y = roof_y;
  a.w = w;
  Building& b = s.buildings[1];
  b.exists = true;
  b.index = 11;
  b.type = BuildingType::Roof;
  b.x = -64 + w + 100000;
  b.y = roof_y;
  b.w = 1000;
  s.next_index = 12;
  s.next_special = 1000000;
  s.bomb = Bomb{};
  s.n_doves = 0;
  s.shake_left = s.shake_y = 0;
  Runner& r = s.runner;
  r.x = 0;
  r.y = roof_y - physics::kHitH;
  r.vx = vx;
  r.vy = 0;
  r.on_floor = true;
  r.jump = 0;
}

inline KeySet jump_key(bool down) {
  KeySet k;
  k.set(Key::Jump, down);
  return k;
}

}  // namespace star::rooftop::testing
