// The rooftop external functions' rules for the current roof's end and for
// platforms the lines stage misses, applied after find_platforms. Each rule
// answers a failure traced in pixel games (see each comment); each has a
// parameter of `external_functions` that turns it off.
#pragma once
#include <cstdint>
#include <vector>

#include "memory/notepad.h"
#include "vision/types.h"

namespace star::executive {

// A line's y at x (clamped to its ends).
float edge_y_at(const vision::LineSegment& l, float x);
// A vertical edge (its ends within max_dx_px in x) at least min_px long: a
// wall, a window, a girder's side.
bool wall_line(const vision::LineSegment& l, float min_px, float max_dx_px = 2.0f);
// Moves the edge's right end to x along its own line.
void set_end_x(vision::LineSegment& e, float x);

// Per line of `lines`, 1 where its left end moved slower than the playfield
// since `before` (the previous frame's lines): an edge of a skyline layer,
// never a platform. The previous edge at that height whose left end is
// closest to the playfield's move `move_px` (> 0, leftward) is taken as the
// same edge; slower by a quarter and 1.5 px is the skyline's.
void mark_slower_lines(const std::vector<vision::LineSegment>& lines, const std::vector<vision::LineSegment>& before,
                       float move_px, std::vector<uint8_t>& slower);

// A roof's top edge may run on to the left into a skyline edge at the same
// height (the lines stage joins them across the gap): its left end then moves
// at the skyline's speed, and the next roof is taken for the skyline (traced:
// the runner then aimed at a line 130 px lower and hit the next roof's wall).
// The roof's building shows its left wall, a vertical edge that crosses the
// top's height and runs on down at least `drop_px`: such a line (one marked in
// `slower`) starts there, and is unmarked. `out` is `lines` with the cuts.
void cut_at_left_walls(const std::vector<vision::LineSegment>& lines, std::vector<uint8_t>& slower,
                       std::vector<vision::LineSegment>& out, float drop_px = 30);

// A platform seen last frame and missed now is carried with the scroll
// (scroll_dx px, <= 0) for up to max_frames frames: the lines stage misses an
// edge now and then, and a roof end that blinks out just before the gap must
// not cancel the jump. `carried` counts the frames.
void carry_platform(memory::PlatformEstimate& now, const memory::PlatformEstimate& before, int& carried,
                    int max_frames, float scroll_dx);

struct RoofEndDef {
  float gate_px = 3;       // an end this far past where the scroll carries it is overruled (0: off, with the band rule)
  int confirm_frames = 4;  // ... unless it is seen so, moving with the scroll, this many frames in a row
  // ... or moving steadily (the same step as the frame before, within 2.5 px)
  // at this share of the scroll or more, up to 1.3 (0: only with the scroll).
  // The tracked speed lags a slowing playfield (a crate hit takes 30% off in
  // 0.3 s); the skyline's layers move at 0.4 of it and slower.
  float steady_min_share = 0;
  float near_gate_px = 0;  // an end this much nearer than where the scroll carries it is held off the same way (0: off)
  float wall_tol_px = 16;  // the end wall this near the end is the end (0: off)
  float hold_tol_px = 0;   // hold_end_with_world: readings this close, carried by the scroll, agree (0: off)
  // gate_end: an end within this of the end hold (carried by the scroll) is
  // no misreading, whatever the last frame's end was (0: off).
  float trust_hold_px = 0;
  float ledge_px = 8;      // the ledge one may run on past a roof's end
  int frame_width = 1024;
};

// The roof's top is a band of parallel edges a few px apart, and the stage
// may break one of them where something stands on the roof: the end is the
// farthest end of the band's edges that start under the runner (the chosen
// edge alone flips between them frame to frame).
void extend_end_to_band(memory::SceneEstimate& s, const std::vector<vision::LineSegment>& lines,
                        const RoofEndDef& def);

// The current roof's end is a point of the playfield: once seen it moves with
// the scroll. A line that ends farther right than that has run on into a
// skyline edge at the same height (it then "ends" where that slower edge
// does, and the roof seems to last longer than it does). The end stays where
// the scroll carries it, unless the longer line persists and moves with the
// scroll (the roof was longer). Needs a locked speed (scroll_locked); keeps
// its count and the last seen end in the scene. An end that jumps much nearer
// (near_gate_px) is held off too: a true end comes into view at the right and
// never moves back along the roof; a nearer "end" is the roof's top edge
// broken under the runner (its piece at the feet wins over the unbroken edge
// of the band below) until it persists, moving with the scroll.
// With trust_hold_px, an end where the end hold (hold_end_with_world: two
// frames agreed on it, with a wall under it) is carried passes the far gate:
// a one-frame misreading near the runner that passed the near gate (its piece
// at another height) then held the true end off while the jitter of its steps
// broke every confirmation, and the runner jumped at the phantom end
// (pixel agent, seeds 1003, 1042: 200-400 px early, into the next wall).
void gate_end(memory::SceneEstimate& s, const memory::PlatformEstimate& before, bool scroll_locked, float scroll_dx,
              const RoofEndDef& def);

// The roof under the runner cannot change while its end is still ahead of
// the runner's back (one leaves a roof only past its end): an edge at
// another height found there instead, and farther from the feet
// (`feet_y`) than the last frame's roof (a skyline edge across the frame
// near the feet, once the roof's own top is too short for the lines stage),
// is refused, so that the roof is carried and its end wall can keep its end.
void keep_current_roof(memory::SceneEstimate& s, const memory::PlatformEstimate& before, float feet_y,
                       float scroll_dx, float ledge_px = 16, float height_tol_px = 6);

// The next roof starts past the current roof's end. A next edge found against
// an edge that keep_current_roof then refused, or carried while the current
// roof moved, may start before it (a collapsing roof's facade lines, or its
// own top a moment ago): it is not the next roof, and is dropped.
void next_past_end(memory::SceneEstimate& s, float tol_px = 8);

// The roof's end wall: the lines stage keeps only lines of 100 px and more,
// so the roof's top goes when the runner is 100 px from its end, but the
// building's wall stays in view to the last frame. A vertical edge that
// crosses the roof's height near where its end is (seen, or carried with the
// scroll) and runs on down is that end (its top may lie higher: a sign or a
// skyline edge above the roof joins it).
void end_at_wall(memory::SceneEstimate& s, const memory::PlatformEstimate& before,
                 const std::vector<vision::LineSegment>& lines, float scroll_dx, const RoofEndDef& def);

// A roof's end moves exactly with the scroll; the lines stage's reading of
// it does not always: the roof's top edge runs on into a skyline building's
// top at the same height (a slower layer), so the reading drifts beyond the
// end, and the gates above, carrying a reading that was already long, keep
// it long. The end is held where the world carries it: the nearest `raw`
// reading that two frames in a row agree on (within hold_tol_px, the last one
// carried by scroll_dx) and that has the roof's wall under it (a vertical
// edge down from the roof's height, `raw_top`: a break in the top edge where
// something stands on the roof moves with the world too, but has the
// building's face under it). Then the current end is never beyond it; a hold the
// runner has passed (a new roof) is dropped. With steady_min_share, a
// reading that moves steadily (see RoofEndDef) carries the hold instead of
// the scroll, and after 3 such frames may move it farther. `raw` is the lines
// stage's own end of the current platform this frame (NaN: none seen).
void hold_end_with_world(memory::SceneEstimate& s, float raw, float raw_top, const std::vector<vision::LineSegment>& lines,
                         float scroll_dx, const RoofEndDef& def);

// The vertical edge in [x_lo, x_hi] nearest x that runs from the height
// `top` (within 6 px) at least 30 px down: a building's wall (NaN: none).
float wall_near(const std::vector<vision::LineSegment>& lines, float x, float top, float x_lo, float x_hi);

// The nearest vertical edge in [x_lo, x_hi] that reaches the frame's top
// (its upper end at y <= top_max_y) and runs at least 30 px down: the wall of
// a building whose roof is above the view (NaN: none).
float tall_wall_ahead(const std::vector<vision::LineSegment>& lines, float x_lo, float x_hi, float top_max_y);

// A hallway's window: the vertical edge within 8 px of x whose lower end is
// within 6 px of the floor's height `top` and which runs at least 60 px up.
// Its upper end (frame y) is the ceiling's underside, or the frame's top when
// the ceiling is above the view (NaN: none).
float window_above(const std::vector<vision::LineSegment>& lines, float x, float top);

// Hallways (SceneEstimate::hall_*): a next roof with a ceiling over it (or
// its window's top) three frames in a row is remembered, a ceiling under
// 60 px being no hallway's. It is carried with the scroll (scroll_dx, px this
// frame), and the runner is in it from when it passes the hallway's start
// until the hallway's floor ends behind it.
void track_hall(memory::SceneEstimate& s, float scroll_dx);

// The next roof's top edge runs on left into a skyline top at its height as
// well (seen 11-59 px early on a sixth of the frames before a jump, in
// `perceive --player agent`): a gap read too narrow, a press too short. A next
// roof with no wall under its start, and a building's wall (wall_near) within
// max_px right of it, starts at that wall (0: off).
void next_at_wall(memory::SceneEstimate& s, const std::vector<vision::LineSegment>& lines, float max_px);

}  // namespace star::executive

