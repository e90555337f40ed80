// Level generation: random pieces joined together (fact sheet, "Speed and
// difficulty"), each a platform whose top and underside are smooth curves
// sampled every kSampleDx px: slabs with uneven tops, arched bridges, ramps
// down into a lower run, step-ups, thin ledges above slabs, pointed pillars.
// Gaps and rises are sized so that one held jump (rise and float) crosses
// them at the current speed; later pieces need more (air jumps, dashes).
#include <algorithm>
#include <cmath>

#include "games/unicorn/sim_internal.h"
#include "games/unicorn/unicorn.h"

namespace star::unicorn {

using namespace physics;
using detail::zero;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSampleDx = 16;
constexpr double kTopMin = 170, kTopMax = 470;  // world y range of walkable tops

double smoothstep(double a, double b, double u) {
  double t = std::clamp((u - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Platform* free_platform(World& w) {
  for (Platform& p : w.platforms)
    if (!p.exists) return &p;
  return nullptr;
}

// Fills the surface from top(u) and depth(u) (rock thickness below the top), u in [0, 1].
template <typename Top, typename Depth>
void sample(Surface& s, double x0, double width, Top top, Depth depth) {
  int n = std::clamp(static_cast<int>(std::ceil(width / kSampleDx)) + 1, 2, kMaxSamples);
  s.n = n;
  for (int i = 0; i < n; ++i) {
    double u = static_cast<double>(i) / (n - 1);
    s.x[i] = static_cast<float>(x0 + u * width);
    s.top[i] = static_cast<float>(top(u));
    s.bottom[i] = static_cast<float>(s.top[i] + std::max(6.0, depth(u)));
  }
}

// The underside of a floating island: thin at the ends, deepest in the middle, lumpy.
auto island_depth(Rng& r, double width) {
  const double edge = r.uniform(26, 44), mid = std::min(width * 0.35, r.uniform(110, 240));
  const double f1 = r.uniform(2, 5), f2 = r.uniform(6, 11), p1 = r.uniform(0, 6.28), p2 = r.uniform(0, 6.28);
  return [=](double u) {
    double bulge = std::pow(std::sin(kPi * u), 0.8);
    return edge + (mid - edge) * bulge + bulge * (14 * std::sin(f1 * kPi * u + p1) + 7 * std::sin(f2 * kPi * u + p2));
  };
}

auto uneven_top(Rng& r, double y0, double amp) {
  const double f1 = r.uniform(1.5, 4), f2 = r.uniform(5, 9), p1 = r.uniform(0, 6.28), p2 = r.uniform(0, 6.28);
  return [=](double u) { return y0 + amp * std::sin(f1 * kPi * u + p1) + amp * 0.4 * std::sin(f2 * kPi * u + p2); };
}

void add_star(World& w, double x, double top) {
  for (Star& s : w.stars) {
    if (s.exists) continue;
    zero(s);
    s.exists = true;
    s.x = x;
    s.y = top - detail::kStarR - 4;  // standing on the surface
    s.phase = w.fx_rng.uniform(0, 6.28);
    return;
  }
}

void add_fairy(World& w, double x, double y) {
  for (Fairy& f : w.fairies) {
    if (f.exists) continue;
    zero(f);
    f.exists = true;
    f.x = x;
    f.y = y;
    f.phase = w.fx_rng.uniform(0, 6.28);
    return;
  }
}

double top_at(const Surface& s, double x) {
  double t = 0;
  edges_at(s, x, &t, nullptr);
  return t;
}

// Stars along a piece, on its top, away from its ends (room to land and dash).
void place_stars(World& w, const Surface& s, double difficulty) {
  const double speed = w.body.speed;
  double x = s.x0() + 260 + w.rng.uniform(0, 120);
  while (x < s.x1() - 160) {
    if (w.rng.chance(0.12 + 0.38 * difficulty)) {
      add_star(w, x, top_at(s, x));
      x += speed * 1.3 + w.rng.uniform(0, 200);  // a dash recharges in between
    } else {
      x += w.rng.uniform(200, 420);
    }
  }
}

// A row of fairies running along a piece, a little above its top.
void place_fairy_row(World& w, const Surface& s) {
  if (s.x1() - s.x0() < 420 || !w.rng.chance(0.35)) return;
  const int k = w.rng.range(3, 5);
  const double x0 = s.x0() + w.rng.uniform(120, std::max(130.0, s.x1() - s.x0() - 120 - 60.0 * k));
  const double lift = w.rng.chance(0.5) ? 24 : 90;  // run through, or hop for them
  for (int i = 0; i < k; ++i) {
    double x = x0 + 60 * i;
    if (x > s.x1() - 40) break;
    add_fairy(w, x, top_at(s, x) - lift);
  }
}

// An arc of fairies over a gap, along the path of a held jump from the edge.
void place_gap_fairies(World& w, double x_from, double y_from, double x_to, double y_to) {
  if (!w.rng.chance(0.7)) return;
  const int k = w.rng.range(3, 6);
  const double peak = std::min(y_from, y_to) - w.rng.uniform(70, 140);
  for (int i = 0; i < k; ++i) {
    double u = (i + 1.0) / (k + 1.0);
    double x = x_from + u * (x_to - x_from);
    // Quadratic through (0, y_from - 20), (0.5, peak), (1, y_to - 20).
    double a = y_from - 20, c = y_to - 20;
    double y = a * (1 - u) * (1 - 2 * u) + 4 * peak * u * (1 - u) + c * u * (2 * u - 1);
    add_fairy(w, x, y);
  }
}

// Picks a piece kind for the wish's time: hard ones grow more likely.
PlatformKind pick_kind(Rng& r, double difficulty) {
  double u = r.uniform();
  const double hard = 0.15 + 0.35 * difficulty;
  if (u < hard * 0.35) return PlatformKind::StepUp;
  if (u < hard * 0.7) return PlatformKind::Ledge;  // a slab with a ledge above it
  if (u < hard) return PlatformKind::Pillar;
  u = r.uniform();
  if (u < 0.4) return PlatformKind::Slab;
  if (u < 0.7) return PlatformKind::Arch;
  return PlatformKind::Ramp;
}

// Builds one piece starting at x0 with its top near y0; returns its right end's top.
double build_piece(World& w, Platform& p, PlatformKind kind, double x0, double y0, double difficulty) {
  Rng& r = w.rng;
  Surface& s = p.s;
  zero(p);
  p.exists = true;
  p.kind = kind;
  p.art_seed = static_cast<uint32_t>(r.next_u64());
  const double speed = w.body.speed;
  switch (kind) {
    case PlatformKind::Slab:
    case PlatformKind::Ledge: {
      p.kind = PlatformKind::Slab;
      const double width = r.uniform(std::max(520.0, speed * 1.1), std::min(1900.0, speed * 2.6 + 200));
      sample(s, x0, width, uneven_top(r, y0, r.uniform(2, 6)), island_depth(r, width));
      if (kind == PlatformKind::Ledge) {
        // A thin wedge above the slab's middle: a second level (one-way).
        Platform* q = free_platform(w);
        if (q != nullptr && width > 700) {
          zero(*q);
          q->exists = true;
          q->kind = PlatformKind::Ledge;
          q->art_seed = static_cast<uint32_t>(r.next_u64());
          q->s.one_way = true;
          const double lw = r.uniform(260, std::min(560.0, width - 300));
          const double lx = x0 + r.uniform(150, width - lw - 100);
          const double ly = std::max(kTopMin - 60, y0 - r.uniform(130, 175));
          const double thick = r.uniform(22, 34);
          sample(q->s, lx, lw, uneven_top(r, ly, 2),
                 [=](double u) { return 4 + thick * std::pow(std::sin(kPi * u), 0.6); });
          place_stars(w, q->s, difficulty);
        }
      }
      break;
    }
    case PlatformKind::Arch: {
      const double width = r.uniform(std::max(560.0, speed * 1.2), std::min(1600.0, speed * 2.2 + 300));
      const double amp = r.uniform(30, 70);
      const double yb = y0 + amp * 0.3;
      const double end_depth = r.uniform(110, 200);
      sample(s, x0, width, [=](double u) { return yb - amp * std::sin(kPi * u); },
             [=](double u) { return 34 + (end_depth - 34) * std::pow(1 - std::sin(kPi * u), 2.5); });
      break;
    }
    case PlatformKind::Ramp: {
      const double width = r.uniform(std::max(700.0, speed * 1.4), std::min(1900.0, speed * 2.6 + 300));
      const double drop = r.uniform(50, 150);
      const double ua = r.uniform(0.25, 0.45);
      const double ub = std::min(0.9, ua + std::max(2.2 * drop / width, r.uniform(0.15, 0.3)));
      auto bumps = uneven_top(r, 0, 2.5);
      const double ytop = std::clamp(y0, kTopMin, kTopMax - drop);
      sample(s, x0, width, [=](double u) { return ytop + drop * smoothstep(ua, ub, u) + bumps(u); },
             island_depth(r, width));
      break;
    }
    case PlatformKind::StepUp: {
      const double width = r.uniform(std::max(640.0, speed * 1.3), std::min(1700.0, speed * 2.4 + 300));
      const double rise = r.uniform(45, std::min(100.0, 55 + 60 * difficulty));
      const double ylow = std::clamp(y0, kTopMin + rise, kTopMax);
      const double at = r.uniform(0.55, 0.72);
      const double face = kSampleDx / width;  // the face rises within one sample: a wall
      auto bumps = uneven_top(r, 0, 2);
      auto depth = island_depth(r, width);
      sample(s, x0, width, [=](double u) { return ylow - rise * smoothstep(at, at + face, u) + bumps(u); },
             [=](double u) { return depth(u) + rise * smoothstep(at, at + face, u); });
      break;
    }
    case PlatformKind::Pillar: {
      const double width = r.uniform(170, 230);
      const double depth = r.uniform(180, 320);
      const double ytop = std::clamp(y0, kTopMin, kTopMax);
      sample(s, x0, width, [=](double u) { return ytop - 10 * std::sin(kPi * u) + 8 * (1 - std::sin(kPi * u)); },
             [=](double u) { return 20 + depth * std::pow(std::sin(kPi * u), 3); });
      break;
    }
  }
  if (p.kind != PlatformKind::Pillar) place_stars(w, s, difficulty);
  place_fairy_row(w, s);
  return s.top[s.n - 1];
}

}  // namespace

void generate_until(World& w, double x_needed) {
  while (w.gen_x < x_needed) {
    Platform* p = free_platform(w);
    if (p == nullptr) return;  // all slots busy: more once the left ones scroll away
    const double difficulty = std::min(1.0, w.time / 120.0);
    const double speed = w.body.speed;
    // Flight time over the gap and the height change: a held jump (rise, then
    // float down at kFloatVy) stays above its take-off for about kHoldMax s.
    // Later on, wider gaps and higher steps: a held jump still crosses most,
    // the widest want the air jump or a dash as well (fact sheet, "Speed and difficulty").
    const double gap_s = w.rng.uniform(0.18, 0.45 + 0.9 * difficulty);
    const double gap = std::max(120.0, gap_s * speed);
    double dy = w.rng.uniform(-100 - 40 * difficulty, 140);
    double y0 = std::clamp(w.gen_y + dy, kTopMin, kTopMax);
    const double x0 = w.gen_x + gap;
    PlatformKind kind = pick_kind(w.rng, difficulty);
    const double from_x = w.gen_x, from_y = w.gen_y;
    w.gen_y = build_piece(w, *p, kind, x0, y0, difficulty);
    w.gen_x = p->s.x1();
    place_gap_fairies(w, from_x, from_y, x0, p->s.top[0]);
    ++w.pieces;
  }
}

void start_wish(World& w) {
  // Each wish gets its own level, from the game's seed and the wish number.
  w.rng = Rng(w.seed * 0x9E3779B97F4A7C15ull + 0x51ED2701ull * static_cast<uint64_t>(w.wish + 1));
  for (Platform& p : w.platforms) zero(p);
  for (Star& s : w.stars) zero(s);
  for (Fairy& f : w.fairies) zero(f);
  for (Explosion& e : w.explosions) zero(e);
  for (Dolphin& d : w.dolphins) zero(d);
  w.n_particles = 0;
  zero(w.body);
  w.body = Body{};
  w.body.x = 0;
  w.body.y = 380;
  w.time = 0;
  w.fairy_chain = w.star_chain = 0;
  w.fairies_taken = w.stars_broken = 0;
  w.bonus = 0;
  w.dead = false;
  w.dead_t = 0;
  w.cause = Cause::None;
  w.trail_head = w.trail_n = 0;
  w.popup = Popup{};
  w.scale = detail::camera_scale(w.body.speed);
  w.cam_x = w.body.x - detail::kAnchorX / w.scale;
  w.cam_y = w.body.y - 0.68 * kFrameH / w.scale;
  w.cam_vx = w.body.speed;
  // The first piece: a long flat slab to run in on.
  Platform& p = w.platforms[0];
  p.exists = true;
  p.kind = PlatformKind::Slab;
  p.art_seed = static_cast<uint32_t>(w.rng.next_u64());
  sample(p.s, -400, 1900, uneven_top(w.rng, 380, 2), island_depth(w.rng, 1900));
  w.gen_x = p.s.x1();
  w.gen_y = p.s.top[p.s.n - 1];
  w.pieces = 1;
  double t0 = 0;
  edges_at(p.s, w.body.x, &t0, nullptr);
  w.body.y = t0;
  w.ground_y = t0;
  generate_until(w, w.cam_x + 3 * kFrameW);
}

}  // namespace star::unicorn
