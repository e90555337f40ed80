// Internal to the renderer (render*.cpp): the view transform and the parts
// drawn back to front. Everything is a function of the World alone.
#pragma once
#include <cmath>

#include "games/kit/bitmap.h"
#include "games/unicorn/world.h"

namespace star::unicorn::draw {

struct View {
  double cam_x = 0, cam_y = 0, s = 1;  // world top-left, frame px per world px
  double t = 0;                        // seconds since reset (cosmetic motion)
  double fx(double wx) const { return (wx - cam_x) * s; }
  double fy(double wy) const { return (wy - cam_y) * s; }
  int sx(double wx) const { return static_cast<int>(std::floor(fx(wx))); }
  int sy(double wy) const { return static_cast<int>(std::floor(fy(wy))); }
};

// Small deterministic hash for cosmetic detail (cloud layouts, rock cracks).
inline uint32_t hash32(uint32_t x) {
  x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
  return x;
}

void sky(kit::Bitmap& c, const View& v);                        // gradient, rainbow arc, clouds, far islands
void platforms(kit::Bitmap& c, const View& v, const World& w);  // rock and grass, column by column
void stars(kit::Bitmap& c, const View& v, const World& w);
void fairies(kit::Bitmap& c, const View& v, const World& w);
void trail(kit::Bitmap& c, const View& v, const World& w);      // the rainbow behind the unicorn
void unicorn(kit::Bitmap& c, const View& v, const World& w);
void explosions(kit::Bitmap& c, const View& v, const World& w);
void particles(kit::Bitmap& c, const View& v, const World& w);
void dolphins(kit::Bitmap& c, const World& w);                  // screen space, along the bottom
void hud(kit::Bitmap& c, const World& w);                       // score, wishes, pop-ups, messages

// A filled ellipse (axis-aligned), clipped.
void fill_ellipse(kit::Bitmap& c, double cx, double cy, double rx, double ry, uint8_t col);
// A four-point sparkle of half-size r.
void sparkle(kit::Bitmap& c, int x, int y, int r, uint8_t col);

}  // namespace star::unicorn::draw
