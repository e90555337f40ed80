#include "memory/fixation_history.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace star::memory {

Status FixationHistoryMap::init(const FixationHistoryDef& def) {
  if (def.width <= 0 || def.height <= 0)
    return Status::error("fixation history: size " + std::to_string(def.width) + "x" + std::to_string(def.height) +
                         " (expected positive)");
  if (def.cell_px <= 0) return Status::error("fixation history: cell_px " + std::to_string(def.cell_px) + " (expected > 0)");
  if (!(def.decay > 0.0f && def.decay <= 1.0f))
    return Status::error("fixation history: decay " + std::to_string(def.decay) + " (expected in (0, 1])");
  def_ = def;
  cols_ = (def.width + def.cell_px - 1) / def.cell_px;
  rows_ = (def.height + def.cell_px - 1) / def.cell_px;
  grid_.assign(static_cast<size_t>(cols_) * rows_, 0.0f);
  scratch_.assign(grid_.size(), 0.0f);
  reset();
  return Status::ok();
}

void FixationHistoryMap::reset() {
  std::fill(grid_.begin(), grid_.end(), 0.0f);
  shift_residual_ = 0;
  fixations_ = 0;
  inhibit_ = true;
  weight_ = 1.0f;
}

void FixationHistoryMap::add_fixation(float x, float y) {
  ++fixations_;
  const float cs = static_cast<float>(def_.cell_px);
  const float r = def_.radius_px;
  const int c0 = std::max(0, static_cast<int>(std::floor((x - r) / cs)));
  const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((x + r) / cs)));
  const int r0 = std::max(0, static_cast<int>(std::floor((y - r) / cs)));
  const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((y + r) / cs)));
  for (int rr = r0; rr <= r1; ++rr)
    for (int cc = c0; cc <= c1; ++cc) {
      const float dx = (cc + 0.5f) * cs - x, dy = (rr + 0.5f) * cs - y;
      if (dx * dx + dy * dy <= r * r) grid_[static_cast<size_t>(rr) * cols_ + cc] = 1.0f;
    }
}

void FixationHistoryMap::decay() {
  for (float& v : grid_) v *= def_.decay;
}

void FixationHistoryMap::shift(float dx) {
  shift_residual_ += dx;
  const int cells = static_cast<int>(std::trunc(shift_residual_ / def_.cell_px));
  if (cells == 0) return;
  shift_residual_ -= static_cast<float>(cells * def_.cell_px);
  std::fill(scratch_.begin(), scratch_.end(), 0.0f);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const int nc = c + cells;
      if (nc >= 0 && nc < cols_) scratch_[static_cast<size_t>(r) * cols_ + nc] = grid_[static_cast<size_t>(r) * cols_ + c];
    }
  grid_.swap(scratch_);
}

float FixationHistoryMap::value(float x, float y) const {
  if (cols_ == 0 || x < 0 || y < 0) return 0.0f;
  const int c = static_cast<int>(x) / def_.cell_px, r = static_cast<int>(y) / def_.cell_px;
  if (c >= cols_ || r >= rows_) return 0.0f;
  return grid_[static_cast<size_t>(r) * cols_ + c];
}

}  // namespace star::memory
