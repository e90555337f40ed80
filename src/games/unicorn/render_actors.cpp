// The unicorn (chrome body, rainbow mane and tail, gold horn, a run cycle),
// its rainbow trail, crystal stars, fairies, explosions, sparkles and dolphins.
// All drawn procedurally from polygons and ellipses, scaled by the camera.
#include <algorithm>
#include <cmath>

#include "games/unicorn/art.h"
#include "games/unicorn/render_parts.h"
#include "games/unicorn/sim_internal.h"

namespace star::unicorn::draw {

using kit::Bitmap;
using kit::Point;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Local (unicorn) coordinates, origin at the hooves' middle, x forward, y down,
// world px; rotated by `angle` and scaled to the frame.
struct Pose {
  double ox, oy, s, ca, sa;
  Point at(double lx, double ly) const {
    return Point{static_cast<float>(ox + (lx * ca - ly * sa) * s), static_cast<float>(oy + (lx * sa + ly * ca) * s)};
  }
};

void poly(Bitmap& c, const Pose& p, const double (*pts)[2], int n, uint8_t col, double grow = 0) {
  Point q[24];
  n = std::min(n, 24);
  // Grow outward from the centroid (for outlines).
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i) { mx += pts[i][0]; my += pts[i][1]; }
  mx /= n;
  my /= n;
  for (int i = 0; i < n; ++i) {
    double dx = pts[i][0] - mx, dy = pts[i][1] - my, len = std::sqrt(dx * dx + dy * dy) + 1e-9;
    q[i] = p.at(pts[i][0] + dx / len * grow, pts[i][1] + dy / len * grow);
  }
  kit::fill_polygon(c, q, n, col);
}

void limb(Bitmap& c, const Pose& p, double x, double y, double a1, double a2, double l1, double l2, uint8_t col) {
  const double kx = x + std::sin(a1) * l1, ky = y + std::cos(a1) * l1;
  const double fx = kx + std::sin(a2) * l2, fy = ky + std::cos(a2) * l2;
  const int th = std::max(2, static_cast<int>(5 * p.s + 0.5));
  Point a = p.at(x, y), k = p.at(kx, ky), f = p.at(fx, fy);
  kit::line(c, static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(k.x), static_cast<int>(k.y), kChromeOutline, th + 2);
  kit::line(c, static_cast<int>(k.x), static_cast<int>(k.y), static_cast<int>(f.x), static_cast<int>(f.y), kChromeOutline, th + 1);
  kit::line(c, static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(k.x), static_cast<int>(k.y), col, th);
  kit::line(c, static_cast<int>(k.x), static_cast<int>(k.y), static_cast<int>(f.x), static_cast<int>(f.y), col, std::max(2, th - 1));
  kit::fill_rect(c, static_cast<int>(f.x) - th / 2 - 1, static_cast<int>(f.y) - 1, th + 2, std::max(2, th / 2 + 1), kHoof);
}

// A strand of the mane or tail: six rainbow lines fanning from a root.
void strand(Bitmap& c, const Pose& p, double x0, double y0, double x1, double y1, double wave, double spread) {
  const int th = std::max(2, static_cast<int>(3 * p.s + 0.5));
  for (int k = 0; k < 6; ++k) {
    const double o = (k - 2.5) * spread;
    Point a = p.at(x0, y0 + o * 0.4), m = p.at((x0 + x1) / 2, (y0 + y1) / 2 + o + wave), b = p.at(x1, y1 + o * 1.2 - wave);
    const uint8_t col = static_cast<uint8_t>(kRainbowFirst + k);
    kit::line(c, static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(m.x), static_cast<int>(m.y), col, th);
    kit::line(c, static_cast<int>(m.x), static_cast<int>(m.y), static_cast<int>(b.x), static_cast<int>(b.y), col, th);
  }
}

}  // namespace

void unicorn(Bitmap& c, const View& v, const World& w) {
  if (w.dead) return;  // it exploded
  const physics::Body& b = w.body;
  const double angle = detail::body_angle(b);
  Pose p{v.fx(b.x), v.fy(b.y), v.s, std::cos(angle), std::sin(angle)};
  const double run = w.time * (8 + b.speed / 60.0);  // run-cycle phase, rad
  const bool ground = b.on_ground && !b.dashing();
  // Glow in front during a dash.
  if (b.dashing()) {
    Point g = p.at(30, -24);
    fill_ellipse(c, g.x, g.y, 30 * v.s, 22 * v.s, kFairyHalo);
  }
  // Tail.
  strand(c, p, -26, -34, -52, -26 + 4 * std::sin(run * 0.5), 3 * std::sin(run * 0.7), 1.6);
  // Far legs (darker), then body, then near legs.
  const double swing = ground ? 0.7 : 0.0;
  auto leg_angles = [&](double phase, double base, double* a1, double* a2) {
    const double s = std::sin(run + phase);
    *a1 = base + swing * s;
    *a2 = *a1 + (ground ? 0.5 * std::max(0.0, -std::cos(run + phase)) : 0.9);
  };
  double a1, a2;
  leg_angles(kPi, ground ? 0 : -0.9, &a1, &a2);
  limb(c, p, 14, -22, -a1, -a2 * 0.2, 11, 11, kChromeDark);
  leg_angles(0.5 * kPi + kPi, ground ? 0 : 0.9, &a1, &a2);
  limb(c, p, -18, -22, a1, a2 * 0.3, 11, 11, kChromeDark);
  static const double body[][2] = {{-28, -30}, {-20, -37}, {0, -38}, {18, -37}, {26, -30}, {24, -20},
                                    {12, -16}, {-8, -16}, {-24, -19}, {-30, -24}};
  static const double neck[][2] = {{12, -34}, {22, -46}, {28, -54}, {34, -52}, {30, -40}, {26, -26}};
  static const double head[][2] = {{24, -56}, {32, -60}, {40, -56}, {50, -48}, {50, -44}, {44, -42}, {32, -44}, {26, -48}};
  static const double horn[][2] = {{33, -59}, {50, -76}, {38, -57}};
  static const double ear[][2] = {{27, -56}, {26, -64}, {31, -58}};
  static const double shine[][2] = {{-20, -34}, {0, -36}, {16, -35}, {4, -32}, {-14, -31}};
  poly(c, p, body, 10, kChromeOutline, 1.8);
  poly(c, p, neck, 6, kChromeOutline, 1.8);
  poly(c, p, head, 8, kChromeOutline, 1.8);
  poly(c, p, body, 10, kChromeLight);
  poly(c, p, neck, 6, kChromeLight);
  poly(c, p, head, 8, kChromeLight);
  poly(c, p, shine, 5, kChromeWhite);
  {
    Point belly = p.at(-2, -19);
    fill_ellipse(c, belly.x, belly.y, 20 * v.s, 3 * v.s, kChromeMid);
  }
  poly(c, p, ear, 3, kChromeMid);
  poly(c, p, horn, 3, kHorn);
  {
    Point h0 = p.at(36, -60), h1 = p.at(44, -68);
    kit::line(c, static_cast<int>(h0.x), static_cast<int>(h0.y), static_cast<int>(h1.x), static_cast<int>(h1.y), kHornDark, 1);
    Point e = p.at(36, -52);
    kit::fill_rect(c, static_cast<int>(e.x) - 1, static_cast<int>(e.y) - 1, std::max(2, static_cast<int>(3 * v.s)),
                   std::max(2, static_cast<int>(3 * v.s)), kEye);
    Point n = p.at(48, -46);
    c.set(static_cast<int>(n.x), static_cast<int>(n.y), kChromeDark);
  }
  // Mane: rainbow strands down the neck.
  strand(c, p, 28, -56, 8, -40 + 2 * std::sin(run * 0.6), 2 * std::sin(run * 0.9), 1.4);
  leg_angles(0, ground ? 0 : -0.9, &a1, &a2);
  limb(c, p, 16, -20, -a1, -a2 * 0.2, 11, 11, kChromeMid);
  leg_angles(0.5 * kPi, ground ? 0 : 0.9, &a1, &a2);
  limb(c, p, -20, -20, a1, a2 * 0.3, 11, 11, kChromeMid);
}

void trail(Bitmap& c, const View& v, const World& w) {
  if (w.dead || w.trail_n < 2) return;
  const physics::Body& b = w.body;
  const int len = std::min(w.trail_n, b.dashing() ? kTrail : (!b.on_ground ? 26 : 8));
  const double band = (b.dashing() ? 4.5 : 2.5) * v.s;
  const int th = std::max(1, static_cast<int>(band + 0.5));
  for (int k = 0; k < 6; ++k) {
    const uint8_t col = static_cast<uint8_t>(kRainbowFirst + k);
    const double off = (k - 2.5) * band;
    for (int i = 1; i < len; ++i) {
      const int a = (w.trail_head - i + kTrail) % kTrail, bi = (w.trail_head - i - 1 + kTrail) % kTrail;
      if (i + 1 > w.trail_n) break;
      kit::line(c, v.sx(w.trail_x[a]), static_cast<int>(v.fy(w.trail_y[a]) + off), v.sx(w.trail_x[bi]),
                static_cast<int>(v.fy(w.trail_y[bi]) + off), col, th);
    }
  }
}

void stars(Bitmap& c, const View& v, const World& w) {
  for (const Star& s : w.stars) {
    if (!s.exists || s.broken) continue;
    const double cx = v.fx(s.x), cy = v.fy(s.y);
    const double R = detail::kStarR * 1.45 * v.s * (1 + 0.04 * std::sin(v.t * 5 + s.phase)), r = R * 0.48;
    if (cx < -R || cx > c.w + R || cy < -R || cy > c.h + R) continue;
    Point outer[10], grown[10];
    for (int i = 0; i < 10; ++i) {
      const double a = -kPi / 2 + i * kPi / 5, rr = i % 2 ? r : R;
      outer[i] = Point{static_cast<float>(cx + std::cos(a) * rr), static_cast<float>(cy + std::sin(a) * rr)};
      grown[i] = Point{static_cast<float>(cx + std::cos(a) * (rr + 2.5)), static_cast<float>(cy + std::sin(a) * (rr + 2.5))};
    }
    kit::fill_polygon(c, grown, 10, kStarOutline);
    // Facets: each point split into a light and a dark half.
    const Point ctr{static_cast<float>(cx), static_cast<float>(cy)};
    for (int i = 0; i < 10; ++i) {
      Point tri[3] = {ctr, outer[i], outer[(i + 1) % 10]};
      kit::fill_polygon(c, tri, 3, i % 2 ? kStarMid : (i % 4 == 0 ? kStarLight : kStarDeep));
    }
    Point hi[3] = {ctr, outer[9], Point{static_cast<float>(cx - R * 0.2), static_cast<float>(cy - R * 0.55)}};
    kit::fill_polygon(c, hi, 3, kStarWhite);
    if (static_cast<int>(v.t * 3 + s.phase) % 3 == 0) sparkle(c, static_cast<int>(cx + R * 0.3), static_cast<int>(cy - R * 0.5), 4, kStarWhite);
  }
}

void fairies(Bitmap& c, const View& v, const World& w) {
  for (const Fairy& f : w.fairies) {
    if (!f.exists || f.taken) continue;
    const double cx = v.fx(f.x), cy = v.fy(f.y + 4 * std::sin(v.t * 3 + f.phase));
    if (cx < -30 || cx > c.w + 30 || cy < -30 || cy > c.h + 30) continue;
    const double s = v.s, flap = std::abs(std::sin(v.t * 14 + f.phase));
    fill_ellipse(c, cx, cy, 15 * s, 15 * s, kFairyHalo);
    fill_ellipse(c, cx - 7 * s, cy - 4 * s, 8 * s, (3 + 5 * flap) * s, kFairyWing);
    fill_ellipse(c, cx + 7 * s, cy - 4 * s, 8 * s, (3 + 5 * flap) * s, kFairyWing);
    fill_ellipse(c, cx, cy, 5 * s, 6 * s, kFairyGlow);
    fill_ellipse(c, cx, cy - 1, 2.5 * s, 3 * s, kFairyCore);
    if (static_cast<int>(v.t * 6 + f.phase) % 4 == 0) sparkle(c, static_cast<int>(cx + 10 * s), static_cast<int>(cy + 9 * s), 3, kWhite);
  }
}

void explosions(Bitmap& c, const View& v, const World& w) {
  for (const Explosion& e : w.explosions) {
    if (!e.active) continue;
    const double r = detail::explosion_radius(e) * v.s, cx = v.fx(e.x), cy = v.fy(e.y);
    const double u = e.age / detail::explosion_life(e);
    // Rays first, then the fireball from the red rim to the white-hot core.
    const int rays = e.big ? 12 : 8;
    for (int i = 0; i < rays; ++i) {
      const double a = i * 2 * kPi / rays + e.age * 1.5, a2 = a + 0.18;
      const double rr = r * (1.35 + 0.25 * std::sin(i * 2.3 + e.age * 9));
      Point tri[3] = {{static_cast<float>(cx), static_cast<float>(cy)},
                      {static_cast<float>(cx + std::cos(a) * rr), static_cast<float>(cy + std::sin(a) * rr)},
                      {static_cast<float>(cx + std::cos(a2) * rr), static_cast<float>(cy + std::sin(a2) * rr)}};
      kit::fill_polygon(c, tri, 3, u < 0.5 ? kBlastOrange : kBlastRed);
    }
    if (u > 0.65) {
      fill_ellipse(c, cx, cy - r * 0.2, r, r * 0.9, kSmoke);
      fill_ellipse(c, cx, cy, r * 0.7, r * 0.6, kBlastDeep);
      fill_ellipse(c, cx, cy, r * 0.45, r * 0.4, kBlastRed);
      continue;
    }
    fill_ellipse(c, cx, cy, r, r, kBlastDeep);
    fill_ellipse(c, cx, cy, r * 0.86, r * 0.84, kBlastRed);
    fill_ellipse(c, cx, cy, r * 0.7, r * 0.66, kBlastOrange);
    fill_ellipse(c, cx, cy, r * 0.52, r * 0.5, kBlastYellow);
    fill_ellipse(c, cx, cy, r * 0.34, r * 0.32, kBlastWhite);
  }
}

void particles(Bitmap& c, const View& v, const World& w) {
  for (int i = 0; i < w.n_particles; ++i) {
    const Particle& p = w.particles[i];
    const int x = v.sx(p.x), y = v.sy(p.y);
    if (x < -10 || y < -10 || x >= c.w + 10 || y >= c.h + 10) continue;
    const int sz = std::max(1, static_cast<int>(p.size * v.s * std::min(1.0f, p.life / p.max_life + 0.3f)));
    if (p.kind == ParticleKind::Sparkle) sparkle(c, x, y, sz, p.colour);
    else kit::fill_rect(c, x - sz / 2, y - sz / 2, sz, sz, p.colour);
  }
}

void dolphins(Bitmap& c, const World& w) {
  for (const Dolphin& d : w.dolphins) {
    if (!d.active) continue;
    const double u = d.t / d.dur;
    const double x = d.x + d.dx * u, y = c.h + 40 - d.height * 4 * u * (1 - u);
    const double dy = -d.height * 4 * (1 - 2 * u) / d.dx;  // slope of the leap
    const double a = std::atan(dy);
    Pose p{x, y, 1.0, std::cos(a), std::sin(a)};
    static const double body[][2] = {{-34, 0}, {-20, -8}, {0, -11}, {20, -8}, {34, -2}, {42, 0}, {34, 3}, {14, 8}, {-10, 7}, {-30, 3}};
    static const double fin[][2] = {{-2, -10}, {-10, -20}, {8, -10}};
    static const double fluke[][2] = {{-32, 0}, {-46, -10}, {-40, 0}, {-46, 10}};
    static const double belly[][2] = {{-20, 3}, {0, 7}, {20, 4}, {30, 2}, {10, 2}};
    poly(c, p, fin, 3, kDolphinDark);
    poly(c, p, fluke, 4, kDolphinDark);
    poly(c, p, body, 10, kDolphinDark, 1.5);
    poly(c, p, body, 10, kDolphin);
    poly(c, p, belly, 5, kDolphinBelly);
    Point e = p.at(28, -3);
    kit::fill_rect(c, static_cast<int>(e.x), static_cast<int>(e.y), 2, 2, kEye);
    for (int i = 0; i < 3; ++i) {
      Point g = p.at(-40 - i * 12, 4 * std::sin(d.t * 10 + i));
      sparkle(c, static_cast<int>(g.x), static_cast<int>(g.y), 3, kDolphinGlow);
    }
  }
}

}  // namespace star::unicorn::draw
