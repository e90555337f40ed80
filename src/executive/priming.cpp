#include "executive/priming.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace star::executive {

Status Priming::init(int width, int height) {
  if (width <= 0 || height <= 0)
    return Status::error("priming: size " + std::to_string(width) + "x" + std::to_string(height) + " (expected positive)");
  map_.create(height, width, CV_32F);
  clear();
  return Status::ok();
}

void Priming::clear() {
  map_.setTo(1.0f);
  active_ = false;
}

void Priming::begin(float floor) {
  map_.setTo(std::clamp(floor, 0.0f, 1.0f));
  active_ = true;
}

void Priming::prime_rect(float x0, float y0, float x1, float y1, float weight) {
  const int ix0 = std::clamp(static_cast<int>(std::floor(x0)), 0, map_.cols);
  const int ix1 = std::clamp(static_cast<int>(std::ceil(x1)), 0, map_.cols);
  const int iy0 = std::clamp(static_cast<int>(std::floor(y0)), 0, map_.rows);
  const int iy1 = std::clamp(static_cast<int>(std::ceil(y1)), 0, map_.rows);
  if (ix1 <= ix0 || iy1 <= iy0) return;
  cv::Mat roi = map_(cv::Rect(ix0, iy0, ix1 - ix0, iy1 - iy0));
  cv::max(roi, cv::Scalar(weight), roi);  // regions only raise weights: overlapping primes combine
}

void Priming::prime_above_lines(const std::vector<vision::LineSegment>& lines, float band_px, float weight) {
  for (const auto& l : lines) {
    const float dx = l.x2 - l.x1;
    if (dx <= 0 || std::fabs(l.y2 - l.y1) > 0.2f * dx) continue;
    // Column strips follow a slightly sloped line in steps of 16 px.
    for (float x = l.x1; x < l.x2; x += 16.0f) {
      const float xe = std::min(x + 16.0f, l.x2);
      const float y = l.y1 + (l.y2 - l.y1) * ((x + xe) * 0.5f - l.x1) / dx;
      prime_rect(x, y - band_px, xe, y + 2.0f, weight);
    }
  }
}

}  // namespace star::executive
