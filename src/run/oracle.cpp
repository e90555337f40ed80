#include "run/oracle.h"

#include <algorithm>
#include <cmath>

namespace star::run {

using namespace rooftop::physics;

namespace {

constexpr int kMaxHold = 22;  // ticks: 0.35 s is 21 ticks
constexpr int kMaxHazards = 32;
constexpr int kMaxBlocks = 16;
constexpr int kMinRunway = 12;  // ticks on a roof after landing that the oracle likes to keep

bool overlaps(const Body& b, const RooftopOracle::Hazard& h) {
  return b.x < h.x1 && b.x + kHitW > h.x0 && b.y < h.y1 && b.y + kHitH > h.y0;
}

}  // namespace

void RooftopOracle::reset() {
  have_prev_ = false;
  vx_ = kStartVx;
  key_was_down_ = false;
  hold_left_ = 0;
}

void RooftopOracle::build_model(const GroundTruth& t, Model& m) {
  // Collapse roofs seen in the previous frame, to measure how fast they sink.
  double prev_x[Model::kMaxCollapse], prev_y[Model::kMaxCollapse];
  const int n_prev = m.n_collapse;
  std::copy(m.collapse_x, m.collapse_x + n_prev, prev_x);
  std::copy(m.collapse_y, m.collapse_y + n_prev, prev_y);
  m.n_collapse = 0;
  m.blocks.clear();
  m.hazards.clear();
  const double s = t.scale > 0 ? t.scale : 1;
  auto wx = [&](double fx) { return fx / s + t.camera_x; };
  auto wy = [&](double fy) { return (fy - t.shake_y) / s + t.camera_y; };
  for (const TruthSurface& sf : t.surfaces) {
    if (sf.top.size() < 2) continue;
    double x0 = wx(sf.top.front().first), x1 = wx(sf.top.back().first) + kLedge, y = wy(sf.top.front().second);
    if (sf.kind == "ceiling") m.blocks.push_back(Block{x0, kCeilingTop, x1, y, true});
    else if (sf.kind == "crane") m.blocks.push_back(Block{x0, y, x1, y + kCraneBeamH, false});
    else m.blocks.push_back(Block{x0, y, x1, kWorldBottom + 400, false});
    if (sf.kind == "collapse") {
      Block& k = m.blocks.back();
      if (m.n_collapse < Model::kMaxCollapse) {
        m.collapse_x[m.n_collapse] = x0;
        m.collapse_y[m.n_collapse++] = y;
      }
      for (int i = 0; i < n_prev; ++i)
        if (std::abs(prev_x[i] - x0) < 0.5 && y > prev_y[i] + 1e-9) k.vy = (y - prev_y[i]) / kDt;
    }
  }
  for (const TruthObject& o : t.objects) {
    if (!o.active || m.hazards.size() >= kMaxHazards) continue;
    Hazard h{wx(o.hitbox.x), wy(o.hitbox.y), wx(o.hitbox.x + o.hitbox.w), wy(o.hitbox.y + o.hitbox.h), o.kind == "bomb"};
    m.hazards.push_back(h);
  }
}

RooftopOracle::Rollout RooftopOracle::rollout(const Model& m, Body b, int delay, int hold, int horizon,
                                              bool stop_on_landing) {
  Rollout r;
  uint32_t hit = 0;  // crates already knocked away in this rollout
  // Sinking (collapse) roofs move: keep a local copy that sinks as the game's do.
  Block blocks[kMaxBlocks];
  const int n_blocks = std::min<int>(kMaxBlocks, static_cast<int>(m.blocks.size()));
  std::copy(m.blocks.begin(), m.blocks.begin() + n_blocks, blocks);
  double known_x1 = -1e18;  // right end of the level the truth shows; beyond it nothing is known
  for (int i = 0; i < n_blocks; ++i) known_x1 = std::max(known_x1, blocks[i].x1);
  for (int t = 0; t < horizon; ++t) {
    bool key = t >= delay && t < delay + hold;
    bool was_on_floor = b.on_floor;
    for (int i = 0; i < n_blocks; ++i) {
      if (blocks[i].vy <= 0) continue;
      double d = integrate(blocks[i].vy, kCollapseAy, 0, kCollapseMaxVy, kDt);
      blocks[i].y0 += d;
      blocks[i].y1 += d;
    }
    Contact c = runner_tick(b, key, blocks, n_blocks);
    r.tick = t;
    if (!b.on_floor && b.x >= known_x1) break;  // off the known level: not a death we can foresee
    if (c == Contact::Wall || c == Contact::Ceiling || b.y > kFallDeathY) {
      r.event = Event::Death;
      break;
    }
    bool died = false;
    for (size_t i = 0; i < m.hazards.size(); ++i) {
      if ((hit >> i) & 1u || !overlaps(b, m.hazards[i])) continue;
      if (m.hazards[i].deadly) { died = true; break; }
      hit |= 1u << i;
      b.vx *= kCrateSlow;
      if (r.event == Event::None) r.event = Event::Crate;
    }
    if (died) { r.event = Event::Death; break; }
    if (stop_on_landing && t > delay && b.on_floor && !was_on_floor) {
      r.landed = true;
      break;
    }
  }
  r.end = b;
  return r;
}

int RooftopOracle::max_hold_ticks(double vx) const {
  return std::min(kMaxHold, static_cast<int>(std::ceil(jump_limit(vx) / kDt)) + 1);
}

bool RooftopOracle::continuation_ok(const Body& landed, int* runway) const {
  Rollout noj = rollout(model_, landed, 0, 0, o_.horizon_ticks, false);
  if (runway) *runway = noj.tick;
  if (noj.event != Event::Death) return true;  // at worst a crate: survivable
  int holds = max_hold_ticks(landed.vx);
  for (int d = 0; d <= noj.tick; d += 2) {
    for (int h = 1; h <= holds; h += (h < 4 ? 1 : 2)) {
      Rollout p = rollout(model_, landed, d, h, o_.horizon_ticks, true);
      if (p.landed && p.event == Event::None) return true;
    }
  }
  return false;
}

bool RooftopOracle::good_jump(const Body& b, int delay, int hold, bool clean, int* runway) const {
  Rollout p = rollout(model_, b, delay, hold, o_.horizon_ticks, true);
  if (!p.landed || p.event == Event::Death) return false;
  if (clean && p.event == Event::Crate) return false;
  return continuation_ok(p.end, runway);
}

// Among the good holds (ascending), the shortest whose neighbour below is
// also good (a margin against speed errors) and that leaves a runway after
// landing (what comes after the known level may need a jump); else the one
// with the longest runway.
int RooftopOracle::choose_hold(int* runway) const {
  for (size_t i = 0; i < good_.size(); ++i) {
    bool margin = i > 0 && good_[i - 1] == good_[i] - 1;
    if ((margin || good_.size() == 1) && runway_[i] >= kMinRunway) {
      if (runway) *runway = runway_[i];
      return good_[i];
    }
  }
  size_t best = 0;
  for (size_t i = 1; i < good_.size(); ++i)
    if (runway_[i] > runway_[best]) best = i;
  if (runway) *runway = runway_[best];
  return good_[best];
}

KeySet RooftopOracle::act(const GroundTruth& t, double game_time) {
  KeySet keys;
  const double s = t.scale > 0 ? t.scale : 1;
  double x = t.player_hitbox.x / s + t.camera_x;
  double y = (t.player_hitbox.y - t.shake_y) / s + t.camera_y;
  if (have_prev_ && std::abs(game_time - prev_t_ - kDt) < 1e-6) {
    // The position moved by the mean of the old and new speed (half/half integration).
    double v = (x - prev_x_) / kDt + acceleration(vx_) * kDt / 2;
    vx_ = std::clamp(v, 0.0, kMaxVx);
  }
  have_prev_ = true;
  prev_x_ = x;
  prev_y_ = y;
  prev_t_ = game_time;

  if (hold_left_ > 0) {
    --hold_left_;
    keys.set(Key::Jump, true);
    key_was_down_ = true;
    return keys;
  }
  bool grounded = t.player_state == "run" || t.player_state == "stumble";
  if (!grounded || key_was_down_) {
    key_was_down_ = false;
    return keys;
  }

  build_model(t, model_);
  Body b;
  b.x = x;
  b.y = y;
  b.vx = vx_;
  b.on_floor = true;
  b.jump = 0;
  for (const Block& k : model_.blocks)  // standing on a sinking roof: moving down with it
    if (k.vy > 0 && b.x + kHitW > k.x0 && b.x < k.x1 && std::abs(b.y + kHitH - k.y0) < 2) b.vy = k.vy;

  Rollout noj = rollout(model_, b, 0, 0, o_.horizon_ticks, false);
  if (noj.event == Event::None) return keys;

  const int holds = max_hold_ticks(vx_);
  // Waiting is fine while a jump later still lands with a runway left.
  auto exists_later = [&](int delay, bool clean) {
    int runway = 0;
    for (int h = 1; h <= holds; ++h)
      if (good_jump(b, delay, h, clean, &runway) && runway >= kMinRunway) return true;
    return false;
  };
  auto press = [&](int h) {
    hold_left_ = h - 1;
    key_was_down_ = true;
    keys.set(Key::Jump, true);
    return keys;
  };
  // A clean jump (no crate) that is still possible a little later: wait.
  if (exists_later(o_.margin_ticks, true)) return keys;
  good_.clear();
  runway_.clear();
  int runway = 0;
  for (int h = 1; h <= holds; ++h)
    if (good_jump(b, 0, h, true, &runway)) { good_.push_back(h); runway_.push_back(runway); }
  if (!good_.empty()) {
    int h = choose_hold(&runway);
    // Only crates ahead: hop over them unless the hop lands with no runway
    // left (a crate costs speed; a short runway can cost the run).
    if (noj.event == Event::Death || runway >= kMinRunway) return press(h);
  }
  if (noj.event != Event::Death) return keys;  // only crates ahead: run through them

  // Death ahead and no clean jump: accept crates.
  if (exists_later(o_.margin_ticks, false)) return keys;
  for (int h = 1; h <= holds; ++h)
    if (good_jump(b, 0, h, false, &runway)) { good_.push_back(h); runway_.push_back(runway); }
  if (!good_.empty()) return press(choose_hold(nullptr));
  // Nothing safe now: wait if something safe exists later, else jump hardest.
  for (int d = o_.margin_ticks + 1; d <= noj.tick; ++d)
    if (exists_later(d, false)) return keys;
  if (noj.tick <= 1) return press(holds);
  return keys;
}

}  // namespace star::run
