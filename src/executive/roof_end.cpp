#include "executive/roof_end.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace star::executive {
namespace {
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// This frame's move of a reading is steady: as the frame before's, within
// 2.5 px, and leftward at `min_share` to 1.3 of the scroll (NaNs: not).
bool steady_step(float step, float prev_step, float scroll_dx, float min_share) {
  return min_share > 0 && std::fabs(step - prev_step) <= 2.5f && step <= min_share * scroll_dx &&
         step >= 1.3f * scroll_dx;
}

}  // namespace

bool wall_line(const vision::LineSegment& l, float min_px, float max_dx_px) {
  return std::fabs(l.x2 - l.x1) <= max_dx_px && std::fabs(l.y2 - l.y1) >= min_px;
}

float edge_y_at(const vision::LineSegment& l, float x) {
  const float dx = l.x2 - l.x1;
  if (dx <= 0) return l.y1;
  return l.y1 + (l.y2 - l.y1) * std::clamp((x - l.x1) / dx, 0.0f, 1.0f);
}

void set_end_x(vision::LineSegment& e, float x) {
  e.y2 = e.y1 + (e.y2 - e.y1) * (x - e.x1) / std::max(1.0f, e.x2 - e.x1);
  e.x2 = x;
}

void mark_slower_lines(const std::vector<vision::LineSegment>& lines, const std::vector<vision::LineSegment>& before,
                       float move, std::vector<uint8_t>& slower) {
  slower.assign(lines.size(), 0);
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto& l = lines[i];
    if (l.x1 <= 4.0f) continue;  // clipped by the frame: no real end
    float best = kNaNf;
    for (const auto& b : before) {
      if (b.x1 <= 4.0f || std::fabs(b.y1 - l.y1) > 3.0f || std::fabs(b.y2 - l.y2) > 3.0f) continue;
      const float m = b.x1 - l.x1;
      if (m < -2.0f || m > 1.5f * move + 3.0f) continue;
      if (std::isnan(best) || std::fabs(m - move) < std::fabs(best - move)) best = m;
    }
    if (!std::isnan(best) && best < 0.75f * move - 1.5f) slower[i] = 1;
  }
}

void cut_at_left_walls(const std::vector<vision::LineSegment>& lines, std::vector<uint8_t>& slower,
                       std::vector<vision::LineSegment>& out, float drop_px) {
  out.assign(lines.begin(), lines.end());
  for (size_t i = 0; i < lines.size() && i < slower.size(); ++i) {
    const auto& l = lines[i];
    if (!slower[i] || l.x2 - l.x1 < 40.0f || std::fabs(l.y2 - l.y1) > 0.1f * (l.x2 - l.x1)) continue;
    float cut = kNaNf;
    for (const auto& w : lines) {
      if (!wall_line(w, 0.0f)) continue;
      const float x = 0.5f * (w.x1 + w.x2), y = edge_y_at(l, x);
      if (x <= l.x1 + 2.0f || x >= l.x2 - 40.0f) continue;
      if (std::min(w.y1, w.y2) > y + 4.0f || std::max(w.y1, w.y2) < y + drop_px) continue;
      if (std::isnan(cut) || x < cut) cut = x;
    }
    if (std::isnan(cut)) continue;
    out[i].y1 = edge_y_at(l, cut);
    out[i].x1 = cut;
    slower[i] = 0;
  }
}

void carry_platform(memory::PlatformEstimate& now, const memory::PlatformEstimate& before, int& carried,
                    int max_frames, float scroll_dx) {
  if (now.found) {
    carried = 0;
    return;
  }
  if (!before.found || carried >= max_frames) return;
  now = before;
  now.edge.x1 += scroll_dx;
  now.edge.x2 += scroll_dx;
  ++carried;
}

void extend_end_to_band(memory::SceneEstimate& s, const std::vector<vision::LineSegment>& lines,
                        const RoofEndDef& def) {
  if (def.gate_px <= 0 || !s.current.found || s.current.extends_past_right) return;
  const float y = edge_y_at(s.current.edge, s.runner_x);
  for (const auto& l : lines) {
    if (l.x1 > s.runner_x + 16.0f || l.x2 <= s.current.edge.x2 || std::fabs(l.y2 - l.y1) > 4.0f) continue;
    if (std::fabs(edge_y_at(l, s.runner_x) - y) > 6.0f) continue;
    if (l.x2 >= static_cast<float>(def.frame_width) - 4.0f) continue;  // runs off the frame: not this roof's end
    set_end_x(s.current.edge, l.x2);
  }
}

void gate_end(memory::SceneEstimate& s, const memory::PlatformEstimate& before, bool scroll_locked, float scroll_dx,
              const RoofEndDef& def) {
  const float seen_end = s.current.found ? s.current.edge.x2 : kNaNf;
  const int held = s.current_end_held;  // frames the overruled end has been seen so
  s.current_end_held = 0;
  if (def.gate_px > 0 && scroll_locked && s.current.found && before.found && !s.current.extends_past_right &&
      !before.extends_past_right && s.current.edge.x1 < before.edge.x2 + scroll_dx - 8.0f) {  // the same roof, not the next
    const float predicted = before.edge.x2 + scroll_dx;
    // The same height: at the end for the far rule, under the runner for the
    // near one (a short piece's slope, carried to a far end, moves its y there).
    const float hold = s.end_hold_x + scroll_dx;  // NaN: none
    const bool held_there = def.trust_hold_px > 0 && std::fabs(s.current.edge.x2 - hold) <= def.trust_hold_px;
    const bool far = std::fabs(s.current.edge.y2 - before.edge.y2) <= 6.0f && s.current.edge.x2 > predicted + def.gate_px &&
                     !held_there;
    const bool near = def.near_gate_px > 0 && s.current.edge.x2 < predicted - def.near_gate_px && predicted > s.runner_x &&
                      std::fabs(edge_y_at(s.current.edge, s.runner_x) - edge_y_at(before.edge, s.runner_x)) <= 6.0f;
    if (far || near) {
      const float step = seen_end - s.current_end_seen;
      const bool with_scroll =
          std::fabs(step - scroll_dx) <= 2.5f || steady_step(step, s.current_end_step, scroll_dx, def.steady_min_share);
      s.current_end_held = with_scroll ? held + 1 : 0;
      if (s.current_end_held < def.confirm_frames)
        set_end_x(s.current.edge, std::max(predicted, s.current.edge.x1 + 1.0f));
    }
  }
  s.current_end_step = seen_end - s.current_end_seen;
  s.current_end_seen = seen_end;
}

void keep_current_roof(memory::SceneEstimate& s, const memory::PlatformEstimate& before, float feet_y,
                       float scroll_dx, float ledge_px, float height_tol_px) {
  if (!s.current.found || !before.found || before.extends_past_right) return;
  if (before.edge.x2 + scroll_dx < s.runner_x - ledge_px) return;  // its end has passed: a new roof
  const float now_y = edge_y_at(s.current.edge, s.runner_x), was_y = edge_y_at(before.edge, s.runner_x);
  if (std::fabs(now_y - was_y) <= height_tol_px) return;
  if (std::fabs(now_y - feet_y) <= std::fabs(was_y - feet_y)) return;  // nearer the feet: the last one was wrong
  s.current.found = false;
}

void next_past_end(memory::SceneEstimate& s, float tol_px) {
  if (!s.next.found || !s.current.found || s.current.extends_past_right) return;
  if (s.next.edge.x1 < s.current.edge.x2 - tol_px) s.next = memory::PlatformEstimate{};
}

float wall_near(const std::vector<vision::LineSegment>& lines, float x, float top, float x_lo, float x_hi) {
  float wall = kNaNf;
  for (const auto& l : lines) {
    if (!wall_line(l, 30.0f)) continue;
    const float wx = 0.5f * (l.x1 + l.x2);
    if (std::min(l.y1, l.y2) > top + 6.0f || std::max(l.y1, l.y2) < top + 30.0f) continue;  // crosses the roof's height
    if (wx < x_lo || wx > x_hi) continue;
    if (std::isnan(wall) || std::fabs(wx - x) < std::fabs(wall - x)) wall = wx;
  }
  return wall;
}

float tall_wall_ahead(const std::vector<vision::LineSegment>& lines, float x_lo, float x_hi, float top_max_y) {
  float wall = kNaNf;
  for (const auto& l : lines) {
    if (!wall_line(l, 30.0f) || std::min(l.y1, l.y2) > top_max_y) continue;
    const float wx = 0.5f * (l.x1 + l.x2);
    if (wx >= x_lo && wx <= x_hi && (std::isnan(wall) || wx < wall)) wall = wx;
  }
  return wall;
}

// The lowest hallway (3 tiles: 77 prepared px) less a margin; a shorter
// edge rising from a roof's start is a prop or a skyline building's edge
// (pixel agent, seed 2008: a 32 px "hallway" no jump fitted under).
constexpr float kMinHallPx = 60.0f;
constexpr int kHallFrames = 3;

float window_above(const std::vector<vision::LineSegment>& lines, float x, float top) {
  float best = kNaNf;
  for (const auto& l : lines) {
    if (!wall_line(l, kMinHallPx)) continue;
    const float lo = std::max(l.y1, l.y2), hi = std::min(l.y1, l.y2);
    if (std::fabs(0.5f * (l.x1 + l.x2) - x) > 8.0f || std::fabs(lo - top) > 6.0f) continue;
    if (std::isnan(best) || hi > best) best = hi;  // the lowest ceiling: the safe reading
  }
  return best;
}

void track_hall(memory::SceneEstimate& s, float scroll_dx) {
  if (!std::isnan(s.hall_start_x)) s.hall_start_x += scroll_dx;
  if (!std::isnan(s.hall_end_x)) s.hall_end_x += scroll_dx;
  if (!std::isnan(s.hall_seen_x)) s.hall_seen_x += scroll_dx;
  bool seen = false;
  if (s.next.found && (s.next.has_ceiling || !std::isnan(s.next.window_top_y))) {
    // The ceiling seen, else the window's top: the lowest the ceiling can be.
    const float px = edge_y_at(s.next.edge, s.next.edge.x1) - (s.next.has_ceiling ? s.next.ceiling_y : s.next.window_top_y);
    if (px >= kMinHallPx) {
      seen = true;
      // Over kHallFrames frames in a row at the same start (one frame's
      // skyline edge above a roof is no hallway: pixel agent, seed 2025).
      const bool same = !std::isnan(s.hall_seen_x) && std::fabs(s.next.edge.x1 - s.hall_seen_x) < 12.0f;
      s.hall_seen_n = same ? s.hall_seen_n + 1 : 1;
      s.hall_seen_x = s.next.edge.x1;
      if (s.hall_seen_n >= kHallFrames && !s.in_hall) {
        s.hall_start_x = s.next.edge.x1;
        s.hall_px = px;
        s.hall_end_x = kNaNf;
      }
    }
  }
  if (!seen) s.hall_seen_n = 0;
  const bool was_in = s.in_hall;
  s.in_hall = false;
  if (std::isnan(s.hall_start_x) || !s.runner_known) return;
  // In it: its floor is the roof under the runner, whose end (once seen) is
  // the hallway's end, carried with the scroll from then on.
  const bool floor = s.current.found && s.hall_start_x <= s.runner_x;
  if (floor && !s.current.extends_past_right && s.current.edge.x2 > s.runner_x &&
      (was_in || std::isnan(s.hall_end_x)))
    s.hall_end_x = s.current.edge.x2;
  if (!std::isnan(s.hall_end_x) && s.hall_end_x < s.runner_x - 24.0f) {  // out at its end
    s.hall_start_x = s.hall_px = s.hall_end_x = kNaNf;
    return;
  }
  s.in_hall = floor || (was_in && std::isnan(s.hall_end_x));
}

void end_at_wall(memory::SceneEstimate& s, const memory::PlatformEstimate& before,
                 const std::vector<vision::LineSegment>& lines, float scroll_dx, const RoofEndDef& def) {
  if (def.wall_tol_px <= 0 || !(s.current.found || (before.found && !before.extends_past_right))) return;
  const bool seen = s.current.found;
  const memory::PlatformEstimate& base = seen ? s.current : before;
  if (base.extends_past_right) return;
  const float shift = seen ? 0.0f : scroll_dx;
  const float end = base.edge.x2 + shift, top = base.edge.y2;
  const float wall = wall_near(lines, end, top, end - def.wall_tol_px, end + (seen ? 4.0f : def.wall_tol_px));
  if (std::isnan(wall) || wall <= s.runner_x - 24.0f) return;
  if (!seen) {
    s.current = before;
    s.current.edge.x1 += scroll_dx;
    s.current.edge.x2 += scroll_dx;
    s.current_carried = 0;
  }
  s.current.edge.x2 = std::max(wall, s.current.edge.x1 + 1.0f);
}

void hold_end_with_world(memory::SceneEstimate& s, float raw, float raw_top, const std::vector<vision::LineSegment>& lines,
                         float scroll_dx, const RoofEndDef& def) {
  if (def.hold_tol_px <= 0) return;
  // A reading that moves steadily, at a plausible share of the scroll, moves
  // with the world even when the tracked speed does not (it lags a slowing
  // playfield): it carries the hold then, and after 3 such frames it may move
  // the hold farther too (a skyline edge at 0.4 of the scroll never does).
  const float step = raw - s.end_read_x;
  const bool steady_now = steady_step(step, s.end_read_step, scroll_dx, def.steady_min_share);
  s.end_read_steady = steady_now ? s.end_read_steady + 1 : 0;
  s.end_read_step = step;
  const float carry = steady_now ? step : scroll_dx;
  s.end_hold_x += carry;  // NaN stays NaN
  const float last = s.end_read_x + carry;
  s.end_read_x = raw;
  if (s.runner_known && s.end_hold_x + def.ledge_px < s.runner_x - 12.0f) s.end_hold_x = kNaNf;  // passed: a new roof
  const bool nearer = !(raw >= s.end_hold_x) || s.end_read_steady >= 3;
  if (!std::isnan(raw) && std::fabs(raw - last) <= def.hold_tol_px && nearer &&
      !std::isnan(wall_near(lines, raw, raw_top, raw - def.hold_tol_px - 4.0f, raw + def.hold_tol_px + 4.0f)))
    s.end_hold_x = raw;
  if (std::isnan(s.end_hold_x) || !s.current.found) return;
  if (s.current.extends_past_right || s.current.edge.x2 > s.end_hold_x) {
    set_end_x(s.current.edge, std::max(s.end_hold_x, s.current.edge.x1 + 1.0f));
    s.current.extends_past_right = false;
  }
}

void next_at_wall(memory::SceneEstimate& s, const std::vector<vision::LineSegment>& lines, float max_px) {
  if (max_px <= 0 || !s.next.found) return;
  auto& e = s.next.edge;
  const float top = e.y1;
  if (!std::isnan(wall_near(lines, e.x1, top, e.x1 - 6.0f, e.x1 + 6.0f))) return;  // its own wall is under it
  const float wall = wall_near(lines, e.x1, top, e.x1 + 6.0f, std::min(e.x1 + max_px, e.x2 - 16.0f));
  if (std::isnan(wall)) return;
  e.y1 = edge_y_at(e, wall);
  e.x1 = wall;
}

}  // namespace star::executive
