// The layers behind the buildings, back to front, with the fact sheet's
// scroll factors (x, y): mothership and tower (0.015, 0), smoke (0.1, 0.05),
// walkers (0.1, 0.15), far city (0.15, 0.1), jet (0, 0.3), mid city (0.4, 0.2),
// and the foreground girders (2-5, 0).
#include <algorithm>
#include <cmath>

#include "games/rooftop/art.h"
#include "games/rooftop/render_parts.h"

namespace star::rooftop {

namespace {
using kit::Bitmap;
// Camera y at which each layer sits at its base height; the layer moves by
// (cam_y - kRefCamY) * factor from there.
constexpr double kRefCamY = 140;

int layer_y(const View& v, double base, double factor) {
  return static_cast<int>(std::lround(base - (v.cam_y - kRefCamY) * factor)) + v.oy;
}

void draw_far_things(Bitmap& c, const View& v) {
  const Art& a = art();
  int y = v.oy;
  kit::blit(c, a.mothership, static_cast<int>(std::lround(900 - v.cam_x * 0.015)), y + 6);
  kit::blit(c, a.tower, static_cast<int>(std::lround(1700 - v.cam_x * 0.015)), y + 12);
}

// Smoke columns: emitters every ~300 px of the layer, each puffing every
// 0.8 s; a puff rises for 4 s, drifting and growing.
void draw_smoke(Bitmap& c, const View& v) {
  const Art& a = art();
  constexpr double kSpacing = 300, kEvery = 0.8, kLife = 4.0;
  const double lx = v.cam_x * 0.1;
  const int base = layer_y(v, 64, 0.05);
  const int64_t k0 = static_cast<int64_t>(std::floor((lx - 80) / kSpacing)), k1 = static_cast<int64_t>(std::floor((lx + 560) / kSpacing));
  for (int64_t k = k0; k <= k1; ++k) {
    if (cosmetic_unit(v.seed, 11, k) < 0.4) continue;  // not every place burns
    const double ex = k * kSpacing + cosmetic_unit(v.seed, 12, k) * 200 - lx;
    const double phase = cosmetic_unit(v.seed, 13, k) * kEvery;
    const double newest = std::floor((v.t + phase) / kEvery) * kEvery - phase;
    for (int j = 0; j < static_cast<int>(kLife / kEvery); ++j) {
      const double age = v.t - (newest - j * kEvery);
      if (age < 0 || age >= kLife) continue;
      const Bitmap& s = a.smoke[std::min(2, static_cast<int>(age / kLife * 3))];
      int x = static_cast<int>(std::lround(ex + age * 7)) - s.w / 2, y = base - static_cast<int>(age * 11) - s.h / 2;
      kit::blit(c, s, x, y);
    }
  }
}

// Two walkers pace the far distance at 40 px/s, stopping now and then to fire.
void draw_walkers(Bitmap& c, const View& v) {
  const Art& a = art();
  constexpr double kPeriod = 1500;  // layer px before a walker comes round again
  constexpr double kCycle = 9, kWalk = 7;  // s: walk 7, fire 2
  for (int i = 0; i < 2; ++i) {
    const double dir = cosmetic_unit(v.seed, 21, i) < 0.5 ? -1 : 1;
    const double shift = cosmetic_unit(v.seed, 22, i) * kCycle;
    const double tt = v.t + shift;
    const double cycles = std::floor(tt / kCycle), in = tt - cycles * kCycle;
    const double walked = cycles * kWalk + std::min(in, kWalk);
    double x = cosmetic_unit(v.seed, 23, i) * kPeriod + i * 700 + dir * 40 * walked - v.cam_x * 0.1;
    x = std::fmod(x, kPeriod);
    if (x < 0) x += kPeriod;
    const int sx = static_cast<int>(std::lround(x)) - kRobotW;
    if (sx >= c.w) continue;
    const Bitmap& f = in < kWalk ? a.robot_walk[static_cast<int>(in * 8) % kRobotWalkFrames]
                                 : a.robot_fire[static_cast<int>((in - kWalk) * 8) % kRobotFireFrames];
    kit::blit(c, f, sx, layer_y(v, 10 + 6 * i, 0.15), dir < 0);
  }
}

void draw_jet(Bitmap& c, const View& v, const Jet& jet) {
  if (!jet.active) return;
  // The sim moves the jet in screen x; its y (-10..50) is placed so the
  // fuselage crosses the upper half of the view, with the 0.3 y factor.
  const int y = layer_y(v, -44 + jet.y * 0.6, 0.3);
  kit::blit(c, art().jet, static_cast<int>(std::lround(jet.x)), y);
}

// A skyline strip, repeated, with solid body below it to the bottom.
void draw_city(Bitmap& c, const View& v, const Bitmap& strip, double factor_x, int y, uint8_t body, uint64_t salt) {
  const int offset = static_cast<int>(std::floor(v.cam_x * factor_x)) + static_cast<int>(cosmetic_unit(v.seed, salt, 0) * strip.w);
  kit::blit_wrapped(c, strip, offset, y);
  kit::fill_rect(c, 0, y + strip.h, c.w, c.h - (y + strip.h), body);
}
}  // namespace

void draw_backdrop(Bitmap& c, const View& v, const Jet& jet) {
  const Art& a = art();
  kit::clear(c, kSky);
  draw_far_things(c, v);
  draw_smoke(c, v);
  draw_walkers(c, v);
  draw_city(c, v, a.far_city, 0.15, layer_y(v, 30, 0.1), kFar, 41);
  draw_jet(c, v, jet);
  draw_city(c, v, a.mid_city, 0.4, layer_y(v, 46, 0.2), kMid, 42);
}

// Girders rush past in front of everything: one per slot of 15 screens of
// camera travel, at a random factor 2-5 (the sheet: again 10-20 screens later).
void draw_foreground(Bitmap& c, const View& v) {
  constexpr double kSlot = 15 * kViewW;
  const int64_t k = static_cast<int64_t>(std::floor(v.cam_x / kSlot));
  for (int64_t j = k - 1; j <= k; ++j) {
    const double start = j * kSlot + 600 + cosmetic_unit(v.seed, 51, j) * (kSlot - 1200);
    const double factor = 2 + 3 * cosmetic_unit(v.seed, 52, j);
    const int x = static_cast<int>(std::lround(kViewW - (v.cam_x - start) * factor));
    if (x >= c.w || x < -kGirderW) continue;
    if (cosmetic_unit(v.seed, 53, j) < 0.5) kit::blit(c, art().girder, x, v.oy);
    else kit::fill_rect(c, x, 0, 16, c.h, kDark);
  }
}

}  // namespace star::rooftop
