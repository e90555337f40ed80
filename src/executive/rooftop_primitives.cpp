// The `rooftop` game's primitives (paper, Figure 5a): runner found? on the
// roof? obstacle on the roof? roof end in the fovea? jump over? and the
// external functions that feed them. Geometry is in frame pixels (960x320):
// the runner's hitbox is 24x28, a crate 28x28, a bomb 40x80.
#include <algorithm>
#include <cmath>
#include <limits>

#include "executive/context.h"
#include "executive/primitive_sets.h"
#include "executive/roof_end.h"

namespace star::executive {
namespace {

using V = Value;
using P = ParamSpec;

void gaze_to(ExecutionContext& c, float x, float y) {
  c.gaze_x = std::clamp(x, 0.0f, static_cast<float>(c.frame_w - 1));
  c.gaze_y = std::clamp(y, 0.0f, static_cast<float>(c.frame_h - 1));
  c.gaze_moved = true;
}

// external_functions parameter indices
enum { kRunnerClass, kCrateClass, kBombClass, kRunnerMaxX, kRunnerHalfH, kLookahead, kSpeedFrames, kMaxDx, kCarryFrames, kRunnerTrackPx,
       kRunnerTrackFrames, kGroundTolPx, kSettlePxS, kLandTolPx, kSpeedRecent, kSpeedChange, kSpeedTrend,
       kSpeedTrack, kMaxSpeed, kEndGate, kEndConfirm, kFirstAhead, kWallTol, kMovingNext, kSpeedLost, kLeftWall, kKeepRoof,
       kCrateMinConf, kBombMinConf, kNextPastEnd, kEndNearGate, kEndHold, kNextWall, kFigurePlatforms, kEndSteady, kNextWalled, kHallWindows,
       kMinGap, kPropPx, kRunnerTrackDx, kRiseTilePx, kRiseTiles, kRiseFullSpeed,
       kForegroundSpan, kCrateSlow, kEndTrustHold, kSpeedBaseline, kCameraSettle, kRunAccel };

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A roof's top as read lies within this of where the level put it (px).
constexpr double kRiseTolPx = 8;
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// The runner's contact with its platform, kept in notepad variables (tWM):
// the feet's height above the current platform (px, up; NaN: unknown), whether
// it stands there, and when it last landed and last left. A runner whose feet
// are near the roof but still falling towards it has not landed: a press then
// does nothing (the game jumps only from the floor). The speed at the landing
// bounds the gap at this roof's end: the game made it as the runner came onto
// the roof, and the speed only drops since (crate hits).
struct GroundSlots {
  int above, grounded, landed_at, left_at, landed_speed;
};
GroundSlots ground_slots(memory::ActiveScriptNotepad& np) {
  auto slot = [&](const char* name, Value init) {
    const int s = np.find(name);
    return s >= 0 ? s : np.define(name, init);  // once, on the first frame
  };
  return GroundSlots{slot("rooftop.feet_above_px", V::number(kNaN)), slot("rooftop.grounded", V::boolean(false)),
                     slot("rooftop.landed_at_s", V::number(-1e9)), slot("rooftop.left_at_s", V::number(-1e9)),
                     slot("rooftop.landed_speed_px_s", V::number(0))};
}

// Updates the ground contact from this frame's runner and current platform.
// It stands once its feet are within land_tol_px of the roof and have settled
// (they moved less than settle_px_s relative to the roof since the last frame); it
// keeps standing while they stay within tol_px, so that noisy detections do
// not make it flicker.
void update_ground(ExecutionContext& c, float half_h, double tol_px, double settle_px_s, double land_tol_px) {
  auto& np = *c.notepad;
  const auto& sc = np.scene;
  const GroundSlots g = ground_slots(np);
  const double prev = np.var(g.above).num;
  double above = kNaN;
  if (sc.runner_known && sc.current.found) above = edge_y_at(sc.current.edge, sc.runner_x) - (sc.runner_y + half_h);
  np.var(g.above) = V::number(above);
  if (std::isnan(above)) return;  // unknown: keep the state (the platform blinked out)
  const bool was = np.var(g.grounded).b;
  bool now = was;
  if (std::fabs(above) > tol_px) {
    now = false;
  } else if (!was && !std::isnan(prev) && c.dt_s > 0 && std::fabs(above) <= land_tol_px) {
    // A jump of the platform under the feet (a new roof) is not a motion.
    now = std::fabs(above - prev) <= settle_px_s * c.dt_s;
  }
  if (now != was) np.var(now ? g.landed_at : g.left_at) = V::number(c.now_s);
  if (now && !was) np.var(g.landed_speed) = V::number(sc.speed_px_s);
  np.var(g.grounded) = V::boolean(now);
}

// How fast the current platform sinks relative to the next one (a collapsing
// roof), px/s down, smoothed over a few frames; kept in notepad variables.
// The camera moves both alike, so only their difference counts.
struct SinkSlots {
  int rel, sink, steady;
};
SinkSlots sink_slots(memory::ActiveScriptNotepad& np) {
  auto slot = [&](const char* name, Value init) {
    const int s = np.find(name);
    return s >= 0 ? s : np.define(name, init);
  };
  return SinkSlots{slot("rooftop.next_rise_px", V::number(kNaN)), slot("rooftop.sink_px_s", V::number(0)),
                   slot("rooftop.next_steady_frames", V::integer(0))};
}

void update_sink(ExecutionContext& c, double max_step_px, double smoothing) {
  auto& np = *c.notepad;
  const auto& sc = np.scene;
  const SinkSlots g = sink_slots(np);
  const double prev = np.var(g.rel).num;
  double rel = kNaN;
  if (sc.runner_known && sc.current.found && sc.next.found)
    rel = edge_y_at(sc.current.edge, sc.runner_x) - edge_y_at(sc.next.edge, sc.next.edge.x1);
  np.var(g.rel) = V::number(rel);
  // Frames in a row the next roof's height over the current one held (within
  // 6 px): a reading of one frame may be a misread.
  const bool held = !std::isnan(rel) && !std::isnan(prev) && std::fabs(rel - prev) <= 6;
  np.var(g.steady) = V::integer(held ? np.var(g.steady).i + 1 : 0);
  double& sink = np.var(g.sink).num;
  if (std::isnan(rel) || std::isnan(prev) || c.dt_s <= 0 || std::fabs(rel - prev) > max_step_px) {
    if (std::isnan(rel)) sink = 0;  // no pair of platforms: nothing known
    return;                         // a new pair: keep the estimate, measure from here
  }
  sink += smoothing * ((rel - prev) / c.dt_s - sink);
}

// A crate the runner reaches on the roof hits it: the game takes 30% of the
// runner's speed at once, and the camera follows within 0.2 s. The measured
// speed would take many frames to follow (the tracker's window stays on the
// old speed), and the next gap's plan came with it: the pixel agent, seeds
// 1000, 1005, 1007, 1043 at fixed 16 ms, landed on a crate and jumped the next
// gap 0.1-1 s later with a speed 25-80% too high, and short into its wall.
// So the agent's own knowledge of the hit moves the speed: a consistent crate
// track (not one first seen on the runner) whose centre comes within the
// runner's hitbox (kCrateReachPx), while the runner is on the roof, is a
// hit, once per track. A crate whose centre lies below the runner's feet is
// not in its way: it stands on a lower roof the runner is passing over (pixel
// agent, seed 1003 at 4.5 s: a crate 21 px under the feet of a runner about to
// land was taken for a hit, and the speed fell 30% for nothing).
constexpr float kCrateReachPx = 14;  // the runner's hitbox's half width and a crate's overlap, prepared px
constexpr float kCrateUnderFeetPx = 4;  // a crate's centre this far below the feet or more is not hit

void slow_at_crate_hit(ExecutionContext& c, double factor, int crate_class, double first_ahead_px, float half_h,
                       bool camera_follows) {
  auto& np = *c.notepad;
  const auto& sc = np.scene;
  int slot = np.find("rooftop.crate_hit_id");  // the last track taken for a hit
  if (slot < 0) slot = np.define("rooftop.crate_hit_id", V::integer(-1));
  if (!sc.runner_known || !np.var(ground_slots(np).grounded).b) return;
  for (const auto& t : np.objects) {
    if (t.class_id != crate_class || t.seen < 2 || t.id <= np.var(slot).i) continue;
    if (t.first_x <= sc.runner_x + first_ahead_px || std::fabs(t.x - sc.runner_x) > kCrateReachPx) continue;
    if (t.y >= sc.runner_y + half_h + kCrateUnderFeetPx) continue;
    np.var(slot) = V::integer(t.id);
    c.external->speed.scale(factor);
    if (c.external->tracker.locked()) c.external->tracker.slow(factor, camera_follows);
    np.scene.speed_px_s *= factor;
  }
}

}  // namespace

void register_rooftop_primitives(PrimitiveRegistry& r) {
  r.add_action(
      "external_functions",
      {P::opt("runner_class", V::integer(0)), P::opt("crate_class", V::integer(1)), P::opt("bomb_class", V::integer(2)),
       P::opt("runner_max_x", V::number(320), "the runner stays in the left third (frame px)"),
       P::opt("runner_half_h", V::number(14), "half the runner's height, frame px"),
       P::opt("lookahead_px", V::number(700), "obstacles farther ahead are ignored"),
       P::opt("speed_frames", V::integer(15), "frames of displacements for the speed"),
       P::opt("max_dx_px", V::number(40), "largest scroll step per frame"),
       P::opt("carry_frames", V::integer(6), "frames a platform missed by the lines stage is kept, moved with the scroll"),
       P::opt("runner_track_px", V::number(48), "a runner seen recently is the detection within this of its last place"),
       P::opt("runner_track_frames", V::integer(30), "how recently"),
       P::opt("ground_tol_px", V::number(14), "feet this close to the platform may stand on it"),
       P::opt("settle_px_s", V::number(200), "... once they move slower than this relative to it (px/s)"),
       P::opt("land_tol_px", V::number(8), "... and are this close to it (the apex of a jump may hover just above a roof)"),
       // Both corrections are off by default: on ground truth they halve the
       // speed errors, but the VH's wrong votes come in pairs and they double its errors.
       P::opt("speed_recent_frames", V::integer(0), "the speed follows these last frames when they all differ from the window's median ..."),
       P::opt("speed_change_px_s", V::number(40), "... by more than this (a crate hit: the camera slows 30% in 0.3 s)"),
       P::opt("speed_trend_px_s2", V::number(0), "the largest trend (px/s per s) that carries the speed to now (0: none)"),
       P::opt("speed_track", V::boolean(true), "track the playfield's speed (SpeedTracker) instead of the plain median"),
       P::opt("max_speed_px_s", V::number(1707), "the game's top scroll speed, prepared px/s (the tracker never passes it)"),
       P::opt("end_gate_px", V::number(3), "a current roof's end seen this far beyond where the scroll carries it is overruled (0: off) ..."),
       P::opt("end_confirm_frames", V::integer(4), "... unless it is seen so, moving with the scroll, this many frames in a row"),
       P::opt("obstacle_first_ahead_px", V::number(64),
              "an object first detected no farther ahead of the runner's centre is the runner misread, not an obstacle"),
       P::opt("wall_tol_px", V::number(16),
              "the roof's end wall (a vertical edge down from the roof's height) this near its end is where it ends (0: off)"),
       P::opt("moving_next", V::boolean(true), "an edge whose left end moves slower than the playfield is never the next roof"),
       P::opt("speed_lost_frames", V::integer(20), "the tracker relocks onto the median after this many frames with nothing in its window"),
       P::opt("left_wall", V::boolean(true), "an edge that moves slower than the playfield starts at a roof's left wall crossing it (it ran on into the skyline)"),
       P::opt("keep_roof", V::boolean(true), "the roof under the runner stays until its end has passed (an edge at another height is refused)"),
       // The CNN's votes split on office furniture, doors and roof clutter
       // (false crates at 0.16-0.40 of a cluster's votes); real crates take
       // 0.45-0.8, falling bombs 0.8-1.0 (seeds 2000-2003, against the truth).
       P::opt("crate_min_conf", V::number(0), "a crate detection with a smaller share of its cluster's votes is no object (0: all)"),
       P::opt("bomb_min_conf", V::number(0), "the same for bombs"),
       P::opt("next_past_end", V::boolean(true), "a next roof that starts before the current roof's end is dropped"),
       P::opt("end_near_gate_px", V::number(48), "a current roof's end seen this much nearer than where the scroll carries it is held off the same way (0: off)"),
       P::opt("end_hold_px", V::number(0),
              "the roof's end is held where the scroll carries the nearest one two frames in a row saw this close (0: off)"),
       P::opt("next_wall_px", V::number(0), "a next roof with no wall under its start starts at a wall this near to its right (0: off)"),
       P::opt("figure_platforms", V::boolean(false), "an edge the VH tagged ground (no dark ink at it: the city behind) is never a platform"),
       P::opt("end_steady_share", V::number(0),
              "a roof end moving steadily at this share of the scroll or more passes the end gate and carries the hold (a slowing playfield; 0: only with the scroll)"),
       P::opt("next_walled_px", V::number(0),
              "a reachable next edge with a wall under its start (or this near to its right) wins over higher ones without (0: off)"),
       P::opt("hall_windows", V::boolean(false),
              "a vertical edge rising from the next roof's start is a hallway's window: its top is the ceiling (the hallway's own edge is often above the view)"),
       P::opt("min_gap_s", V::number(0),
              "a break in the roof's edge shorter than this at the scroll speed is no gap (a prop on the roof): the roof goes on (0: off)"),
       P::opt("prop_px", V::number(0),
              "an edge over an edge twice as long, 12 px to this far under it, is a prop's top (a fence): never the roof under the runner nor the next roof (0: off)"),
       P::opt("runner_track_dx_px", V::number(1e9),
              "a runner seen recently is also within this per frame since it was seen of its last x (the camera follows it: its screen x moves little)"),
       P::opt("rise_tile_px", V::number(0),
              "a level tile's height: a next roof rises at most rise_tiles of them above the current roof, in proportion to the speed up to rise_full_speed_px_s (0: off)"),
       P::opt("rise_tiles", V::number(6), "the most tiles a next roof rises, at full speed"),
       P::opt("rise_full_speed_px_s", V::number(1), "the speed from which a next roof may rise rise_tiles (the game's jump limit is full)"),
       P::opt("foreground_span", V::number(0),
              "two upright edges spanning this share of the view's height, a girder's width apart (20-80 px), bound a foreground girder or bar rushing past: nothing between them votes for the scroll (0: off)"),
       P::opt("crate_slow", V::number(0),
              "a crate reaching the runner on the roof slows it to this share of its speed at once: the speed follows then (0: off, measured only)"),
       P::opt("end_trust_hold_px", V::number(0),
              "a current roof's end this near the end hold (carried by the scroll) passes the far gate (0: off)"),
       P::opt("speed_baseline_frames", V::integer(1),
              "the tracker measures the playfield's move against the tWM record this many frames back first (1: frame to frame only)"),
       P::opt("camera_settle_per_s", V::number(0),
              "after a crate hit the scroll closes on the runner's new speed at this rate, 1/s (0: at once)"),
       P::opt("run_accel", V::string(""),
              "the runner's acceleration law, \"below:accel ...\" (px/s, px/s per s; the last bound may be inf): the tracker predicts the speed with it (empty: none)")
           .checked([](const Value& v) {
             SpeedTrackDef d;
             return parse_accel_steps(v.str, d);
           }, "\"below:accel ...\" pairs with rising bounds, e.g. \"500:60 inf:30\"")},
      [](ExecutionContext& c, const Args& a) {
        if (!c.external) return Status::error("external_functions: no external state in the context");
        auto& ex = *c.external;
        auto& np = *c.notepad;
        auto& sc = np.scene;
        const auto& bb = *c.blackboard;
        if (ex.speed.frames() != a.integer(kSpeedFrames)) ex.speed.init(static_cast<int>(a.integer(kSpeedFrames)));
        ex.speed.recent = static_cast<int>(a.integer(kSpeedRecent));
        ex.speed.change_px_s = a.num(kSpeedChange);
        ex.speed.max_trend_px_s2 = a.num(kSpeedTrend);
        update_runner(sc, bb.detections, static_cast<int>(a.integer(kRunnerClass)), static_cast<float>(a.num(kRunnerMaxX)),
                      static_cast<float>(a.num(kRunnerTrackPx)), static_cast<int>(a.integer(kRunnerTrackFrames)),
                      static_cast<float>(a.num(kRunnerTrackDx)));
        // Matching and displacement: this frame against the previous tWM record.
        sc.frame_dx = 0;
        const double frame_dt = c.twm && c.twm->size() >= 2 && bb.time_s > c.twm->at(1).time_s
                                    ? bb.time_s - c.twm->at(1).time_s : c.dt_s;
        if (c.twm && c.twm->size() >= 2) {
          DisplacementVoteDef vd;
          vd.max_dx_px = static_cast<float>(a.num(kMaxDx));
          vd.exclude_class = static_cast<int>(a.integer(kRunnerClass));
          vd.frame_width = c.frame_w;
          vd.frame_height = c.frame_h;
          vd.foreground_span = static_cast<float>(a.num(kForegroundSpan));
          const auto& prev = c.twm->at(1);
          DisplacementVote v = vote_displacement(bb, prev, vd, ex.vote_candidates, ex.vote_hist);
          // The longer baseline: the oldest record the tracker can use, never across a crate hit.
          SpeedBaseline longer;
          const int k = std::min({static_cast<int>(a.integer(kSpeedBaseline)), c.twm->size() - 1,
                                  ex.tracker.max_baseline_frames() + 1});
          if (k >= 2 && bb.time_s > c.twm->at(k).time_s) {
            DisplacementVoteDef dk = vd;
            dk.max_dx_px = vd.max_dx_px * static_cast<float>(k);
            longer = {&ex.baseline_candidates, k, bb.time_s - c.twm->at(k).time_s,
                      vote_displacement(bb, c.twm->at(k), dk, ex.baseline_candidates, ex.vote_hist)};
          }
          if (v.valid) sc.frame_dx = v.dx;
          // The median takes the longer baseline's vote where several features agree on it.
          if (longer.vote.valid && longer.vote.support >= 2) ex.speed.push(longer.vote.dx, longer.span_s, bb.time_s);
          else if (v.valid) ex.speed.push(v.dx, frame_dt, bb.time_s);
          SpeedTrackDef td;
          td.enabled = a.flag(kSpeedTrack);
          td.max_px_s = a.num(kMaxSpeed);
          td.lost_frames = static_cast<int>(a.integer(kSpeedLost));
          td.camera_settle_per_s = a.num(kCameraSettle);
          if (ex.accel_text != a.str(kRunAccel)) {
            ex.accel_text = a.str(kRunAccel);
            ex.accel_ok = parse_accel_steps(ex.accel_text, ex.accel_law);
          }
          if (!ex.accel_ok)
            return Status::error("external_functions: run_accel \"" + ex.accel_text +
                                 "\": expected \"below:accel ...\" with rising bounds");
          td.accel = ex.accel_law.accel;
          td.accel_steps = ex.accel_law.accel_steps;
          ex.tracker.update(ex.vote_candidates, frame_dt, v, ex.speed, td, longer);
        }
        sc.speed_valid = ex.speed_valid();
        // The planner's speed is the runner's: the scroll's less the camera's lag after a crate hit.
        sc.speed_px_s = ex.tracker.locked() ? ex.tracker.run_speed_px_s() : ex.speed.speed_at(bb.time_s);
        // If the vote failed this frame, move tracks with the estimated speed.
        float dx = sc.frame_dx;
        if (dx == 0 && sc.speed_valid) dx = static_cast<float>(-ex.speed_px_s() * c.dt_s);
        MatchDef md;
        md.exclude_class = static_cast<int>(a.integer(kRunnerClass));
        const int min_conf_class[2] = {static_cast<int>(a.integer(kCrateClass)), static_cast<int>(a.integer(kBombClass))};
        const double min_conf[2] = {a.num(kCrateMinConf), a.num(kBombMinConf)};
        for (int i = 0; i < 2; ++i)
          if (min_conf_class[i] >= 0 && min_conf_class[i] < MatchDef::kMaxClasses)
            md.min_confidence[min_conf_class[i]] = static_cast<float>(min_conf[i]);
        match_objects(np.objects, np.next_object_id, bb.detections, dx, md);
        PlatformDef pd;
        pd.frame_width = c.frame_w;
        if (c.jump_model && sc.speed_valid)
          pd.max_rise_px = static_cast<float>(
              c.jump_model->apex(c.jump_model->effective_hold(c.jump_model->press_cap_s, sc.speed_px_s)));
        // Edges whose left end moves slower than the playfield belong to the skyline.
        if (a.flag(kMovingNext) && ex.tracker.locked() && c.twm && c.twm->size() >= 2)
          mark_slower_lines(bb.lines, c.twm->at(1).lines, static_cast<float>(ex.tracker.speed_px_s() * frame_dt),
                            ex.line_background);
        else
          ex.line_background.assign(bb.lines.size(), 0);
        if (a.flag(kLeftWall))
          cut_at_left_walls(bb.lines, ex.line_background, ex.platform_lines);
        else
          ex.platform_lines.assign(bb.lines.begin(), bb.lines.end());
        pd.background = &ex.line_background;
        pd.skip_ground = a.flag(kFigurePlatforms);
        pd.walled_px = static_cast<float>(a.num(kNextWalled));
        pd.windows = a.flag(kHallWindows);
        pd.prop_px = static_cast<float>(a.num(kPropPx));
        if (a.num(kRiseTilePx) > 0 && sc.speed_valid) {
          // The game made the next roof as the runner came onto this one: at
          // the speed of the landing (crate hits only slow it since), and
          // never less than a tile up (consecutive roofs never share a height).
          const double v = std::max(sc.speed_px_s, np.var(ground_slots(np).landed_speed).num);
          const double tiles = std::ceil(std::min(1.0, v / a.num(kRiseFullSpeed)) * a.num(kRiseTiles) - 1e-6);
          pd.max_next_rise_px = static_cast<float>(std::max(1.0, tiles) * a.num(kRiseTilePx) + kRiseTolPx);
        }
        if (sc.speed_valid) pd.bridge_px = static_cast<float>(a.num(kMinGap) * sc.speed_px_s);
        const memory::PlatformEstimate prev_current = sc.current, prev_next = sc.next;
        find_platforms(sc, ex.platform_lines, sc.runner_y + static_cast<float>(a.num(kRunnerHalfH)), pd);
        const float raw_end = sc.current.found && !sc.current.extends_past_right ? sc.current.edge.x2 : kNaNf;
        const float raw_top = sc.current.found ? sc.current.edge.y2 : kNaNf;
        // The playfield's move this frame: the tracked speed's once it is
        // locked (the frame's own vote is often a skyline layer's, slower).
        const float scroll_dx = ex.tracker.locked() ? static_cast<float>(-ex.tracker.speed_px_s() * frame_dt) : dx;
        RoofEndDef rd;
        rd.gate_px = static_cast<float>(a.num(kEndGate));
        rd.confirm_frames = static_cast<int>(a.integer(kEndConfirm));
        rd.steady_min_share = static_cast<float>(a.num(kEndSteady));
        rd.near_gate_px = static_cast<float>(a.num(kEndNearGate));
        rd.wall_tol_px = static_cast<float>(a.num(kWallTol));
        rd.trust_hold_px = static_cast<float>(a.num(kEndTrustHold));
        rd.frame_width = c.frame_w;
        if (a.flag(kKeepRoof))
          keep_current_roof(sc, prev_current, sc.runner_y + static_cast<float>(a.num(kRunnerHalfH)), scroll_dx);
        extend_end_to_band(sc, bb.lines, rd);
        gate_end(sc, prev_current, ex.tracker.locked(), scroll_dx, rd);
        end_at_wall(sc, prev_current, bb.lines, scroll_dx, rd);
        const int carry_frames = static_cast<int>(a.integer(kCarryFrames));
        carry_platform(sc.current, prev_current, sc.current_carried, carry_frames, scroll_dx);
        rd.hold_tol_px = static_cast<float>(a.num(kEndHold));
        if (ex.tracker.locked()) hold_end_with_world(sc, raw_end, raw_top, bb.lines, scroll_dx, rd);
        else sc.end_hold_x = sc.end_read_x = kNaNf;  // no scroll to carry it with
        if (sc.current.found && !sc.current.extends_past_right)
          carry_platform(sc.next, prev_next, sc.next_carried, carry_frames, scroll_dx);
        if (a.flag(kNextPastEnd)) next_past_end(sc);
        next_at_wall(sc, bb.lines, static_cast<float>(a.num(kNextWall)));
        track_hall(sc, scroll_dx);
        const int obstacle_classes[2] = {static_cast<int>(a.integer(kCrateClass)), static_cast<int>(a.integer(kBombClass))};
        find_obstacle(sc, np.objects, obstacle_classes, 2, static_cast<float>(a.num(kLookahead)),
                      static_cast<float>(a.num(kFirstAhead)));
        update_ground(c, static_cast<float>(a.num(kRunnerHalfH)), a.num(kGroundTolPx), a.num(kSettlePxS),
                      a.num(kLandTolPx));
        update_sink(c, 12.0, 0.3);
        if (a.num(kCrateSlow) > 0)
          slow_at_crate_hit(c, a.num(kCrateSlow), static_cast<int>(a.integer(kCrateClass)), a.num(kFirstAhead),
                            static_cast<float>(a.num(kRunnerHalfH)), a.num(kCameraSettle) > 0);
        return Status::ok();
      },
      "runner, object matching, scroll speed (15 frames), current and next platform, nearest obstacle");

  r.add_predicate(
      "runner_found",
      {P::opt("fovea_px", V::number(72), "fovea radius, frame px"),
       P::opt("max_missing_frames", V::integer(90), "after this long unseen the position is no longer trusted")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (sc.runner_detected) return true;
        if (!sc.runner_known || sc.frames_since_runner > a.integer(1)) return false;
        // Not detected: if its last place is outside the fovea the system is looking elsewhere
        // (tracking an obstacle or a roof end), and the runner is assumed where it was (paper).
        const float dx = sc.runner_x - c.gaze_x, dy = sc.runner_y - c.gaze_y;
        const float r = static_cast<float>(a.num(0));
        return dx * dx + dy * dy > r * r;
      },
      "runner found? (detected, or assumed unchanged while the gaze is elsewhere)");

  r.add_predicate(
      "runner_on_roof",
      {P::opt("runner_half_h", V::number(14)), P::opt("tolerance_px", V::number(10)),
       P::opt("after_jump_s", V::number(0.12),
              "a press whose jump has not shown this long after its key landed did nothing (the runner was not on the floor)")},
      [](ExecutionContext& c, const Args& a) {
        auto& np = *c.notepad;
        const auto& sc = np.scene;
        if (!sc.runner_known || !sc.current.found) return false;
        const auto& key = np.key;
        if (key.down) return false;  // a jump in progress
        const GroundSlots g = ground_slots(np);
        // A press in the very frame it landed counts as after the landing (the
        // oracle, seeds 2000-2039: 84 second presses in the air, one of which
        // the game took as a longer hold, flying seed 2039 into a wall).
        if (key.presses > 0 && key.pressed_at_s >= np.var(g.landed_at).num) {
          // No landing since the last press: in the air, or about to leave.
          if (np.var(g.left_at).num > key.pressed_at_s) return false;
          if (c.now_s - key.pressed_at_s < c.latency_s + a.num(2)) return false;
        }
        if (!np.var(g.grounded).b) return false;  // falling onto it, or above it
        const float feet = sc.runner_y + static_cast<float>(a.num(0));
        return std::fabs(feet - edge_y_at(sc.current.edge, sc.runner_x)) <= a.num(1);
      },
      "is the runner on the roof (landed on the current platform, not jumping)?");

  r.add_predicate(
      "runner_airborne",
      {P::opt("runner_half_h", V::number(14)), P::opt("tolerance_px", V::number(6))},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (!sc.runner_known) return false;
        if (!sc.current.found) return true;
        const float feet = sc.runner_y + static_cast<float>(a.num(0));
        return feet < edge_y_at(sc.current.edge, sc.runner_x) - a.num(1);
      },
      "the runner's feet are above the platform under it (the monitor expects this after a jump)");

  r.add_predicate(
      "obstacle_on_roof",
      {P::opt("within_s", V::number(0.8), "time to reach it at the current speed"),
       P::opt("min_px", V::number(200), "always consider obstacles this close")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (!sc.obstacle_found) return false;
        const double reach = std::max(a.num(1), sc.speed_px_s * a.num(0));
        return sc.obstacle_x - sc.runner_x <= reach;
      },
      "is a crate or bomb on the roof ahead, close enough to decide?");

  r.add_predicate(
      "roof_end_in_fovea", {P::opt("fovea_px", V::number(72), "fovea radius, frame px")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (!sc.current.found || sc.current.extends_past_right) return false;
        const float dx = sc.current.edge.x2 - c.gaze_x, dy = sc.current.edge.y2 - c.gaze_y;
        const float r = static_cast<float>(a.num(0));
        return dx * dx + dy * dy <= r * r;
      },
      "is the end of the current roof inside the fovea?");

  r.add_predicate(
      "roof_end_visible", {},
      [](ExecutionContext& c, const Args&) {
        const auto& sc = c.notepad->scene;
        return sc.current.found && !sc.current.extends_past_right;
      },
      "does the current roof end inside the frame (its right end is seen)?");

  r.add_predicate(
      "should_jump",
      {P::one_of("target", {"gap", "obstacle"}), P::opt("runner_half_w", V::number(12)),
       P::opt("runner_half_h", V::number(14)), P::opt("clearance_px", V::number(8)), P::opt("lead_s", V::number(0.1)),
       P::opt("comfort", V::number(0.75)), P::opt("bomb_class", V::integer(2)),
       P::opt("crate_half_px", V::number(14), "crates are 28x28"), P::opt("bomb_half_w", V::number(20)),
       P::opt("bomb_h", V::number(80)),
       P::opt("decide_margin_s", V::number(1.0 / 60),
              "jump now if a jump a frame later plus this would no longer clear (s)"),
       // Off: the sink estimate is noisy on roofs that do not sink, and at 60
       // px/s the early jumps it caused ran into walls (seeds 2000-2012 at
       // fixed 16 ms: 13 of 13 games lost, mean 1,820 -> 884 m).
       P::opt("sink_hurry_px_s", V::number(0),
              "gaps: on a roof sinking this fast (px/s, a collapsing building) jump as soon as a press clears the gap (0: off)"),
       P::opt("crate_class", V::integer(1)),
       P::opt("land_runway_s", V::number(0),
              "gaps: a landing must leave this long of run before a crate on the next roof, or pass it; crates: a hop must, before the next crate on its roof (0: those crates ignored)"),
       // A collapsing roof sinks out of the view's bottom before the last
       // moment, and with it the runner: the oracle's seeds 2000-2039 at fixed
       // 16 ms lost 4 games so (the program waited for a shorter press).
       P::opt("low_hurry_px", V::number(0),
              "gaps: once the ground sinks (40 px/s or more) and, carried 0.2 s on, is this near the frame's bottom, jump at the first press that clears the next roof (0: off)"),
       // A building taller than the view shows only its wall: the program
       // took the unseen next roof to be at its own height, pressed short and
       // hit it (14 of the oracle's 33 wall deaths, seeds 2000-2039).
       P::opt("tall_wall_px", V::number(0),
              "gaps: no next roof seen, a wall ahead whose top is this near the frame's top: its roof is above the view, so the biggest jump, timed to be at its apex at the wall (0: off)"),
       P::opt("unseen_gap_s", V::number(0),
              "gaps: no next roof seen and no wall up: the game's widest gap is crossed in this long at the speed, so the next roof starts by then, below the view (0: off: it starts at the frame's edge at the runner's height)"),
       P::opt("land_in_view", V::boolean(false),
              "gaps: a press that comes down past a crate on the next roof must land before that roof's end, or the last of it in view"),
       P::opt("crate_h_px", V::number(0),
              "obstacles: the height over the roof a jump must hold over a crate, px (0: its art's, 2 x crate_half_px)"),
       P::opt("runner_h_px", V::number(0),
              "the runner's height that must pass under a ceiling, px (0: 2 x runner_half_h)"),
       P::opt("hall_min_px", V::number(0),
              "gaps: a press that passes crates on a next roof with no ceiling seen keeps the head below where the lowest hallway's would be, this far over that roof, if it is out of view (0: below the frame's top)"),
       // A hallway's ceiling block ends 8 game px past its floor (the ledge):
       // its right side, a wall up out of view just past the roof end, was
       // taken for the next building's (pixel agent, seeds 1012, 1029: the
       // biggest jump, apex at it, and short of the real roof 500 px on).
       P::opt("wall_gap_s", V::number(0),
              "gaps: a wall up out of view counts only this long past the roof end at the speed, or farther (the game's shortest gap takes 0.11 s; 0: 8 px)"),
       P::opt("hall_hop", V::boolean(false),
              "crates in a hallway: a hop may meet its ceiling (it only ends the rise), flown capped under it (false: no jump that meets it)"),
       // A hallway's window (the white strip at its start) runs from its floor
       // up to a ceiling that may be above the view: at the frame's edge, before
       // the floor has scrolled in far enough to be a platform (40 px), it is
       // a wall up out of view (oracle, seeds 1010, 1019, 1029, 1042: the
       // biggest jump, into the ceiling's face).
       P::opt("wall_edge_px", V::number(0),
              "gaps: a wall up out of view this near the frame's right edge is not yet taken for one (a hallway's floor may not be in view yet)")},
      [](ExecutionContext& c, const Args& a) {
        auto& np = *c.notepad;
        const auto& sc = np.scene;
        np.plan_valid = false;
        np.planned_press_s = 0;
        if (!c.jump_model || !sc.runner_known || !sc.current.found || !sc.speed_valid) return false;
        JumpQuery q;
        q.speed_px_s = sc.speed_px_s;
        q.front_x = sc.runner_x + a.num(1);
        q.back_x = sc.runner_x - a.num(1);
        q.ground_y = edge_y_at(sc.current.edge, sc.runner_x);
        q.clearance_px = a.num(3);
        q.lead_s = a.num(4);
        q.comfort = a.num(5);
        q.latency_s = c.latency_s;
        q.decide_s = std::max(c.dt_s, 1.0 / 60) + a.num(10);
        q.runner_h = a.num(19) > 0 ? a.num(19) : 2 * a.num(2);
        // The crates standing on a platform's edge past after_x, nearest first.
        auto set_land_crates = [&](const vision::LineSegment& edge, float after_x) {
          float cx[JumpQuery::kMaxLandCrates];
          q.land_crates = objects_on_edge(edge, np.objects, static_cast<int>(a.integer(12)), 3 * a.num(7), after_x, cx,
                                          JumpQuery::kMaxLandCrates);
          for (int i = 0; i < q.land_crates; ++i) {
            q.land_crate_x0[i] = cx[i] - a.num(7);
            q.land_crate_x1[i] = cx[i] + a.num(7);
          }
        };
        if (a.str(0) == "gap") {
          if (sc.current.extends_past_right) return false;
          q.target = JumpQuery::Target::Gap;
          q.sink_px_s = np.var(sink_slots(np).sink).num;
          q.hurry_sink_px_s = a.num(11);
          // Only on ground seen sinking, towards a next roof in view: a roof
          // merely low in the view (the camera lags a drop) is no reason to
          // hurry (pixel agent, seed 2007: a jump 850 px early, a fall).
          // Hurried, the press has 10 px more to spare: the shortest one fell
          // 20 px short of the next roof (pixel agent, seed 2004).
          if (a.num(14) > 0 && sc.next.found && q.sink_px_s >= 40 &&
              q.ground_y + q.sink_px_s * 0.2 >= c.frame_h - a.num(14)) {
            q.hurry = true;
            q.clearance_px += 10;
          }
          q.x0 = sc.current.edge.x2;
          if (sc.next.found) {
            // A next roof read in this frame only (its height not yet held
            // for a frame) is no reason to jump early: the last moment, when
            // it comes, reads it again (pixel agent, seed 2029 at 54.5 s: a
            // roof read 100 px too low for a frame, jumped 400 px early).
            if (np.var(sink_slots(np).steady).i < 1) q.decide_s = 0;
            q.x1 = sc.next.edge.x1;
            q.top_y = edge_y_at(sc.next.edge, sc.next.edge.x1);
            if (sc.next.has_ceiling) q.ceiling_y = sc.next.ceiling_y;
            if (a.num(13) > 0) {
              set_land_crates(sc.next.edge, -std::numeric_limits<float>::infinity());
              if (q.land_crates > 0) {
                q.land_runway_s = a.num(13);
                if (a.flag(17)) q.land_end_x = sc.next.edge.x2;
                // A hallway's ceiling just out of view is not seen.
                if (!sc.next.has_ceiling)
                  q.land_head_min_y = a.num(20) > 0 ? std::min(0.0, q.top_y - a.num(20)) : 0.0;
              }
            }
          } else {
            // The next roof is not in view. A wall ahead running up out of the
            // view: its roof is above the view (no press is known to clear
            // it). Else, knowing the game's widest gap (unseen_gap_s at the
            // speed it was made at: the speed at the landing on this roof) and
            // seeing all of it, the next roof starts within it, below the
            // view's bottom. Else at the frame's edge at the earliest, at the
            // runner's height.
            q.x1 = std::max<double>(q.x0 + 16, c.frame_w);
            q.top_y = q.ground_y;
            const float wall_from = static_cast<float>(q.x0 + std::max(8.0, a.num(21) * q.speed_px_s));
            const float wall = a.num(15) > 0 ? tall_wall_ahead(c.blackboard->lines, wall_from,
                                                               static_cast<float>(c.frame_w - a.num(23)),
                                                               static_cast<float>(a.num(15)))
                                             : kNaNf;
            const double made_at = std::max(q.speed_px_s, np.var(ground_slots(np).landed_speed).num);
            if (!std::isnan(wall)) {
              q.x1 = wall;
              q.top_unseen = true;
            } else if (a.num(16) > 0 && q.x0 + a.num(16) * made_at < c.frame_w) {
              q.x1 = q.x0 + a.num(16) * made_at;
              q.top_y = c.frame_h;
            }
          }
        } else {
          if (!sc.obstacle_found) return false;
          q.target = JumpQuery::Target::Obstacle;
          const bool bomb = sc.obstacle_class == a.integer(6);
          const double hw = bomb ? a.num(8) : a.num(7);
          q.x0 = sc.obstacle_x - hw;
          q.x1 = sc.obstacle_x + hw;
          q.top_y = bomb ? q.ground_y - a.num(9) : q.ground_y - (a.num(18) > 0 ? a.num(18) : 2 * a.num(7));
          q.deadly = bomb;
          q.sink_px_s = np.var(sink_slots(np).sink).num;
          if (!bomb && a.num(13) > 0) {
            // The crates behind this one on the roof: a hop must not come down onto the next.
            set_land_crates(sc.current.edge, sc.obstacle_x + static_cast<float>(a.num(7)));
            q.land_runway_s = a.num(13);
          }
          if (!sc.current.extends_past_right) {
            q.land_x_max = sc.current.edge.x2 + q.ledge_px;
            if (sc.next.found) {
              q.next_x1 = sc.next.edge.x1;
              q.next_top_y = edge_y_at(sc.next.edge, sc.next.edge.x1);
            }
          }
        }
        if (sc.in_hall && !std::isnan(sc.hall_px)) {
          // In a hallway: the head stays under its ceiling until the runner is out at its end.
          q.over_ceiling_y = q.ground_y - sc.hall_px;
          q.over_ceiling_end_x = sc.current.extends_past_right ? 1e9 : sc.current.edge.x2;
          q.bump_ok = a.flag(22);
        }
        JumpPlan p = plan_jump(*c.jump_model, q);
        np.plan_valid = true;
        np.planned_press_s = p.jump ? p.press_s : 0;
        return p.jump;
      },
      "jump over? (the jump planner: a press time now, or wait)");

  r.add_action("jump_over", {P::opt("key", V::string("jump"))},
               [](ExecutionContext& c, const Args& a) {
                 auto& np = *c.notepad;
                 if (!np.plan_valid || np.planned_press_s <= 0)
                   return Status::error("jump_over: no jump planned (put it under 'if: should_jump')");
                 press_key_for(c, key_from_name(a.str(0)), np.planned_press_s);
                 np.plan_valid = false;
                 return Status::ok();
               }, "presses the jump key for the planned time");

  r.add_action("track", {P::one_of("target", {"runner", "obstacle", "roof_end", "next_roof"})},
               [](ExecutionContext& c, const Args& a) {
                 const auto& sc = c.notepad->scene;
                 const std::string& t = a.str(0);
                 if (t == "runner" && sc.runner_known) gaze_to(c, sc.runner_x, sc.runner_y);
                 else if (t == "obstacle" && sc.obstacle_found) gaze_to(c, sc.obstacle_x, sc.obstacle_y);
                 else if (t == "roof_end" && sc.current.found) gaze_to(c, sc.current.edge.x2, sc.current.edge.y2);
                 else if (t == "next_roof" && sc.next.found) gaze_to(c, sc.next.edge.x1, sc.next.edge.y1);
                 return Status::ok();
               }, "keeps the gaze on a target");

  r.add_action("look_for_next_edge", {P::opt("fovea_px", V::number(72)), P::opt("ahead_px", V::number(100))},
               [](ExecutionContext& c, const Args& a) {
                 const auto& sc = c.notepad->scene;
                 // The next roof's start if it is visible, else the FC's choice to the right of the runner.
                 if (sc.next.found) { gaze_to(c, sc.next.edge.x1, sc.next.edge.y1); return Status::ok(); }
                 if (sc.current.found && !sc.current.extends_past_right) {
                   gaze_to(c, sc.current.edge.x2, sc.current.edge.y2);
                   return Status::ok();
                 }
                 if (c.fc && c.fhm) {
                   const float x_min = sc.runner_known ? sc.runner_x + static_cast<float>(a.num(1)) : 0.0f;
                   Fixation f = c.fc->next(*c.blackboard, c.saliency, *c.fhm, c.gaze_x, c.gaze_y,
                                           static_cast<float>(a.num(0)), x_min, static_cast<float>(c.frame_w));
                   if (f.valid && f.priority > 0) gaze_to(c, f.x, f.y);
                 }
                 return Status::ok();
               }, "after a jump: look for the next edge to the right");
}

}  // namespace star::executive
