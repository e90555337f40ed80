// Ground truth of `unicorn` in FRAME pixels (512x512): frame = (world - cam)
// * scale. Classes for the patch classifier: 0 unicorn, 1 star, 2 fairy,
// 3 other (dolphins, shown as inactive objects).
// Surfaces: each platform's top edge (and its underside in `bottom`) at
// its samples, clipped to the frame's columns (what a frame can show),
// with kind "slab", "arch", "ramp", "step", "ledge" or "pillar"; a ledge
// (one-way) has solid_left_wall = false.
// The unicorn is hidden (player_visible false) after a death and while the
// middle of its body is inside an explosion's fireball.
#include <algorithm>
#include <cmath>

#include "games/ground_truth.h"
#include "games/unicorn/sim_internal.h"
#include "games/unicorn/unicorn.h"

namespace star::unicorn {

using namespace physics;

namespace {

const char* kind_name(PlatformKind k) {
  switch (k) {
    case PlatformKind::Slab: return "slab";
    case PlatformKind::Arch: return "arch";
    case PlatformKind::Ramp: return "ramp";
    case PlatformKind::StepUp: return "step";
    case PlatformKind::Ledge: return "ledge";
    case PlatformKind::Pillar: return "pillar";
  }
  return "slab";
}

struct ToFrame {
  double cam_x, cam_y, s;
  double fx(double wx) const { return (wx - cam_x) * s; }
  double fy(double wy) const { return (wy - cam_y) * s; }
  Box box(double x, double y, double w, double h) const { return Box{fx(x), fy(y), w * s, h * s}; }
};

template <typename T>
T& push(std::vector<T>& v, size_t& n) {
  if (n == v.size()) v.emplace_back();
  return v[n++];
}

// Surface samples inside world [xa, xb], with the ends interpolated at xa and xb.
void clipped(const Surface& s, double xa, double xb, const ToFrame& t, TruthSurface& out) {
  out.top.clear();
  out.bottom.clear();
  const double x0 = std::max(xa, s.x0()), x1 = std::min(xb, s.x1());
  if (x1 <= x0) return;
  auto add = [&](double x) {
    double top = 0, bot = 0;
    edges_at(s, x, &top, &bot);
    out.top.emplace_back(t.fx(x), t.fy(top));
    out.bottom.emplace_back(t.fx(x), t.fy(bot));
  };
  add(x0);
  for (int i = 0; i < s.n; ++i)
    if (s.x[i] > x0 && s.x[i] < x1) add(s.x[i]);
  add(x1);
}

}  // namespace

void Unicorn::truth(GroundTruth& out) const {
  const World& w = world_;
  const Body& b = w.body;
  ToFrame t{w.cam_x, w.cam_y, w.scale};
  const double view_w = kFrameW / w.scale;

  out.player_hitbox = t.box(b.x - kBodyW / 2, b.y - kBodyH, kBodyW, kBodyH);
  // The drawn unicorn: tail to muzzle and horn tip to hooves (render_actors.cpp).
  out.player = t.box(b.x - 56, b.y - 78, 108, 78);
  {
    // The barrel polygon (render_actors.cpp: x -30..26, y -38..-16 about the
    // hooves), its centre turned with the body's tilt; the box keeps its size.
    const double a = detail::body_angle(b), lx = -2, ly = -27;
    const double cx = b.x + lx * std::cos(a) - ly * std::sin(a), cy = b.y + lx * std::sin(a) + ly * std::cos(a);
    out.player_torso = t.box(cx - 28, cy - 11, 56, 22);
  }
  if (w.dead) out.player_state = "dead";
  else if (b.dashing()) out.player_state = "dash";
  else if (b.on_ground) out.player_state = "run";
  else if (b.rising()) out.player_state = "jump";
  else if (b.floating()) out.player_state = "float";
  else out.player_state = "fall";
  bool hidden = w.dead;
  for (const Explosion& e : w.explosions) {
    if (!e.active) continue;
    const double r = detail::explosion_radius(e) * 0.86;  // the opaque fireball inside the rim
    const double dx = b.x - e.x, dy = b.y - kBodyH / 2 - e.y;
    if (dx * dx + dy * dy < r * r) hidden = true;
  }
  out.player_visible = !hidden;
  out.scroll_speed = w.cam_vx * w.scale;
  out.run_speed = b.speed * w.scale;
  out.shake_y = 0;
  out.camera_x = w.cam_x;
  out.camera_y = w.cam_y;
  out.scale = w.scale;

  size_t no = 0, ns = 0;
  for (const Platform& p : w.platforms) {
    if (!p.exists || p.s.x1() < w.cam_x || p.s.x0() > w.cam_x + view_w) continue;
    TruthSurface& s = push(out.surfaces, ns);
    clipped(p.s, w.cam_x, w.cam_x + view_w, t, s);
    s.solid_left_wall = !p.s.one_way;
    s.kind = kind_name(p.kind);
    if (s.top.size() < 2) --ns;
  }
  for (const Star& s : w.stars) {
    if (!s.exists || s.broken) continue;
    TruthObject& o = push(out.objects, no);
    o.kind = "star";
    o.class_id = 1;
    const double R = detail::kStarR * 1.45 + 2.5;
    o.box = t.box(s.x - R, s.y - R, 2 * R, 2 * R);
    o.hitbox = t.box(s.x - detail::kStarR, s.y - detail::kStarR, 2 * detail::kStarR, 2 * detail::kStarR);
    o.active = true;
  }
  const double now = static_cast<double>(w.tick) * kDt;
  for (const Fairy& f : w.fairies) {
    if (!f.exists || f.taken) continue;
    TruthObject& o = push(out.objects, no);
    o.kind = "fairy";
    o.class_id = 2;
    const double y = f.y + 4 * std::sin(now * 3 + f.phase);  // as drawn (the bob)
    o.box = t.box(f.x - 15, y - 15, 30, 30);
    o.hitbox = t.box(f.x - detail::kFairyR, f.y - detail::kFairyR, 2 * detail::kFairyR, 2 * detail::kFairyR);
    o.active = !f.passed;
  }
  for (const Dolphin& d : w.dolphins) {
    if (!d.active) continue;
    const double u = d.t / d.dur;
    const double x = d.x + d.dx * u, y = kFrameH + 40 - d.height * 4 * u * (1 - u);
    TruthObject& o = push(out.objects, no);
    o.kind = "dolphin";
    o.class_id = 3;
    o.box = Box{x - 48, y - 22, 92, 40};  // already frame px: dolphins live in screen space
    o.hitbox = o.box;
    o.active = false;  // decoration: never collides
  }
  out.objects.resize(no);
  out.surfaces.resize(ns);
}

}  // namespace star::unicorn
