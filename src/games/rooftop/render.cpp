// render_world: World -> 960x320 RGB. Draws the 480x160 logical view into a
// palette-indexed canvas, back to front with the fact sheet's scroll factors
// (section 4), then expands it 2x through a palette LUT.
// Pure: the output depends only on the World; cosmetic motion (robots, jet,
// smoke, girders) is a function of (seed, tick, camera). The only state is
// the read-only art cache and a per-thread scratch canvas.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "games/kit/expand.h"
#include "games/kit/font.h"
#include "games/rooftop/art.h"
#include "games/rooftop/render_parts.h"
#include "games/rooftop/rooftop.h"

namespace star::rooftop {

namespace {
using kit::Bitmap;

const kit::PaletteLut& lut() {
  static const kit::PaletteLut l = kit::make_lut(kShadeRgb, kShades, kPixelScale).value();
  return l;
}

int runner_frame(const Runner& r) {
  const double t = std::max(0.0, r.anim_t);
  const double vx = std::abs(r.vx);
  switch (r.anim) {
    case RunnerAnim::Run: {
      // Frame rate grows with speed (fact sheet section 5); all 16 frames at 60 fps from 600 px/s.
      double fps = vx < 150 ? 15 : vx < 300 ? 28 : vx < 600 ? 40 : 60;
      return kRunFirst + static_cast<int>(t * fps) % kRunFrames;
    }
    case RunnerAnim::Jump: return kJumpFirst + std::min(kJumpFrames - 1, static_cast<int>(t * 12));
    case RunnerAnim::Stumble: {
      double fps = vx < 150 ? 14 : vx < 300 ? 21 : vx < 550 ? 28 : 35;
      return kStumbleFirst + std::min(kStumbleFrames - 1, static_cast<int>(t * fps));
    }
    case RunnerAnim::Fall:
    case RunnerAnim::Dead: break;
  }
  return kFallFirst + static_cast<int>(t * 14) % kFallFrames;
}

void draw_runner(Bitmap& c, const View& v, const World& w) {
  if (w.over && w.cause == Cause::Bomb) return;  // blown up: nothing left to draw
  const Runner& r = w.runner;
  kit::blit(c, art().runner[runner_frame(r)], v.sx(r.x) - kRunnerOffX, v.sy(r.y) - kRunnerOffY);
}

void draw_bomb(Bitmap& c, const View& v, const World& w) {
  const Bomb& b = w.bomb;
  if (!b.active) return;
  const Bitmap& s = art().bomb;
  if (b.tilt == 0) {
    kit::blit(c, s, v.sx(b.x), v.sy(b.y));
  } else {
    kit::blit_rotated(c, s, static_cast<float>(v.sx(b.x) + kBombW / 2.0), static_cast<float>(v.sy(b.y) + kBombH / 2.0),
                      static_cast<float>(b.tilt * 3.14159265358979 / 180.0));
  }
}

void draw_doves(Bitmap& c, const View& v, const World& w) {
  const Art& a = art();
  for (int i = 0; i < std::min(w.n_doves, kMaxDoves); ++i) {
    const Dove& d = w.doves[i];
    int x = v.sx(d.x), y = v.sy(d.y);
    if (x < -kDoveArt || x >= c.w || y < -kDoveArt || y >= c.h) continue;
    if (!d.flying) {
      kit::blit(c, a.dove_perched, x, y, ((i + d.phase) & 3) == 0);  // a few face the other way
    } else {
      int f = static_cast<int>((d.phase + w.tick / 3) % kDoveFlapFrames);
      kit::blit(c, a.dove_flap[f], x, y, d.vx > 0);
    }
  }
}

void draw_particles(Bitmap& c, const View& v, const World& w) {
  const Art& a = art();
  constexpr float kDeg = 3.14159265f / 180.f;
  for (int i = 0; i < std::min(w.n_particles, kMaxParticles); ++i) {
    const Particle& p = w.particles[i];
    if (p.life <= 0) continue;
    const float cx = static_cast<float>(v.sx(p.x)) + p.w * 0.5f, cy = static_cast<float>(v.sy(p.y)) + p.h * 0.5f;
    if (cx < -24 || cx > c.w + 24 || cy < -24 || cy > c.h + 24) continue;
    const uint8_t shade = p.shade < kShades ? p.shade : static_cast<uint8_t>(kWhite);
    switch (p.kind) {
      case ParticleKind::Shard:
        kit::fill_rect(c, v.sx(p.x), v.sy(p.y), std::max(1, static_cast<int>(p.w)), std::max(1, static_cast<int>(p.h)), shade);
        break;
      case ParticleKind::Gib:
        kit::blit_rotated(c, a.gibs[p.variant % kGibFrames], cx, cy, p.angle * kDeg);
        break;
      case ParticleKind::Crate:
        if ((w.tick / 3 + i) % 2 == 0)  // knocked crates flicker
          kit::blit_rotated(c, a.crates[p.variant % kCrateKinds], cx, cy, p.angle * kDeg);
        break;
      case ParticleKind::Smoke:
        kit::fill_circle(c, static_cast<int>(cx), static_cast<int>(cy), std::max(1, static_cast<int>(p.w * 0.5f)), shade);
        break;
    }
  }
}

void draw_flash(Bitmap& c, double flash) {
  if (flash <= 0) return;
  // Full white for the first half of a 4 s flash, then an ordered-dither fade.
  constexpr double kSolid = 2.0;
  if (flash >= kSolid) { kit::clear(c, kWhite); return; }
  static constexpr uint8_t kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  const int level = static_cast<int>(flash / kSolid * 16.0 + 0.5);
  for (int y = 0; y < c.h; ++y) {
    uint8_t* r = c.row(y);
    for (int x = 0; x < c.w; ++x) if (kBayer[y & 3][x & 3] < level) r[x] = kWhite;
  }
}

void draw_hud(Bitmap& c, const World& w) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%dm", static_cast<int>(std::max(0.0, w.distance_m)));
  kit::draw_text_outlined(c, buf, c.w - 5 - kit::text_width(buf), 4, kWhite, kDark);
}

const char* epitaph(const World& w) {
  switch (w.cause) {
    case Cause::Fall: return "BEFORE FALLING TO YOUR DEATH.";
    case Cause::Wall: return "BEFORE SLAMMING INTO A WALL.";
    case Cause::Ceiling: return "BEFORE HITTING A CEILING.";
    case Cause::Bomb: return "BEFORE THE BOMB GOT YOU.";
    case Cause::None: break;
  }
  return "AND THEN STOPPED.";
}

// The fact sheet's HF layout for a 160-high view (section 6): banner at y 42,
// a 32 px dark band at y 77 with a 2 px white line under it, an 18 px bottom bar.
void draw_game_over(Bitmap& c, const World& w) {
  const char* title = "GAME OVER";
  kit::fill_rect(c, 0, 42, c.w, 27, kDark);
  kit::hline(c, 0, c.w - 1, 42, kWhite);
  kit::draw_text(c, title, (c.w - kit::text_width(title, 3)) / 2, 45, kWhite, 3);
  kit::fill_rect(c, 0, 77, c.w, 32, kDark);
  kit::fill_rect(c, 0, 109, c.w, 2, kWhite);
  char line1[48];
  std::snprintf(line1, sizeof line1, "YOU RAN %dm", static_cast<int>(std::max(0.0, w.distance_m)));
  kit::draw_text(c, line1, (c.w - kit::text_width(line1)) / 2, 81, kWhite);
  const char* line2 = epitaph(w);
  kit::draw_text(c, line2, (c.w - kit::text_width(line2)) / 2, 95, kSky);
  kit::fill_rect(c, 0, c.h - 18, c.w, 18, kDark);
  const char* retry = "PRESS X TO RETRY";
  if (w.over_t >= 0.35 || (w.tick / 20) % 2 == 0)  // steady once retry is accepted
    kit::draw_text(c, retry, (c.w - kit::text_width(retry)) / 2, c.h - 13, kWhite);
}
}  // namespace

void draw_scene(Bitmap& c, const World& w) {
  View v;
  v.cam_x = std::floor(w.cam_x);
  v.cam_y = std::floor(w.cam_y);
  v.oy = static_cast<int>(std::lround(w.shake_y));
  v.t = static_cast<double>(w.tick) * kTick;
  v.seed = w.seed;
  draw_backdrop(c, v, w.jet);
  for (const Building& b : w.buildings)
    if (b.exists) draw_building(c, v, b);
  draw_bomb(c, v, w);
  draw_doves(c, v, w);
  draw_runner(c, v, w);
  draw_particles(c, v, w);
  draw_foreground(c, v);
  draw_flash(c, w.flash);
  draw_hud(c, w);
  if (w.over) draw_game_over(c, w);
}

void render_world(const World& w, ImageView out) {
  thread_local Bitmap canvas(kViewW, kViewH, kSky);
  draw_scene(canvas, w);
  (void)kit::expand(canvas, lut(), out);  // a too-small view is left untouched
}

}  // namespace star::rooftop
