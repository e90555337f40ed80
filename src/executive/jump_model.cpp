#include "executive/jump_model.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "memory/method_store.h"

namespace star::executive {

double JumpModel::effective_hold(double press_s, double speed_px_s) const {
  double limit = press_cap_s;
  if (limit_s_per_px_s > 0) limit = std::min(limit, limit_s_per_px_s * std::max(0.0, speed_px_s));
  limit = std::max(0.0, limit);
  if (tick_s <= 0) return std::clamp(press_s, 0.0, limit);
  // The game counts a hold in whole ticks: a released key ends it at its last
  // tick, a limit at the last whole tick that does not pass it.
  if (press_s <= limit) return std::max(1.0, std::round(press_s / tick_s)) * tick_s;
  return std::max(1.0, std::floor(limit / tick_s + 1e-6)) * tick_s;
}

// The parabola's initial upward speed at release (the game integrates with half
// steps, so it differs a little from the rise speed during the hold).
static double launch_speed(const JumpModel& m, double hold) {
  if (hold <= m.early_s) return m.early_release_px_s > 0 ? m.early_release_px_s : m.early_rise_px_s;
  return m.release_px_s > 0 ? m.release_px_s : m.rise_px_s;
}

static double hold_height(const JumpModel& m, double t) {
  return t <= m.early_s ? m.early_rise_px_s * t : m.early_rise_px_s * m.early_s + m.rise_px_s * (t - m.early_s);
}

double JumpModel::height(double t, double hold) const {
  if (t <= hold) return hold_height(*this, t);
  const double y0 = hold_height(*this, hold);
  const double u = launch_speed(*this, hold);
  const double tau = t - hold;
  const double g = std::max(gravity_px_s2, 1e-6);
  const double t_term = max_fall_px_s > 0 ? (u + max_fall_px_s) / g : 1e30;
  if (tau <= t_term) return y0 + u * tau - 0.5 * g * tau * tau;
  return y0 + u * t_term - 0.5 * g * t_term * t_term - max_fall_px_s * (tau - t_term);
}

double JumpModel::apex(double hold) const {
  const double u = launch_speed(*this, hold);
  return hold_height(*this, hold) + u * u / (2 * std::max(gravity_px_s2, 1e-6));
}

double JumpModel::apex_time(double hold) const {
  return hold + launch_speed(*this, hold) / std::max(gravity_px_s2, 1e-6);
}

double JumpModel::height_under(double t, double hold, double cap) const {
  const double top = apex_time(hold);
  if (apex(hold) <= cap || t <= 0) return height(t, hold);
  double lo = 0, hi = top;  // height rises monotonically up to the apex
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (height(mid, hold) < cap ? lo : hi) = mid;
  }
  const double t_cap = hi;
  if (t <= t_cap) return height(t, hold);
  const double t_fall = std::max(t_cap, hold);
  if (t <= t_fall) return cap;
  const double g = std::max(gravity_px_s2, 1e-6);
  const double tau = t - t_fall;
  const double t_term = max_fall_px_s > 0 ? max_fall_px_s / g : 1e30;
  if (tau <= t_term) return cap - 0.5 * g * tau * tau;
  return cap - 0.5 * g * t_term * t_term - max_fall_px_s * (tau - t_term);
}

Json JumpModel::to_json() const {
  Json j;
  j["game"] = game;
  j["units"] = "frame pixels and seconds; heights up from take-off";
  j["gravity_px_s2"] = gravity_px_s2;
  j["rise_px_s"] = rise_px_s;
  j["early_rise_px_s"] = early_rise_px_s;
  j["early_s"] = early_s;
  j["max_fall_px_s"] = max_fall_px_s;
  j["release_px_s"] = release_px_s;
  j["early_release_px_s"] = early_release_px_s;
  j["press_cap_s"] = press_cap_s;
  j["limit_s_per_px_s"] = limit_s_per_px_s;
  j["tick_s"] = tick_s;
  j["height_vs_press"] = {height_vs_press[0], height_vs_press[1], height_vs_press[2]};
  j["height_vs_speed"] = {height_vs_speed[0], height_vs_speed[1]};
  j["jumps"] = jumps;
  j["rms_px"] = rms_px;
  return j;
}

Result<JumpModel> jump_model_from_json(const Json& j, const std::string& where) {
  JumpModel m;
  if (!j.is_object()) return Status::error(where + ": expected a JSON object with the jump model's parameters");
  auto num = [&](const char* k, double& out, bool positive) -> Status {
    if (!j.contains(k) || !j[k].is_number()) return Status::error(where + ": missing number '" + k + "'");
    out = j[k].get<double>();
    if (positive && !(out > 0)) return Status::error(where + ": '" + k + "' is " + std::to_string(out) + " (expected > 0)");
    return Status::ok();
  };
  Status s;
  if (!(s = num("gravity_px_s2", m.gravity_px_s2, true))) return s;
  if (!(s = num("rise_px_s", m.rise_px_s, true))) return s;
  if (!(s = num("early_rise_px_s", m.early_rise_px_s, true))) return s;
  if (!(s = num("early_s", m.early_s, false))) return s;
  if (!(s = num("max_fall_px_s", m.max_fall_px_s, true))) return s;
  if (!(s = num("press_cap_s", m.press_cap_s, true))) return s;
  if (m.press_cap_s > 0.35 + 1e-9)
    return Status::error(where + ": 'press_cap_s' is " + std::to_string(m.press_cap_s) + " (expected <= 0.35)");
  if (!(s = num("limit_s_per_px_s", m.limit_s_per_px_s, false))) return s;
  if (j.contains("tick_s") && j["tick_s"].is_number()) m.tick_s = j["tick_s"].get<double>();
  if (j.contains("release_px_s") && j["release_px_s"].is_number()) m.release_px_s = j["release_px_s"].get<double>();
  if (j.contains("early_release_px_s") && j["early_release_px_s"].is_number())
    m.early_release_px_s = j["early_release_px_s"].get<double>();
  if (j.contains("game") && j["game"].is_string()) m.game = j["game"].get<std::string>();
  if (j.contains("height_vs_press") && j["height_vs_press"].is_array() && j["height_vs_press"].size() == 3)
    for (int i = 0; i < 3; ++i) m.height_vs_press[i] = j["height_vs_press"][i].get<double>();
  if (j.contains("height_vs_speed") && j["height_vs_speed"].is_array() && j["height_vs_speed"].size() == 2)
    for (int i = 0; i < 2; ++i) m.height_vs_speed[i] = j["height_vs_speed"][i].get<double>();
  if (j.contains("jumps") && j["jumps"].is_number()) m.jumps = j["jumps"].get<int>();
  if (j.contains("rms_px") && j["rms_px"].is_number()) m.rms_px = j["rms_px"].get<double>();
  return m;
}

Result<JumpModel> load_jump_model(const std::string& path) {
  auto text = memory::read_text_file(path);
  if (!text) return text.status();
  Json j = Json::parse(*text, nullptr, false);
  if (j.is_discarded()) return Status::error(path + ": not valid JSON (expected a jump model)");
  return jump_model_from_json(j, path);
}

Status save_jump_model(const JumpModel& m, const std::string& path) {
  std::ofstream out(path);
  if (!out) return Status::error(path + ": cannot write the jump model");
  out << m.to_json().dump(2) << "\n";
  return out ? Status::ok() : Status::error(path + ": write failed");
}

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Least squares y = sum_k c_k x^k, k < order.
std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y, int order) {
  Eigen::MatrixXd a(x.size(), order);
  Eigen::VectorXd b(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    double p = 1;
    for (int k = 0; k < order; ++k) { a(i, k) = p; p *= x[i]; }
    b(i) = y[i];
  }
  Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + order);
}

}  // namespace

Result<JumpModel> fit_jump_model(const std::vector<JumpSample>& samples, double tick, const std::string& game) {
  if (samples.size() < 5) return Status::error("jump fit: " + std::to_string(samples.size()) + " jumps (expected >= 5)");
  JumpModel m;
  m.game = game;
  m.tick_s = tick;
  // Per jump: finite-difference velocities; the hold is the leading run of
  // non-decreasing upward velocity, free flight the part after it.
  struct Seg { size_t hold_end; double hold_s; };
  std::vector<Seg> seg(samples.size());
  std::vector<double> early_v, late_v, gravities, falls;
  std::vector<std::pair<double, double>> launches;  // (hold s, upward speed at release)
  for (size_t s = 0; s < samples.size(); ++s) {
    const auto& ty = samples[s].ty;
    if (ty.size() < 6) return Status::error("jump fit: jump " + std::to_string(s) + " has " +
                                            std::to_string(ty.size()) + " points (expected >= 6)");
    size_t k = 1;
    double prev_v = (ty[1].second - ty[0].second) / (ty[1].first - ty[0].first);
    while (k + 1 < ty.size()) {
      const double v = (ty[k + 1].second - ty[k].second) / (ty[k + 1].first - ty[k].first);
      // After release the upward speed drops by gravity * tick (40 px/s a tick here); 10 px/s absorbs noise.
      if (v < prev_v - 10.0) break;
      prev_v = v;
      ++k;
    }
    seg[s] = Seg{k, ty[k].first - ty[0].first};
    // Free flight: fit a parabola to the points after the hold, before terminal speed.
    std::vector<double> t, y;
    double vmin = 0;
    for (size_t i = k; i + 1 < ty.size(); ++i)
      vmin = std::min(vmin, (ty[i + 1].second - ty[i].second) / (ty[i + 1].first - ty[i].first));
    falls.push_back(-vmin);
    for (size_t i = k; i < ty.size(); ++i) {
      if (i + 1 < ty.size()) {
        const double v = (ty[i + 1].second - ty[i].second) / (ty[i + 1].first - ty[i].first);
        if (v < 0.98 * vmin && vmin < 0 && i > k) break;  // terminal speed reached (v close to vmin)
        if (std::fabs(v - vmin) < 1e-9 && vmin < 0 && i > k + 3) break;
      }
      t.push_back(ty[i].first);
      y.push_back(ty[i].second);
    }
    if (t.size() >= 4) {
      auto c = polyfit(t, y, 3);
      gravities.push_back(-2 * c[2]);
      const double tr = ty[k].first - ty[0].first;
      launches.emplace_back(tr, c[1] + 2 * c[2] * ty[k].first);
    }
    // Hold-phase speeds: the first steps and the steady part.
    for (size_t i = 0; i + 1 <= k && i + 1 < ty.size(); ++i) {
      const double v = (ty[i + 1].second - ty[i].second) / (ty[i + 1].first - ty[i].first);
      (i == 0 ? early_v : late_v).push_back(v);
    }
  }
  if (gravities.empty()) return Status::error("jump fit: no jump has a free-flight part to fit a parabola to");
  m.gravity_px_s2 = median(gravities);
  m.max_fall_px_s = *std::max_element(falls.begin(), falls.end());
  m.early_rise_px_s = median(early_v);
  // The steady rise speed is the top speed in holds: the largest mode of the late speeds.
  double vmax = late_v.empty() ? m.early_rise_px_s : *std::max_element(late_v.begin(), late_v.end());
  std::vector<double> top;
  for (double v : late_v) if (v >= 0.97 * vmax) top.push_back(v);
  m.rise_px_s = top.empty() ? m.early_rise_px_s : median(top);
  // The knee: intercept of the steady part, y = r0 + rise * t with r0 = (early - rise) * early_s.
  std::vector<double> r0;
  for (size_t s = 0; s < samples.size(); ++s)
    for (size_t i = 1; i <= seg[s].hold_end; ++i) {
      const auto& p = samples[s].ty[i];
      const auto& q = samples[s].ty[i - 1];
      const double v = (p.second - q.second) / (p.first - q.first);
      if (v >= 0.97 * vmax) r0.push_back(p.second - m.rise_px_s * (p.first - samples[s].ty[0].first));
    }
  if (!r0.empty() && m.rise_px_s > m.early_rise_px_s * 1.01)
    m.early_s = std::max(0.0, median(r0) / (m.early_rise_px_s - m.rise_px_s));
  {
    std::vector<double> late, early;
    for (auto [h, u] : launches) (h > m.early_s + 1e-9 ? late : early).push_back(u);
    m.release_px_s = late.empty() ? m.rise_px_s : median(late);
    m.early_release_px_s = early.empty() ? m.early_rise_px_s : median(early);
  }
  // Hold limits: holds that ended before the key was released were cut by the
  // speed limit (k * speed) or by the cap. The longest hold seen is the cap;
  // cut holds clearly below it were cut by speed: k by least squares through
  // the origin (h = k v), which averages out the rounding to whole ticks.
  double hmax = 0;
  for (size_t s = 0; s < samples.size(); ++s) hmax = std::max(hmax, seg[s].hold_s);
  double shv = 0, svv = 0;
  std::vector<double> capped;
  for (size_t s = 0; s < samples.size(); ++s) {
    const double h = seg[s].hold_s, press = samples[s].press_s, v = samples[s].speed_px_s;
    if (h >= press - 1.5 * tick) continue;  // the key was released first
    // A limit ends the hold at the last whole tick below it: on average half a tick early.
    if (h < hmax - 1.5 * tick && v > 0) { shv += (h + 0.5 * tick) * v; svv += v * v; }
    else capped.push_back(h);
  }
  if (svv > 0) m.limit_s_per_px_s = shv / svv;
  m.press_cap_s = std::min(0.35, capped.empty() ? hmax : median(capped));
  // The paper's relations.
  std::vector<double> hx, hy, sx, sy;
  for (size_t s = 0; s < samples.size(); ++s) {
    double apex = 0;
    for (const auto& p : samples[s].ty) apex = std::max(apex, p.second);
    hx.push_back(seg[s].hold_s);
    hy.push_back(apex);
    const bool full = samples[s].press_s >= m.press_cap_s - 0.5 * tick;
    if (full && seg[s].hold_s < m.press_cap_s - 1.5 * tick) { sx.push_back(samples[s].speed_px_s); sy.push_back(apex); }
  }
  auto c = polyfit(hx, hy, 3);
  for (int i = 0; i < 3; ++i) m.height_vs_press[i] = c[i];
  if (sx.size() >= 2) {
    auto d = polyfit(sx, sy, 2);
    m.height_vs_speed[0] = d[0];
    m.height_vs_speed[1] = d[1];
  }
  // How well the whole model reproduces the logged trajectories.
  double se = 0;
  size_t n = 0;
  for (const auto& smp : samples) {
    const double hold = m.effective_hold(smp.press_s, smp.speed_px_s);
    const double t0 = smp.ty[0].first;
    for (const auto& p : smp.ty) {
      if (p.second < -1) break;  // below take-off: landed on something lower
      const double e = m.height(p.first - t0, hold) - p.second;
      se += e * e;
      ++n;
    }
  }
  m.rms_px = n ? std::sqrt(se / n) : 0;
  m.jumps = static_cast<int>(samples.size());
  return m;
}

JumpPlan plan_jump(const JumpModel& m, const JumpQuery& q) {
  JumpPlan plan;
  const double v = std::max(q.speed_px_s, 1.0);
  const double shift = v * q.latency_s;  // where the runner is when the key lands
  const double front = q.front_x + shift, back = q.back_x + shift;
  if (q.target == JumpQuery::Target::Gap && back > q.x0 + q.ledge_px) {
    plan.reason = "past the edge";
    return plan;
  }
  const double need = (q.ground_y - q.top_y) + q.clearance_px;  // height to hold over the target
  const double longest = m.effective_hold(m.press_cap_s, v);
  const double biggest_press = std::min(std::max(longest, m.press_cap_s), 0.35);  // the key time of the biggest jump
  // The last moment: for a gap, when the runner's back is about to leave the
  // roof (its end plus the ledge the game lets one run on); for an obstacle,
  // when its front is about to meet it. A gap only gets easier the later one
  // takes off, so a program that waits (comfort 0) jumps there.
  const double dist = q.target == JumpQuery::Target::Gap ? (q.x0 + q.ledge_px) - back : q.x0 - front;
  const bool last_chance = dist <= v * q.lead_s;
  // Under a ceiling (a hallway) the head must stay below it until the back is out.
  const double over_room = std::isnan(q.over_ceiling_y) ? 1e30 : (q.ground_y - q.over_ceiling_y) - q.runner_h - q.clearance_px;
  const double t_out = std::isnan(q.over_ceiling_y) ? -1.0 : (q.over_ceiling_end_x - back) / v;
  auto bonks = [&](double hold) {
    if (t_out <= 0) return false;
    const double t_top = m.apex_time(hold);
    return m.height(std::min(t_top, t_out), hold) > over_room;  // it rises until its apex
  };
  if (q.target == JumpQuery::Target::Gap && q.top_unseen) {
    // A wall whose top is out of view: the most height at it is the biggest
    // jump reaching it at its apex; later the runner meets it lower.
    const double t_wall = (q.x1 - front) / v;
    if ((t_wall <= m.apex_time(longest) + q.decide_s && !bonks(longest)) || last_chance) {
      plan.jump = true;
      plan.press_s = biggest_press;
      plan.reason = "a wall up out of view: biggest jump, apex at it";
    } else {
      plan.reason = "a wall up out of view: later";
    }
    return plan;
  }
  // Over which times must the runner be above `need`?
  double ta, tb;
  if (q.target == JumpQuery::Target::Gap) {
    ta = tb = (q.x1 - front) / v;  // the front meets the next roof's wall
  } else {
    ta = (q.x0 - front) / v;       // front reaches the obstacle
    tb = (q.x1 - back) / v;        // back leaves it
  }
  ta = std::max(ta, 0.0);
  // Under a ceiling the head must stay below it as the front goes in.
  const double headroom = std::isnan(q.ceiling_y) ? 1e30 : (q.ground_y - q.ceiling_y) - q.runner_h - q.clearance_px;
  // A hop over a crate under a ceiling may meet it: flown capped there (the
  // physical room: the head, no clearance), not refused.
  const bool capped = q.bump_ok && q.target == JumpQuery::Target::Obstacle && !q.deadly && t_out > 0;
  const double cap = over_room + q.clearance_px;
  auto h = [&](double t, double hold) { return capped ? m.height_under(t, hold, cap) : m.height(t, hold); };
  auto clears = [&](double hold) {
    if (!capped && bonks(hold)) return false;
    if (tb < 0) return true;
    if (h(ta, hold) > headroom) return false;
    for (double t = ta; t <= tb + 1e-9; t += q.tick_s * 0.5)
      if (h(t, hold) < need) return false;
    return h(tb, hold) >= need;
  };
  // A lower roof may be reached by running off the edge without a jump: the
  // shortest flight there is, so the landing leaves the most roof ahead.
  if (q.target == JumpQuery::Target::Gap && need < 0) {
    const double g = std::max(m.gravity_px_s2, 1e-6);
    const double t_term = m.max_fall_px_s > 0 ? m.max_fall_px_s / g : 1e30;
    // The fall starts when the back leaves the ledge, not now.
    const double t0 = std::max(0.0, (q.x0 + q.ledge_px - back) / v);
    const double tf = std::max(0.0, tb - t0);
    const double drop = tf <= t_term ? 0.5 * g * tf * tf : 0.5 * g * t_term * t_term + m.max_fall_px_s * (tf - t_term);
    if (-drop >= need) {
      plan.reachable = true;
      plan.reason = "runs off the edge: falls onto it";
      return plan;
    }
  }
  // The crates of land_crate_x0/x1 (nearest first): the first one the back
  // has not passed at t (-1: none), and whether a landing at t leaves
  // land_runway_s of run before crate i.
  auto first_unpassed = [&](double t) {
    const int n = std::min(q.land_crates, JumpQuery::kMaxLandCrates);
    for (int i = 0; i < n; ++i)
      if (back + v * t < q.land_crate_x1[i]) return i;
    return -1;
  };
  auto runway_before = [&](double t, int i) { return front + v * (t + q.land_runway_s) <= q.land_crate_x0[i]; };
  // After a gap: down past a crate on the next roof, or with runway before it.
  // After an obstacle: landed on its roof before the back leaves the roof's
  // end, or high enough to clear the next roof.
  auto lands_safely = [&](double hold) {
    if (q.target == JumpQuery::Target::Gap) {
      if (q.land_crates <= 0) return true;
      if (!std::isnan(q.land_head_min_y) && q.ground_y - m.height(ta, hold) - q.runner_h < q.land_head_min_y) return false;
      // Where it comes down on the next roof: the first time past the wall
      // at which it is no higher than that roof's top.
      const double land_h = q.ground_y - q.top_y;
      double t = std::max(tb, 0.0);
      while (t < 5 && m.height(t, hold) > land_h) t += q.tick_s * 0.5;
      // The first crate the back has not passed needs the runway before it.
      if (const int i = first_unpassed(t); i >= 0) return runway_before(t, i);
      return std::isnan(q.land_end_x) || front + v * t <= q.land_end_x;
    }
    if (!std::isfinite(q.land_x_max)) return true;
    const double t_edge = (q.land_x_max - back) / v;
    if (t_edge <= 0) return true;
    // Landed by then (on a roof that may be sinking away from under the runner).
    const double t_land = t_edge - q.land_margin_s;
    const double sink = std::max(0.0, q.sink_px_s);
    if (t_land > hold && m.height(t_land, hold) <= -sink * t_land) return true;
    if (std::isnan(q.next_x1) || std::isnan(q.next_top_y)) return false;
    const double t1 = std::max(0.0, (q.next_x1 - front) / v);
    return h(t1, hold) >= (q.ground_y - q.next_top_y) + q.clearance_px;
  };
  // After an obstacle, the crates behind it on the same roof (nearest
  // first): the hop comes down with runway before the first it has not
  // passed, or past them all. A press that does not is kept only as the
  // fallback (a hop that lands on the next crate costs no more than running
  // into this one).
  auto clear_of_next = [&](double hold) {
    if (q.target != JumpQuery::Target::Obstacle || q.land_crates <= 0) return true;
    // The flight is above the roof from take-off to the landing (a capped
    // hop may come down before the uncapped apex time).
    double t = q.tick_s * 0.5;
    while (t < 5 && h(t, hold) > 0) t += q.tick_s * 0.5;
    const int i = first_unpassed(t);
    return i < 0 || runway_before(t, i);
  };
  double best = -1, best_unsafe = -1, best_landed = -1;
  auto consider = [&](double d) {
    if (!clears(d)) return;
    if (best_unsafe < 0) best_unsafe = d;
    if (!lands_safely(d)) return;
    if (best_landed < 0) best_landed = d;
    if (clear_of_next(d)) best = d;
  };
  for (double d = q.tick_s; d <= longest + 1e-9 && best < 0; d += q.tick_s) consider(d);
  if (best < 0 && longest > 0) consider(longest);
  if (best < 0) best = best_landed;
  plan.reachable = best > 0;
  const bool hurry = q.target == JumpQuery::Target::Gap &&
                     (q.hurry || (q.hurry_sink_px_s > 0 && q.sink_px_s > q.hurry_sink_px_s));
  const double comfort = hurry ? 1.0 : q.comfort;
  if (plan.reachable) {
    if (best <= comfort * longest + 1e-9 || last_chance) {
      plan.jump = true;
      plan.press_s = std::min(best, 0.35);
      plan.reason = last_chance ? "clears it: last moment" : "clears it";
    } else {
      plan.reason = "reachable only with a long press: later";
    }
    if (!plan.jump && q.decide_s > 0) {
      // Would it still be reachable at the next decision? (Farther along, and
      // from a ground that has sunk meanwhile.)
      JumpQuery later = q;
      later.front_x += v * q.decide_s;
      later.back_x += v * q.decide_s;
      later.ground_y += std::max(0.0, q.sink_px_s) * q.decide_s;
      if (q.target == JumpQuery::Target::Obstacle) later.top_y += std::max(0.0, q.sink_px_s) * q.decide_s;  // it sinks too
      later.decide_s = 0;
      if (!plan_jump(m, later).reachable) {
        plan.jump = true;
        plan.press_s = std::min(best, 0.35);
        plan.reason = "clears it: the last moment it does";
      }
    }
    return plan;
  }
  if (last_chance && q.target == JumpQuery::Target::Obstacle && !q.deadly) {
    plan.reason = "no safe jump over it: runs into it";
  } else if (last_chance && best_unsafe > 0) {
    plan.jump = true;  // over a bomb, then maybe into the gap: the only chance
    plan.press_s = std::min(best_unsafe, 0.35);
    plan.reason = "clears it, not what follows: last moment";
  } else if (last_chance) {
    plan.jump = true;
    plan.press_s = biggest_press;
    plan.reason = "too close: biggest jump";
  } else {
    plan.reason = "too far: later";
  }
  return plan;
}

}  // namespace star::executive
