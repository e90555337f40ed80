// The `dino` game's primitives (Chromium's T-Rex runner, played through the
// screen). Geometry is in prepared-frame pixels (the 600x150 canvas is
// prepared to 1024x256: kPx = 1.707 px per canvas px on both axes): the dino
// runs at canvas x 13..57 with its feet on the ground line (prepared y ~236);
// cacti stand on the ground; birds fly with their centre at canvas y ~70
// (high: stay on the ground), ~95 (mid: duck) or ~120 (low: jump) (facts
// sheet sections 2-3).
//
// What the traces of session 4 showed (star-rt play --screen --trace):
// - the speed came from the nearest obstacle's step between frames only, with
//   a bound of 90 px a step; between obstacles it kept a stale median
//   (50-190 px/s against a true ~650), so the first jump of a game came
//   100-200 ms late and ended it;
// - a full jump lasts ~0.57 s; a cactus 170-250 canvas px behind the one just
//   jumped arrived while the dino was still falling, and the press made in
//   the air was lost;
// - "in the air" was a timer from the press, not what the dino did.
// So: every tracked obstacle's own step gives a speed sample (bounded per
// second, not per frame), with the game's lowest speed as a floor; the jump
// is timed so that the obstacle's passage is centred in the jump's clearance
// window (from the measured key latency); once the obstacle is behind, Down
// drops the dino fast (the game's speed drop) so it can jump again; "in the
// air" is the dino's detected height; a mid bird is ducked under until it
// has passed, even after it has left the look-ahead.
//
// The primitives keep their state between frames in one DinoState per
// registry (one per agent); a restart (or a fresh script) resets it.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "executive/context.h"
#include "executive/primitive_sets.h"

namespace star::executive {
namespace {

using V = Value;
using P = ParamSpec;

constexpr const char* kStillTimer = "dino.still";
constexpr float kPx = 1024.0f / 600.0f;  // prepared px per canvas px

// Chromium 156: the dino's collision boxes span canvas x 14..52 at the body,
// 22..38 at the legs; its centre detection sits at prepared x ~60.
constexpr float kDinoX = 60.0f;
constexpr float kDinoFront = 44.0f * kPx;  // front of the lower body boxes (canvas 13 + 31)
constexpr float kDinoBack = 16.0f * kPx;   // back of the legs and tail boxes (canvas 13 + 3)
// Detections left of this are the dino's own parts as often as obstacles (the
// CNN calls its head a bird and its legs a cactus, and the ducking dino, 59
// canvas px long, reaches prepared x ~125): not the next obstacle. Jumps are
// decided with the obstacle 100-250 px further right.
constexpr float kObstacleMinX = 140.0f;
// Obstacles enter at the right edge and move left, so a real one's track
// starts far right of the dino (~1,000 px; a track lost and found again, or a
// class flip, starts where it was). A track born left of this is the dino's
// own picture: session 9's traces showed a one-frame "bird" at prepared x
// ~141, y ~204 as the dino landed, in 5 of 6 deaths: the agent jumped for it,
// was in the air when the real cactus came and jumped again too late.
constexpr float kBornMinX = 240.0f;
// Dino detections right of this are its head, left of it its body (the
// standing dino's parts centre at prepared x ~70 and ~88).
constexpr float kHeadX = 80.0f;
// Below this (the ground line at ~236) a "dino" detection is the ground under it.
constexpr float kDinoLowestY = 230.0f;

// A full jump's height above the ground (canvas px) tick by tick from the
// take-off, at 60 Hz (trex.js physics: v0 = -10 - speed/10, gravity 0.6, the
// rise capped at -5 once 30 px up), and the speed drop's fall: Down sets the
// velocity to 1 px/tick down and triples it (SPEED_DROP_COEFFICIENT 3).
constexpr std::array<float, 35> kFullJump = {11, 21, 30, 39, 47, 55, 62, 68, 73, 77, 81, 84, 87, 89, 90, 91, 91, 91,
                                             90, 88, 86, 83, 80, 76, 71, 66, 60, 54, 47, 39, 31, 22, 13, 3, 0};
// Ticks a speed drop takes to fall h canvas px.
int drop_ticks(float h) {
  float v = 1, fallen = 0;
  int n = 0;
  while (fallen < h && n < 30) {
    fallen += std::round(v * 3);
    v += 0.6f;
    ++n;
  }
  return n;
}
// The game's acceleration at 60 fps (0.001 canvas px per tick per tick) and
// its top speed (13 px per tick), in prepared px/s per s and prepared px/s.
constexpr double kAccel = 0.001 * 60 * 60 * kPx;
constexpr double kTopSpeed = 13 * 60 * kPx;
// Still this long: crashed (or not started). Chromium under load repeats a
// frame now and then (twice in a row at most, ~50 ms, in the traces).
constexpr double kCrashStillS = 0.3;
// The score and HI score digits (canvas y 5..18): never obstacles.
constexpr float kScoreBottomY = 24.0f * kPx;

int still_timer(memory::ActiveScriptNotepad& np) {
  int t = np.find_timer(kStillTimer);
  return t >= 0 ? t : np.define_timer(kStillTimer);  // once, on the first frame
}

struct DinoState {
  // Each track's x before this frame's matching (by id): its own step is a speed sample.
  struct Prev {
    int id;
    float x;
  };
  std::array<Prev, 64> prev{};
  int n_prev = 0;
  // Where and when each track was first seen: its speed over its whole life
  // (0.1 s or more) is a sample far steadier than one frame's step (a 5 px
  // jitter over a 20 ms frame is 250 px/s).
  struct First {
    int id;
    float x;
    double t;
  };
  std::array<First, 64> first{}, first_next{};
  int n_first = 0;
  // Speed samples, prepared px/s (a ring; median of the newest `frames`).
  std::array<float, 32> samples{};
  int n_samples = 0, head = 0;
  float speed = 0;  // 0: nothing measured yet in this game
  double dt_ema = 1.0 / 20;
  // The dino's height, from its lowest detection in its column.
  float rest_y = 207;       // its body's centre when standing (learned)
  float head_rest_y = 176;  // its head's
  float y = 207;            // the body's centre (from the higher part)
  bool seen = false, airborne = false;
  double seen_air_s = -10;
  // The current jump: when it was pressed, when its obstacle is behind the dino.
  double jump_s = -10, clear_s = -10, drop_s = -10;
  // The press that obstacle_coming / obstacle_cleared planned goes down this
  // long after the frame (timed between frames: the runner sends it then).
  double jump_delay_s = 0, drop_delay_s = 0;
  double duck_until_s = -10;
  double down_until_s = -10;  // the duck's press is held until then
  // From a jump's decision (its frame's capture time) to the first frame that
  // shows the dino up: the key's way through X and Chromium plus the capture's
  // own age (both count: the obstacle was that much further along). Measured
  // on every jump; under load it grows from ~0.1 to 0.25 s.
  double lag_s = 0.11;
  // The newest measurements; the lag is their median, so that a few rises
  // seen late (the dino lost for a frame or two, as in night mode's fade)
  // do not move every following jump early.
  std::array<double, 5> lags{};
  int n_lags = 0, lag_head = 0;
  void push_lag(double v) {
    lags[lag_head] = v;
    lag_head = (lag_head + 1) % static_cast<int>(lags.size());
    n_lags = std::min(n_lags + 1, static_cast<int>(lags.size()));
    // The unfilled slots sort last, so the median of the n filled ones is m[n / 2].
    std::array<double, 5> m;
    for (size_t i = 0; i < m.size(); ++i)
      m[i] = static_cast<int>(i) < n_lags ? lags[i] : std::numeric_limits<double>::infinity();
    std::sort(m.begin(), m.end());
    lag_s = std::clamp(m[static_cast<size_t>(n_lags / 2)], 0.06, 0.35);
  }
  bool rise_pending = false;
  double game_start_s = -1;  // first moving frame of this game
  bool was_stopped = true;    // still for kCrashStillS or longer (and not moving since)
  double still_since_s = -1;  // the current still run's first frame
  int64_t last_frames = -1;
  void reset() { *this = DinoState{}; }

  void push_speed(float v, int frames) {
    samples[head] = v;
    head = (head + 1) % static_cast<int>(samples.size());
    n_samples = std::min(n_samples + 1, static_cast<int>(samples.size()));
    const int n = std::min(n_samples, std::max(1, frames));
    std::array<float, 32> s{};
    for (int i = 0; i < n; ++i) s[i] = samples[(head - 1 - i + 64) % static_cast<int>(samples.size())];
    std::nth_element(s.begin(), s.begin() + n / 2, s.begin() + n);
    speed = s[n / 2];
  }
};
using StatePtr = std::shared_ptr<DinoState>;

// The next thing to get past: a run of tracked obstacles ahead of the dino
// whose members are at most `group_px` apart (a cactus group), nearest first.
struct Next {
  bool found = false;
  int class_id = -1;
  float x_near = 0, x_far = 0, y = 0;  // centres of the first and last member, the first's height
  float y_low = 0;  // the lowest detection within 40 px of the first: a cactus has one near the ground
  int members = 0;
};

struct Classes {
  int dino, cactus, bird;
};

// Anything whose centre is above high_y (a high bird, whatever the CNN calls
// it) flies over a standing dino: not an obstacle.
Next next_obstacle(const ExecutionContext& c, const Classes& k, float min_x, float high_y, float group_px) {
  Next n;
  const auto& objs = c.notepad->objects;
  const memory::TrackedObject* first = nullptr;
  auto usable = [&](const memory::TrackedObject& o) {
    if (o.missed > 1 || (o.class_id != k.cactus && o.class_id != k.bird)) return false;
    if (o.y < kScoreBottomY || o.x < min_x || o.first_x < kBornMinX) return false;
    return o.y >= high_y;
  };
  for (const auto& o : objs)
    if (usable(o) && (!first || o.x < first->x)) first = &o;
  if (!first) return n;
  n.found = true;
  n.class_id = first->class_id;
  n.x_near = n.x_far = first->x;
  n.y = n.y_low = first->y;
  n.members = 1;
  for (const auto& o : objs)
    if (usable(o) && std::abs(o.x - first->x) < 40) n.y_low = std::max(n.y_low, o.y);
  // Extend the group to the right while members are close.
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& o : objs) {
      if (!usable(o) || o.class_id != n.class_id || o.x <= n.x_far || o.x > n.x_far + group_px) continue;
      n.x_far = o.x;
      ++n.members;
      grew = true;
    }
  }
  return n;
}

// Parameter layouts shared by the predicates below.
#define DINO_CLASS_PARAMS                                                                                   \
  P::opt("dino_class", V::integer(0)), P::opt("cactus_class", V::integer(1)), P::opt("bird_class", V::integer(2))
Classes classes_of(const Args& a) {
  return {static_cast<int>(a.integer(0)), static_cast<int>(a.integer(1)), static_cast<int>(a.integer(2))};
}

// Half widths (prepared px) of what a detection's centre stands for: a large
// cactus is 25 canvas px wide, a bird 46.
float half_width(const Classes& k, int class_id) { return class_id == k.bird ? 23.0f * kPx : 13.0f * kPx; }
// Off the ground (centre above any cactus' top half): a bird, whatever the class.
constexpr float kFlyingY = 176.0f;

// Times (s from now) at which the group's near edge reaches the dino's front
// and its far edge passes the dino's back, at speed v.
struct Passage {
  double in_s = 0, out_s = 0;
};
Passage passage_of(const Next& n, const Classes& k, double v) {
  const float hw = n.y_low < kFlyingY ? 23.0f * kPx : half_width(k, n.class_id);
  return {(n.x_near - hw - kDinoFront) / v, (n.x_far + hw - kDinoBack) / v};
}

// New script (np.frames restarts at 0 after a reset) or a new game: the state starts over.
DinoState& state_for(const StatePtr& st, memory::ActiveScriptNotepad& np) {
  if (np.frames < st->last_frames) st->reset();
  st->last_frames = np.frames;
  return *st;
}

}  // namespace

void register_dino_primitives(PrimitiveRegistry& r) {
  auto st = std::make_shared<DinoState>();

  enum { kDinoMaxX = 3, kSpeedFrames, kMinSpeed, kMaxSpeed, kAirPx };
  r.add_action(
      "dino_external_functions",
      {DINO_CLASS_PARAMS, P::opt("dino_max_x", V::number(100), "dino detections lie left of this (prepared px)"),
       P::opt("speed_frames", V::integer(8), "speed samples the speed is the median of"),
       P::opt("min_speed_px_s", V::number(600), "the game's lowest speed (6 canvas px per 60 Hz tick = 614 prepared px/s)"),
       P::opt("max_speed_px_s", V::number(1500), "its highest (13 px per tick = 1331 prepared px/s), with room for birds"),
       P::opt("air_px", V::number(24), "the dino is in the air when its centre is this far above its standing place")},
      [st](ExecutionContext& c, const Args& a) {
        if (!c.external) return Status::error("dino_external_functions: no external state in the context");
        auto& np = *c.notepad;
        DinoState& s = state_for(st, np);
        auto& sc = np.scene;
        const auto& bb = *c.blackboard;
        const Classes k = classes_of(a);
        if (c.dt_s > 0 && c.dt_s < 0.5) s.dt_ema = 0.9 * s.dt_ema + 0.1 * c.dt_s;

        // The dino: it never moves sideways. The CNN finds it as its body (left
        // of kHeadX) and its head (right of it, ~30 px higher), often only
        // one of the two; each part's height above its own standing place is
        // the dino's height, and the higher of the two counts. (Session 8:
        // the lowest detection of either, against the body's standing place,
        // took a head seen alone for a dino 30 px up, 11% of all frames, and
        // held back the jump of a game at 78 s.) Detections below
        // kDinoLowestY are the ground line under it.
        float body = -1, head = -1;
        for (const auto& d : bb.detections) {
          if (d.class_id != k.dino || d.x < 25 || d.x > a.num(kDinoMaxX) || d.y > kDinoLowestY) continue;
          float& part = d.x < kHeadX ? body : head;
          part = std::max(part, d.y);
        }
        s.seen = body >= 0 || head >= 0;
        if (body >= 0 && body > s.rest_y - 8) s.rest_y = std::clamp(0.95f * s.rest_y + 0.05f * body, 190.0f, 225.0f);
        if (head >= 0 && head > s.head_rest_y - 8)
          s.head_rest_y = std::clamp(0.95f * s.head_rest_y + 0.05f * head, 160.0f, 195.0f);
        if (s.seen) {
          const float h = std::max(body >= 0 ? s.rest_y - body : -1e9f, head >= 0 ? s.head_rest_y - head : -1e9f);
          s.y = s.rest_y - h;  // as the body's centre
        }
        s.airborne = s.seen && s.y < s.rest_y - a.num(kAirPx);
        if (s.airborne) s.seen_air_s = c.now_s;
        sc.runner_known = true;
        sc.runner_detected = s.seen;
        sc.runner_x = kDinoX;
        sc.runner_y = s.y;

        // Stillness (before the first game, after a crash): most detections
        // ahead of the dino are where the same class was in the previous
        // frame. Obstacles move 20-60 px a frame; the dino's own parts, which
        // stand still while it runs, are left out. (The displacement vote over
        // detections and line ends missed the game-over screen.)
        sc.frame_dx = 0;
        bool still = false;
        if (c.twm && c.twm->size() >= 2) {
          const auto& prev = c.twm->at(1).detections;
          int n = 0, same = 0;
          for (const auto& d : bb.detections) {
            if (d.x < kObstacleMinX || d.y < kScoreBottomY) continue;
            ++n;
            for (const auto& p : prev)
              if (p.class_id == d.class_id && std::abs(p.x - d.x) <= 8 && std::abs(p.y - d.y) <= 8) {
                ++same;
                break;
              }
          }
          still = same >= 3 && same * 10 >= n * 4;
        }
        // A still picture for a frame or two is Chromium not drawing a new
        // frame in time (under load, and during night mode's fade), not a
        // crash: the game runs on. (Session 8: each such repeat reset the speed
        // to the lowest and the game clock to 0, so a cactus at ~1,000 px/s
        // was jumped for 640 and hit.) Only a longer stillness is a crash,
        // after which the next game starts at the lowest speed.
        if (still && s.still_since_s < 0) s.still_since_s = c.now_s;
        if (!still) s.still_since_s = -1;
        const bool stopped = still && c.now_s - s.still_since_s >= kCrashStillS;
        if (stopped) {
          s.n_samples = 0;
          s.speed = 0;
        }
        if (!still && (s.was_stopped || s.game_start_s < 0)) s.game_start_s = c.now_s;
        s.was_stopped = stopped || (s.was_stopped && still);
        if (s.rise_pending && s.airborne) {
          const double seen = c.now_s - s.jump_s;
          if (seen > 0.03 && seen < 0.5) s.push_lag(seen - 0.5 * s.dt_ema);
          s.rise_pending = false;
        }
        if (s.rise_pending && c.now_s - s.jump_s > 0.5) s.rise_pending = false;
        const int t = still_timer(np);
        if (!still) np.timer(t).running = false;
        else if (!np.timer(t).running) np.start_timer(t, c.now_s, 0);

        // Tracks move with the speed (the vote often has too few objects here).
        const double vmin = a.num(kMinSpeed), vmax = a.num(kMaxSpeed);
        const double v_now = std::max<double>(vmin, s.speed);
        s.n_prev = 0;
        for (const auto& o : np.objects)
          if (s.n_prev < static_cast<int>(s.prev.size())) s.prev[s.n_prev++] = {o.id, o.x};
        MatchDef md;
        md.exclude_class = k.dino;
        md.tol_px = 40;
        md.max_missed = 3;
        const float dx = still ? 0.0f : static_cast<float>(-v_now * c.dt_s);
        match_objects(np.objects, np.next_object_id, bb.detections, dx, md);
        // Each obstacle tracked for 0.1 s or more gives its mean speed since it was first seen.
        int n_next = 0;
        for (const auto& o : np.objects) {
          if (o.x < kObstacleMinX || o.y < kScoreBottomY || (o.class_id != k.cactus && o.class_id != k.bird)) continue;
          if (n_next >= static_cast<int>(s.first_next.size())) break;
          DinoState::First f{o.id, o.x, c.now_s};
          for (int i = 0; i < s.n_first; ++i)
            if (s.first[i].id == o.id) f = s.first[i];
          s.first_next[n_next++] = f;
          if (still || !o.matched_now || o.seen < 3) continue;
          const double span = c.now_s - f.t;
          if (span < 0.1) continue;
          const double v = (f.x - o.x) / span;
          if (v > 0.7 * vmin && v < vmax) s.push_speed(static_cast<float>(v), static_cast<int>(a.integer(kSpeedFrames)));
        }
        s.first = s.first_next;
        s.n_first = n_next;
        // The game only speeds up (0.001 px per tick per tick, 6.1 prepared px/s
        // per second at 60 Hz, to 1,331 px/s): 75% of that from the game's
        // start is a floor for a median that lags or has too few samples, and
        // 115% (+80 px/s) a ceiling over one that spikes. (The median alone
        // fell from ~1,000 to 640 px/s while Chromium drew night mode's fade
        // at ~20 fps, each picture repeated 2-7 times, and the next cactus
        // ended the game. Chromium slower than 60 fps accelerates the game
        // less per second: the floor holds down to 45 fps.)
        const double run_s = std::max(0.0, c.now_s - s.game_start_s);
        const double floor = std::min(kTopSpeed, vmin + 0.75 * kAccel * run_s);
        const double ceiling = std::min(vmax, vmin + 1.15 * kAccel * run_s + 80);
        sc.speed_valid = true;
        sc.speed_px_s = std::clamp<double>(s.speed, floor, ceiling);
        const Next n = next_obstacle(c, k, kObstacleMinX, 0, 60);
        sc.obstacle_found = n.found;
        sc.obstacle_class = n.class_id;
        sc.obstacle_x = n.x_near;
        sc.obstacle_y = n.y;
        return Status::ok();
      },
      "the dino's height, the scroll speed from every tracked obstacle's step, object matching, the nearest "
      "obstacle, and whether the world stands still");

  r.add_predicate("dino_found", {}, [](ExecutionContext& c, const Args&) { return c.notepad->scene.runner_known; },
                  "the dino's place is known (it never moves sideways)");

  r.add_predicate(
      "world_still", {P::opt("for_ms", V::number(1300), "standing still at least this long")},
      [](ExecutionContext& c, const Args& a) {
        auto& np = *c.notepad;
        const int t = np.find_timer(kStillTimer);
        return t >= 0 && np.timer(t).running && c.now_s - np.timer(t).start_s >= a.num(0) / 1000.0;
      },
      "nothing has moved for a while: the game has not started, or it is over (restart after 1200 ms)");

  // obstacle_coming parameter indices
  enum { kKind = 3, kMidS, kDuckS, kHighY, kMidY, kGroupPx, kPlanS };
  r.add_predicate(
      "obstacle_coming",
      {DINO_CLASS_PARAMS, P::one_of("kind", {"jump", "duck"}),
       P::opt("mid_s", V::number(0.27), "jump: the middle of a full jump's clearance window, s after take-off "
                                         "(above the tallest cactus from tick 5 to 28 at 60 Hz)"),
       P::opt("duck_lead_s", V::number(0.12), "duck: this long before a mid bird's near edge reaches the dino"),
       P::opt("high_y", V::number(140), "birds centred above this fly over a standing dino"),
       P::opt("mid_y", V::number(176), "obstacles centred between high_y and this (mid birds): duck; lower: jump"),
       P::opt("group_px", V::number(60), "obstacles this close form one group (one jump)"),
       P::opt("plan_ahead_s", V::number(0.1), "jump: a press due within this long (or a frame) is sent at its time")},
      [st](ExecutionContext& c, const Args& a) {
        DinoState& s = state_for(st, *c.notepad);
        const Classes k = classes_of(a);
        const double v = c.notepad->scene.speed_px_s > 0 ? c.notepad->scene.speed_px_s : 614;
        const bool duck = a.str(kKind) == "duck";
        if (duck && c.now_s < s.duck_until_s) return true;  // a mid bird still above the dino
        const Next n = next_obstacle(c, k, kObstacleMinX, static_cast<float>(a.num(kHighY)),
                                     static_cast<float>(a.num(kGroupPx)));
        if (!n.found) return false;
        // By height, not class: a bird called a cactus (or a cactus top called a
        // bird) must not decide between jumping and ducking. Cacti centre at
        // prepared y 183-222, mid birds at ~162.
        const bool mid_bird = n.y_low < a.num(kMidY);
        if (duck != mid_bird) return false;
        const Passage p = passage_of(n, k, v);
        const double lag = s.lag_s;  // the decision's capture time to the dino's visible reaction (measured)
        if (p.out_s <= 0) return false;
        if (duck) {
          if (p.in_s - lag > a.num(kDuckS)) return false;
          s.duck_until_s = c.now_s + p.out_s + 0.05;
          return true;
        }
        // Jump so that the passage is centred in the jump's clearance window;
        // the next frame comes dt later, so jump now if waiting would be later
        // than the centre by more than half a frame.
        const double takeoff_wanted = 0.5 * (p.in_s + p.out_s) - a.num(kMidS);
        // The press is sent at its time, between frames, as long as that is
        // no more than plan_ahead_s away (or one frame, if frames come slower):
        // a frame that comes late (~100 ms under load at top speed, session 8)
        // no longer makes the jump late. Further off, the next frame decides.
        const double wait = takeoff_wanted - lag;
        if (wait > std::max(a.num(kPlanS), s.dt_ema)) return false;
        s.jump_delay_s = std::max(0.0, wait);
        s.clear_s = c.now_s + p.out_s + 0.02;
        return true;
      },
      "is an obstacle of this kind (jump: cactus or low bird; duck: mid bird) due now? A jump is due when its "
      "press, timed to centre the passage in a full jump's clearance window, lies within plan_ahead_s");

  r.add_predicate(
      "dino_airborne",
      {P::opt("rise_ms", V::number(260), "after a press, this long counts as in the air before the rise shows (longer than the press: a new press would cut the jump)"),
       P::opt("air_ms", V::number(650), "no jump lasts longer")},
      [st](ExecutionContext& c, const Args& a) {
        DinoState& s = state_for(st, *c.notepad);
        // The windows start when the press shows (the measured lag), not at the press.
        const double since = c.now_s - s.jump_s;
        if (since < std::max(a.num(0) / 1000.0, s.lag_s)) return true;
        if (s.airborne) return since < 1.2;  // seen up: in the air, whatever the clock says
        return !s.seen && since < s.lag_s + a.num(1) / 1000.0;
      },
      "the dino is in the air: seen above its standing place, or just pressed");

  r.add_predicate(
      "obstacle_cleared",
      {P::opt("lag_share", V::number(0.8), "press this share of the measured key lag before the obstacle is behind")},
      [st](ExecutionContext& c, const Args& a) {
        DinoState& s = state_for(st, *c.notepad);
        // Down lands the key's lag after the press (the measured lag also
        // holds ~2 ticks of the rise, hence less than all of it): pressed
        // then, the drop starts as the obstacle's far edge passes the dino's
        // back. (Session 8, at ~1,050 px/s and 0.16 s of lag: Down pressed
        // once the cactus was behind brought the dino down 0.3 s later, too
        // late to jump a cactus 630 px behind the first.)
        const double due = s.clear_s - a.num(0) * s.lag_s;
        return s.clear_s > s.jump_s && s.drop_s < s.jump_s && c.now_s >= due && s.airborne;
      },
      "the obstacle of the current jump will be behind the dino when a key pressed now lands, and the dino is "
      "in the air");

  r.add_action(
      "dino_jump", {P::opt("ms", V::number(220), "a full jump: past the 30 px minimum, the game caps the rise itself")},
      [st](ExecutionContext& c, const Args& a) {
        DinoState& s = state_for(st, *c.notepad);
        // At the time obstacle_coming planned (0 when it did not plan one).
        const double delay = s.jump_delay_s;
        s.jump_delay_s = 0;
        press_key_after(c, Key::Jump, delay, a.num(0) / 1000.0);
        s.jump_s = c.now_s + delay;
        s.rise_pending = true;
        return Status::ok();
      },
      "jumps (a full jump; Down cuts it short once the obstacle is behind)");

  r.add_action(
      "dino_duck", {P::opt("ms", V::number(120), "hold Down at least this long, and until the bird has passed")},
      [st](ExecutionContext& c, const Args& a) {
        DinoState& s = state_for(st, *c.notepad);
        // One press for the whole passage, extended only when it is about to
        // end. (Pressed again every frame, Down went up and down between two
        // game frames each time, and in a 150 s trace the dino never ducked:
        // a mid bird ended a game at 62 s.)
        if (c.now_s < s.down_until_s - 0.05) return Status::ok();
        const double hold = std::max(a.num(0) / 1000.0, s.duck_until_s - c.now_s + 0.05);
        press_key_for(c, Key::Down, hold);
        s.down_until_s = c.now_s + hold;
        return Status::ok();
      },
      "ducks (Down held) under a mid-height bird until it has passed");

  r.add_action(
      "dino_drop", {P::opt("extra_ms", V::number(10), "hold Down this much past the predicted landing")},
      [st](ExecutionContext& c, const Args& a) {
        DinoState& s = state_for(st, *c.notepad);
        // Down lands as long after now as the jump key landed after its press,
        // so the jump's own clock gives the height then. Down is held until the
        // predicted landing only: held on landing it would duck (and a ducking
        // dino cannot jump); pressed again it would slow the fall.
        const int tick = static_cast<int>((c.now_s - s.jump_s) * 60.0);
        float h = tick < static_cast<int>(kFullJump.size()) ? kFullJump[std::max(0, tick)] : 0.0f;
        // The height seen (older than now by the capture's age) when it is
        // higher: a late take-off under load puts the jump's clock behind.
        // (80% of it: the dino has come down further by the time Down lands.)
        if (s.seen) h = std::max(h, 0.8f * (s.rest_y - s.y) / kPx);
        if (h < 8) return Status::ok();  // about to land anyway
        press_key_for(c, Key::Down, drop_ticks(h) / 60.0 + a.num(0) / 1000.0);
        s.drop_s = c.now_s;
        return Status::ok();
      },
      "Down in the air, once, until the predicted landing: the game's speed drop (three times as fast), so the next "
      "jump can come soon");

  r.add_action("restart", {P::opt("ms", V::number(60))},
               [st](ExecutionContext& c, const Args& a) {
                 press_key_for(c, Key::Jump, a.num(0) / 1000.0);
                 auto& np = *c.notepad;
                 const int t = still_timer(np);
                 np.timer(t).running = false;  // wait a full still period before pressing again
                 np.objects.clear();
                 // A new game starts at the lowest speed; what was measured of
                 // the dino and the frames stays. The key lag starts over: a
                 // game that ends in night mode (session 9: at 3,570 points,
                 // 70 after the inversion; session 8: at 1,623) measured the
                 // rise late while the inverted dino was seen late, and the
                 // next game, playing with that lag, jumped its first cacti too
                 // early (52 and 41 points). Its first jump measures it again.
                 const DinoState kept = *st;
                 st->reset();
                 st->rest_y = kept.rest_y;
                 st->head_rest_y = kept.head_rest_y;
                 st->dt_ema = kept.dt_ema;
                 st->last_frames = np.frames;
                 return Status::ok();
               }, "starts or restarts the game (Space, released after the 1200 ms the game ignores it)");

  r.add_action(
      "look_ahead",
      {P::opt("ahead_px", V::number(260), "gaze this far ahead of the dino, along the ground"),
       P::opt("obstacle_weight", V::number(0.5), "move this share of the way to the next obstacle")},
      [](ExecutionContext& c, const Args& a) {
        const auto& sc = c.notepad->scene;
        float x = kDinoX + static_cast<float>(a.num(0));
        const float y = 0.8f * c.frame_h;
        if (sc.obstacle_found && sc.obstacle_x > kDinoX) x += static_cast<float>(a.num(1)) * (sc.obstacle_x - x);
        c.gaze_x = std::clamp(x, 0.0f, static_cast<float>(c.frame_w - 1));
        c.gaze_y = std::clamp(y, 0.0f, static_cast<float>(c.frame_h - 1));
        c.gaze_moved = true;
        return Status::ok();
      },
      "looks ahead along the ground, drawn towards the next obstacle");
}

}  // namespace star::executive
