// The simulation of `unicorn`: one fixed tick of movement (physics.cpp),
// stars, fairies, scoring, the camera and the wishes.
#include <algorithm>
#include <cmath>

#include "games/unicorn/sim_internal.h"
#include "games/unicorn/unicorn.h"

namespace star::unicorn {

using namespace physics;
using detail::zero;

namespace detail {

double camera_scale(double speed) {
  const double u = std::clamp((speed - kStartSpeed) / (kMaxSpeed - kStartSpeed), 0.0, 1.0);
  return 1.0 - 0.32 * u;  // 512 world px at the start, 750 at full speed
}

int surfaces(const World& w, const Surface** out) {
  int n = 0;
  for (const Platform& p : w.platforms)
    if (p.exists) out[n++] = &p.s;
  return n;
}

}  // namespace detail

double time_points(double t) { return std::floor(1.776 * t * t + 66 * t); }

double wish_score(const World& w) {
  if (w.dead) return w.wish_scores[w.wish];
  return time_points(w.time) + w.bonus;
}

void reset_world(World& w, uint64_t seed) {
  zero(w);
  w = World{};
  w.seed = seed;
  w.fx_rng = Rng(seed ^ 0xF00DFACEull);
  start_wish(w);
}

namespace {

bool circle_hits_body(const Body& b, double cx, double cy, double r) {
  const double x0 = b.x - kBodyW / 2, x1 = b.x + kBodyW / 2, y0 = b.y - kBodyH, y1 = b.y;
  const double nx = std::clamp(cx, x0, x1), ny = std::clamp(cy, y0, y1);
  return (cx - nx) * (cx - nx) + (cy - ny) * (cy - ny) < r * r;
}

void die(World& w, Cause c) {
  w.dead = true;
  w.dead_t = 0;
  w.cause = c;
  w.wish_scores[w.wish] = time_points(w.time) + w.bonus;
  detail::add_explosion(w, w.body.x, w.body.y - kBodyH / 2, 0, true);
  detail::spawn_debris(w, w.body.x, w.body.y - kBodyH / 2, 0, 24, true);
  if (w.wish + 1 >= kWishes) w.over = true;
}

void pop(World& w, int points) {
  w.popup.age = 0;
  w.popup.points = points;
  w.bonus += points;
}

void update_objects(World& w) {
  Body& b = w.body;
  for (Star& s : w.stars) {
    if (!s.exists) continue;
    if (s.x < w.cam_x - 200) { s.exists = false; continue; }
    if (s.broken || s.passed) continue;
    if (circle_hits_body(b, s.x, s.y, detail::kStarR)) {
      if (b.dashing()) {
        s.broken = true;
        ++w.star_chain;
        ++w.stars_broken;
        pop(w, 100 * w.star_chain);  // 100, 200, 300... in a row
        // The blast is carried along with the dash: it hides the unicorn for many frames.
        detail::add_explosion(w, s.x, s.y, b.speed, false, true);
        detail::spawn_debris(w, s.x, s.y, b.speed, 14, false);
      } else {
        die(w, Cause::Star);
        return;
      }
    } else if (s.x + detail::kStarR < b.x - kBodyW / 2) {
      s.passed = true;
      w.star_chain = 0;
    }
  }
  for (Fairy& f : w.fairies) {
    if (!f.exists) continue;
    if (f.x < w.cam_x - 200) { f.exists = false; continue; }
    if (f.taken || f.passed) continue;
    if (circle_hits_body(b, f.x, f.y, detail::kFairyR)) {
      f.taken = true;
      ++w.fairy_chain;
      ++w.fairies_taken;
      pop(w, 10 * w.fairy_chain);  // 10, 20, 30... in a row
      detail::spawn_sparkles(w, f.x, f.y, 10, 160);
    } else if (f.x + detail::kFairyR < b.x - kBodyW / 2) {
      f.passed = true;
      w.fairy_chain = 0;
    }
  }
  for (Platform& p : w.platforms)
    if (p.exists && p.s.x1() < w.cam_x - 200) p.exists = false;
}

void update_camera(World& w, double dt) {
  const Body& b = w.body;
  const double old_x = w.cam_x;
  w.scale = detail::camera_scale(b.speed);
  const double view_w = kFrameW / w.scale, view_h = kFrameH / w.scale;
  (void)view_w;
  // Moves with the running speed and springs back to keep the unicorn at the
  // anchor: a dash carries it forward on the screen for a moment.
  const double tx = b.x - detail::kAnchorX / w.scale;
  w.cam_x += b.speed * dt;
  w.cam_x += (tx - w.cam_x) * (1 - std::exp(-4 * dt));
  // Keep the ground the unicorn ran on in the lower third; follow a jump
  // only when it would leave the top of the view.
  if (b.on_ground) w.ground_y = b.y;
  double ty = w.ground_y - 0.68 * view_h;
  ty = std::min(ty, b.y - kBodyH - 70);
  w.cam_y += (ty - w.cam_y) * (1 - std::exp(-3 * dt));
  w.cam_y = std::min(w.cam_y, kDeathY + 30 - view_h);
  w.cam_y = std::min(w.cam_y, b.y - kBodyH - 20);          // never lose the unicorn at the top
  w.cam_y = std::max(w.cam_y, b.y + 40 - view_h);          // nor at the bottom while it can still land
  w.cam_vx = (w.cam_x - old_x) / dt;
}

void push_trail(World& w) {
  const Body& b = w.body;
  w.trail_x[w.trail_head] = static_cast<float>(b.x - kBodyW / 2);
  w.trail_y[w.trail_head] = static_cast<float>(b.y - kBodyH * 0.7);
  w.trail_head = (w.trail_head + 1) % kTrail;
  w.trail_n = std::min(kTrail, w.trail_n + 1);
}

}  // namespace

void step_world(World& w, KeySet keys) {
  const double dt = kDt;
  ++w.tick;
  const bool jump = keys.has(Key::Jump);
  const bool press = jump && !w.jump_was_down;
  w.jump_was_down = jump;
  if (w.over || w.dead) {
    w.dead_t += dt;
    detail::update_effects(w, dt);
    if (!w.over && ((press && w.dead_t >= detail::kRespawnMin) || w.dead_t >= detail::kRespawnAuto)) {
      ++w.wish;
      start_wish(w);
      w.body.jump_was_down = jump;  // the restart press is not also a jump
    }
    return;
  }
  const Surface* s[kMaxPlatforms];
  const int n = detail::surfaces(w, s);
  const bool was_air = !w.body.on_ground;
  Contact c = physics::tick(w.body, keys, s, n);
  w.time += dt;
  if (c == Contact::Wall) { die(w, Cause::Wall); return; }
  if (c == Contact::Fell) { die(w, Cause::Fall); return; }
  if (c == Contact::Landed && was_air) detail::spawn_sparkles(w, w.body.x, w.body.y, 4, 90);
  update_camera(w, dt);
  push_trail(w);
  // A trail of little stars behind every jump and dash.
  if ((!w.body.on_ground || w.body.dashing()) && w.tick % 3 == 0)
    detail::spawn_sparkles(w, w.body.x - kBodyW / 2, w.body.y - kBodyH / 2, 1, 40);
  update_objects(w);
  if (w.dead) return;
  generate_until(w, w.cam_x + 2.2 * kFrameW / w.scale + 400);
  detail::update_effects(w, dt);
}

}  // namespace star::unicorn
