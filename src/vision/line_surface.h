// Figure and ground along a line: what lies on and just below a horizontal
// edge. A roof top and a skyline top at the same height make one straight
// edge, and where one building ends and the other begins the edge itself
// shows nothing; its lower side does. In `rooftop` every surface one can run
// on has dark ink on its top (a roof's cap and rim, a hallway's floor slab, a
// crane's top chord: the prop grey #4d4d59 and the dark #35353d), while the
// city behind is drawn in the middle greys (#868696, #646a7d) with lighter
// windows, and the sky is lighter still. So a column is figure where a pixel
// of the rows just at and under the edge is darker than `ink_level`, ground
// where none is (a skyline top, or the sky in a gap between the city's
// buildings that the line finder bridged).
//
// Each near-horizontal line is cut where it passes from one to the other and
// every piece is tagged (LineSegment::surface). Pieces shorter than
// `min_piece_px` are not kept, the paper's "at most 10" is not applied again
// (the pieces of a kept line are that line), and a line that is one surface
// all along keeps its ends and gets the tag.
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "vision/types.h"

namespace star::vision {

struct SurfaceParams {
  bool on = false;
  int rows_from = -1, rows_to = 4;  // the rows searched, from the edge's row (prepared px)
  int ink_level = 90;         // green below this is dark ink (figure)
  int min_figure_run_px = 8;  // figure runs narrower than this (a post crossing a skyline) are ground
  int max_gap_px = 6;         // ground gaps this narrow inside figure are bridged (blends at a facade's edge)
  int min_piece_px = 16;      // a piece must be this long to be kept on its own
  float max_slope = 0.1f;     // only lines this flat are judged
  bool operator==(const SurfaceParams&) const = default;
};

// Column c of `figure` (size: the line's columns) is 1 where the rows at the
// line hold dark ink, after dropping narrow figure runs and bridging narrow
// gaps. Exposed for the reference test.
void surface_profile(const cv::Mat& prepared, const LineSegment& l, const SurfaceParams& p, std::vector<uint8_t>& figure);

// Replaces `lines` by their tagged pieces (order kept: a line's pieces left to right).
class SurfaceSplitter {
 public:
  explicit SurfaceSplitter(SurfaceParams p = {}) : p_(p) {}
  const SurfaceParams& params() const { return p_; }
  void split(const cv::Mat& prepared, std::vector<LineSegment>& lines);

 private:
  SurfaceParams p_;
  std::vector<LineSegment> out_;
  std::vector<uint8_t> figure_;
};

}  // namespace star::vision
