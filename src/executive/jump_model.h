// The jump model (paper, "EXTERNAL FUNCTIONS" and Figure 8): learned offline
// from logged jumps, used online by the jump planner. Units: frame pixels and
// seconds; heights are measured UP from the take-off point.
//
// While the key is held the runner rises at a constant speed (slower for the
// first `early_s`), for at most the effective hold min(press, cap, k * speed)
// (holding longer does nothing: the 350 ms cap); after release it flies a
// parabola under `gravity` down to the terminal fall speed. The paper's two
// relations (apex height vs press duration, apex height vs speed at a full
// press) are fitted too and kept in the file for the report and the plot.
#pragma once
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/json.h"
#include "core/status.h"

namespace star::executive {

struct JumpModel {
  std::string game;
  double gravity_px_s2 = 0;   // parabola: the 2 learned parameters are gravity and rise speed
  double rise_px_s = 0;       // upward speed while held (after early_s)
  double early_rise_px_s = 0; // upward speed during the first early_s
  double early_s = 0;
  double release_px_s = 0;    // upward speed the parabola starts with after a hold past early_s
  double early_release_px_s = 0;  // ... after a hold within early_s
  double max_fall_px_s = 0;   // terminal fall speed
  double press_cap_s = 0.35;  // longest hold that has an effect
  double limit_s_per_px_s = 0;// the hold limit grows with speed: k (s per px/s)
  double tick_s = 0;          // the game counts holds in whole ticks (0: continuous)
  double height_vs_press[3] = {0, 0, 0};  // apex = c0 + c1 d + c2 d^2 (d: effective hold, s)
  double height_vs_speed[2] = {0, 0};     // full-press apex = s0 + s1 v, below the cap
  int jumps = 0;              // samples it was fitted on
  double rms_px = 0;          // trajectory error of the fitted model on them

  double effective_hold(double press_s, double speed_px_s) const;
  // Height above take-off t seconds after it, for an effective hold of hold_s.
  double height(double t, double hold_s) const;
  double apex(double hold_s) const;
  double apex_time(double hold_s) const;  // seconds from take-off to the apex
  // The same under a ceiling cap_px above take-off: the head meets it and the
  // rise stops there, it stays while the key holds, then falls from rest.
  double height_under(double t, double hold_s, double cap_px) const;
  Json to_json() const;
};

Result<JumpModel> jump_model_from_json(const Json& j, const std::string& where);
Result<JumpModel> load_jump_model(const std::string& path);
Status save_jump_model(const JumpModel& m, const std::string& path);

// One logged jump: what was pressed, how fast the game ran, and the runner's
// height above take-off at times since the key went down.
struct JumpSample {
  double press_s = 0;
  double speed_px_s = 0;
  std::vector<std::pair<double, double>> ty;  // (t s, height px up), t ascending, first at the press
};
// Least-squares fit of the model to logged jumps sampled every tick_s seconds.
Result<JumpModel> fit_jump_model(const std::vector<JumpSample>& samples, double tick_s, const std::string& game);

// ---- the jump planner -------------------------------------------------------
struct JumpQuery {
  enum class Target { Gap, Obstacle };
  Target target = Target::Gap;
  double speed_px_s = 0;     // runner speed = scroll speed, frame px/s
  double front_x = 0;        // right edge of the runner (frame px)
  double back_x = 0;         // left edge
  double ground_y = 0;       // top of the platform it stands on (frame y, down)
  double x0 = 0, x1 = 0;     // gap: roof end, next roof start; obstacle: its left and right edge
  double top_y = 0;          // gap: next roof top; obstacle: its top (frame y, down)
  double clearance_px = 6;   // vertical margin over the wall or obstacle
  double ledge_px = 16;      // the runner may still take off this far past the roof end
  double lead_s = 0.1;       // at the latest, jump this long before the front reaches x0 (obstacle)
                             // or the back leaves x0 + ledge_px (gap)
  double comfort = 0.75;     // jump earlier once the press needed is at most this share of the longest
  double latency_s = 0;      // the key takes effect this much later
  double tick_s = 1.0 / 60;  // press durations are whole ticks
  // Gap into a hallway: the runner's head must pass below this edge (frame y,
  // down) as its front reaches x1. NaN: no ceiling.
  double ceiling_y = std::numeric_limits<double>::quiet_NaN();
  double runner_h = 28;      // feet to head, px
  // Gap: the far side is a wall at x1 whose top is above the view (top_y is
  // then unused): the biggest jump, timed to be at its apex at the wall.
  bool top_unseen = false;
  // A ceiling over the runner (a hallway; frame y, NaN: none) that ends at
  // over_ceiling_end_x: until the back passes that end the head must stay
  // under it (a jump that meets it stops rising and falls short).
  double over_ceiling_y = std::numeric_limits<double>::quiet_NaN();
  double over_ceiling_end_x = std::numeric_limits<double>::infinity();
  // The ground sinks (a collapsing roof) at this speed relative to the target,
  // px/s down; waiting makes the target higher.
  double sink_px_s = 0;
  // Gaps: on ground sinking faster than this (px/s; 0: off) jump at the first
  // press that clears the gap, whatever `comfort` says: waiting only loses
  // height, and a collapsing roof may sink out of view before the last moment.
  double hurry_sink_px_s = 0;
  // Gaps: jump at the first press that clears the gap, whatever `comfort`
  // says (the caller knows waiting is worse: the ground leaves the view).
  bool hurry = false;
  // The next decision comes this much later (s; 0: never, decide now). A jump
  // that clears the target now but would not from there is made now, however
  // long the press: the last moment at which it can be made.
  double decide_s = 0;
  // Obstacles. Deadly (a bomb) or not (a crate only slows the runner down: if
  // no jump gets over it safely, running into it is the better choice).
  bool deadly = true;
  // The roof under the obstacle ends here (its edge plus the ledge, frame x;
  // +inf: beyond the frame). A jump over the obstacle still in the air when the
  // back passes it must clear the next roof too: its start and top (NaN: not
  // seen, so such a jump is not safe).
  double land_x_max = std::numeric_limits<double>::infinity();
  double next_x1 = std::numeric_limits<double>::quiet_NaN();
  double next_top_y = std::numeric_limits<double>::quiet_NaN();
  // ... and under a ceiling over the runner (over_ceiling_y) a head bump only
  // ends the rise (the game stops it; no death): a hop over a crate in a
  // hallway is flown capped under the ceiling instead of refused. Off: no
  // jump that meets the ceiling.
  bool bump_ok = false;
  // ... and landing on the roof, it must land this long before the back leaves
  // it, to have time to jump the gap after it.
  double land_margin_s = 0.12;
  // Gaps: the crates on the next roof (left and right edges, nearest first).
  // A landing must leave land_runway_s of run before the first crate it has
  // not passed (to jump it from there), or come down past them all; else the
  // press is not safe (the last moment still takes the shortest press that
  // clears the gap). Seed 1002: a landing past the nearest crate ran into the
  // next, 100 game px on.
  // Obstacles: the crates behind the obstacle on the same roof, the same way
  // (a hop lands with land_runway_s of run before the first it has not
  // passed, or past them all; else it is taken only if nothing better clears).
  static constexpr int kMaxLandCrates = 4;
  int land_crates = 0;
  double land_crate_x0[kMaxLandCrates] = {};
  double land_crate_x1[kMaxLandCrates] = {};
  double land_runway_s = 0.25;
  // ... and one that comes down past it must land before this x, the next
  // roof's end or the last of it in view (NaN: no bound). A long press over
  // a crate near a short roof's end flew over the whole roof (seed 1015).
  double land_end_x = std::numeric_limits<double>::quiet_NaN();
  // ... and a press that passes crates must keep the head at or below this y
  // as the front meets the next roof (NaN: no bound): the frame's top where
  // no ceiling is seen, for a hallway's may be just above the view (oracle
  // seed 1012: a 250 ms press over two crates met one's face).
  double land_head_min_y = std::numeric_limits<double>::quiet_NaN();
};
struct JumpPlan {
  bool jump = false;         // press now
  double press_s = 0;        // how long (0: wait), never more than the cap
  bool reachable = false;    // some press clears the target from here
  const char* reason = "";
};
JumpPlan plan_jump(const JumpModel& m, const JumpQuery& q);

}  // namespace star::executive
