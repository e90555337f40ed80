// Internals of the rooftop renderer, split by layer (render_*.cpp).
#pragma once
#include <cmath>
#include <cstdint>

#include "core/rng.h"
#include "games/kit/bitmap.h"
#include "games/rooftop/world.h"

namespace star::rooftop {

// Where the view is: integer camera (world px) plus the vertical shake.
struct View {
  double cam_x = 0, cam_y = 0;  // floored world top-left of the view
  int oy = 0;                   // shake, canvas px (added to every world layer)
  double t = 0;                 // game time, s (tick * kTick)
  uint64_t seed = 0;
  // World to canvas; world coordinates are floored first so that things
  // resting on a building stay glued to it while the camera moves.
  int sx(double wx) const { return static_cast<int>(std::floor(wx) - cam_x); }
  int sy(double wy) const { return static_cast<int>(std::floor(wy) - cam_y) + oy; }
};

// A reproducible value in [0, 1) for cosmetic choices: (seed, salt, k).
inline double cosmetic_unit(uint64_t seed, uint64_t salt, int64_t k) {
  Rng r(seed * 0x9E3779B97F4A7C15ull ^ (salt << 32) ^ static_cast<uint64_t>(k) * 0xD1B54A32D192ED03ull);
  return r.uniform();
}

void draw_backdrop(kit::Bitmap& c, const View& v, const Jet& jet);    // sky .. midground city
void draw_building(kit::Bitmap& c, const View& v, const Building& b);
void draw_foreground(kit::Bitmap& c, const View& v);  // girders in front of everything
// Everything of one frame into the 480x160 canvas (render_world = this + expand).
void draw_scene(kit::Bitmap& c, const World& w);

}  // namespace star::rooftop
