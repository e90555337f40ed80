// The far world: walking war machines, the fly-by jet, a mothership and a
// dark tower, two skyline strips and the foreground girder.
#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "games/rooftop/art.h"

namespace star::rooftop {

namespace {
using kit::Bitmap;
using kit::fill_rect;
using kit::hline;
using kit::line;
using kit::Point;
using kit::vline;
constexpr float kPi = 3.14159265f;

// A two-legged walker seen from the side: a hull on long bird legs with a
// cannon in front. walk_phase in [0,1); fire_frame -1 while walking.
Bitmap robot(float walk_phase, int fire_frame) {
  Bitmap b(kRobotW, kRobotH);
  const float w = 2 * kPi * walk_phase;
  float bob = fire_frame >= 0 ? 0 : 1.5f * std::abs(std::sin(w));
  float recoil = fire_frame == 1 ? 3 : fire_frame == 2 ? 2 : fire_frame == 3 ? 1 : 0;
  int hx = 60 + static_cast<int>(recoil), hy = 12 + static_cast<int>(bob);
  // Legs: hip, backward knee, foot.
  for (int i = 0; i < 2; ++i) {
    float a = fire_frame >= 0 ? (i ? -0.25f : 0.25f) : 0.45f * std::sin(w + i * kPi);
    int hipx = hx - 6 + i * 12, hipy = hy + 22;
    int kx = hipx + static_cast<int>(std::lround(22 * std::sin(a) + 10)), ky = hipy + 20;
    int fx = kx + static_cast<int>(std::lround(22 * std::sin(a - 0.9f))) , fy = 78;
    float lift = fire_frame < 0 ? std::max(0.f, std::cos(w + i * kPi)) * 6 : 0;
    fy -= static_cast<int>(lift);
    line(b, hipx, hipy, kx, ky, kFar, 5);
    line(b, kx, ky, fx, fy, kFar, 4);
    fill_rect(b, fx - 7, fy - 2, 14, 3, kFar);  // foot pad
  }
  // Hull: a wedge with a sensor slit.
  Point hull[] = {{float(hx - 30), float(hy + 6)}, {float(hx - 14), float(hy - 6)}, {float(hx + 22), float(hy - 6)},
                  {float(hx + 32), float(hy + 8)}, {float(hx + 22), float(hy + 26)}, {float(hx - 22), float(hy + 26)}};
  kit::fill_polygon(b, hull, 6, kFar);
  fill_rect(b, hx + 12, hy + 2, 12, 2, kSky);
  // Cannon, slightly raised when firing.
  int cy = hy + 14 - (fire_frame >= 0 ? 3 : 0);
  line(b, hx + 26, cy, hx + 56 - static_cast<int>(recoil) * 2, cy - (fire_frame >= 0 ? 6 : 2), kFar, 4);
  // Antenna and exhaust.
  line(b, hx - 12, hy - 6, hx - 18, hy - 12, kFar, 1);
  if (fire_frame == 1 || fire_frame == 2) {  // muzzle flash
    int mx = hx + 58 - static_cast<int>(recoil) * 2, my = cy - 7;
    kit::fill_circle(b, mx, my, fire_frame == 1 ? 5 : 3, kWhite);
    line(b, mx, my, mx + 12, my - 4, kWhite, 1);
  }
  return b;
}

Bitmap jet() {  // 256x128 heavy bomber, nose left, moving left
  Bitmap b(kJetW, kJetH);
  // Fuselage.
  Point body[] = {{6, 70}, {30, 60}, {200, 56}, {236, 40}, {250, 40}, {244, 72}, {210, 80}, {30, 80}};
  kit::fill_polygon(b, body, 8, kMid);
  // Swept wing (far side, a shade darker) and near wing.
  Point wing_far[] = {{110, 60}, {150, 60}, {196, 30}, {184, 30}};
  kit::fill_polygon(b, wing_far, 4, kProp);
  Point wing[] = {{96, 74}, {140, 74}, {200, 118}, {180, 118}};
  kit::fill_polygon(b, wing, 4, kMid);
  // Tail fin and stabiliser.
  Point fin[] = {{204, 56}, {226, 8}, {242, 8}, {240, 44}};
  kit::fill_polygon(b, fin, 4, kMid);
  Point stab[] = {{214, 70}, {246, 70}, {254, 84}, {236, 84}};
  kit::fill_polygon(b, stab, 4, kProp);
  // Engines under the wing, cockpit glass and a row of windows.
  fill_rect(b, 124, 88, 28, 8, kProp); fill_rect(b, 150, 102, 26, 7, kProp);
  Point glass[] = {{18, 66}, {34, 60}, {46, 60}, {46, 66}};
  kit::fill_polygon(b, glass, 4, kDark);
  hline(b, 20, 230, 76, kProp);
  for (int x = 60; x < 200; x += 10) fill_rect(b, x, 64, 4, 3, kProp);
  fill_rect(b, 250, 52, 6, 10, kWhite);  // afterburner
  return b;
}

Bitmap mothership() {  // 240x40
  Bitmap b(240, 40);
  Point hull[] = {{0, 22}, {30, 10}, {90, 4}, {150, 4}, {210, 10}, {240, 22}, {200, 32}, {40, 32}};
  kit::fill_polygon(b, hull, 8, kFar);
  fill_rect(b, 100, 0, 40, 5, kFar);
  for (int x = 30; x < 220; x += 14) b.set(x, 22, kSky);
  for (int x = 60; x < 190; x += 26) fill_rect(b, x, 32, 6, 6, kFar);  // hanging pods
  return b;
}

Bitmap tower() {  // 128x128: a dark spire with buttresses
  Bitmap b(128, 128);
  Point spire[] = {{52, 128}, {58, 20}, {64, 0}, {70, 20}, {76, 128}};
  kit::fill_polygon(b, spire, 5, kFar);
  Point butt_l[] = {{20, 128}, {54, 60}, {56, 128}};
  Point butt_r[] = {{108, 128}, {74, 60}, {72, 128}};
  kit::fill_polygon(b, butt_l, 3, kFar);
  kit::fill_polygon(b, butt_r, 3, kFar);
  for (int y = 30; y < 120; y += 12) hline(b, 61, 67, y, kSky);
  line(b, 64, 0, 40, 30, kFar); line(b, 64, 0, 88, 30, kFar);
  return b;
}

// A skyline strip: blocks of random width and height, flat or stepped tops,
// antennas; `window` dots in rows. Transparent above the skyline; the strip's
// last row continues down the screen as solid `body`.
Bitmap skyline(int w, int h, uint64_t seed, uint8_t body, uint8_t window, int min_h, int max_h, int win_step) {
  Bitmap b(w, h);
  Rng r(seed);
  int x = 0;
  while (x < w) {
    int bw = r.range(14, 46), bh = r.range(min_h, max_h);
    bw = std::min(bw, w - x);
    int top = h - bh;
    fill_rect(b, x, top, bw, bh, body);
    int style = r.range(0, 4);
    if (style == 1 && bw > 16) fill_rect(b, x + 3, top - 6, bw - 6, 6, body);              // setback
    if (style == 2) { Point p[] = {{float(x), float(top)}, {x + bw / 2.f, float(top - 10)}, {float(x + bw), float(top)}};
                      kit::fill_polygon(b, p, 3, body); }                                   // gable
    if (style == 3) vline(b, x + bw / 2, top - r.range(8, 22), top, body);                 // mast
    if (style == 4 && bw > 20) { fill_rect(b, x + 4, top - 8, 8, 8, body); }               // tank
    if (win_step > 0)
      for (int yy = top + 4; yy < h - 2; yy += win_step)
        for (int xx = x + 3; xx < x + bw - 3; xx += 4)
          if (r.chance(0.35)) b.set(xx, yy, window);
    x += bw + (r.chance(0.3) ? r.range(1, 6) : 0);
  }
  return b;
}

Bitmap girder() {  // a foreground steel lattice column, full view height
  Bitmap b(kGirderW, kViewH);
  fill_rect(b, 0, 0, 5, kViewH, kDark);
  fill_rect(b, kGirderW - 5, 0, 5, kViewH, kDark);
  for (int y = 0; y < kViewH; y += 24) {
    line(b, 4, y, kGirderW - 5, y + 24, kDark, 2);
    line(b, kGirderW - 5, y, 4, y + 24, kDark, 2);
    fill_rect(b, 0, y, kGirderW, 3, kDark);
  }
  for (int y = 6; y < kViewH; y += 12) { b.set(2, y, kProp); b.set(kGirderW - 3, y, kProp); }  // rivets
  return b;
}

Bitmap smoke(int r) {  // a dithered puff: half its pixels, so the sky shows through
  Bitmap full(2 * r + 2, 2 * r + 2);
  kit::fill_circle(full, r, r, r, kFar);
  kit::fill_circle(full, r + r / 2, r - r / 3, r / 2, kFar);
  Bitmap b(full.w, full.h);
  for (int y = 0; y < b.h; ++y)
    for (int x = 0; x < b.w; ++x)
      if (full.at(x, y) != kit::kClear && ((x + y) & 1) == 0) b.set(x, y, kFar);
  return b;
}
}  // namespace

void build_backdrop_art(Art& a) {
  for (int i = 0; i < kRobotWalkFrames; ++i) a.robot_walk[i] = robot(i / float(kRobotWalkFrames), -1);
  for (int i = 0; i < kRobotFireFrames; ++i) a.robot_fire[i] = robot(0, i);
  a.jet = jet();
  a.mothership = mothership();
  a.tower = tower();
  a.far_city = skyline(960, 64, 0xfa5c17, kFar, kSky, 12, 56, 6);
  a.mid_city = skyline(1200, 90, 0x3dc17e, kMid, kFar, 20, 84, 5);
  a.girder = girder();
  a.smoke[0] = smoke(3); a.smoke[1] = smoke(5); a.smoke[2] = smoke(8);
}

const Art& art() {
  static const Art a = [] {
    Art x;
    build_runner_frames(x);
    build_object_art(x);
    build_backdrop_art(x);
    return x;
  }();
  return a;
}

}  // namespace star::rooftop
