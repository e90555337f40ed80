// Line segments from the edge mask, by the paper's rules: segments of at
// least 100 px, dropped when the gaps along them add up to more than 15% of
// their length, at most 10 kept (longest first), and near-duplicates
// (parallel, within a few pixels and overlapping a longer kept one) removed so
// that the 10 are distinct.
//
// Three ways to find the candidates:
// - AxisRuns: horizontal and vertical segments only, as runs along
//   each row (and each column) of the mask, an edge within one pixel across
//   counting as support and gaps of up to max_line_gap px bridged. What the
//   programs read from lines is axis-aligned: rooftop's roof tops and hallway
//   ceilings are horizontal (find_platforms takes |slope| <= 0.1, the priming
//   band |slope| <= 0.2), walls and roof ends vertical (the scroll vote);
//   unicorn's platforms come from curve tracing, dino reads no lines. A run is
//   a roof top found exactly where it is, in ~0.1 ms instead of the PPHT's
//   2-8 ms (it votes every edge pixel over 180 angles). Not the default: on
//   the same tree the agent went less far with it (`star-rt eval --game
//   rooftop --games 6 --seed 1000 --mode fixed --latency-ms 16`: mean 431 m
//   against 664 m with Hough; 443 against 502 on an earlier tree), though it
//   finds more roof tops (46% vs 42% within 2 px over 80% of their length,
//   `star-rt bench vision --compare-lines`); its ends are off by 2.4 px on
//   average against Hough's 1.1.
// - Hough: OpenCV's progressive probabilistic Hough transform (Matas et al.
//   2000; the CPU counterpart of the paper's GPU Hough), any orientation, on
//   the mask without its small components. The default until line_grow.
// - Grow (default): any orientation, from straight pieces of the traced edge
//   chains grown along the mask at full resolution (line_grow.h), in time
//   linear in the edge pixels. On 500 frames of play (`star-rt bench vision
//   --compare-lines`, one thread): tops found 78% against Hough's 40%, 0.6 ms
//   against 4.6 ms (edges and lines 0.9 against 5.0 ms); end error over the tops
//   both find 2.5 px against Hough's 2.6, over all it finds 4.1 (the tops only
//   it finds are the hard ones: a roof edge that runs on into the next
//   building's at the same height). Its own duplicate distance
//   (GrowParams::duplicate_distance), since it takes each line's pixels.
#pragma once
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/line_grow.h"
#include "vision/types.h"

namespace star::vision {

enum class LineMethod { AxisRuns, Hough, Grow };

struct LineParams {
  LineMethod method = LineMethod::Grow;
  bool vertical = true;            // AxisRuns: vertical segments as well as horizontal ones
  int max_lines = 10;
  float min_length = 100;          // pixels, Euclidean
  float max_gap_fraction = 0.15f;  // of the segment's length
  int hough_threshold = 40;        // Hough: accumulator votes
  double max_line_gap = 25;        // px bridged by the Hough walk or a run; the gap rule then judges
  double theta_step_deg = 1.0;
  float duplicate_distance = 4;    // px: a segment this close to a kept, parallel one is a duplicate
  // Hough only: before the transform, edge components (8-connected) whose bounding
  // box is shorter than this on both sides are removed: window grids, crates'
  // corners and debris give thousands of edge pixels that can never make a
  // 100 px line but cost the PPHT a vote over every angle each. A line whose
  // every piece is shorter than this (a gap at least every 25 px) is lost; 0 = off.
  int min_component_extent = 25;
  bool components_for_runs = true;  // AxisRuns on the mask without those components as well
  GrowParams grow;                  // Grow only (line_grow.h); it needs no component filter
};

// Share of the segment's length whose pixels have no edge within one pixel
// across the segment (its major axis stepped one pixel at a time).
float gap_fraction(const cv::Mat& mask, const LineSegment& s);

// AxisRuns' candidates along the rows of `mask` (CV_8U): for each row r, the
// pixels with an edge in rows r-1..r+1 (its support), split where more than
// `max_gap` px in a row have none; a run shorter than `min_length` (last minus
// first px) is dropped; one whose unsupported share exceeds
// `max_gap_fraction` loses its sparser end piece (an end stretch of support
// and the gap inside it) until it passes or is too short. Of candidates in
// adjacent rows that overlap, the one with the larger share of edge pixels in
// its own row is kept (the upper one on a tie), so that one edge gives one
// candidate. Appends to `out`, in row order.
struct AxisRun {
  int row = 0, first = 0, last = 0;  // pixels [first, last] of row `row`
  int exact = 0;                     // edge pixels of the row itself in [first, last]
};
struct AxisRunScratch {  // reused buffers (nothing allocates after the first frame)
  std::vector<uint8_t> support, dropped;
  std::vector<std::pair<int, int>> pieces;
};
void find_axis_runs(const cv::Mat& mask, int min_length, int max_gap, float max_gap_fraction,
                    std::vector<AxisRun>& out, AxisRunScratch& scratch);

class LineFinder {
 public:
  explicit LineFinder(LineParams params = {}) : params_(params) {}
  const LineParams& params() const { return params_; }
  // `mask`: CV_8U edge mask. Replaces `out` with the kept segments, longest first.
  void find(const cv::Mat& mask, std::vector<LineSegment>& out);

 private:
  LineParams params_;
  std::vector<cv::Vec4i> raw_;
  std::vector<LineSegment> candidates_;
  cv::Mat filtered_, labels_, stats_, centroids_;
  std::vector<uint8_t> keep_;
  cv::Mat transposed_;
  std::vector<AxisRun> runs_, runs_t_;
  AxisRunScratch scratch_;
  LineGrower grower_{params_.grow};
  void axis_candidates(const cv::Mat& mask);
  void hough_candidates(const cv::Mat& mask);
  const cv::Mat& without_small_components(const cv::Mat& mask);
};

}  // namespace star::vision
