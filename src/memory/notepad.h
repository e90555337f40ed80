// tWM active script notepad: everything the running script needs between
// frames (paper, "tWM"): a pointer to the current step, named typed variables,
// timers, the key being held and for how long, the script monitor's
// expectations, and the temporally consistent detections and scene estimates
// that the external functions keep. Variables and timers get their slots when
// the script is constructed; per frame they are read and written by index.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/keys.h"
#include "memory/value.h"
#include "vision/types.h"

namespace star::memory {

// An object seen in several consecutive frames (matched by position after
// removing the scroll), the only detections the decision tree trusts.
struct TrackedObject {
  int id = 0;
  int class_id = 0;
  float x = 0, y = 0;   // last known centre, frame pixels
  int seen = 0;         // frames it was matched in
  int missed = 0;       // consecutive frames without a match
  bool matched_now = false;
  float first_x = 0;    // where it was first detected, frame pixels
};

// A platform top edge as the external functions see it.
struct PlatformEstimate {
  bool found = false;
  vision::LineSegment edge;
  bool extends_past_right = false;  // runs off the right of the frame
  bool has_ceiling = false;         // an edge just above it (a hallway): one enters below
  float ceiling_y = 0;              // that edge's y at the platform's start
  // The top of a hallway's window rising from its start (frame y; NaN: none):
  // the ceiling's underside, or the frame's top when that is above the view.
  float window_top_y = std::numeric_limits<float>::quiet_NaN();
};

// The player's screen motion, for carrying its position through frames with
// no detection of it (executive::track_player): frame px, seconds.
struct PlayerMotion {
  static constexpr int kRing = 8;
  float x[kRing] = {};     // the last detections' x ...
  double t[kRing] = {};    // ... and their times
  int n = 0, head = 0;
  float home_x = 0;        // where the camera holds the player (a slow average of its x)
  bool home_valid = false;
  float push_px_s = 0;     // while carried: the push that moved it ahead of home (a dash) ...
  float push_left_s = 0;   // ... and how much longer it lasts
  float y_above_surface = -1;  // at the last detection: its centre above the surface under it (-1: none)
  static constexpr int kFrames = 16;
  float frame_x[kFrames] = {};   // the tracked x of the last frames (detected or carried) ...
  double frame_t[kFrames] = {};  // ... at these times
  int frame_n = 0, frame_head = 0;
};

struct SceneEstimate {
  bool runner_known = false;     // a position, detected now or assumed unchanged
  bool runner_detected = false;  // detected in this frame
  float runner_x = 0, runner_y = 0;  // centre, frame pixels
  int frames_since_runner = 0;
  PlayerMotion runner_motion;    // track_player's (games that use it)
  bool speed_valid = false;
  double speed_px_s = 0;         // scroll speed, frame pixels per second (leftward positive)
  float frame_dx = 0;            // this frame's displacement estimate, frame px (<= 0)
  PlatformEstimate current, next;
  // Frames the current / next platform has been carried over unseen (moved
  // with the scroll speed): a line the Hough stage misses for a frame or two.
  int current_carried = 0, next_carried = 0;
  // Frames in a row the current platform's measured end lay beyond where the
  // scroll carries the last estimate (and was overruled).
  int current_end_held = 0;
  float current_end_seen = 0;  // the lines stage's end of the current platform last frame (NaN: none)
  float current_end_step = std::numeric_limits<float>::quiet_NaN();  // how far that end moved the frame before (px)
  // The current platform's end held where the world carries it (frame px,
  // moved with the scroll each frame; NaN: none), and last frame's reading
  // carried so (executive::hold_end_with_world).
  float end_hold_x = std::numeric_limits<float>::quiet_NaN();
  float end_read_x = std::numeric_limits<float>::quiet_NaN();
  float end_read_step = std::numeric_limits<float>::quiet_NaN();  // the reading's last move (px)
  int end_read_steady = 0;  // frames in a row it moved as the frame before (roof_end.h, steady_min_share)
  // A hallway: the start of the last next roof seen with a ceiling over it
  // (frame px, moved with the scroll; NaN: none) and that ceiling's height
  // over its floor (px). The ceiling is mostly above the view once the runner
  // is inside, so it is remembered from the approach (executive::track_hall).
  float hall_start_x = std::numeric_limits<float>::quiet_NaN();
  float hall_px = std::numeric_limits<float>::quiet_NaN();
  float hall_end_x = std::numeric_limits<float>::quiet_NaN();  // its floor's end once seen (frame px, carried)
  float hall_seen_x = std::numeric_limits<float>::quiet_NaN();  // a candidate's start (carried) ...
  int hall_seen_n = 0;                                           // ... seen with a ceiling this many frames in a row
  bool in_hall = false;  // the runner is on that hallway's floor, under its ceiling
  // The nearest temporally consistent obstacle ahead of the runner on its platform.
  bool obstacle_found = false;
  int obstacle_class = -1;
  float obstacle_x = 0, obstacle_y = 0;  // centre, frame pixels
};

struct KeyHold {
  Key key = Key::Jump;
  bool down = false;
  double pressed_at_s = 0, release_at_s = 0;
  int presses = 0;
};

struct Timer {
  std::string name;
  bool running = false;
  double start_s = 0, duration_s = 0;
};

// What the script monitor expects to see after an action, and by when: a
// predicate (by its registry index) that should hold before the deadline.
struct Expectation {
  int predicate = -1;  // -1: none pending
  bool negate = false;
  double deadline_s = 0;
};

class ActiveScriptNotepad {
 public:
  ActiveScriptNotepad();
  void reset();  // back to the START state; keeps the defined slots with their initial values

  // Variables: defined at script construction, then accessed by slot.
  int define(const std::string& name, Value initial);
  int find(std::string_view name) const;  // -1 if absent
  Value& var(int slot) { return vars_[slot].value; }
  const Value& var(int slot) const { return vars_[slot].value; }
  int variables() const { return static_cast<int>(vars_.size()); }
  const std::string& var_name(int slot) const { return vars_[slot].name; }

  // Timers.
  int define_timer(const std::string& name);
  int find_timer(std::string_view name) const;
  void start_timer(int t, double now_s, double duration_s);
  bool timer_expired(int t, double now_s) const;  // false if not running
  Timer& timer(int t) { return timers_[t]; }

  // The script pointer, as the vTE walked it this frame.
  int current_method = -1;
  int current_node = -1;
  std::vector<int> path;  // node ids visited this frame (capacity reserved)
  int64_t frames = 0;     // frames the script has run
  bool started = false;   // the START block has run

  KeyHold key;
  Expectation expectation;
  int expectations_met = 0, expectations_failed = 0;

  SceneEstimate scene;
  std::vector<TrackedObject> objects;  // capacity reserved
  int next_object_id = 1;

  // The jump the planner chose this frame: press time in seconds (0: wait).
  double planned_press_s = 0;
  bool plan_valid = false;

 private:
  struct Var {
    std::string name;
    Value initial, value;
  };
  std::vector<Var> vars_;
  std::vector<Timer> timers_;
};

}  // namespace star::memory
