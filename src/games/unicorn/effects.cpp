// Cosmetic effects of `unicorn`: sparkles, debris, explosions, dolphins and
// bonus pop-ups. They draw from fx_rng only, so they never change play.
#include <algorithm>
#include <cmath>

#include "games/unicorn/art.h"
#include "games/unicorn/sim_internal.h"
#include "games/unicorn/unicorn.h"

namespace star::unicorn::detail {

inline constexpr double kExplosionSeconds = 1.1, kBigExplosionSeconds = 1.6, kCarrySeconds = 0.75;

Particle* add_particle(World& w) {
  if (w.n_particles >= kMaxParticles) return nullptr;
  Particle* p = &w.particles[w.n_particles++];
  zero(*p);
  return p;
}

void spawn_sparkles(World& w, double x, double y, int n, double speed) {
  Rng& r = w.fx_rng;
  for (int i = 0; i < n; ++i) {
    Particle* p = add_particle(w);
    if (p == nullptr) return;
    const double a = r.uniform(0, 6.2832), v = r.uniform(0.3, 1.0) * speed;
    p->kind = ParticleKind::Sparkle;
    p->x = static_cast<float>(x);
    p->y = static_cast<float>(y);
    p->vx = static_cast<float>(std::cos(a) * v + w.body.speed * 0.6);
    p->vy = static_cast<float>(std::sin(a) * v);
    p->ay = 60;
    p->max_life = p->life = static_cast<float>(r.uniform(0.4, 0.9));
    p->colour = static_cast<uint8_t>(kSparkleFirst + r.range(0, kSparkleColours - 1));
    p->size = static_cast<uint8_t>(r.range(2, 4));
  }
}

void spawn_debris(World& w, double x, double y, double vx, int n, bool chrome) {
  Rng& r = w.fx_rng;
  for (int i = 0; i < n; ++i) {
    Particle* p = add_particle(w);
    if (p == nullptr) return;
    const double a = r.uniform(0, 6.2832), v = r.uniform(120, 420);
    p->kind = chrome ? ParticleKind::Chrome : ParticleKind::Debris;
    p->x = static_cast<float>(x);
    p->y = static_cast<float>(y);
    p->vx = static_cast<float>(std::cos(a) * v + vx * 0.8);
    p->vy = static_cast<float>(std::sin(a) * v - 150);
    p->ay = 900;
    p->max_life = p->life = static_cast<float>(r.uniform(0.6, 1.3));
    p->colour = static_cast<uint8_t>(chrome ? kChromeLight + r.range(0, 2) : kStarLight + r.range(0, 2));
    p->size = static_cast<uint8_t>(r.range(3, 7));
  }
}

void add_explosion(World& w, double x, double y, double vx, bool big, bool carried) {
  Explosion* slot = &w.explosions[0];
  for (Explosion& e : w.explosions) {
    if (!e.active) { slot = &e; break; }
    if (e.age > slot->age) slot = &e;  // all busy: reuse the oldest
  }
  zero(*slot);
  slot->active = true;
  slot->big = big;
  slot->x = x;
  slot->y = y;
  slot->vx = vx;
  slot->carried = carried;
}

double explosion_radius(const Explosion& e) {
  // Fast bloom, then a slow fade; world px.
  const double full = e.big ? 110 : 70;
  const double life = e.big ? kBigExplosionSeconds : kExplosionSeconds;
  const double u = std::clamp(e.age / life, 0.0, 1.0);
  return full * std::min(1.0, e.age / 0.12) * (1.0 - 0.35 * u);
}

double explosion_life(const Explosion& e) { return e.big ? kBigExplosionSeconds : kExplosionSeconds; }

void update_effects(World& w, double dt) {
  const float fdt = static_cast<float>(dt);
  int k = 0;
  for (int i = 0; i < w.n_particles; ++i) {
    Particle p = w.particles[i];
    p.life -= fdt;
    if (p.life <= 0) continue;
    p.vy += p.ay * fdt;
    p.x += p.vx * fdt;
    p.y += p.vy * fdt;
    w.particles[k++] = p;
  }
  for (int i = k; i < w.n_particles; ++i) zero(w.particles[i]);
  w.n_particles = k;
  for (Explosion& e : w.explosions) {
    if (!e.active) continue;
    e.age += dt;
    if (e.carried && e.age < kCarrySeconds && !w.dead) {
      // The dash drags the blast along: it stays over the unicorn (the
      // paper's Figure 4: hidden for almost 50 frames), then falls behind.
      const double tx = w.body.x + 6, ty = w.body.y - physics::kBodyH / 2;
      const double k = 1 - std::exp(-42 * dt);  // half the gap each tick: it trails the unicorn by ~20 px
      e.x += (tx - e.x) * k;
      e.y += (ty - e.y) * k;
      e.vx = w.body.speed * 0.5;
    } else {
      e.x += e.vx * dt;
      e.vx *= std::exp(-0.8 * dt);
    }
    if (e.age >= explosion_life(e)) zero(e);
  }
  w.popup.age += dt;
  // Dolphins leap along the bottom: one per 5,000 points of this wish (fact
  // sheet) plus one per star broken in a row (the paper), at most kMaxDolphins.
  const int want = std::min(kMaxDolphins, static_cast<int>(wish_score(w) / 5000) + w.star_chain);
  for (int i = 0; i < kMaxDolphins; ++i) {
    Dolphin& d = w.dolphins[i];
    if (d.active) {
      d.t += fdt;
      if (d.t >= d.dur) d.active = false;
    } else if (i < want && !w.dead && w.fx_rng.chance(0.02)) {
      d.active = true;
      d.t = 0;
      d.dur = static_cast<float>(w.fx_rng.uniform(1.0, 1.6));
      d.x = static_cast<float>(w.fx_rng.uniform(-40, kFrameW - 200));
      d.height = static_cast<float>(w.fx_rng.uniform(70, 150));
      d.dx = static_cast<float>(w.fx_rng.uniform(180, 300));
    }
  }
}

}  // namespace star::unicorn::detail
