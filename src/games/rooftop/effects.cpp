// Cosmetic effects: particles (glass shards, debris gibs, flying crates),
// doves, the fly-by jet and the screen shake. They never change play: all
// their randomness comes from w.fx_rng, and nothing here touches w.rng.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "games/rooftop/sim_internal.h"

namespace star::rooftop::detail {

using namespace physics;

Particle* add_particle(World& w) {
  if (w.n_particles >= kMaxParticles) return nullptr;
  Particle* p = &w.particles[w.n_particles++];
  zero(*p);
  return p;
}

void spawn_shards(World& w, double x, double top, double height) {
  Rng& r = w.fx_rng;
  const Runner& run = w.runner;
  for (int i = 0; i < 50; ++i) {
    Particle* p = add_particle(w);
    if (!p) return;
    double boost = r.uniform(1, 3);
    p->kind = ParticleKind::Shard;
    p->x = static_cast<float>(x + r.uniform(0, 2));
    p->y = static_cast<float>(top + r.uniform() * height);
    p->vx = static_cast<float>(run.vx / 2 * boost);
    p->vy = static_cast<float>((run.vy / 2 - r.uniform() * 40) * boost);
    p->ay = 500;
    p->w = static_cast<float>(r.range(1, 5));
    p->h = static_cast<float>(r.range(1, 5));
    p->life = 3;
    p->shade = 0;
  }
}

void spawn_gibs(World& w, double x0, double x1, double y, int n, double vx_range, double vy_min, double gravity) {
  Rng& r = w.fx_rng;
  for (int i = 0; i < n; ++i) {
    Particle* p = add_particle(w);
    if (!p) return;
    p->kind = ParticleKind::Gib;
    p->x = static_cast<float>(r.uniform(x0, x1));
    p->y = static_cast<float>(y + r.uniform(0, 8));
    p->vx = static_cast<float>(r.uniform(-vx_range, vx_range));
    p->vy = static_cast<float>(r.uniform(vy_min, 0));
    p->ay = static_cast<float>(gravity);
    p->w = p->h = 10;  // 20x20 gibs at the iOS scale, halved for the 160 px view
    p->spin = static_cast<float>(r.uniform(-360, 360));
    p->life = 4;
    p->shade = static_cast<uint8_t>(r.range(4, 5));
    p->variant = static_cast<uint8_t>(r.range(0, 5));
  }
}

void spawn_crate(World& w, const Crate& c) {
  Particle* p = add_particle(w);
  if (!p) return;
  Rng& r = w.fx_rng;
  p->kind = ParticleKind::Crate;
  p->x = static_cast<float>(c.x - 1);
  p->y = static_cast<float>(c.y + kCrateH - kCrateArt);
  p->vx = static_cast<float>(w.runner.vx + r.uniform(-50, 50));
  p->vy = -120;
  p->ay = 320;
  p->w = p->h = static_cast<float>(kCrateArt);
  p->spin = static_cast<float>(r.chance(0.5) ? 360 : -360);
  p->life = 3;
  p->shade = 5;
  p->variant = c.kind;
}

void spawn_doves(World& w, const Building& b) {
  Rng& r = w.fx_rng;
  if (!r.chance(0.35)) return;
  int n = static_cast<int>(b.w / 120 * r.uniform(2, 14));
  for (int i = 0; i < n && w.n_doves < kMaxDoves; ++i) {
    Dove& d = w.doves[w.n_doves++];
    zero(d);
    d.x = static_cast<float>(b.x + 8 + r.uniform() * std::max(0.0, b.w - 16));
    d.y = static_cast<float>(b.y - 8);
    d.trigger_x = static_cast<float>(d.x - r.uniform(20, 140));
    d.phase = static_cast<uint8_t>(r.range(0, 3));
  }
}

void start_shake(World& w, double intensity, double seconds) {
  w.shake_intensity = intensity;
  w.shake_left = seconds;
}

namespace {

void update_particles(World& w, double dt) {
  int n = 0;
  for (int i = 0; i < w.n_particles; ++i) {
    Particle& p = w.particles[i];
    p.vy += static_cast<float>(p.ay * dt);
    p.x += static_cast<float>(p.vx * dt);
    p.y += static_cast<float>(p.vy * dt);
    p.angle += static_cast<float>(p.spin * dt);
    p.life -= static_cast<float>(dt);
    if (p.kind == ParticleKind::Shard && p.vy > 0) {  // shards bounce on roofs
      for (const Building& b : w.buildings) {
        double top = roof_top(b);
        if (b.exists && p.x >= b.x && p.x < b.x + b.w && p.y + p.h > top && p.y + p.h - p.vy * dt <= top + 1) {
          p.y = static_cast<float>(top - p.h);
          p.vy *= -0.35f;
          p.vx *= 0.6f;
        }
      }
    }
    bool gone = p.life <= 0 || p.y > kWorldBottom + 20 || p.x < w.cam_x - 64 || p.x > w.cam_x + kViewW + 400;
    // memcpy, not assignment: the bytes (padding too) stay deterministic.
    if (!gone && n++ != i) std::memcpy(static_cast<void*>(&w.particles[n - 1]), &p, sizeof p);  // keeps drawing order
  }
  for (int i = n; i < w.n_particles; ++i) zero(w.particles[i]);
  w.n_particles = n;
}

void update_doves(World& w, double dt) {
  Rng& r = w.fx_rng;
  int n = 0;
  for (int i = 0; i < w.n_doves; ++i) {
    Dove& d = w.doves[i];
    if (!d.flying && w.runner.x > d.trigger_x) {
      d.flying = true;
      d.vy = static_cast<float>(-r.uniform(50, 100));
      d.ay = static_cast<float>(-r.uniform(50, 350));
      d.ax = static_cast<float>(r.uniform(-1, 1) * std::max(0.0, w.runner.vx - 300));
    }
    if (d.flying) {
      d.vx += static_cast<float>(d.ax * dt);
      d.vy += static_cast<float>(d.ay * dt);
      d.x += static_cast<float>(d.vx * dt);
      d.y += static_cast<float>(d.vy * dt);
      if (w.tick % 4 == 0) d.phase = static_cast<uint8_t>((d.phase + 1) & 3);
    }
    bool gone = d.x < w.cam_x - 32 || d.y < w.cam_y - 200;
    if (!gone && n++ != i) std::memcpy(static_cast<void*>(&w.doves[n - 1]), &d, sizeof d);
  }
  for (int i = n; i < w.n_doves; ++i) zero(w.doves[i]);
  w.n_doves = n;
}

void update_jet(World& w, double dt) {
  Jet& j = w.jet;
  if (!j.active && w.time >= j.next_t) {
    j.active = true;
    j.x = kViewW;
    j.y = w.fx_rng.uniform(-10, 50);
    start_shake(w, 0.015, 1.4);
  }
  if (j.active) {
    j.x -= 1200 * dt;
    if (j.x < -256) {
      j.active = false;
      j.next_t = w.time + w.fx_rng.uniform(10, 30);
    }
  }
}

}  // namespace

void update_effects(World& w, double dt) {
  update_particles(w, dt);
  update_doves(w, dt);
  if (!w.over) update_jet(w, dt);
  if (w.shake_left > 0) {
    w.shake_left -= dt;
    w.shake_y = (w.fx_rng.uniform() * 2 - 1) * w.shake_intensity * kViewH;
  } else {
    w.shake_left = 0;
    w.shake_y = 0;
  }
  if (w.flash > 0) w.flash = std::max(0.0, w.flash - dt);
}

}  // namespace star::rooftop::detail
