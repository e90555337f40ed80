// Line segments from the edge mask: OpenCV's progressive probabilistic Hough
// transform (Matas et al. 2000; the CPU counterpart of the paper's GPU Hough),
// then the paper's rules: segments of at least 100 px, dropped when the gaps
// along them add up to more than 15% of their length, at most 10 kept
// (longest first), and near-duplicates (parallel, within a few pixels and
// overlapping a longer kept one) removed so that the 10 are distinct.
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "vision/types.h"

namespace star::vision {

struct LineParams {
  int max_lines = 10;
  float min_length = 100;          // pixels, Euclidean
  float max_gap_fraction = 0.15f;  // of the segment's length
  int hough_threshold = 40;        // accumulator votes
  double max_line_gap = 25;        // px bridged by the Hough walk; the gap rule then judges
  double theta_step_deg = 1.0;
  float duplicate_distance = 4;    // px: a segment this close to a kept, parallel one is a duplicate
  // Before the Hough transform, edge components (8-connected) whose bounding
  // box is shorter than this on both sides are removed: window grids, crates'
  // corners and debris give thousands of edge pixels that can never make a
  // 100 px line but cost the PPHT a vote over every angle each. A line whose
  // every piece is shorter than this (a gap at least every 25 px) is lost; 0 = off.
  int min_component_extent = 25;
};

// Share of the segment's length whose pixels have no edge within one pixel
// across the segment (its major axis stepped one pixel at a time).
float gap_fraction(const cv::Mat& mask, const LineSegment& s);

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
};

}  // namespace star::vision
