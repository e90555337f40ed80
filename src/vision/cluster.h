// Object centroids: mean-shift (Fukunaga & Hostetler 1975) over each class's
// patch centres, with sklearn's conventions: seeds from a grid of pitch h (bin
// seeding), a seed climbs until it moves <= 1e-3 h (or 300 iterations), modes
// are ranked by the points within h and a mode within h of a stronger one is
// dropped. Neighbours come from a uniform grid of cell h, so each step looks at
// a few cells instead of every point. The paper's rule on top: a cluster whose
// surroundings (within h of its mode) hold more "other" points than not is
// ignored.
#pragma once
#include <cstdint>
#include <vector>

#include "vision/types.h"

namespace star::vision {

enum class MeanShiftKernel { Flat, Gaussian };

struct MeanShiftParams {
  float bandwidth = 20;  // h, prepared-frame pixels (the paper's 20 px for Canabalt)
  MeanShiftKernel kernel = MeanShiftKernel::Flat;  // Gaussian: exp(-d^2 / 2h^2), cut at 3h
  int max_iter = 300;
  float stop_fraction = 1e-3f;  // of h
  bool bin_seeding = true;      // false: every point is a seed
};

struct Mode {
  float x = 0, y = 0;
  int support = 0;  // points within h of the mode
};

class MeanShift {
 public:
  explicit MeanShift(MeanShiftParams params = {}) : params_(params) {}
  const MeanShiftParams& params() const { return params_; }
  // `xy`: n points as x0, y0, x1, y1, ...; writes the merged modes, strongest first.
  void fit(const float* xy, int n, std::vector<Mode>& modes);

 private:
  void build_grid(const float* xy, int n);
  template <typename F>
  void for_neighbours(float x, float y, int reach, F&& f) const;
  MeanShiftParams params_;
  // the uniform grid: points sorted by cell, cell_start_ offsets (counting sort)
  float x0_ = 0, y0_ = 0;
  int gw_ = 0, gh_ = 0;
  std::vector<int> cell_start_, cell_of_, sorted_, next_;
  std::vector<int64_t> keys_;
  const float* xy_ = nullptr;
  std::vector<Mode> raw_;
  std::vector<float> seeds_;
  std::vector<uint8_t> keep_;
};

struct ClusterParams {
  MeanShiftParams mean_shift;
  // Drop a cluster when "other" points exceed this share around it. The paper's
  // rule is a majority (0.5); with the runner labelled only near its centre
  // (run/collect.h) most points within h of a true runner mode are "other", and
  // 0.5 kept 55% of the runners (0.9: 97%, measured on 600 frames of seeds
  // 5000-5002). The refinement pass (feed_forward.h) then drops stray clusters.
  float max_other_share = 0.9f;
  int min_votes = 1;             // drop a cluster with fewer points of its class within h of its mode
  // Objects of a class that stand side by side (a row of crates) are one
  // mean-shift mode when their centres are little more than h apart: the
  // flat kernel sees one wide blob. A class with a width here (prepared px,
  // by class id; 0 or missing: never) has each mode's points within 1.5
  // widths of it split in two by 2-means on x; when the halves' means are at
  // least split_separation widths apart (one object's points give about half
  // a width, two side by side about one) and each half holds split_min_share
  // of the points, the mode becomes two detections. Detections of such a class
  // closer than half a width are one object: the one with more votes stays.
  std::vector<float> split_width_px;
  float split_separation = 0.75f;
  float split_min_share = 0.25f;
};

class ObjectClusterer {
 public:
  explicit ObjectClusterer(ClusterParams params = {}) : params_(params), shift_(params.mean_shift) {}
  // Mean-shift per class over `samples` (class_id < 0 ignored; `other_class`
  // not clustered), one Detection per surviving mode.
  void cluster(const std::vector<SampledPoint>& samples, int num_classes, int other_class,
               std::vector<Detection>& out);

 private:
  ClusterParams params_;
  MeanShift shift_;
  std::vector<float> xy_;
  std::vector<Mode> modes_;
  std::vector<float> near_x_, near_y_;
  // Appends the mode's detection, or two if it splits (see split_width_px).
  void emit(int class_id, const Mode& m, float score, int votes, std::vector<Detection>& out);
  // ... and keeps one of the class's detections (out[first..]) per object.
  void suppress_duplicates(int class_id, size_t first, std::vector<Detection>& out) const;
  float split_width(int class_id) const {
    return class_id >= 0 && class_id < static_cast<int>(params_.split_width_px.size())
               ? params_.split_width_px[static_cast<size_t>(class_id)] : 0.0f;
  }
};

}  // namespace star::vision
