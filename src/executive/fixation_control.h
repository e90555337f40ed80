// FC, fixation control (paper, "Fixation Control"): the next fixation is the
// maximum of the history-biased priority map (HBPM) = central priority (the
// VH's results inside the fovea: detections and platform-edge ends) + the
// peripheral priority map (the AIM saliency outside the fovea, normalised to
// [0, 1]), minus the fixation history map's inhibition of return. Computed on a
// coarse grid (cell_px) because a fixation needs no finer resolution.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "core/status.h"
#include "memory/blackboard.h"
#include "memory/fixation_history.h"

namespace star::executive {

struct FixationControlDef {
  int width = 960, height = 320;
  int cell_px = 8;
  float central_weight = 1.0f;     // a detection in the fovea
  float edge_weight = 0.5f;        // a line endpoint in the fovea
  float peripheral_weight = 1.0f;  // AIM, outside the fovea
  float history_weight = 1.0f;     // how much the FHM subtracts
};

struct Fixation {
  float x = 0, y = 0;
  float priority = 0;
  bool valid = false;
};

class FixationController {
 public:
  Status init(const FixationControlDef& def);
  // `saliency` (CV_32F, any size: it is sampled by relative position) may be empty.
  // Only cells with x in [x_min, x_max) are candidates.
  Fixation next(const memory::Blackboard& bb, const cv::Mat& saliency, const memory::FixationHistoryMap& fhm,
                float fovea_x, float fovea_y, float fovea_radius_px, float x_min, float x_max);
  const std::vector<float>& priority_map() const { return hbpm_; }  // rows x cols, last computed
  int cols() const { return cols_; }
  int rows() const { return rows_; }

 private:
  void splat(float x, float y, float v);
  FixationControlDef def_;
  int cols_ = 0, rows_ = 0;
  std::vector<float> hbpm_;
};

}  // namespace star::executive
