// Line segments of any orientation grown from edge chains (LineMethod::Grow),
// in time linear in the edge pixels, instead of the PPHT's vote of every edge
// pixel over 180 angles (4.6 ms a frame of play at ~20k edge pixels, with the
// component filter, against 0.6 ms; one thread).
//
// 1. Chains: the thinned mask is traced into 8-connected chains (straight on
//    where the chain can, turning at most 90 degrees a step); only the pixels of
//    chains at least min_support_extent long support lines below.
// 2. Pieces: each chain is split where it leaves a straight line by more than
//    split_tolerance_px (Douglas-Peucker); a piece at least min_seed_px long is
//    a seed. Seeds shorter than that are what the Hough path's component filter
//    removes: a line whose every piece is shorter is not found.
// 3. Growth, longest seed first: the seed's least-squares line is walked along
//    its major axis one pixel at a time on the supporting pixels, an edge within one
//    pixel across counting as support (the rule of gap_fraction), through gaps
//    of up to max_gap px, to the last supported pixel each way (the PPHT's
//    walk); the line is refitted (least squares on the supported pixels) and
//    walked again from the seed, `refits` times, so that a seed a degree off
//    still follows its edge to both ends at full resolution; the last walk
//    ends on pixels about on the line. Its pixels are then used: a seed
//    whose pixels a longer line already took is skipped.
// 4. The caller's rules: at least min_length px and at most max_gap_fraction of
//    unsupported length (on the supporting pixels); the kept segments are
//    appended to `out`, x1 <= x2.
// Deterministic: the result depends on the mask only.
#pragma once
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/types.h"

namespace star::vision {

struct GrowParams {
  int min_seed_px = 25;             // shortest straight chain piece that seeds a line
  // Only chains at least this long (bounding box, px) support a line: specks
  // (a facade's studs, 3x3 diamonds) lined up less than max_gap apart would
  // otherwise carry a roof's edge far past its end (the Hough path's component
  // filter plays this part there). Longer would cut real tops: a roof edge
  // broken by the runner's or a crate's outline leaves short chains (on 500
  // frames of play, tops found 77% at 4 px, 73% at 8, 64% at 12, 46% at 25).
  int min_support_extent = 4;
  float split_tolerance_px = 1.0f;  // a chain piece's largest distance from its chord
  int refits = 1;                   // least-squares refits of a grown line (each followed by a walk)
  // Largest distance across (px) from the line of a pixel that supports it:
  // the pixel it rounds to and both neighbours (1.5), so that a roof edge
  // stepping a pixel under a crate or the runner is still one line; an end,
  // on the last walk, must be about the pixel the line rounds to (0.6, plus
  // end_tolerance_slope_px times the slope |b|: a digital oblique line's
  // pixels stray from its fit by up to ~0.7 px, an axis-aligned edge's by
  // none), so that an edge one pixel off (the next roof a pixel lower) is no
  // end. On 500 frames of play 0.75 for all lines gave a mean end error of 4.5
  // px against 4.1.
  float follow_tolerance_px = 1.5f;
  float end_tolerance_px = 0.6f;
  float end_tolerance_slope_px = 0.2f;
  // Replaces LineParams::duplicate_distance for grown lines (px): a grown line
  // takes its pixels, so a parallel one beside it is another edge (a roof's
  // lip 3-4 px under its top), not the PPHT's second vote for the same one.
  float duplicate_distance = 4;
};

// A straight line in major-axis form: minor = a + b * major, |b| <= 1, where
// the major axis is x for a line nearer horizontal, y otherwise.
struct AxisLine {
  bool horizontal = true;
  double a = 0, b = 0;
};

// Supported extent of `line` on `mask` (CV_8U, nonzero = edge): a pixel at
// major coordinate m supports the line when it is no farther across than
// `tolerance` px from it. [lo, hi] (major coordinates) is walked without a
// stop; the walk then goes on outward while no more than `max_gap` px in a row
// lack support. first/last: the outermost supported major coordinates whose
// pixel is within `end_tolerance` (<= tolerance) of the line (first > last
// when there is none); `hits` (if not null) gets every supporting pixel as
// (major, minor), the one nearest the line where several are.
struct Walk {
  int first = 0, last = -1;
};
Walk walk_line(const cv::Mat& mask, const AxisLine& line, int lo, int hi, int max_gap, double tolerance,
               double end_tolerance, std::vector<cv::Point>* hits);

class LineGrower {
 public:
  explicit LineGrower(GrowParams params = {}) : params_(params) {}
  const GrowParams& params() const { return params_; }
  void find(const cv::Mat& mask, float min_length, int max_gap, float max_gap_fraction, std::vector<LineSegment>& out);
  // After find(): seeds tried and seeds skipped as used (for the bench).
  int seeds_tried() const { return tried_; }

 private:
  struct Piece {
    int begin = 0, end = 0;  // points_[begin..end]
    float length = 0;
  };
  GrowParams params_;
  cv::Mat work_;                         // padded copy of the mask, cleared as it is traced
  cv::Mat support_;  // pixels of chains at least min_support_extent long; bit 0: taken by a grown line
  std::vector<cv::Point> points_;        // all chains, one after another
  std::vector<cv::Point> back_;          // the backward half of the chain being traced
  std::vector<std::pair<int, int>> stack_;
  std::vector<Piece> pieces_;
  std::vector<cv::Point> hits_;
  int tried_ = 0;
  void trace_chains();
  void split_chain(int begin, int end);
};

}  // namespace star::vision
