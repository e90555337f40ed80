// External functions the vTE calls every frame (paper, "EXTERNAL FUNCTIONS"):
// object matching and scroll speed by the globally most consistent
// displacement, the runner's position, the current and next platform, and the
// nearest obstacle ahead. They read the blackboard and tWM and write the
// notepad's SceneEstimate and tracked objects. Nothing here allocates per frame
// once the buffers have their size.
#pragma once
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "memory/blackboard.h"
#include "memory/notepad.h"

namespace star::executive {

// ---- displacement voting (object matching and scroll in one step) ----------
struct DisplacementVoteDef {
  float max_dx_px = 60;   // largest leftward move in one frame (1000 px/s at 60 Hz is 17 px in world units x2)
  float y_tol_px = 6;     // a match moves horizontally only (scrolling), up to this much vertically
  float border_px = 4;    // line ends this close to the frame border are clipped, not real ends
  int exclude_class = -1; // the runner: it does not scroll with the world
  int frame_width = 960;
  // The fastest move wins if this share of the best-supported move's votes
  // agree on it (the parallax skyline is slower and has more edges).
  float fastest_share = 0.5f;
  // Foreground girders and bars (rooftop: scroll factor 2-5) rush past faster
  // than the playfield, and the fastest agreed move would be theirs. Their
  // sides span the view's whole height: two near-vertical edges spanning this
  // share of frame_height, as far apart as a girder or bar is wide, bound a
  // column in which no line end or detection votes, in this frame or the
  // previous one (0: off). A building's wall reaching the top of the view is
  // one such edge with no partner at that distance (a building is wider).
  int frame_height = 0;
  float foreground_span = 0;
  float foreground_min_w_px = 20, foreground_max_w_px = 80;
};

struct DisplacementVote {
  bool valid = false;
  float dx = 0;     // frame px, <= 0 (scrolling is right to left)
  int support = 0;  // candidate pairs agreeing with dx (within one bin)
  int candidates = 0;
};

// Pairs every current detection and line end with every previous one of the
// same kind at the same height, and takes the displacement most pairs agree on
// (1 px bins, each scored with its neighbours). If every displacement is
// unique, the smallest move wins (paper). `hist` is scratch storage.
DisplacementVote vote_displacement(const memory::Blackboard& cur, const memory::Blackboard& prev,
                                   const DisplacementVoteDef& def, std::vector<float>& candidates,
                                   std::vector<int>& hist);

// ---- scroll speed over the last N frames ------------------------------------
// The median of the per-frame speeds over the window (robust to a wrong vote),
// with two corrections for a speed that changes: when the last `recent`
// frames all lie more than `change_px_s` on one side of the median (a crate
// hit slows the camera by 30% within 0.3 s), their own mean speed; and the
// trend of the last kMaxFrames samples (Theil-Sen slope) carries the estimate
// from the time it was measured to now, which matters when nothing has moved
// for a while (a long roof running off both frame edges).
class SpeedEstimator {
 public:
  static constexpr int kMaxFrames = 64;
  void init(int frames) { frames_ = frames < 1 ? 1 : (frames > kMaxFrames ? kMaxFrames : frames); reset(); }
  void reset() { n_ = 0; head_ = 0; }
  // One frame's displacement (px, <= 0) over dt seconds, observed at t_s.
  void push(float dx, double dt, double t_s = 0);
  // Every stored shift times `factor`: the playfield slowed at once by that
  // much (the agent knows a crate hit it), so the window reads the new speed.
  void scale(double factor);
  bool valid() const { return n_ > 0; }
  int frames() const { return frames_; }
  int samples() const { return n_ < frames_ ? n_ : frames_; }  // in the window
  // The speed at the last sample, px/s, positive leftward.
  double speed_px_s() const;
  // ... carried to time now_s along the trend.
  double speed_at(double now_s) const;

  int recent = 0;              // frames that may show a change of speed (0: the plain median)
  // 0: the window's level is its median. > 0: the mean of this middle share of
  // its sorted speeds (0.5: the interquartile mean). Shifts measured on a
  // coarse grid (the curve tracer's 8 px cells) take two or three values whose
  // mix follows the true shift: the median snaps to one of them (unicorn: 27
  // px/s steps at a 9-frame baseline), the middle's mean keeps the mix.
  double middle_share = 0;
  double change_px_s = 40;     // ... when all are this far from the median
  double max_trend_px_s2 = 200;// the trend's slope is clamped to this (0: no trend)
  // ... and from below to this, within +-max_trend_px_s2 (NaN: -max_trend_px_s2). A game whose speed
  // only rises (unicorn) floors it above 0, so that a held level keeps rising
  // through the seconds no shift can be measured (no platform end in view).
  double min_trend_px_s2 = std::numeric_limits<double>::quiet_NaN();

 private:
  struct Sample {
    double t = 0, speed = 0, dx = 0, dt = 0;
  };
  const Sample& back(int i) const { return s_[(head_ - 1 - i + 2 * kMaxFrames) % kMaxFrames]; }  // i = 0: newest
  double level(double* t_level) const;
  double trend() const;
  int frames_ = 15, n_ = 0, head_ = 0;  // n_ counts up to kMaxFrames (the trend's history)
  std::array<Sample, kMaxFrames> s_{};
  mutable std::array<double, kMaxFrames> scratch_{};
  mutable std::array<double, kMaxFrames*(kMaxFrames - 1) / 2> slopes_{};
};

// ---- the playfield's speed, tracked ---------------------------------------
// The median above takes every frame's winning vote, and the winner is often
// a parallax layer (the skyline scrolls at 0.4, 0.15 and 0.1 of the camera)
// or a periodic pattern matched one period off. The playfield obeys physics
// the layers do not mimic: its speed changes slowly (a few px/s per second,
// or 30% over 0.3 s at a crate hit) and never passes the game's top speed
// (Canabalt's 800 px/s, paper). So once the median has a full window the
// tracker locks onto it and from then on takes, each frame, only the
// candidates within a narrow window around the move its speed predicts (the
// densest 1 px group there), blending their mean in with `gain`. With no
// candidate in the window (a long roof running off both frame edges: nothing
// of the playfield moves in view) the speed stays fixed at the last estimate,
// as the paper's does. Two ways out of a wrong lock: the median is faster
// by `challenge_ratio` while most of the last `challenge_frames` winning
// votes were faster and had more support than the window (locked on a slower
// layer); or nothing fell in the window for `lost_frames` (a sharp slowdown,
// two crates hit at once, leaves the window faster than the gain follows: on
// ground truth, 60 frames there cost the oracle 4,322 -> 3,593 m over 20
// games; 20 frames cost nothing).
// Replaying the votes of 20 logged pixel games (seeds 1000-1019) against the
// truth, frame px/s: |error| median 27 -> 10, 95th percentile 320 -> 62,
// within +-50 px/s 77% -> 93% of frames.
// Three refinements (rooftop.yaml turns them on): the move is measured
// against a record several frames back first (SpeedBaseline: a line end's
// error of a px or two is a k-th of the speed's), the runner's speed is
// predicted each frame by the game's acceleration law (SpeedTrackDef::accel),
// and after a known crate hit the runner's speed drops at once while the
// scroll it predicts follows the camera's lag (camera_settle_per_s).
struct SpeedTrackDef {
  bool enabled = true;
  float window_share = 0.1f;     // the window: the predicted move +- this share ...
  float window_px = 1.5f;        // ... + this many px (a line end moves in whole px)
  double gain = 0.2;             // share of the window's measurement blended in per frame
  double max_px_s = 1707;        // the game's top speed (prepared px/s)
  int challenge_frames = 8;      // <= 64
  double challenge_ratio = 1.25;
  int lost_frames = 20;
  // The camera follows the runner with a lag: after slow() (a crate hit) the
  // runner runs at the new speed at once, and the scroll closes on it at this
  // rate (1/s; the game's lerp of 15/s per 60 Hz tick closes 25% a tick,
  // exp(-17.3/s)). 0: the scroll slows at once with the runner.
  double camera_settle_per_s = 0;
  // The runner's acceleration (game fact, px/s per s) while its speed is below
  // each step's bound, the first step that holds; it predicts the speed from
  // frame to frame, so that it keeps rising through frames with nothing in the
  // window (a long roof clipped by both frame edges). No steps: none.
  struct AccelStep {
    double below_px_s = 0, px_s2 = 0;
  };
  static constexpr int kMaxAccelSteps = 8;
  std::array<AccelStep, kMaxAccelSteps> accel{};
  int accel_steps = 0;
  double accel_at(double v) const {
    for (int i = 0; i < accel_steps; ++i)
      if (v < accel[i].below_px_s) return accel[i].px_s2;
    return 0;
  }
};
// Reads accel steps from "below:accel below:accel ..." (px/s, px/s per s;
// bounds rising, "inf" for the last); false on a malformed text.
bool parse_accel_steps(const std::string& text, SpeedTrackDef& def);

// The same playfield's move measured over a longer baseline: this frame's
// candidates against a tWM record `frames` back, `span_s` earlier. A line
// end's position is good to a pixel or two; over k frames that error is a
// k-th of the speed's (at 300 px/s a frame's move is 5 px).
// Its winning vote, where valid, also challenges the lock (below).
struct SpeedBaseline {
  const std::vector<float>* candidates = nullptr;
  int frames = 0;
  double span_s = 0;
  DisplacementVote vote;
};

class SpeedTracker {
 public:
  static constexpr int kMaxChallenge = 64;
  SpeedTracker() { window_.reserve(4096); }
  void reset() {
    locked_ = false;
    speed_ = lag_ = 0;
    lost_ = support_ = since_slow_ = baseline_frames_ = 0;
    ring_n_ = ring_head_ = 0;
    lag_px_.fill(0);
  }
  // One frame: its displacement candidates (px, <= 0, vote_displacement's
  // `candidates`), the time since the previous frame, the frame's winning
  // vote and the median estimator it has been pushed into.
  // `longer` (optional, its candidates non-null): the same over a longer
  // baseline, measured first; the frame's own candidates only when it has
  // nothing in its window.
  void update(const std::vector<float>& candidates, double dt, const DisplacementVote& vote,
              const SpeedEstimator& median, const SpeedTrackDef& def, const SpeedBaseline& longer = {});
  bool locked() const { return locked_; }
  // The runner slowed at once to `factor` of its speed (a crate hit): the
  // lock moves there, with its window (the gain would take many frames). With
  // `camera_follows` the scroll follows at def.camera_settle_per_s, else at once.
  void slow(double factor, bool camera_follows = false) {
    if (camera_follows) lag_ += speed_ * (1 - factor);
    speed_ *= factor;
    lost_ = 0;
    ring_n_ = ring_head_ = 0;
    since_slow_ = 0;
  }
  // The scroll speed, px/s, positive leftward; valid once locked.
  double speed_px_s() const { return speed_ + lag_; }
  // The runner's speed: the scroll's, less the camera's lag after a slowdown.
  double run_speed_px_s() const { return speed_; }
  int support() const { return support_; }      // candidates in this frame's window
  int baseline_frames() const { return baseline_frames_; }  // the last frame's baseline (0: none in the window)
  // The longest baseline the tracker can use now: frames since its last
  // slow(), so that a baseline never spans a crate hit.
  int max_baseline_frames() const { return since_slow_; }

 private:
  void relock(double v, const SpeedTrackDef& def);
  // The densest 1 px group of `candidates` within the window around the move
  // `e` (px, leftward): its mean, and how many it holds (0: none).
  int measure(const std::vector<float>& candidates, double e, const SpeedTrackDef& def, double* move);
  bool locked_ = false;
  double speed_ = 0, lag_ = 0;
  int lost_ = 0, support_ = 0, since_slow_ = 0, baseline_frames_ = 0;
  std::array<bool, kMaxChallenge> ring_{};
  int ring_n_ = 0, ring_head_ = 0;
  // The camera's lag (px) in each of the last frames, newest first, for a
  // longer baseline's prediction.
  static constexpr int kMaxBaseline = 16;
  std::array<double, kMaxBaseline> lag_px_{};
  std::vector<float> window_;
};

// ---- temporally consistent detections --------------------------------------
struct MatchDef {
  float tol_px = 24;     // a detection belongs to a track within this distance of its prediction
  int max_missed = 4;    // frames a track survives unseen (occlusion, fovea blur)
  int exclude_class = -1;
  // Per class id: a detection whose cluster voted for its class by a smaller
  // share is not an object (it neither starts nor continues a track). 0: all.
  static constexpr int kMaxClasses = 8;
  float min_confidence[kMaxClasses] = {};
};
// Moves every track by dx, matches this frame's detections to them (greedy by
// distance, same class), starts tracks for the rest, drops stale ones.
void match_objects(std::vector<memory::TrackedObject>& tracks, int& next_id,
                   const std::vector<vision::Detection>& dets, float dx, const MatchDef& def);
inline bool consistent(const memory::TrackedObject& t) { return t.seen >= 2 && t.missed == 0; }

// ---- the runner -------------------------------------------------------------
// The runner detection within x <= max_x: while it was seen in the last
// track_frames frames, the one within track_px of its last place; otherwise the
// most confident. If none, the previous position is assumed unchanged (paper),
// so the runner stays "known".
// The camera follows the runner, so its screen x moves little: while tracking,
// a detection also lies within track_dx_px per frame since it was last seen
// (track_px at most) of its last x. A patch scrolling past (a prop voted
// "runner") moves 15+ px a frame and is not followed (pixel agent, seed
// 2014: the tracker followed one off to x 15 and ignored the runner at 68).
void update_runner(memory::SceneEstimate& scene, const std::vector<vision::Detection>& detections, int runner_class,
                   float max_x, float track_px = 1e9f, int track_frames = 0, float track_dx_px = 1e9f);

// ---- the player, tracked through frames without a detection -----------------
// For games whose camera holds the player near a home x and pulls it back when
// it runs ahead (a dash): the player is the strongest detection (votes x
// confidence; weak ones are patches of other things voted "player") near its
// tracked place, or anywhere once it has been unseen for takeover_frames. With
// none, its position is carried: x returns to home at return_per_s (the
// camera's pull), pushed on while the screen velocity seen at the loss says a
// push was under way (for push_s since its onset); y is held (the caller may
// set it from the surface under it). runner_known stays true.
struct PlayerTrackDef {
  int player_class = 0;
  float max_x = 1e9f;          // frame px: the player stays left of this
  float min_strength = 0;      // votes x confidence
  float track_px = 60;
  int takeover_frames = 10;
  double return_per_s = 4;     // 1/s
  double push_s = 0.35;        // s
  double min_push_px_s = 120;  // a slower screen velocity at the loss is no push
  double home_rate = 0.02;     // per detection, the home's average ...
  float push_offset_px = 0;    // ... of its x less this: its offset from home the agent's own push predicts now
  int velocity_frames = 5;     // the screen velocity at the loss: over this many frames (< PlayerMotion::kRing)
};
void track_player(memory::SceneEstimate& scene, const std::vector<vision::Detection>& detections,
                  const PlayerTrackDef& def, double now_s, double dt_s);
// The tracked player's mean offset from its home x over the frames in (t0, t1]
// (frame px; 0 with no home or no frames). A camera that pulls the player back
// home at k/s scrolls k times this faster than the player runs.
double player_home_offset(const memory::PlayerMotion& motion, double t0, double t1);

// ---- platforms --------------------------------------------------------------
struct PlatformDef {
  float max_slope = 0.1f;     // |dy/dx| of a platform top
  float min_length_px = 40;
  float ledge_px = 16;        // the runner's x may be this far past an edge's end and still stand on it
  float feet_tol_px = 14;     // a roof under the feet is within this of the runner's bottom
  float max_below_px = 260;   // farther below is not "directly below"
  int frame_width = 960;
  float border_px = 4;
  // The highest rise above the feet a jump can reach now (the jump model's apex
  // at this speed); edges higher up are ceilings or the roofs of hallway
  // buildings that one enters through a window below.
  float max_rise_px = 1e9f;
  // An edge this far above another one it overlaps is that one's ceiling (a
  // hallway entered through its window), not a platform of its own.
  float ceiling_min_px = 30, ceiling_max_px = 220;
  // Read the vertical edge rising from the next roof's start (a hallway's
  // window, roof_end.h's window_above) into next.window_top_y.
  bool windows = false;
  // Per line (same order as `lines`), nonzero: its left end moves slower than
  // the playfield (a skyline layer's edge), never a platform. May be null.
  const std::vector<uint8_t>* background = nullptr;
  // Edges the VH tagged ground (no dark ink at them: the city behind,
  // vision/line_surface.h) are never platforms.
  bool skip_ground = false;
  // Among the reachable next edges, one with a building's wall under its
  // start (or this near to its right, roof_end.h's wall_near) wins over
  // higher ones without: a fence or a prop on the next roof stands higher
  // than its top but has no wall down the facade (0: off).
  float walled_px = 0;
  // A flat edge at the current roof's height (within 4 px) that starts within
  // this of its end continues it: the stage breaks a roof's edge where a prop
  // stands on it. The game's gaps take 0.11 s or more to cross at any speed,
  // and consecutive roofs never share a height (Flash: a drop of 0 becomes
  // one tile up). 0: off.
  float bridge_px = 0;
  // An edge with a flat edge of twice its length between 12 px and this far
  // under it, over its whole extent, is the top of a prop standing on a roof
  // (a fence, a vent): never the platform under the runner, who falls through
  // it onto the roof, nor the next roof, which starts before it and lower
  // (pixel agent, seeds 6002, 6004, 6006: a fence's top read as the next
  // roof, 20 px high and 100-300 px late; 0: off).
  float prop_px = 0;
  // The most a next roof rises above the current roof's end (px; the game
  // raises a roof at most a few tiles, fewer at low speed: generation.cpp's
  // rise cap). Edges higher up are a hallway's ceiling block, a facade or
  // the skyline, never the next roof (pixel agent, seed 1017 at 26 s: the
  // top of the slab over a hallway's ceiling, the ceiling of no edge, read as
  // the next roof 4.9 tiles up where the cap was 4, and a high jump into the
  // ceiling block's face).
  float max_next_rise_px = 1e9f;
};
// The current platform is the edge directly below the runner (a prop's top
// aside): the nearest one at the feet, else the longest below, carried over
// breaks narrower than `bridge_px`. The next one is the top edge among those
// that start after the current one ends and that a jump can reach (the lowest
// one when none can).
void find_platforms(memory::SceneEstimate& scene, const std::vector<vision::LineSegment>& lines, float runner_bottom_y,
                    const PlatformDef& def);

// The nearest consistent object of one of `classes` ahead of the runner on the
// current platform (or in the gap after it), within `lookahead_px`. Objects
// scroll in from the right, so one first detected no more than
// `first_ahead_px` ahead of the runner's centre is a misreading of the
// runner's own pixels (a real crate there would already have been hit).
void find_obstacle(memory::SceneEstimate& scene, const std::vector<memory::TrackedObject>& tracks,
                   const int* classes, int n_classes, float lookahead_px, float first_ahead_px = -1e9f);

// The nearest consistent object of `class_id` standing on the next platform
// (within its extent, on or just above its top): its centre x, or NaN.
float object_on_next(const memory::SceneEstimate& scene, const std::vector<memory::TrackedObject>& tracks,
                     int class_id, float above_px);
// The same on any platform's top edge, for objects past after_x only.
int objects_on_edge(const vision::LineSegment& edge, const std::vector<memory::TrackedObject>& tracks, int class_id,
                    float above_px, float after_x, float* xs, int max);
// All of them, nearest first: their centres' x in xs[0..n), n <= max (the nearest max).
int objects_on_next(const memory::SceneEstimate& scene, const std::vector<memory::TrackedObject>& tracks,
                    int class_id, float above_px, float* xs, int max);

}  // namespace star::executive
