#include "vision/frame_prep.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace star::vision {

cv::Rect FramePrep::crop_for(const ImageView& frame) const {
  if (params_.crop.area() == 0) return {0, 0, frame.width, frame.height};
  return params_.crop;
}

Status FramePrep::prepare(const ImageView& frame, cv::Mat& out) const {
  if (frame.data == nullptr || frame.width <= 0 || frame.height <= 0)
    return Status::error("frame prep: empty frame (expected an RGB image)");
  const cv::Rect c = crop_for(frame);
  if (c.x < 0 || c.y < 0 || c.x + c.width > frame.width || c.y + c.height > frame.height ||
      c.width <= 0 || c.height <= 0)
    return Status::error("frame prep: crop " + std::to_string(c.x) + "," + std::to_string(c.y) +
                         " " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                         " (expected inside the " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + " frame)");
  if (params_.output.width <= 0 || params_.output.height <= 0)
    return Status::error("frame prep: output size " + std::to_string(params_.output.width) + "x" +
                         std::to_string(params_.output.height) + " (expected positive)");
  const cv::Mat whole(frame.height, frame.width, CV_8UC3, frame.data, static_cast<size_t>(frame.stride));
  out.create(params_.output, CV_8UC3);  // no-op after the first frame
  // Linear keeps the games' hard edges sharp; 960->1024 is a mild enlargement
  // in x and 320->256 a mild reduction in y, where area averaging would not help.
  cv::resize(whole(c), out, params_.output, 0, 0, cv::INTER_LINEAR);
  if (params_.levels.on) normalise_levels(out);
  return Status::ok();
}

void FramePrep::normalise_levels(cv::Mat& out) const {
  const LevelNormalisation& L = params_.levels;
  // Grey histogram on a 3-px lattice (BT.601 integer weights, as COLOR_RGB2GRAY).
  std::array<int, 256> h{};
  for (int y = 0; y < out.rows; y += 3) {
    const uint8_t* r = out.ptr<uint8_t>(y);
    for (int x = 0; x < out.cols; x += 3) {
      const uint8_t* p = r + 3 * x;
      ++h[(77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8];
    }
  }
  const int bg = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
  int ink = bg, best = 0;
  for (int v = 0; v < 256; ++v)
    if (std::abs(v - bg) >= L.min_contrast && h[v] > best) {
      best = h[v];
      ink = v;
    }
  if (ink == bg || (bg == L.background && ink == L.ink)) return;  // a fade's middle, or already right
  std::array<uint8_t, 256> lut{};
  const double gain = double(L.ink - L.background) / double(ink - bg);
  for (int v = 0; v < 256; ++v) lut[v] = cv::saturate_cast<uint8_t>(L.background + (v - bg) * gain);
  const cv::Mat table(1, 256, CV_8U, lut.data());  // a header on the stack array: no allocation
  cv::LUT(out, table, out);
}

cv::Point2f FramePrep::to_frame(cv::Point2f p, const ImageView& frame) const {
  const cv::Rect c = crop_for(frame);
  return {c.x + p.x * c.width / params_.output.width, c.y + p.y * c.height / params_.output.height};
}

cv::Point2f FramePrep::to_prepared(cv::Point2f p, const ImageView& frame) const {
  const cv::Rect c = crop_for(frame);
  return {(p.x - c.x) * params_.output.width / c.width, (p.y - c.y) * params_.output.height / c.height};
}

}  // namespace star::vision
