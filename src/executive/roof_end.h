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
// Moves the edge's right end to x along its own line.
void set_end_x(vision::LineSegment& e, float x);

// Per line of `lines`, 1 where its left end moved slower than the playfield
// since `before` (the previous frame's lines): an edge of a skyline layer,
// never a platform. The previous edge at that height whose left end is
// closest to the playfield's move `move_px` (> 0, leftward) is taken as the
// same edge; slower by a quarter and 1.5 px is the skyline's.
void mark_slower_lines(const std::vector<vision::LineSegment>& lines, const std::vector<vision::LineSegment>& before,
                       float move_px, std::vector<uint8_t>& slower);

// A platform seen last frame and missed now is carried with the scroll
// (scroll_dx px, <= 0) for up to max_frames frames: the lines stage misses an
// edge now and then, and a roof end that blinks out just before the gap must
// not cancel the jump. `carried` counts the frames.
void carry_platform(memory::PlatformEstimate& now, const memory::PlatformEstimate& before, int& carried,
                    int max_frames, float scroll_dx);

struct RoofEndDef {
  float gate_px = 3;       // an end this far past where the scroll carries it is overruled (0: off, with the band rule)
  int confirm_frames = 4;  // ... unless it is seen so, moving with the scroll, this many frames in a row
  float wall_tol_px = 16;  // the end wall this near the end is the end (0: off)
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
// its count and the last seen end in the scene.
void gate_end(memory::SceneEstimate& s, const memory::PlatformEstimate& before, bool scroll_locked, float scroll_dx,
              const RoofEndDef& def);

// The roof's end wall: the lines stage keeps only lines of 100 px and more,
// so the roof's top goes when the runner is 100 px from its end, but the
// building's wall stays in view to the last frame. A vertical edge whose top
// meets the roof's height near where its end is (seen, or carried with the
// scroll) is that end.
void end_at_wall(memory::SceneEstimate& s, const memory::PlatformEstimate& before,
                 const std::vector<vision::LineSegment>& lines, float scroll_dx, const RoofEndDef& def);

}  // namespace star::executive
