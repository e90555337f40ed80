// The primitives of curved-platform games (first: `unicorn`, the paper's
// Robot Unicorn Attack; Figure 5b): nothing in them is unicorn-specific. The
// external functions (player, matching, speed, surfaces chained from the
// curve-traced tops, a shadow of the jump in progress), and the predicates and
// actions of the hold-and-release jump: press near the platform's edge, hold
// while the next platform is out of sight, release once the learned jump model
// says releasing lands on it, a second press in the air when even the float
// falls short; dash at a target (stars) ahead; hop at bonus objects above.
// Every distance is in frame pixels; the body's size and the float are
// parameters of the program (unicorn.yaml), the jump model is learned.
#include <algorithm>
#include <cmath>

#include "executive/context.h"
#include "executive/curve_platforms.h"
#include "executive/primitive_sets.h"

namespace star::executive {
namespace {

using V = Value;
using P = ParamSpec;

// The jump's shadow, in notepad variables (the tWM's script state).
struct Shadow {
  int press_t, vy, jumps, dash_t, ground, zoom, body_h, float_fall, hold_max, join_px, min_surface_px, feet_px, dash_s,
      speed_t, base_v, seen_t;
};
Shadow shadow(memory::ActiveScriptNotepad& np) {
  auto slot = [&](const char* name, double init) {
    const int s = np.find(name);
    return s >= 0 ? s : np.define(name, V::number(init));
  };
  return {slot("curve.press_t", -1e9), slot("curve.vy", 0),       slot("curve.jumps", 0),
          slot("curve.dash_t", -1e9),  slot("curve.ground", 1),   slot("curve.zoom", 1),
          slot("curve.body_h", 30),    slot("curve.float_fall", 70), slot("curve.hold_max", 1.6),
          slot("curve.join_px", 3),    slot("curve.min_surface_px", 40), slot("curve.feet_px", 38),
          slot("curve.dash_s", 0.35),  slot("curve.speed_t", -1e9), slot("curve.base_v", 0),
          slot("curve.seen_t", -1e9)};
}
double& var(ExecutionContext& c, int slot) { return c.notepad->var(slot).num; }

// A dash in progress: it holds the altitude for dash_s, unless a jump press
// since it ended it (the press starts a rise instead).
bool dashing(ExecutionContext& c, const Shadow& sh) {
  return c.now_s - var(c, sh.dash_t) < var(c, sh.dash_s) && var(c, sh.press_t) < var(c, sh.dash_t);
}

void gaze_to(ExecutionContext& c, float x, float y) {
  c.gaze_x = std::clamp(x, 0.0f, static_cast<float>(c.frame_w - 1));
  c.gaze_y = std::clamp(y, 0.0f, static_cast<float>(c.frame_h - 1));
  c.gaze_moved = true;
}

void surfaces(ExecutionContext& c, const Shadow& sh, SurfaceSet& out) {
  SurfaceDef d;
  d.join_px = static_cast<float>(var(c, sh.join_px));
  d.min_length_px = static_cast<float>(var(c, sh.min_surface_px));
  chain_surfaces(c.blackboard->lines, d, out);
}

bool jump_held(const ExecutionContext& c) { return c.notepad->key.down && c.notepad->key.key == Key::Jump; }

double body_h(ExecutionContext& c, const Shadow& sh) { return var(c, sh.body_h) * var(c, sh.zoom); }
double feet_y(ExecutionContext& c, const Shadow& sh) {
  return c.notepad->scene.runner_y + var(c, sh.feet_px) * var(c, sh.zoom);
}

// The flight from now, with the key released (hold = false) or held on.
Landing predict(ExecutionContext& c, const Shadow& sh, const SurfaceSet& set, bool hold, double clearance) {
  const auto& sc = c.notepad->scene;
  FlightModel m = flight_model(*c.jump_model, var(c, sh.base_v), var(c, sh.float_fall), var(c, sh.hold_max));
  FlightQuery q;
  q.x = sc.runner_x + sc.speed_px_s * c.latency_s;  // where the body is when the key lands
  q.feet_y = feet_y(c, sh);
  q.body_h = body_h(c, sh);
  q.speed_px_s = sc.speed_px_s;
  q.vy = var(c, sh.vy);
  q.press_t = c.now_s - var(c, sh.press_t) + c.latency_s;
  if (q.press_t > 5) q.press_t = -1;
  q.hold = hold && jump_held(c);
  q.clearance_px = clearance;
  q.frame_w = c.frame_w;
  q.frame_h = c.frame_h;
  return predict_flight(m, q, set);
}

bool lands_safely(const Landing& l, const SurfaceSet& set, double min_run_px, double frame_w) {
  if (l.kind != Landing::Kind::Lands) return false;
  // Enough of the surface is left to take off again (or it runs off the frame).
  return l.run_left_px >= min_run_px || set.s[l.surface].x1() >= frame_w - 4;
}

const memory::TrackedObject* nearest_ahead(ExecutionContext& c, int cls, double within_px, double dy_lo, double dy_hi) {
  const auto& sc = c.notepad->scene;
  const memory::TrackedObject* best = nullptr;
  const double reach = within_px + sc.speed_px_s * c.latency_s;
  for (const auto& t : c.notepad->objects) {
    if (t.class_id != cls || !consistent(t)) continue;
    const double dx = t.x - sc.runner_x, dy = t.y - sc.runner_y;
    if (dx <= 0 || dx > reach || dy < dy_lo || dy > dy_hi) continue;
    if (!best || t.x < best->x) best = &t;
  }
  return best;
}

void hold(ExecutionContext& c, const Shadow& sh, double max_s) {
  auto& k = c.notepad->key;
  if (k.down && k.key == Key::Jump) return;
  // A hold, not a timed press: the key stays down until `release` (or max_s);
  // the press counter is the timed presses' (the runner times those itself).
  k.key = Key::Jump;
  k.down = true;
  k.pressed_at_s = c.now_s;
  k.release_at_s = c.now_s + max_s;
  var(c, sh.press_t) = c.now_s;
  var(c, sh.jumps) = var(c, sh.ground) > 0 ? 1 : var(c, sh.jumps) + 1;
  var(c, sh.ground) = 0;
}

// An offset beyond +-dead (px), else 0: smaller ones are jitter of the detected centre.
double beyond(double off, double dead) { return std::fabs(off) > dead ? off : 0; }
constexpr int kGateSamples = 5;
// A predicted offset this large (px) must show at least this share of itself
// in the detected one (poses move the detected centre by 5-15 px); once it
// has shown kSeenShare of itself, it is not checked again (a later pose, the
// jump that ends a dash, may hide it).
constexpr double kCheckOffsetPx = 18, kShownShare = 0.3, kSeenShare = 0.7;

enum { kPlayerClass, kSpeedFrames, kPlayerMaxX, kMaxDx, kBodyH, kFloatFall, kHoldMax, kGroundTol, kJoin, kMinSurface,
       kTrackPx, kFeetPx, kMinContrast, kLagFrames, kMinSpeed, kSkipPx, kSpeedMiddle, kDashS, kMinStrength, kTakeover,
       kReturn, kPullMin, kDashPush, kSpeedGate, kGateStale, kForget, kTrendMax, kTrendMin, kStartSpeed, kMaxPullShare };

// The camera's pull predicted from the agent's own dashes (their key lands
// latency_s after the press; a jump press ends one early).
void predict_pull(ExecutionContext& c, const Args& a, const Shadow& sh) {
  const double on = var(c, sh.dash_t) + c.latency_s;
  const double len = var(c, sh.press_t) > var(c, sh.dash_t)
                         ? std::min(var(c, sh.dash_s), var(c, sh.press_t) - var(c, sh.dash_t))
                         : var(c, sh.dash_s);
  c.external->pull.step(c.now_s, a.num(kReturn), a.num(kDashPush) * var(c, sh.zoom), on, on + len);
}

// The scroll speed: the window holds the running speed's (each shift less
// the pull over its frames); the present frame's pull is added back.
void measure_scroll(ExecutionContext& c, const Args& a, const Shadow& sh) {
  auto& ex = *c.external;
  auto& sc = c.notepad->scene;
  const auto& bb = *c.blackboard;
  const double k = a.num(kReturn);
  // The pull no press predicts over (t0, t1], per second: k x the detected
  // offset from home beyond the predicted one (a push the agent did not
  // make), past the detection's jitter.
  auto unforeseen = [&](double t0, double t1) {
    const double seen = player_home_offset(sc.runner_motion, t0, t1) - ex.pull.mean_offset_px(t0, t1);
    return k * beyond(seen, a.num(kPullMin));
  };
  // The whole pull over (t0, t1] per second: the predicted one plus that.
  auto pull_over = [&](double t0, double t1) {
    if (t1 <= t0) return 0.0;
    return ex.pull.moved_px(t0, t1) / (t1 - t0) + unforeseen(t0, t1);
  };
  sc.frame_dx = 0;
  if (c.twm && c.twm->size() >= 2) {
    // The shift that aligns the platforms' ends in this frame and one
    // lag_frames back in tWM (a longer baseline: traced points sit on the
    // tracer's grid, so one frame's shift is coarse).
    const int lag = std::clamp(static_cast<int>(a.integer(kLagFrames)), 1, c.twm->size() - 1);
    const auto& prev = c.twm->at(lag);
    const double dt = bb.time_s - prev.time_s > 0 ? bb.time_s - prev.time_s : c.dt_s * lag;
    const float skip = static_cast<float>(a.num(kSkipPx));
    // The shifts the platforms may show: the world's range, or near the one
    // the running speed and the pull predict (a slower layer, or ends paired
    // wrongly, vote for another); not while the window is young (its first
    // shifts may be wrong ones). The tolerance is a share of the running
    // speed's part: the pull's is predicted.
    double lo = a.num(kMinSpeed) * dt, hi = a.num(kMaxDx) * dt * 60;
    double& counted_t = var(c, sh.speed_t);
    const double run_px_s = ex.speed.speed_px_s();  // the window's, before this frame's shift (0: none yet)
    if (a.num(kSpeedGate) > 0 && ex.speed.samples() >= kGateSamples && c.now_s - counted_t < a.num(kGateStale)) {
      const double run = run_px_s * dt, expect = run + ex.pull.moved_px(prev.time_s, bb.time_s);
      lo = std::max(lo, expect - a.num(kSpeedGate) * run);
      hi = std::min(hi, expect + a.num(kSpeedGate) * run);
    }
    const ProfileShift v = ends_shift(bb.lines, prev.lines, c.frame_w, static_cast<float>(lo), static_cast<float>(hi),
                                      40, ex.vote_candidates, sc.runner_known ? sc.runner_x - skip : 0,
                                      sc.runner_known ? sc.runner_x + skip : -1);
    if (v.valid && v.contrast > a.num(kMinContrast)) {
      // Less the pull, what the world's own scroll moved; never below its least.
      const double pull = pull_over(prev.time_s, bb.time_s);
      const double moved = v.dx + pull * dt;
      // A large pull's error is the sample's (a dash's push mistimed, or one
      // the efference copy dropped): the running speed changes too slowly to
      // need those frames.
      const bool calm = a.num(kMaxPullShare) <= 0 || !ex.speed.valid() ||
                        std::fabs(pull) < a.num(kMaxPullShare) * run_px_s;
      if (calm && -moved >= a.num(kMinSpeed) * dt) {
        ex.speed.push(static_cast<float>(moved), dt, c.now_s);
        counted_t = c.now_s;
      }
      sc.frame_dx = static_cast<float>(v.dx * std::min(1.0, c.dt_s / dt));
    }
  }
  sc.speed_valid = ex.speed.valid();
  sc.speed_px_s = ex.speed.speed_at(c.now_s);
  if (!sc.speed_valid && a.num(kStartSpeed) > 0) {
    sc.speed_valid = true;
    sc.speed_px_s = a.num(kStartSpeed);
  }
  var(c, sh.base_v) = sc.speed_px_s;  // the running speed's scroll
  if (sc.speed_valid && sc.runner_known && sc.runner_motion.home_valid)
    sc.speed_px_s = std::max(0.0, sc.speed_px_s + ex.pull.pull_px_s() + unforeseen(c.now_s - 0.1, c.now_s));
}

}  // namespace

void register_unicorn_primitives(PrimitiveRegistry& r) {
  r.add_action(
      "curve_external_functions",
      {P::opt("player_class", V::integer(0)), P::opt("speed_frames", V::integer(15)),
       P::opt("player_max_x", V::number(260), "the player stays in the left half (frame px)"),
       P::opt("max_dx_px", V::number(16), "largest scroll per 1/60 s, frame px"),
       P::opt("body_h_px", V::number(30), "the body's height at the closest zoom"),
       P::opt("float_fall_px_s", V::number(70), "fall speed while a long hold floats, at the closest zoom"),
       P::opt("hold_max_s", V::number(1.6), "the float ends after so long a press"),
       P::opt("ground_tol_px", V::number(16), "feet this close to a top stand on it"),
       P::opt("join_px", V::number(3), "segments this close continue one surface"),
       P::opt("min_surface_px", V::number(40), "shorter chains are not platforms"),
       P::opt("track_px", V::number(60), "a player seen recently is the detection within this of its last place"),
       P::opt("feet_px", V::number(34), "from the player's detected centre down to its feet, at the closest zoom"),
       P::opt("min_contrast", V::number(0.4), "a scroll shift must have this many more votes than any other"),
       P::opt("lag_frames", V::integer(9), "the scroll is measured against the tWM record this many frames back"),
       P::opt("min_speed_px_s", V::number(270), "the world always scrolls at least this fast"),
       P::opt("skip_px", V::number(70), "surface ends this close to the player's x are its own blob"),
       P::opt("speed_middle_share", V::number(0), "the speed is the mean of this middle share of the window (0: its median)"),
       P::opt("dash_s", V::number(0.35), "a dash holds the altitude this long (s)"),
       P::opt("player_min_strength", V::number(0), "player detections weaker than this (votes x confidence) are not it"),
       P::opt("takeover_frames", V::integer(30), "a player detection far from the tracked place counts after so many frames unseen"),
       P::opt("camera_return_per_s", V::number(0), "unseen, the player's x returns to its home at this rate (0: held)"),
       P::opt("camera_pull_min_px", V::number(15), "the player's offsets from home up to this are detection jitter"),
       P::opt("dash_push_px_s", V::number(0),
              "the agent's own dash carries the player ahead this much faster, at the closest zoom: the camera's "
              "pull it causes is predicted from the press (0: read off the detected offset alone)"),
       P::opt("speed_gate", V::number(0),
              "a scroll shift counts only this close to the one the running speed and the pull predict: a share of the running speed's (0: any)"),
       P::opt("gate_stale_s", V::number(2), "... unless none has counted for this long"),
       P::opt("forget_after_frames", V::integer(0),
              "the player unseen this long (a lost life): the speed is measured afresh (0: never)"),
       P::opt("speed_trend_max_px_s2", V::number(0),
              "the window's trend (Theil-Sen) carries its level to the present frame, clamped to this (0: no trend)"),
       P::opt("speed_trend_min_px_s2", V::number(-1e9), "... and at least this (a speed that only rises; default: -the most)"),
       P::opt("start_speed_px_s", V::number(0),
              "a life starts at this scroll speed: the running speed until a shift is measured (0: none until then)"),
       P::opt("max_pull_share", V::number(0),
              "a shift counts only while the camera's pull over its frames is under this share of the running speed (0: any)")},
      [](ExecutionContext& c, const Args& a) {
        if (!c.external || !c.jump_model) return Status::error("curve_external_functions: no external state or jump model");
        auto& ex = *c.external;
        auto& np = *c.notepad;
        auto& sc = np.scene;
        const auto& bb = *c.blackboard;
        const Shadow sh = shadow(np);
        var(c, sh.body_h) = a.num(kBodyH);
        var(c, sh.float_fall) = a.num(kFloatFall);
        var(c, sh.hold_max) = a.num(kHoldMax);
        var(c, sh.join_px) = a.num(kJoin);
        var(c, sh.min_surface_px) = a.num(kMinSurface);
        var(c, sh.feet_px) = a.num(kFeetPx);
        var(c, sh.dash_s) = a.num(kDashS);
        if (ex.speed.frames() != a.integer(kSpeedFrames)) ex.speed.init(static_cast<int>(a.integer(kSpeedFrames)));
        ex.speed.middle_share = a.num(kSpeedMiddle);
        ex.speed.max_trend_px_s2 = a.num(kTrendMax);
        ex.speed.min_trend_px_s2 = a.num(kTrendMin);
        predict_pull(c, a, sh);
        const int player = static_cast<int>(a.integer(kPlayerClass));
        PlayerTrackDef pd;
        pd.player_class = player;
        pd.max_x = static_cast<float>(a.num(kPlayerMaxX));
        pd.min_strength = static_cast<float>(a.num(kMinStrength));
        pd.track_px = static_cast<float>(a.num(kTrackPx));
        pd.takeover_frames = static_cast<int>(a.integer(kTakeover));
        pd.return_per_s = a.num(kReturn);
        pd.push_s = a.num(kDashS);  // the push that carries the player ahead on the screen is a dash
        pd.push_offset_px = static_cast<float>(ex.pull.offset_px());
        track_player(sc, bb.detections, pd, c.now_s, c.dt_s);
        // The efference copy checked by sight: a push the player does not
        // show (a key that went nowhere) is dropped.
        if (sc.runner_detected && sc.runner_motion.home_valid && ex.pull.offset_px() > kCheckOffsetPx) {
          const double shown = sc.runner_x - sc.runner_motion.home_x, predicted = ex.pull.offset_px();
          if (shown >= kSeenShare * predicted) var(c, sh.seen_t) = var(c, sh.dash_t);
          else if (var(c, sh.seen_t) != var(c, sh.dash_t) && shown < kShownShare * predicted) ex.pull.cancel();
        }
        if (a.integer(kForget) > 0 && sc.frames_since_runner > a.integer(kForget)) {
          ex.speed.reset();  // a new life may start at another speed
          ex.pull.reset();
        }
        // The player's height above the surface under it, kept from its last
        // detection: carried, it follows that surface (a ramp, an arch) where
        // it runs on one; in the air, or over a gap, its y is held.
        SurfaceSet set;
        surfaces(c, sh, set);
        {
          const float tol = static_cast<float>(a.num(kGroundTol));
          const float feet = static_cast<float>(feet_y(c, sh));
          const int under = surface_below(set, sc.runner_x, feet, tol);
          float top = 0;
          const bool on = under >= 0 && set.s[under].y_at(sc.runner_x, &top) && top - feet <= tol;
          auto& motion = sc.runner_motion;
          if (sc.runner_detected) motion.y_above_surface = on ? top - sc.runner_y : -1;
          else if (sc.runner_known && motion.y_above_surface >= 0 && on) sc.runner_y = top - motion.y_above_surface;
        }
        measure_scroll(c, a, sh);
        float dx = sc.frame_dx;
        if (dx == 0 && sc.speed_valid) dx = static_cast<float>(-sc.speed_px_s * c.dt_s);
        MatchDef md;
        md.exclude_class = player;
        md.tol_px = 40;
        match_objects(np.objects, np.next_object_id, bb.detections, dx, md);

        // The jump's shadow: the vertical speed the model gives for what was held.
        // The zoom follows the running speed, not the camera's pull.
        var(c, sh.zoom) = sc.speed_valid ? zoom_at(*c.jump_model, var(c, sh.base_v)) : 1.0;
        const FlightModel m = flight_model(*c.jump_model, var(c, sh.base_v), var(c, sh.float_fall), var(c, sh.hold_max));
        const double t_press = c.now_s - var(c, sh.press_t);
        double& vy = var(c, sh.vy);
        const bool dash_on = dashing(c, sh);
        if (dash_on) vy = 0;  // a dash holds altitude
        else if (jump_held(c) && t_press < m.rise_cap_s) vy = -m.rise;
        else if (jump_held(c) && t_press < m.hold_max_s) vy = std::min(vy + m.gravity * c.dt_s, m.float_fall);
        else vy = std::min(vy + m.gravity * c.dt_s, m.max_fall);
        // On the ground: feet on a top, and not just after a press.
        const float feet = static_cast<float>(feet_y(c, sh));
        const int under = surface_below(set, sc.runner_x, feet, static_cast<float>(a.num(kGroundTol)));
        float top = 0;
        const bool touching = under >= 0 && set.s[under].y_at(sc.runner_x, &top) && top - feet <= a.num(kGroundTol);
        if (touching && t_press > 0.2 && vy >= 0) {
          var(c, sh.ground) = 1;
          var(c, sh.jumps) = 0;
          vy = 0;
        } else if (!touching && !dash_on) {
          // Not while dashing: the dash holds the altitude (on the ground it
          // runs on), and its sprite (streak, glow) moves the detected centre.
          var(c, sh.ground) = 0;
        }
        return Status::ok();
      },
      "player, object matching, scroll speed, surfaces from the traced tops, the jump's shadow");

  r.add_predicate("player_found", {P::opt("max_missing_frames", V::integer(40), "an explosion hides it this long")},
                  [](ExecutionContext& c, const Args& a) {
                    const auto& sc = c.notepad->scene;
                    return sc.runner_known && sc.frames_since_runner <= a.integer(0);
                  }, "player found? (detected, or assumed where it was for a while)");

  r.add_predicate("on_ground", {}, [](ExecutionContext& c, const Args&) {
    const Shadow sh = shadow(*c.notepad);
    return var(c, sh.ground) > 0 && !jump_held(c);
  }, "are the feet on a surface (not in a jump)?");

  r.add_predicate(
      "edge_ahead",
      {P::opt("lead_s", V::number(0.1), "the surface ends (or a wall rises) this soon at the current speed"),
       P::opt("min_px", V::number(12)), P::opt("gap_px", V::number(14), "a surface starting this close after the end continues it"),
       P::opt("step_px", V::number(6), "a top this much above the feet is a wall"),
       P::opt("drop_px", V::number(90), "a continuing surface at most this far below the feet")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (!sc.runner_known || !sc.speed_valid) return false;
        const Shadow sh = shadow(*c.notepad);
        SurfaceSet set;
        surfaces(c, sh, set);
        const float feet = static_cast<float>(feet_y(c, sh));
        const double half_w = body_h(c, sh) * 0.67;
        const double front = sc.runner_x + half_w, reach = std::max(a.num(1), sc.speed_px_s * (a.num(0) + c.latency_s));
        const int cur = surface_below(set, sc.runner_x, feet, 16);
        // A wall: a surface starting ahead whose top is above the feet; the
        // press comes earlier by the time the model's rise needs to clear it.
        const FlightModel m = flight_model(*c.jump_model, var(c, sh.base_v), var(c, sh.float_fall), var(c, sh.hold_max));
        for (int i = 0; i < set.n; ++i) {
          if (i == cur) continue;
          const Surface& s = set.s[i];
          float top;
          if (s.x0() <= sc.runner_x || !s.y_at(s.x0(), &top) || top >= feet - a.num(3) || top < feet - 200) continue;
          const double rise_s = m.rise > 0 ? (feet - top + 4) / m.rise : 0;
          if (s.x0() - front <= reach + sc.speed_px_s * rise_s) return true;
        }
        if (cur < 0) return false;
        const Surface& s = set.s[cur];
        if (s.x1() >= c.frame_w - 4) return false;  // runs off the frame: the end is not in sight
        if (s.x1() - (sc.runner_x - half_w) > reach + 2 * half_w) return false;
        // Does another surface continue it at about this height?
        for (int i = 0; i < set.n; ++i) {
          if (i == cur) continue;
          float top;
          const float xs = std::max(set.s[i].x0(), s.x1());
          if (set.s[i].x0() <= s.x1() + a.num(2) && set.s[i].x1() > s.x1() + 8 && set.s[i].y_at(xs, &top) &&
              top >= feet - a.num(3) && top <= feet + a.num(4))
            return false;
        }
        return true;
      },
      "is the platform's edge (or a wall) close ahead?");

  r.add_predicate(
      "release_lands",
      {P::opt("clearance_px", V::number(4)), P::opt("min_run_px", V::number(60), "surface left after the landing")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (!sc.runner_known || !sc.speed_valid) return false;
        const Shadow sh = shadow(*c.notepad);
        SurfaceSet set;
        surfaces(c, sh, set);
        return lands_safely(predict(c, sh, set, false, a.num(0)), set, a.num(1), c.frame_w);
      },
      "the jump model: does releasing the key now land on a seen surface?");

  r.add_predicate(
      "hold_falls_short", {P::opt("clearance_px", V::number(4))},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        if (!sc.runner_known || !sc.speed_valid) return false;
        const Shadow sh = shadow(*c.notepad);
        SurfaceSet set;
        surfaces(c, sh, set);
        const Landing l = predict(c, sh, set, true, a.num(0));
        return l.kind == Landing::Kind::Wall || l.kind == Landing::Kind::Falls;
      },
      "the jump model: does even holding on hit a wall or fall?");

  r.add_predicate(
      "surface_ahead", {P::opt("min_px", V::number(20), "starting at least this far right of the player")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        const Shadow sh = shadow(*c.notepad);
        SurfaceSet set;
        surfaces(c, sh, set);
        for (int i = 0; i < set.n; ++i)
          if (set.s[i].x1() > sc.runner_x + a.num(0)) return true;
        return false;
      }, "is any platform in sight ahead (or under) the player?");

  r.add_predicate("player_low", {P::opt("frac", V::number(0.62), "feet below this share of the frame height")},
                  [](ExecutionContext& c, const Args& a) {
                    const Shadow sh = shadow(*c.notepad);
                    return feet_y(c, sh) > a.num(0) * c.frame_h && var(c, sh.vy) > 0;
                  }, "falling in the lower part of the frame (the camera keeps the ground there)?");

  r.add_predicate("jumps_left", {P::opt("jumps", V::integer(2), "presses from the ground to the last in the air")},
                  [](ExecutionContext& c, const Args& a) {
                    const Shadow sh = shadow(*c.notepad);
                    return var(c, sh.jumps) < a.integer(0);
                  }, "is a press in the air left?");

  r.add_predicate(
      "target_ahead",
      {P::req("class", ValueType::Int, "the classifier's class"), P::opt("within_px", V::number(150)),
       P::opt("above_px", V::number(40), "the target's centre at most this far above the player's"),
       P::opt("below_px", V::number(40), "... and at most this far below (negative: at least so far above)")},
      [](ExecutionContext& c, const Args& a) {
        return nearest_ahead(c, static_cast<int>(a.integer(0)), a.num(1), -a.num(2), a.num(3)) != nullptr;
      }, "a consistent object of the class ahead, this close and at about this height?");

  r.add_predicate("dashing", {}, [](ExecutionContext& c, const Args&) {
    return dashing(c, shadow(*c.notepad));
  }, "is a dash holding the altitude now (no jump press since it began)?");

  r.add_predicate("dash_ready", {P::opt("cooldown_s", V::number(1.0))}, [](ExecutionContext& c, const Args& a) {
    const Shadow sh = shadow(*c.notepad);
    return c.now_s - var(c, sh.dash_t) >= a.num(0);
  }, "has the dash recharged?");

  r.add_predicate(
      "surface_continues", {P::opt("ahead_s", V::number(0.7), "the current surface goes on this long at the current speed")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        const Shadow sh = shadow(*c.notepad);
        SurfaceSet set;
        surfaces(c, sh, set);
        const int cur = surface_below(set, sc.runner_x, static_cast<float>(feet_y(c, sh)), 16);
        if (cur < 0) return false;
        const Surface& s = set.s[cur];
        return s.x1() >= c.frame_w - 4 || s.x1() - sc.runner_x >= sc.speed_px_s * a.num(0);
      }, "is the ground safe for a hop (no edge within ahead_s)?");

  r.add_action("hold_jump", {P::opt("max_ms", V::number(1600), "released at the latest after so long")},
               [](ExecutionContext& c, const Args& a) {
                 hold(c, shadow(*c.notepad), a.num(0) / 1000.0);
                 return Status::ok();
               }, "presses the jump key and keeps it held (until release_jump)");

  r.add_action("release_jump", {}, [](ExecutionContext& c, const Args&) {
    if (jump_held(c)) c.notepad->key.down = false;
    return Status::ok();
  }, "releases a held jump key");

  r.add_action("air_jump", {P::opt("max_ms", V::number(1600))}, [](ExecutionContext& c, const Args& a) {
    // A new press needs the key up first: release this frame, press the next.
    if (jump_held(c)) c.notepad->key.down = false;
    else hold(c, shadow(*c.notepad), a.num(0) / 1000.0);
    return Status::ok();
  }, "the press in the air (the key goes up for a frame first)");

  r.add_action("dash_now", {P::opt("key", V::string("dash")), P::opt("ms", V::number(80)),
                            P::opt("refunds_jump", V::boolean(true), "a dash gives back the air press")},
               [](ExecutionContext& c, const Args& a) {
                 const Shadow sh = shadow(*c.notepad);
                 press_key_for(c, key_from_name(a.str(0)), a.num(1) / 1000.0);
                 var(c, sh.dash_t) = c.now_s;
                 if (a.flag(2) && var(c, sh.jumps) >= 2) var(c, sh.jumps) = 1;
                 return Status::ok();
               }, "dashes (a timed press of the dash key)");

  r.add_action("look_ahead", {P::opt("ahead_px", V::number(200))}, [](ExecutionContext& c, const Args& a) {
    const auto& sc = c.notepad->scene;
    const Shadow sh = shadow(*c.notepad);
    SurfaceSet set;
    surfaces(c, sh, set);
    // The start of the first surface ahead, else a point ahead of the player.
    for (int i = 0; i < set.n; ++i)
      if (set.s[i].x0() > sc.runner_x + 20) { gaze_to(c, set.s[i].x0(), set.s[i].y[0]); return Status::ok(); }
    gaze_to(c, sc.runner_x + static_cast<float>(a.num(0)), sc.runner_y);
    return Status::ok();
  }, "gaze at the next surface's start, else ahead of the player");
}

}  // namespace star::executive
