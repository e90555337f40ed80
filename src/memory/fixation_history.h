// vWM fixation history map (FHM): where the gaze has been, so that the FC does
// not revisit a spot (inhibition of return). Each fixation stamps a disc of
// value 1 into a coarse grid; every frame the whole map decays by a factor, and
// it can shift with the scrolling world so that the history stays on the things
// that were looked at. A program may switch inhibition off (tracking a target
// means fixating the same thing on purpose): then inhibition() reads 0.
#pragma once
#include <vector>

#include "core/status.h"

namespace star::memory {

struct FixationHistoryDef {
  int width = 960, height = 320;  // frame pixels
  int cell_px = 8;                // grid resolution
  float radius_px = 40;           // inhibited disc around a fixation
  float decay = 0.9f;             // per frame, in (0, 1]
};

class FixationHistoryMap {
 public:
  FixationHistoryMap() = default;
  Status init(const FixationHistoryDef& def);
  void reset();

  void add_fixation(float x, float y);  // frame pixels
  void decay();                         // one frame of decay
  // Moves the history by dx frame pixels (negative: leftward, with the scroll).
  void shift(float dx);

  // History value at a point, in [0, 1] (0 outside the frame).
  float value(float x, float y) const;
  // What the FC subtracts: value() scaled by the inhibition weight, or 0 when overridden.
  float inhibition(float x, float y) const { return inhibit_ ? weight_ * value(x, y) : 0.0f; }
  void set_inhibition(bool on, float weight = 1.0f) { inhibit_ = on; weight_ = weight; }
  bool inhibition_on() const { return inhibit_; }

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int cell_px() const { return def_.cell_px; }
  float cell(int c, int r) const { return grid_[static_cast<size_t>(r) * cols_ + c]; }
  int fixations() const { return fixations_; }

 private:
  FixationHistoryDef def_;
  int cols_ = 0, rows_ = 0;
  std::vector<float> grid_, scratch_;
  float shift_residual_ = 0;  // sub-cell part of the accumulated shift
  bool inhibit_ = true;
  float weight_ = 1.0f;
  int fixations_ = 0;
};

}  // namespace star::memory
