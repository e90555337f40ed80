// Image views and frames. Pixels are 8-bit RGB, row-major, with a stride in
// bytes. A view never owns its memory: games render into a caller's buffer.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace star {

struct ImageView {
  uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // bytes per row, >= 3 * width
  uint8_t* row(int y) const { return data + static_cast<long>(y) * stride; }
};

// An owning RGB image (used by tools and tests; the per-frame path reuses one).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height * 3
  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3) {}
  ImageView view() { return ImageView{pixels.data(), width, height, width * 3}; }
};

// One observation as the agent receives it: pixels plus when they were taken.
struct Frame {
  ImageView image;
  double time_s = 0.0;  // observation time on the runner's clock
  int64_t index = 0;
};

}  // namespace star
