#include "executive/curve_platforms.h"

#include <algorithm>
#include <cmath>

namespace star::executive {

bool Surface::y_at(float px, float* py) const {
  if (n < 2 || px < x[0] || px > x[n - 1]) return false;
  int i = 0;
  while (i + 2 < n && x[i + 1] < px) ++i;
  const float span = x[i + 1] - x[i];
  const float u = span > 0 ? (px - x[i]) / span : 0;
  *py = y[i] + u * (y[i + 1] - y[i]);
  return true;
}

void chain_surfaces(const std::vector<vision::LineSegment>& lines, const SurfaceDef& def, SurfaceSet& out) {
  out.n = 0;
  SurfaceSet tmp;
  for (const auto& l : lines) {
    if (l.x2 <= l.x1) continue;
    if (std::fabs(l.y2 - l.y1) > def.max_slope * (l.x2 - l.x1)) continue;  // a wall: the surfaces on both sides part
    // Continue the chain whose last point is where this segment starts.
    Surface* c = nullptr;
    for (int i = 0; i < tmp.n && !c; ++i) {
      Surface& s = tmp.s[i];
      if (std::fabs(s.x[s.n - 1] - l.x1) <= def.join_px && std::fabs(s.y[s.n - 1] - l.y1) <= def.join_px &&
          s.n < Surface::kMaxPoints)
        c = &s;
    }
    if (c) {
      c->x[c->n] = l.x2;
      c->y[c->n] = l.y2;
      ++c->n;
      continue;
    }
    if (tmp.n >= SurfaceSet::kMax) continue;
    Surface& s = tmp.s[tmp.n++];
    s.n = 2;
    s.x[0] = l.x1; s.y[0] = l.y1;
    s.x[1] = l.x2; s.y[1] = l.y2;
  }
  for (int i = 0; i < tmp.n; ++i)
    if (tmp.s[i].x1() - tmp.s[i].x0() >= def.min_length_px) out.s[out.n++] = tmp.s[i];
  std::sort(out.s, out.s + out.n, [](const Surface& a, const Surface& b) { return a.x0() < b.x0(); });
}

int surface_below(const SurfaceSet& set, float x, float y, float tol_px) {
  int best = -1;
  float best_y = 1e9f;
  for (int i = 0; i < set.n; ++i) {
    float t;
    if (set.s[i].y_at(x, &t) && t >= y - tol_px && t < best_y) { best_y = t; best = i; }
  }
  return best;
}

double zoom_at(const JumpModel& m, double v) {
  const double full = m.apex(m.effective_hold(m.press_cap_s, v));
  if (m.height_vs_speed[1] == 0 || full <= 0) return 1.0;
  return std::clamp((m.height_vs_speed[0] + m.height_vs_speed[1] * v) / full, 0.3, 1.5);
}

FlightModel flight_model(const JumpModel& m, double v, double float_fall, double hold_max_s) {
  const double z = zoom_at(m, v);
  FlightModel f;
  f.gravity = m.gravity_px_s2 * z;
  f.max_fall = m.max_fall_px_s * z;
  f.rise = m.rise_px_s * z;
  f.release = (m.release_px_s > 0 ? m.release_px_s : m.rise_px_s) * z;
  f.rise_cap_s = m.press_cap_s;
  f.float_fall = float_fall * z;
  f.hold_max_s = hold_max_s;
  return f;
}

Landing predict_flight(const FlightModel& m, const FlightQuery& q, const SurfaceSet& set) {
  constexpr double dt = 1.0 / 60;
  Landing r;
  double x = q.x, y = q.feet_y, vy = q.vy, t_press = q.press_t;
  bool released = !q.hold;
  if (released && t_press >= 0 && t_press < m.rise_cap_s) vy = -m.release;  // the parabola starts here
  for (double t = 0; t < q.horizon_s; t += dt) {
    if (!released && t_press >= 0 && t_press < m.rise_cap_s) vy = -m.rise;
    else if (!released && t_press >= 0 && t_press < m.hold_max_s) vy = std::min(vy + m.gravity * dt, m.float_fall);
    else vy = std::min(vy + m.gravity * dt, m.max_fall);
    if (t_press >= 0) t_press += dt;
    const double ny = y + vy * dt, nx = x + q.speed_px_s * dt;
    for (int i = 0; i < set.n; ++i) {
      float top, top0;
      if (!set.s[i].y_at(static_cast<float>(nx), &top)) continue;
      const bool had = set.s[i].y_at(static_cast<float>(x), &top0);
      // Landing: from above the top to on or below it, moving down.
      if (vy >= 0 && ny >= top && y <= (had ? top0 : top) + q.clearance_px) {
        r.kind = Landing::Kind::Lands;
        r.surface = i;
        r.t = t + dt;
        r.x = nx;
        r.run_left_px = set.s[i].x1() - nx;
        r.feet_y = top;
        return r;
      }
      // The middle of the body below the top: into the platform's side.
      const double mid = ny - q.body_h * 0.5;
      if (mid > top + q.clearance_px && mid < top + q.rock_px && (!had || y - q.body_h * 0.5 <= top0 + q.clearance_px)) {
        r.kind = Landing::Kind::Wall;
        r.surface = i;
        r.t = t + dt;
        r.x = nx;
        r.feet_y = ny;
        return r;
      }
    }
    x = nx;
    y = ny;
    if (y > q.frame_h + q.body_h) { r.kind = Landing::Kind::Falls; r.t = t; r.x = x; r.feet_y = y; return r; }
    if (x > q.frame_w) { r.kind = Landing::Kind::Unknown; r.t = t; r.x = x; r.feet_y = y; return r; }
  }
  r.kind = Landing::Kind::Unknown;
  r.x = x;
  r.feet_y = y;
  return r;
}

}  // namespace star::executive

namespace star::executive {

namespace {
constexpr float kNone = -1e9f;
// The highest top per column (y down: the smallest y), kNone where none.
void profile(const std::vector<vision::LineSegment>& lines, int w, float* out) {
  for (int x = 0; x < w; ++x) out[x] = kNone;
  for (const auto& l : lines) {
    const int a = std::max(0, static_cast<int>(std::ceil(l.x1))), b = std::min(w - 1, static_cast<int>(std::floor(l.x2)));
    for (int x = a; x <= b; ++x) {
      const float u = l.x2 > l.x1 ? (x - l.x1) / (l.x2 - l.x1) : 0;
      const float y = l.y1 + u * (l.y2 - l.y1);
      if (out[x] == kNone || y < out[x]) out[x] = y;
    }
  }
}
}  // namespace

ProfileShift profile_shift(const std::vector<vision::LineSegment>& cur, const std::vector<vision::LineSegment>& prev,
                           int w, float max_dx_px, std::vector<float>& scratch, float skip_x0, float skip_x1) {
  ProfileShift r;
  const int maxd = std::max(1, static_cast<int>(max_dx_px));
  scratch.resize(static_cast<size_t>(3 * w + maxd + 1));
  float* pc = scratch.data();
  float* pp = pc + w;
  float* cost = pp + w;
  float* diffs = cost + maxd + 1;
  profile(cur, w, pc);
  profile(prev, w, pp);
  for (int x = std::max(0, static_cast<int>(skip_x0)); x < w && x <= skip_x1; ++x) pc[x] = pp[x] = kNone;
  constexpr float kMiss = 12;  // cost of a column seen in one profile only (an edge moved)
  bool informative = false;
  for (int d = 0; d <= maxd; ++d) {
    // Now at x was at x + d: compare pc[x] with pp[x + d] over x in [0, w - d).
    // The vertical offset: the median difference (robust to a blob seen in one frame only).
    double sum = 0, off = 0;
    int both = 0, n = 0;
    for (int x = 0; x + d < w; x += 2)
      if (pc[x] != kNone && pp[x + d] != kNone) diffs[both++] = pc[x] - pp[x + d];
    if (both) {
      std::nth_element(diffs, diffs + both / 2, diffs + both);
      off = diffs[both / 2];
    }
    for (int x = 0; x + d < w; x += 2) {
      const bool a = pc[x] != kNone, b = pp[x + d] != kNone;
      if (!a && !b) continue;
      ++n;
      if (a && b) sum += std::min(kMiss, std::fabs(static_cast<float>(pc[x] - pp[x + d] - off)));
      else { sum += kMiss; informative = true; }
    }
    cost[d] = n > 0 ? static_cast<float>(sum / n) : 1e9f;
  }
  int best = 0;
  for (int d = 1; d <= maxd; ++d)
    if (cost[d] < cost[best]) best = d;
  // Ambiguity: the best cost elsewhere (outside the best's basin of +-3 px).
  float other = 1e9f;
  for (int d = 0; d <= maxd; ++d)
    if (std::abs(d - best) > 3) other = std::min(other, cost[d]);
  r.score = cost[best];
  r.contrast = other - cost[best];
  float sub = static_cast<float>(best);
  if (best > 0 && best < maxd) {
    const float a = cost[best - 1], b = cost[best], c = cost[best + 1], den = a - 2 * b + c;
    if (den > 1e-6f) sub += 0.5f * (a - c) / den;
  }
  r.dx = -sub;
  r.valid = informative && cost[best] < 1e8f;
  return r;
}

}  // namespace star::executive

namespace star::executive {

ProfileShift ends_shift(const std::vector<vision::LineSegment>& cur, const std::vector<vision::LineSegment>& prev,
                        int w, float min_dx_px, float max_dx_px, float max_dy_px, std::vector<float>& scratch, float skip_x0,
                        float skip_x1) {
  ProfileShift r;
  SurfaceSet a, b;
  SurfaceDef def;
  def.min_length_px = 24;
  chain_surfaces(cur, def, a);
  chain_surfaces(prev, def, b);
  const int bins = std::max(2, static_cast<int>(max_dx_px / 2) + 2);
  scratch.assign(static_cast<size_t>(2 * bins), 0.0f);
  float* votes = scratch.data();
  float* sums = votes + bins;
  auto pair = [&](float xc, float yc, float xp, float yp) {
    const float d = xp - xc;
    if (d < min_dx_px || d > max_dx_px || std::fabs(yc - yp) > max_dy_px) return;
    if ((xc >= skip_x0 && xc <= skip_x1) || (xp >= skip_x0 && xp <= skip_x1)) return;  // the player's own blob
    const int bin = static_cast<int>(d / 2);
    votes[bin] += 1;
    sums[bin] += d;
  };
  const float in0 = 4, in1 = static_cast<float>(w) - 5;
  for (int i = 0; i < a.n; ++i)
    for (int j = 0; j < b.n; ++j) {
      const Surface& s = a.s[i];
      const Surface& p = b.s[j];
      if (s.x0() > in0 && p.x0() > in0) pair(s.x0(), s.y[0], p.x0(), p.y[0]);
      if (s.x1() < in1 && p.x1() < in1) pair(s.x1(), s.y[s.n - 1], p.x1(), p.y[p.n - 1]);
    }
  int best = -1;
  float best_v = 0, second = 0;
  for (int k = 0; k < bins; ++k) {
    const float v = votes[k] + 0.5f * ((k > 0 ? votes[k - 1] : 0) + (k + 1 < bins ? votes[k + 1] : 0));
    if (v > best_v) { second = best_v; best_v = v; best = k; }
    else if (v > second) second = v;
  }
  if (best < 0) return r;
  float n = 0, sum = 0;
  for (int k = std::max(0, best - 1); k <= std::min(bins - 1, best + 1); ++k) { n += votes[k]; sum += sums[k]; }
  r.valid = n > 0;
  r.dx = n > 0 ? -sum / n : 0;
  r.score = best_v;
  r.contrast = best_v - second;
  return r;
}

}  // namespace star::executive
