// General primitives' geometry for games whose platforms are curves (the
// paper's Robot Unicorn Attack): platform surfaces chained from the
// blackboard's segments (curve-traced tops arrive as chains of segments that
// share their points), and a flight predictor for hold-and-release jumps on
// the learned jump model: where does the body land if the key is released
// now, or held on? Frame pixels, seconds, y down. No allocation: fixed arrays.
#pragma once
#include <vector>

#include "executive/jump_model.h"
#include "vision/types.h"

namespace star::executive {

struct Surface {
  static constexpr int kMaxPoints = 40;
  int n = 0;
  float x[kMaxPoints] = {}, y[kMaxPoints] = {};
  float x0() const { return n ? x[0] : 0; }
  float x1() const { return n ? x[n - 1] : 0; }
  // Height of the top at x (linear between points); false outside [x0, x1].
  bool y_at(float px, float* py) const;
};

struct SurfaceSet {
  static constexpr int kMax = 16;
  int n = 0;
  Surface s[kMax];
};

struct SurfaceDef {
  float join_px = 3;        // a segment starting this close to a chain's end continues it
  float min_length_px = 40; // shorter chains (the unicorn's own blob, sparkles) are not platforms
  float max_slope = 1.6f;   // a steeper segment is a wall (a step-up) or a drop: it ends the surface
};
// Chains segments into surfaces, left to right by their first point.
void chain_surfaces(const std::vector<vision::LineSegment>& lines, const SurfaceDef& def, SurfaceSet& out);

// The surface under a point: the highest top at x that is at or below y - tol_px; -1 if none.
int surface_below(const SurfaceSet& set, float x, float y, float tol_px);

// ---- flight ------------------------------------------------------------------
// The jump model in frame px at the current zoom, plus the float of a long hold.
struct FlightModel {
  double gravity = 0, max_fall = 0;  // px/s^2, px/s (down)
  double rise = 0, release = 0;      // px/s up while held, and at release (the parabola's start)
  double rise_cap_s = 0.3;           // the longest rise
  double float_fall = 0;             // px/s down while held past the rise
  double hold_max_s = 1.6;           // the float ends after so long a press
};
// The learned model scaled by the camera's zoom at this frame speed: the
// full-press apex against the speed (height_vs_speed) over the model's apex.
FlightModel flight_model(const JumpModel& m, double speed_px_s, double float_fall_world_px_s, double hold_max_s);
double zoom_at(const JumpModel& m, double speed_px_s);

struct FlightQuery {
  double x = 0;           // body middle, frame px
  double feet_y = 0;      // bottom of the body
  double body_h = 30;     // feet to head
  double speed_px_s = 0;  // the world scrolls left this fast: the body moves right through it
  double vy = 0;          // now, px/s down
  double press_t = -1;    // s since the press that began this jump (< 0: none)
  bool hold = false;      // keep the key held (else: released now)
  double clearance_px = 4;
  double rock_px = 80;    // assumed depth of a platform's rock below its top (the underside is not traced)
  double horizon_s = 2.5;
  double frame_w = 512, frame_h = 512;
};
struct Landing {
  enum class Kind { Lands, Wall, Falls, Unknown };  // Unknown: leaves the seen frame in the air
  Kind kind = Kind::Unknown;
  int surface = -1;
  double t = 0, x = 0;    // when and where (frame px)
  double run_left_px = 0; // surface left ahead of the landing point
  double feet_y = 0;      // at the end (landing or leaving the frame)
};
Landing predict_flight(const FlightModel& m, const FlightQuery& q, const SurfaceSet& set);

}  // namespace star::executive

namespace star::executive {

// ---- scroll from the platform profiles ----------------------------------------
// The horizontal shift that best aligns this frame's top profile (the highest
// top per column) with the previous frame's: the world moved dx <= 0 px. A
// vertical offset (the camera follows jumps) is removed per candidate. Flat
// profiles that fill both frames carry no information: valid is then false.
struct ProfileShift {
  bool valid = false;
  float dx = 0;        // px, <= 0 (subpixel)
  float score = 0;     // mean cost per column at dx
  float contrast = 0;  // how much worse the second-best basin is (0: ambiguous)
};
ProfileShift profile_shift(const std::vector<vision::LineSegment>& cur, const std::vector<vision::LineSegment>& prev,
                           int frame_w, float max_dx_px, std::vector<float>& scratch, float skip_x0 = 0,
                           float skip_x1 = -1);
// (Columns in [skip_x0, skip_x1] of both frames are left out: the player, which the camera holds still.)

// The same from the surfaces' ends alone (chains of at least min_length_px
// whose ends lie inside the frame): each end now is paired with each end of
// the same side before, at about the same height; the shift most pairs agree
// on (2 px bins) wins, refined by the mean of the pairs within its bin.
ProfileShift ends_shift(const std::vector<vision::LineSegment>& cur, const std::vector<vision::LineSegment>& prev,
                        int frame_w, float min_dx_px, float max_dx_px, float max_dy_px, std::vector<float>& scratch,
                        float skip_x0 = 0, float skip_x1 = -1);
// (min_dx_px: the world always scrolls at least this much, so screen-fixed
// blobs (the score, the lives) do not vote for standing still.)

}  // namespace star::executive
