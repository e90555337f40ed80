// Ground truth of `rooftop` in FRAME pixels (960x320): frame = (world - cam)
// * 2, with the vertical shake added as the renderer draws it. Classes for
// the patch classifier: 0 runner, 1 crate, 2 bomb, 3 other.
// Surfaces: each roof's visible top edge (art, without the 8 px invisible
// ledge) with kind "roof", "hallway", "collapse", "bomb" or "crane"; a
// hallway also adds a surface of kind "ceiling" whose `top` is the LOWER
// edge of its ceiling block (the runner must pass below it).
#include "games/ground_truth.h"
#include "games/rooftop/physics.h"
#include "games/rooftop/rooftop.h"

namespace star::rooftop {

using namespace physics;

namespace {

const char* kind_name(BuildingType t) {
  switch (t) {
    case BuildingType::Roof: return "roof";
    case BuildingType::Hallway: return "hallway";
    case BuildingType::Collapse: return "collapse";
    case BuildingType::Bomb: return "bomb";
    case BuildingType::Crane: return "crane";
  }
  return "roof";
}

const char* anim_name(RunnerAnim a) {
  switch (a) {
    case RunnerAnim::Run: return "run";
    case RunnerAnim::Jump: return "jump";
    case RunnerAnim::Fall: return "fall";
    case RunnerAnim::Stumble: return "stumble";
    case RunnerAnim::Dead: return "dead";
  }
  return "run";
}

struct ToFrame {
  double cam_x, cam_y, shake;
  double fx(double wx) const { return (wx - cam_x) * kPixelScale; }
  double fy(double wy) const { return (wy - cam_y + shake) * kPixelScale; }
  Box box(double x, double y, double w, double h) const {
    return Box{fx(x), fy(y), w * kPixelScale, h * kPixelScale};
  }
};

// Reuses the vector's elements (and their strings' capacity): no allocation
// per frame once the vectors have grown.
TruthObject& push(std::vector<TruthObject>& v, size_t& n) {
  if (n == v.size()) v.emplace_back();
  return v[n++];
}
TruthSurface& push(std::vector<TruthSurface>& v, size_t& n) {
  if (n == v.size()) v.emplace_back();
  return v[n++];
}

void set_top(TruthSurface& s, double x0, double x1, double y) {
  s.top.resize(2);
  s.top[0] = {x0, y};
  s.top[1] = {x1, y};
}

}  // namespace

void Rooftop::truth(GroundTruth& out) const {
  const World& w = world_;
  const Runner& r = w.runner;
  ToFrame t{w.cam_x, w.cam_y, w.shake_y};

  out.player_hitbox = t.box(r.x, r.y, kHitW, kHitH);
  out.player = t.box(r.x - kArtOffX, r.y - kArtOffY, kArtW, kArtH);
  out.player_state = anim_name(r.anim);
  out.player_visible = !(w.over && w.cause == Cause::Bomb) && r.y < w.cam_y + kViewH + kArtOffY;
  out.scroll_speed = w.cam_vx * kPixelScale;
  out.run_speed = out.scroll_speed;
  out.obstacle_hits = r.crate_hits;
  out.shake_y = w.shake_y * kPixelScale;
  out.camera_x = w.cam_x;
  out.camera_y = w.cam_y;
  out.scale = kPixelScale;

  size_t no = 0, ns = 0;
  for (const Building& b : w.buildings) {
    if (!b.exists) continue;
    double top = b.y + b.sink;
    TruthSurface& s = push(out.surfaces, ns);
    set_top(s, t.fx(b.x), t.fx(b.x + b.w), t.fy(top));
    s.solid_left_wall = true;
    s.kind = kind_name(b.type);
    if (b.type == BuildingType::Hallway) {
      TruthSurface& c = push(out.surfaces, ns);
      set_top(c, t.fx(b.x), t.fx(b.x + b.w), t.fy(top - b.hall_tiles * kTile));
      c.solid_left_wall = true;
      c.kind = "ceiling";
    }
    for (int i = 0; i < b.n_crates; ++i) {
      const Crate& k = b.crates[i];
      if (k.hit) continue;  // it flies as a particle (below)
      TruthObject& o = push(out.objects, no);
      o.kind = "crate";
      o.class_id = 1;
      o.hitbox = t.box(k.x, k.y, kCrateW, kCrateH);
      o.box = t.box(k.x - 1, k.y + kCrateH - kCrateArt, kCrateArt, kCrateArt);
      o.active = true;
    }
  }
  for (int i = 0; i < w.n_particles; ++i) {
    const Particle& p = w.particles[i];
    if (p.kind != ParticleKind::Crate) continue;
    TruthObject& o = push(out.objects, no);
    o.kind = "crate";
    o.class_id = 1;
    o.box = t.box(p.x, p.y, p.w, p.h);
    o.hitbox = o.box;
    o.active = false;  // knocked away: no longer collides
  }
  if (w.bomb.active) {
    const Bomb& m = w.bomb;
    TruthObject& o = push(out.objects, no);
    o.kind = "bomb";
    o.class_id = 2;
    o.box = t.box(m.x, m.y, kBombW, kBombH);
    // What kills once it has landed: 48 px wide, from roof - 24 to the roof.
    o.hitbox = t.box(m.x + kBombW / 2 - kBombHitW / 2, m.roof_y - kBombStop, kBombHitW, kBombStop);
    o.active = true;
  }
  out.objects.resize(no);
  out.surfaces.resize(ns);
}

}  // namespace star::rooftop
