#include "run/unicorn_oracle.h"

#include <algorithm>
#include <cmath>

namespace star::run {

using namespace unicorn::physics;

namespace {

constexpr int kHorizon = 150;     // ticks (2.5 s); rollouts usually stop earlier, at the frame's edge
constexpr int kReplanEvery = 3;   // ticks between full searches while the plan holds up
constexpr int kMaxSurfaces = 16;
constexpr uint8_t kJ = static_cast<uint8_t>(Key::Jump), kX = static_cast<uint8_t>(Key::Dash);

bool hits(const Body& b, const UnicornOracle::Circle& c) {
  const double nx = std::clamp(c.x, b.x - kBodyW / 2, b.x + kBodyW / 2), ny = std::clamp(c.y, b.y - kBodyH, b.y);
  return (c.x - nx) * (c.x - nx) + (c.y - ny) * (c.y - ny) < c.r * c.r;
}

// What is left to spend: jumps, the float of the current press, the dash.
double reserves(const Body& b) {
  double v = 40.0 * (2 - b.jumps) + (b.dash_cd <= 0 ? 20 : 0);
  if (b.hold_t >= 0 && !b.on_ground) v += 30 * std::max(0.0, kHoldMax - b.hold_t);
  return v;
}

}  // namespace

void UnicornOracle::reset() {
  have_shadow_ = false;
  was_dead_ = false;
  last_keys_ = KeySet();
  have_plan_ = false;
  since_replan_ = 0;
}

void UnicornOracle::build_model(const GroundTruth& t, Model& m) {
  const double s = t.scale > 0 ? t.scale : 1;
  auto wx = [&](double fx) { return fx / s + t.camera_x; };
  auto wy = [&](double fy) { return fy / s + t.camera_y; };
  m.surfaces.clear();
  m.stars.clear();
  m.fairies.clear();
  m.known_x1 = wx(512);
  double best_x1 = -1e18;
  m.ref_y = 400;
  for (const TruthSurface& ts : t.surfaces) {
    if (ts.top.size() < 2 || m.surfaces.size() >= kMaxSurfaces) continue;
    Surface sf;
    sf.one_way = !ts.solid_left_wall;
    const size_t n = std::min<size_t>(ts.top.size(), kMaxSamples);
    sf.n = static_cast<int>(n);
    for (size_t i = 0; i < n; ++i) {
      sf.x[i] = static_cast<float>(wx(ts.top[i].first));
      sf.top[i] = static_cast<float>(wy(ts.top[i].second));
      // No underside known: a deep rock (the safe assumption for walls).
      sf.bottom[i] = i < ts.bottom.size() ? static_cast<float>(wy(ts.bottom[i].second)) : sf.top[i] + 400;
    }
    if (!sf.one_way && sf.x1() > best_x1) {
      best_x1 = sf.x1();
      m.ref_y = sf.top[sf.n - 1];
    }
    m.surfaces.push_back(sf);
  }
  for (const TruthObject& o : t.objects) {
    if (!o.active) continue;
    Circle c{wx(o.hitbox.cx()), wy(o.hitbox.cy()), o.hitbox.w / s / 2};
    if (o.kind == "star") m.stars.push_back(c);
    else if (o.kind == "fairy") m.fairies.push_back(c);
  }
}

UnicornOracle::Outcome UnicornOracle::rollout(const Model& m, Body b, const Plan& p, int horizon) {
  const Surface* ptrs[kMaxSurfaces];
  const int n = std::min<int>(kMaxSurfaces, static_cast<int>(m.surfaces.size()));
  for (int i = 0; i < n; ++i) ptrs[i] = &m.surfaces[i];
  uint32_t star_done = 0, fairy_done = 0;
  int broken = 0, fairies = 0;
  Outcome o;
  for (int t = 0; t < horizon; ++t) {
    // Stop before the step that would cross what the frame shows: the
    // platforms there are clipped, so running on would fall off their cut ends.
    if (b.x + b.vx() * kDt > m.known_x1) break;
    KeySet k(t < p.len ? p.keys[t] : 0);
    Contact c = tick(b, k, ptrs, n);
    o.tick = t + 1;
    if (c == Contact::Wall || c == Contact::Fell) {
      o.died = true;
      o.value = -10000.0 + t;
      return o;
    }
    for (size_t i = 0; i < m.stars.size() && i < 32; ++i) {
      if ((star_done >> i) & 1u || !hits(b, m.stars[i])) continue;
      if (!b.dashing()) {
        o.died = true;
        o.value = -10000.0 + t;
        return o;
      }
      star_done |= 1u << i;
      ++broken;
    }
    for (size_t i = 0; i < m.fairies.size() && i < 32; ++i)
      if (!((fairy_done >> i) & 1u) && hits(b, m.fairies[i])) { fairy_done |= 1u << i; ++fairies; }
  }
  const double bonus = 60.0 * broken + 8.0 * fairies - 6.0 * p.uses;
  if (b.on_ground) {
    o.value = (o.tick < horizon ? 900 : 1000) + reserves(b) + bonus;
  } else {
    // In the air at the edge of the known: keep altitude and reserves.
    o.value = 500 + std::clamp(m.ref_y - b.y, -300.0, 250.0) + reserves(b) + bonus;
  }
  return o;
}

void UnicornOracle::add_plan(int jump_at, int hold, int jump2_at, int hold2, int dash_at, int hold_now) {
  Plan p;
  p.len = 0;
  p.first_action = kMaxPlan;
  auto down = [&](int t, uint8_t bit) {
    if (t < 0 || t >= kMaxPlan) return;
    p.keys[t] |= bit;
    p.len = std::max(p.len, t + 1);
  };
  for (int t = 0; t < hold_now; ++t) down(t, kJ);  // keep holding the current press
  if (hold_now > 0) p.first_action = hold_now;     // releasing is the action
  if (jump_at >= 0) {
    for (int t = jump_at; t < jump_at + hold; ++t) down(t, kJ);
    p.first_action = std::min(p.first_action, jump_at);
    ++p.uses;
  }
  if (jump2_at >= 0) {
    for (int t = jump2_at; t < jump2_at + hold2; ++t) down(t, kJ);
    p.first_action = std::min(p.first_action, jump2_at);
    ++p.uses;
  }
  if (dash_at >= 0) {
    down(dash_at, kX);
    p.first_action = std::min(p.first_action, dash_at);
    ++p.uses;
  }
  plans_.push_back(p);
}

void UnicornOracle::candidates(const Body& b) {
  plans_.clear();
  static const int kDelays[] = {0, 1, 2, 3, 4, 6, 8, 11, 14, 18, 24, 30, 40};
  static const int kHolds[] = {6, 14, 24, 40, 64, 96};
  const bool z_down = b.jump_was_down;
  const int first = z_down ? 1 : 0;  // a new jump needs a fresh press
  add_plan(-1, 0, -1, 0, -1, 0);     // nothing
  if (z_down && !b.on_ground && b.hold_t >= 0) {
    static const int kKeep[] = {3, 6, 10, 15, 20, 30, 45, 60, 96};
    for (int k : kKeep) {
      add_plan(-1, 0, -1, 0, -1, k);
      add_plan(k + 1, 96, -1, 0, -1, k);         // then the air jump
      add_plan(-1, 0, -1, 0, k, k);              // then a dash
    }
  }
  for (int d : kDelays) {
    if (d < first) continue;
    for (int h : kHolds) add_plan(d, h, -1, 0, -1, 0);
    add_plan(-1, 0, -1, 0, d, 0);                // dash at d
    add_plan(d + 22, 96, -1, 0, d, 0);           // dash, then jump as it ends
    if (d <= 24) {
      add_plan(d, 96, d + 97, 96, -1, 0);        // a full jump, then the air jump
      add_plan(d, 20, d + 22, 96, -1, 0);        // a hop, then the air jump
      add_plan(d, 96, -1, 0, d + 60, 0);         // a full jump with a dash in the float
    }
  }
}

KeySet UnicornOracle::act(const GroundTruth& t, double game_time) {
  const double s = t.scale > 0 ? t.scale : 1;
  const double x = (t.player_hitbox.x + t.player_hitbox.w / 2) / s + t.camera_x;
  const double y = (t.player_hitbox.y + t.player_hitbox.h) / s + t.camera_y;
  if (t.player_state == "dead") {
    was_dead_ = true;
    have_plan_ = false;
    last_keys_ = KeySet();
    return KeySet();  // the next wish starts by itself
  }
  build_model(t, model_);
  if (!have_shadow_ || was_dead_) {
    shadow_ = Body{};
    have_shadow_ = true;
    was_dead_ = false;
    have_plan_ = false;
  } else {
    // Advance the shadow with the keys sent last tick, on this frame's platforms.
    const Surface* ptrs[kMaxSurfaces];
    const int n = std::min<int>(kMaxSurfaces, static_cast<int>(model_.surfaces.size()));
    for (int i = 0; i < n; ++i) ptrs[i] = &model_.surfaces[i];
    tick(shadow_, last_keys_, ptrs, n);
  }
  // The truth wins where it speaks.
  shadow_.x = x;
  shadow_.y = y;
  shadow_.on_ground = t.player_state == "run" || (t.player_state == "dash" && shadow_.on_ground);

  if (have_plan_) {
    // Shift the plan by the tick that has passed.
    Plan p = current_;
    std::copy(p.keys + 1, p.keys + kMaxPlan, p.keys);
    p.keys[kMaxPlan - 1] = 0;
    p.len = std::max(0, p.len - 1);
    p.first_action = std::max(0, p.first_action - 1);
    current_ = p;
  }
  Outcome cur{};
  if (have_plan_) cur = rollout(model_, shadow_, current_, kHorizon);
  ++since_replan_;
  if (!have_plan_ || cur.died || since_replan_ >= kReplanEvery) {
    since_replan_ = 0;
    candidates(shadow_);
    double best = -1e18;
    int best_i = -1;
    std::vector<double>& values = values_;
    values.resize(plans_.size());
    for (size_t i = 0; i < plans_.size(); ++i) {
      values[i] = rollout(model_, shadow_, plans_[i], kHorizon).value;
      best = std::max(best, values[i]);
    }
    if (have_plan_ && cur.value >= best - 1e-9) {
      best_i = -1;  // keep the current plan
    } else {
      // Among plans within a margin of the best, the one that acts latest.
      const double margin = best > 0 ? 15 : 0;
      for (size_t i = 0; i < plans_.size(); ++i) {
        if (values[i] < best - margin) continue;
        if (best_i < 0 || plans_[i].first_action > plans_[best_i].first_action ||
            (plans_[i].first_action == plans_[best_i].first_action && values[i] > values[best_i]))
          best_i = static_cast<int>(i);
      }
      current_ = plans_[best_i];
      have_plan_ = true;
    }
  }
  KeySet keys(current_.len > 0 ? current_.keys[0] : 0);
  last_keys_ = keys;
  (void)game_time;
  return keys;
}

}  // namespace star::run
