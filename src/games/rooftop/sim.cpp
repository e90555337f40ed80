// The `rooftop` simulation: one fixed 60 Hz tick of the runner, the level,
// the specials (hallway, collapse, bomb, crane), deaths, camera and retry.
// Numbers are the Flash column of the Canabalt fact sheet (physics.h).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "games/rooftop/rooftop.h"
#include "games/rooftop/sim_internal.h"

namespace star::rooftop {

using namespace physics;
using detail::roof_top;
using detail::zero;

namespace detail {

int solid_blocks(const World& w, Block* out) {
  int n = 0;
  for (const Building& b : w.buildings) {
    if (!b.exists) continue;
    double top = roof_top(b);
    double x1 = b.x + b.w + kLedge;
    if (b.type == BuildingType::Crane) {  // only the beam is solid
      out[n++] = Block{b.x, top, x1, top + kCraneBeamH, false, 0};
      continue;
    }
    out[n++] = Block{b.x, top, x1, kWorldBottom + b.sink + 64, false, b.collapsing ? b.sink_vy : 0};
    if (b.type == BuildingType::Hallway)
      out[n++] = Block{b.x, kCeilingTop, x1, top - b.hall_tiles * kTile, true, 0};
  }
  return n;
}

}  // namespace detail

namespace {

bool overlaps(double ax, double ay, double aw, double ah, double bx, double by, double bw, double bh) {
  return ax < bx + bw && ax + aw > bx && ay < by + bh && ay + ah > by;
}

void set_anim(Runner& r, RunnerAnim a) {
  if (r.anim != a) {
    r.anim = a;
    r.anim_t = 0;
  }
}

// Stumble length: 11 frames at 14..35 fps by speed.
double stumble_seconds(double vx) {
  double fps = vx < 150 ? 14 : vx < 300 ? 21 : vx < 550 ? 28 : 35;
  return 11 / fps;
}

void end_run(World& w, Cause cause) {
  w.over = true;
  w.over_t = 0;
  w.cause = cause;
  w.runner.alive = false;
  set_anim(w.runner, RunnerAnim::Dead);
}

void update_camera(World& w, double dt, bool snap) {
  const Runner& r = w.runner;
  double tx = r.x + 0.5 * kViewW - kViewW / 2.0;
  double ty = r.y + 0.18 * kViewH + (r.on_floor ? 0 : 20) - kViewH / 2.0;
  double old_x = w.cam_x;
  if (snap) {
    w.cam_x = tx;
    w.cam_y = ty;
  } else {
    w.cam_x += (tx - w.cam_x) * 15 * dt;
    w.cam_y += (ty - w.cam_y) * 15 * dt;
  }
  w.cam_y = std::clamp(w.cam_y, 0.0, kWorldBottom - kViewH);
  w.cam_vx = snap ? 0 : (w.cam_x - old_x) / dt;
}

void update_specials(World& w, double dt) {
  Runner& r = w.runner;
  for (Building& b : w.buildings) {
    if (b.type != BuildingType::Collapse) continue;
    if (!b.collapsing && r.x + kHitW >= b.x) {
      b.collapsing = true;
      b.sink_vy = kCollapseVy;
      b.gibs_left = 40;
      detail::start_shake(w, 0.005, 3);
    }
    if (b.collapsing) {
      double before = b.sink;
      b.sink += integrate(b.sink_vy, kCollapseAy, 0, kCollapseMaxVy, dt);
      for (int i = 0; i < b.n_crates; ++i) b.crates[i].y += b.sink - before;
      for (b.gib_t += dt; b.gibs_left > 0 && b.gib_t >= 0.02; b.gib_t -= 0.02, --b.gibs_left)
        detail::spawn_gibs(w, b.x, b.x + b.w, roof_top(b), 1, 200, -120, 400);
    }
  }
  Bomb& m = w.bomb;
  if (!m.active) return;
  if (!m.falling && !m.landed && r.x > m.x - kBombTrigger) m.falling = true;
  if (m.falling) {
    m.y += kBombVy * dt;
    if (m.y >= m.roof_y - kBombStop) {
      m.y = m.roof_y - kBombStop;
      m.falling = false;
      m.landed = true;
      m.tilt_target = w.fx_rng.uniform(-25, 25);
      detail::spawn_gibs(w, m.x - 10, m.x + kBombW + 10, m.roof_y - 8, 40, 240, -320, 800);
      detail::start_shake(w, 0.065, 0.15);
    }
  }
  if (m.landed) m.tilt += (m.tilt_target - m.tilt) * std::min(1.0, 10 * dt);
}

void update_runner(World& w, bool key, double dt) {
  Runner& r = w.runner;
  Block blocks[4];
  int n = detail::solid_blocks(w, blocks);
  Body b;
  b.x = r.x; b.y = r.y; b.vx = r.vx; b.vy = r.vy; b.max_vy = r.max_vy;
  b.jump = r.jump; b.on_floor = r.on_floor; b.alive = r.alive;
  bool was_on_floor = r.on_floor;
  Contact c = runner_tick(b, key, blocks, n, dt);
  r.x = b.x; r.y = b.y; r.vx = b.vx; r.vy = b.vy; r.max_vy = b.max_vy;
  r.jump = b.jump; r.on_floor = b.on_floor; r.alive = b.alive;
  r.ax = r.alive ? acceleration(r.vx) : 0;
  if (c == Contact::Wall) r.hit_cause = Cause::Wall;
  if (c == Contact::Ceiling) r.hit_cause = Cause::Ceiling;

  if (r.on_floor && !was_on_floor && r.fall_t > kHardLanding) r.stumble_t = stumble_seconds(r.vx);
  if (!r.on_floor && r.vy >= r.max_vy) r.fall_t += dt;
  if (r.on_floor) r.fall_t = 0;

  if (!r.alive) return;
  for (Building& bd : w.buildings) {
    for (int i = 0; i < bd.n_crates; ++i) {
      Crate& k = bd.crates[i];
      if (k.hit || !overlaps(r.x, r.y, kHitW, kHitH, k.x, k.y, kCrateW, kCrateH)) continue;
      k.hit = true;
      r.vx *= kCrateSlow;
      ++r.crate_hits;
      r.stumble_t = stumble_seconds(r.vx);
      detail::spawn_crate(w, k);
    }
    if (bd.type == BuildingType::Hallway) {
      double hall_h = bd.hall_tiles * kTile, top = roof_top(bd) - hall_h;
      for (HallWindow& win : bd.windows) {
        // Windows shatter when the runner's box meets their 32 px collision strip.
        if (win.broken || !overlaps(r.x, r.y, kHitW, kHitH, win.x - 15, top, 32, hall_h)) continue;
        win.broken = true;
        detail::spawn_shards(w, win.x, top, hall_h);
      }
    }
  }
}

void update_anim(Runner& r, double dt) {
  r.anim_t += dt;
  if (r.stumble_t > 0) r.stumble_t = std::max(0.0, r.stumble_t - dt);
  if (!r.alive) set_anim(r, RunnerAnim::Dead);
  else if (r.on_floor) set_anim(r, r.stumble_t > 0 ? RunnerAnim::Stumble : RunnerAnim::Run);
  else set_anim(r, r.vy < -140 ? RunnerAnim::Jump : RunnerAnim::Fall);
}

void check_deaths(World& w) {
  Runner& r = w.runner;
  const Bomb& m = w.bomb;
  if (r.alive && m.active && m.landed) {
    double cx = m.x + kBombW / 2;
    if (overlaps(r.x, r.y, kHitW, kHitH, cx - kBombHitW / 2, m.roof_y - kBombStop, kBombHitW, kBombStop)) {
      detail::spawn_gibs(w, r.x - 20, r.x + 30, r.y, 50, 240, -320, 800);
      r.y = 400;  // blown off the screen
      r.vx = r.vy = 0;
      w.flash = 4;
      end_run(w, Cause::Bomb);
      return;
    }
  }
  if (r.y > kFallDeathY) end_run(w, r.hit_cause != Cause::None ? r.hit_cause : Cause::Fall);
  else if (!r.alive && r.on_floor) end_run(w, r.hit_cause);  // hit a wall, then fell onto a roof
}

void regenerate(World& w) {
  // The building behind (lower index) is replaced once it is off screen.
  int behind = w.buildings[0].index < w.buildings[1].index ? 0 : 1;
  const Building& b = w.buildings[behind];
  if (b.x + b.w + kLedge < w.cam_x) generate_building(w, behind, w.runner.vx);
}

}  // namespace

uint64_t next_run_seed(uint64_t seed) {
  Rng r(seed ^ 0x5254524F4F4650ull);
  return r.next_u64();
}

void reset_world(World& w, uint64_t seed) {
  int runs = w.runs;
  zero(w);  // padding included, so save() bytes are a function of the seed and inputs
  w.version = World{}.version;
  w.seed = seed;
  w.runs = runs;
  w.rng = Rng(seed);
  w.fx_rng = Rng(seed ^ 0xF00DF00DF00DF00Dull);
  Runner& r = w.runner;
  r.x = 0;
  r.y = 80 - kHitH;
  r.vx = kStartVx;
  r.ax = acceleration(r.vx);
  r.max_vy = kMaxFallVy;
  r.on_floor = true;
  r.alive = true;
  r.anim = RunnerAnim::Run;
  place_first_buildings(w);
  w.jet.next_t = w.fx_rng.uniform(12, 16);
  detail::start_shake(w, 0.01, 3);
  update_camera(w, kTick, true);
}

void step_world(World& w, KeySet keys) {
  const double dt = kTick;
  bool key = keys.has(Key::Jump);
  ++w.tick;
  if (w.over) {
    w.over_t += dt;
    detail::update_effects(w, dt);
    if (key && !w.key_was_down && w.over_t > kRetryDelay) {
      w.runs += 1;
      reset_world(w, next_run_seed(w.seed));
      w.key_was_down = key;
      w.runner.key_was_down = key;
      return;
    }
    w.key_was_down = key;
    return;
  }
  w.time += dt;
  update_specials(w, dt);
  update_runner(w, key, dt);
  update_anim(w.runner, dt);
  check_deaths(w);
  w.distance_m = std::floor(std::max(0.0, w.runner.x) / 10);
  if (!w.over) update_camera(w, dt, false);
  else w.cam_vx = 0;
  regenerate(w);
  detail::update_effects(w, dt);
  w.key_was_down = key;
  w.runner.key_was_down = key;
}

}  // namespace star::rooftop
