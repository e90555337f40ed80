#include "core/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace star {

Status write_png(const std::string& path, const ImageView& rgb) {
  cv::Mat view(rgb.height, rgb.width, CV_8UC3, rgb.data, rgb.stride);
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) return Status::error(path + ": cannot write PNG (is the folder there and writable?)");
  return Status::ok();
}

Result<RgbImage> read_png(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) return Status::error(path + ": cannot read image (expected a PNG file)");
  RgbImage out(bgr.cols, bgr.rows);
  cv::Mat dst(out.height, out.width, CV_8UC3, out.pixels.data());
  cv::cvtColor(bgr, dst, cv::COLOR_BGR2RGB);
  return out;
}

}  // namespace star
