#include "executive/fixation_control.h"

#include <algorithm>
#include <string>

namespace star::executive {

Status FixationController::init(const FixationControlDef& def) {
  if (def.width <= 0 || def.height <= 0 || def.cell_px <= 0)
    return Status::error("fixation control: size " + std::to_string(def.width) + "x" + std::to_string(def.height) +
                         ", cell " + std::to_string(def.cell_px) + " (expected positive)");
  def_ = def;
  cols_ = (def.width + def.cell_px - 1) / def.cell_px;
  rows_ = (def.height + def.cell_px - 1) / def.cell_px;
  hbpm_.assign(static_cast<size_t>(cols_) * rows_, 0.0f);
  return Status::ok();
}

void FixationController::splat(float x, float y, float v) {
  const int c = static_cast<int>(x) / def_.cell_px, r = static_cast<int>(y) / def_.cell_px;
  if (x < 0 || y < 0 || c >= cols_ || r >= rows_) return;
  float& cell = hbpm_[static_cast<size_t>(r) * cols_ + c];
  cell = std::max(cell, v);
}

Fixation FixationController::next(const memory::Blackboard& bb, const cv::Mat& saliency,
                                  const memory::FixationHistoryMap& fhm, float fx, float fy, float radius,
                                  float x_min, float x_max) {
  const float cs = static_cast<float>(def_.cell_px);
  const float r2 = radius * radius;
  // Peripheral: AIM normalised by its maximum, outside the fovea only.
  double smax = 0;
  if (!saliency.empty()) cv::minMaxLoc(saliency, nullptr, &smax);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const float x = (c + 0.5f) * cs, y = (r + 0.5f) * cs;
      float p = 0;
      const float dx = x - fx, dy = y - fy;
      if (smax > 0 && dx * dx + dy * dy > r2) {
        // Max-pool the saliency pixels under this cell (the map may have any resolution).
        const int sx0 = c * def_.cell_px * saliency.cols / def_.width;
        const int sy0 = r * def_.cell_px * saliency.rows / def_.height;
        const int sx1 = std::min(saliency.cols, std::max(sx0 + 1, (c + 1) * def_.cell_px * saliency.cols / def_.width));
        const int sy1 = std::min(saliency.rows, std::max(sy0 + 1, (r + 1) * def_.cell_px * saliency.rows / def_.height));
        float m = 0;
        for (int sy = sy0; sy < sy1; ++sy) {
          const float* row = saliency.ptr<float>(sy);
          for (int sx = sx0; sx < sx1; ++sx) m = std::max(m, row[sx]);
        }
        p = def_.peripheral_weight * static_cast<float>(m / smax);
      }
      hbpm_[static_cast<size_t>(r) * cols_ + c] = p;
    }
  // Central: what the VH found inside the fovea (cFOA).
  auto in_fovea = [&](float x, float y) { return (x - fx) * (x - fx) + (y - fy) * (y - fy) <= r2; };
  for (const auto& d : bb.detections)
    if (in_fovea(d.x, d.y)) splat(d.x, d.y, def_.central_weight * std::max(0.5f, d.confidence));
  for (const auto& l : bb.lines) {
    if (in_fovea(l.x1, l.y1)) splat(l.x1, l.y1, def_.edge_weight);
    if (in_fovea(l.x2, l.y2)) splat(l.x2, l.y2, def_.edge_weight);
  }
  // History bias and the argmax.
  Fixation best;
  best.priority = -1e30f;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const float x = (c + 0.5f) * cs, y = (r + 0.5f) * cs;
      float& v = hbpm_[static_cast<size_t>(r) * cols_ + c];
      v -= def_.history_weight * fhm.inhibition(x, y);
      if (x < x_min || x >= x_max) continue;
      if (v > best.priority) best = Fixation{x, y, v, true};
    }
  if (!best.valid) best.priority = 0;
  return best;
}

}  // namespace star::executive
