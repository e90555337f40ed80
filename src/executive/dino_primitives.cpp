// The `dino` game's primitives (Chromium's T-Rex runner, played through the
// screen). Geometry is in prepared-frame pixels (the 600x150 canvas is
// prepared to 1024x256: 1.707 px per canvas px): the dino stands at canvas
// x 50..94 with its feet on the ground line (prepared y ~236); cacti stand on
// the ground; birds fly with their centre at canvas y ~70 (high: stay on the
// ground), ~95 (mid: duck) or ~120 (low: jump) (facts sheet sections 2-3).
//
// The external functions reuse the general ones (displacement vote, speed,
// matching, the runner's position); what is dino-specific is which obstacle is
// next and how to get past it, and noticing that the world stands still
// (before the first game, and after a crash), which calls for a restart.
#include <algorithm>
#include <cmath>

#include "executive/context.h"
#include "executive/primitive_sets.h"

namespace star::executive {
namespace {

using V = Value;
using P = ParamSpec;

constexpr const char* kStillTimer = "dino.still";

int still_timer(memory::ActiveScriptNotepad& np) {
  int t = np.find_timer(kStillTimer);
  return t >= 0 ? t : np.define_timer(kStillTimer);  // once, on the first frame
}

// The next thing to get past: a run of tracked obstacles ahead of the dino's
// front whose members are at most `group_px` apart (a cactus group), nearest first.
struct Next {
  bool found = false;
  int class_id = -1;
  float x_near = 0, x_far = 0, y = 0;  // centres of the first and last member, the first's height
  int members = 0;
};

struct Classes {
  int dino, cactus, bird;
};

// Birds whose centre is above high_y fly over a standing dino: not obstacles.
Next next_obstacle(const ExecutionContext& c, const Classes& k, float back_x, float high_y, float group_px) {
  Next n;
  const auto& objs = c.notepad->objects;
  const memory::TrackedObject* first = nullptr;
  for (const auto& o : objs) {
    if (o.missed > 1 || (o.class_id != k.cactus && o.class_id != k.bird)) continue;
    if (o.class_id == k.bird && o.y < high_y) continue;
    if (o.x < back_x) continue;
    if (!first || o.x < first->x) first = &o;
  }
  if (!first) return n;
  n.found = true;
  n.class_id = first->class_id;
  n.x_near = n.x_far = first->x;
  n.y = first->y;
  n.members = 1;
  // Extend the group to the right while members are close.
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& o : objs) {
      if (o.missed > 1 || o.class_id != n.class_id || o.x <= n.x_far || o.x > n.x_far + group_px) continue;
      n.x_far = o.x;
      ++n.members;
      grew = true;
    }
  }
  return n;
}

double speed_of(const ExecutionContext& c, double fallback) {
  const auto& sc = c.notepad->scene;
  return sc.speed_valid && sc.speed_px_s > 50 ? sc.speed_px_s : fallback;
}

// Parameter layouts shared by the predicates below.
#define DINO_CLASS_PARAMS                                                                                   \
  P::opt("dino_class", V::integer(0)), P::opt("cactus_class", V::integer(1)), P::opt("bird_class", V::integer(2))
Classes classes_of(const Args& a) {
  return {static_cast<int>(a.integer(0)), static_cast<int>(a.integer(1)), static_cast<int>(a.integer(2))};
}

// The dino's centre x (Chromium 156 runs it at canvas x 13..57: prepared ~60); front/back are +- half its width (44 canvas px -> 75 prepared).
// The dino never moves sideways: its detections jitter over its parts (head at
// ~95, tail at ~35), so its x is the game's constant, and only detections right
// of its front (prepared x ~97) can be obstacles: the CNN labels some patches
// of the dino's own legs and head as cactus or bird.
float dino_x(const ExecutionContext&) { return 60.0f; }
constexpr float kObstacleMinX = 110.0f;

}  // namespace

void register_dino_primitives(PrimitiveRegistry& r) {
  r.add_action(
      "dino_external_functions",
      {DINO_CLASS_PARAMS, P::opt("dino_max_x", V::number(0.3), "the dino stays in the left 30% (fraction of the width)"),
       P::opt("speed_frames", V::integer(8), "frames of displacements for the speed"),
       P::opt("max_dx_px", V::number(90), "largest scroll step between two frames (13 px/tick x 1.7 x 4 ticks)")},
      [](ExecutionContext& c, const Args& a) {
        if (!c.external) return Status::error("dino_external_functions: no external state in the context");
        auto& ex = *c.external;
        auto& np = *c.notepad;
        auto& sc = np.scene;
        const auto& bb = *c.blackboard;
        const Classes k = classes_of(a);
        if (ex.speed.frames() != a.integer(4)) ex.speed.init(static_cast<int>(a.integer(4)));
        update_runner(sc, bb.detections, k.dino, static_cast<float>(a.num(3) * c.frame_w));
        sc.frame_dx = 0;
        bool still = false;
        if (c.twm && c.twm->size() >= 2) {
          DisplacementVoteDef vd;
          vd.max_dx_px = static_cast<float>(a.num(5));
          vd.exclude_class = k.dino;
          vd.frame_width = c.frame_w;
          const auto& prev = c.twm->at(1);
          DisplacementVote v = vote_displacement(bb, prev, vd, ex.vote_candidates, ex.vote_hist);
          if (v.valid) {
            sc.frame_dx = v.dx;
            still = v.dx == 0 && v.support >= 2;
          }
        }
        sc.speed_valid = ex.speed.valid();
        sc.speed_px_s = ex.speed.speed_px_s();
        float dx = sc.frame_dx;
        if (dx == 0 && sc.speed_valid && !still) dx = static_cast<float>(-sc.speed_px_s * c.dt_s);
        MatchDef md;
        md.exclude_class = k.dino;
        md.tol_px = 30;
        match_objects(np.objects, np.next_object_id, bb.detections, dx, md);
        const int t = still_timer(np);
        if (!still) np.timer(t).running = false;
        else if (!np.timer(t).running) np.start_timer(t, c.now_s, 0);
        // The nearest obstacle, for the gaze and the debugger; its own motion
        // gives the speed (the displacement vote has too few objects here).
        const Next n = next_obstacle(c, k, kObstacleMinX, 0, 60);
        if (n.found && sc.obstacle_found && c.dt_s > 0) {
          const float odx = n.x_near - sc.obstacle_x;  // <= 0: scrolling right to left
          if (odx < -2 && odx > -static_cast<float>(a.num(5))) ex.speed.push(odx, c.dt_s);
        }
        sc.speed_valid = ex.speed.valid();
        sc.speed_px_s = ex.speed.speed_px_s();
        sc.obstacle_found = n.found;
        sc.obstacle_class = n.class_id;
        sc.obstacle_x = n.x_near;
        sc.obstacle_y = n.y;
        return Status::ok();
      },
      "the dino, scroll speed, object matching, the nearest obstacle, and whether the world stands still");

  r.add_predicate("dino_found", {}, [](ExecutionContext& c, const Args&) { return c.notepad->scene.runner_known; },
                  "the dino detected now, or assumed where it was");

  r.add_predicate(
      "world_still", {P::opt("for_ms", V::number(1300), "standing still at least this long")},
      [](ExecutionContext& c, const Args& a) {
        auto& np = *c.notepad;
        const int t = np.find_timer(kStillTimer);
        return t >= 0 && np.timer(t).running && c.now_s - np.timer(t).start_s >= a.num(0) / 1000.0;
      },
      "nothing has moved for a while: the game has not started, or it is over (restart after 1200 ms)");

  // obstacle_coming parameter indices
  enum { kKind = 3, kWithin, kHalfDino, kHalfObstacle, kHighY, kMidY, kSpeed };
  r.add_predicate(
      "obstacle_coming",
      {DINO_CLASS_PARAMS, P::one_of("kind", {"jump", "duck"}),
       P::opt("within_s", V::number(0.15), "time to reach the dino's front at the measured speed"),
       P::opt("half_dino_px", V::number(37), "half the dino's width"),
       P::opt("half_obstacle_px", V::number(18), "half an obstacle's width (cactus 17-25 canvas px, bird 46)"),
       P::opt("high_y", V::number(140), "birds centred above this fly over a standing dino"),
       P::opt("mid_y", V::number(186), "birds centred between high_y and this: duck; lower: jump"),
       P::opt("speed_px_s", V::number(900), "speed to assume before one is measured (Chromium 156 starts at ~530 canvas px/s)")},
      [](ExecutionContext& c, const Args& a) {
        const Classes k = classes_of(a);
        const float half_dino = static_cast<float>(a.num(kHalfDino));
        const float front = dino_x(c) + half_dino;
        // Only what is ahead of the dino's centre: patches of its own legs and tail
        // (classified as cactus now and then) must not make it jump.
        const Next n = next_obstacle(c, k, std::max(kObstacleMinX, front - 10), static_cast<float>(a.num(kHighY)), 60);
        if (!n.found) return false;
        const bool mid_bird = n.class_id == k.bird && n.y < a.num(kMidY);
        if ((a.str(kKind) == "duck") != mid_bird) return false;
        const double gap = n.x_near - a.num(kHalfObstacle) - front;
        const double v = speed_of(c, a.num(kSpeed));
        // The key lands c.latency_s later: decide that much earlier.
        return gap <= v * (a.num(kWithin) + c.latency_s);
      },
      "is an obstacle of this kind (jump: cactus or low bird; duck: mid bird) about to reach the dino?");

  r.add_predicate(
      "dino_airborne", {P::opt("air_ms", V::number(520), "a full jump lasts 33-35 ticks (0.57 s)")},
      [](ExecutionContext& c, const Args& a) {
        const auto& key = c.notepad->key;
        return key.presses > 0 && key.key == Key::Jump && c.now_s - key.pressed_at_s < a.num(0) / 1000.0;
      },
      "a jump was pressed less than a jump's time ago (the dino is in the air)");

  r.add_action(
      "dino_jump",
      {DINO_CLASS_PARAMS, P::opt("short_ms", V::number(90), "a hop: released just past the 30 px minimum (54-65 px high)"),
       P::opt("full_ms", V::number(260), "a full jump (87-93 px high)"),
       P::opt("tall_y", V::number(203), "cacti centred above this are the 50 px tall ones"),
       P::opt("hop_below_px_s", V::number(0), "hop over single small cacti only below this speed (0: never hop)")},
      [](ExecutionContext& c, const Args& a) {
        const Classes k = classes_of(a);
        const Next n = next_obstacle(c, k, kObstacleMinX, 140, 60);
        const bool small_single = n.found && n.class_id == k.cactus && n.members == 1 && n.y >= a.num(5);
        const bool hop = small_single && speed_of(c, 900) < a.num(6);
        press_key_for(c, Key::Jump, (hop ? a.num(3) : a.num(4)) / 1000.0);
        return Status::ok();
      },
      "jumps over the next obstacle: a hop for a single small cactus at low speed, else a full jump");

  r.add_action("dino_duck", {P::opt("ms", V::number(120), "hold Down this long (pressed again each frame while needed)")},
               [](ExecutionContext& c, const Args& a) {
                 press_key_for(c, Key::Down, a.num(0) / 1000.0);
                 return Status::ok();
               }, "ducks (Down held) under a mid-height bird");

  r.add_action("restart", {P::opt("ms", V::number(60))},
               [](ExecutionContext& c, const Args& a) {
                 press_key_for(c, Key::Jump, a.num(0) / 1000.0);
                 auto& np = *c.notepad;
                 const int t = still_timer(np);
                 np.timer(t).running = false;  // wait a full still period before pressing again
                 np.objects.clear();
                 return Status::ok();
               }, "starts or restarts the game (Space, released after the 1200 ms the game ignores it)");

  r.add_action(
      "look_ahead",
      {P::opt("ahead_px", V::number(260), "gaze this far ahead of the dino, along the ground"),
       P::opt("obstacle_weight", V::number(0.5), "move this share of the way to the next obstacle")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        float x = dino_x(c) + static_cast<float>(a.num(0));
        const float y = sc.runner_known ? sc.runner_y : 0.78f * c.frame_h;
        if (sc.obstacle_found && sc.obstacle_x > dino_x(c))
          x += static_cast<float>(a.num(1)) * (sc.obstacle_x - x);
        c.gaze_x = std::clamp(x, 0.0f, static_cast<float>(c.frame_w - 1));
        c.gaze_y = std::clamp(y, 0.0f, static_cast<float>(c.frame_h - 1));
        c.gaze_moved = true;
        return Status::ok();
      },
      "looks ahead along the ground, drawn towards the next obstacle");
}

}  // namespace star::executive
