#include "run/dino_basis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <vector>

#include <Eigen/Dense>
#include <opencv2/core.hpp>

#include "core/image_io.h"
#include "core/rng.h"
#include "vision/aim_basis.h"
#include "vision/frame_prep.h"
#include "vision/ica.h"
#include "vision/saliency.h"

namespace star::run {

Result<Json> learn_basis_from_frames(const FramesBasisDef& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.patch < 3 || o.patch > 31 || o.patch % 2 == 0)
    return Status::error("basis patch: " + std::to_string(o.patch) + " (expected odd, 3..31)");
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(o.frames_dir, ec))
    if (e.path().extension() == ".png") files.push_back(e.path().string());
  if (ec) return Status::error("frames: cannot list " + o.frames_dir + " (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  if (files.size() < 20)
    return Status::error("frames: " + std::to_string(files.size()) + " PNGs in " + o.frames_dir + " (expected >= 20)");
  vision::FramePrep prep;
  cv::Mat prepared, inverted;
  vision::AimInput in;
  std::vector<cv::Mat> greys;  // AIM-scale grey inputs in [0, 1], day and inverted
  for (const auto& f : files) {
    auto img = read_png(f);
    if (!img) return img.status();
    if (Status s = prep.prepare(img->view(), prepared); !s) return s;
    in.make(prepared, 1, o.downscale);
    greys.push_back(in.value.clone());
    cv::subtract(cv::Scalar::all(1.0), in.value, inverted);
    greys.push_back(inverted.clone());
  }
  const int p = o.patch, d = p * p;
  Rng rng(o.seed * 0x9E3779B97F4A7C15ull + 17);
  Eigen::MatrixXd x(o.patches, d);
  int kept = 0;
  long tried = 0;
  while (kept < o.patches && tried < 50L * o.patches) {
    ++tried;
    const cv::Mat& g = greys[static_cast<size_t>(rng.range(0, static_cast<int>(greys.size()) - 1))];
    if (g.cols < p || g.rows < p) return Status::error("basis: AIM input smaller than the patch");
    const int px = rng.range(0, g.cols - p), py = rng.range(0, g.rows - p);
    double sum = 0, sum2 = 0;
    for (int i = 0; i < p; ++i)
      for (int j = 0; j < p; ++j) {
        const double v = g.at<float>(py + i, px + j);
        x(kept, i * p + j) = v;
        sum += v;
        sum2 += v * v;
      }
    const double mean = sum / d;
    if (std::sqrt(std::max(0.0, sum2 / d - mean * mean)) < o.flat_std) continue;
    ++kept;
  }
  if (kept < std::max(1000, 4 * d))
    return Status::error("basis: only " + std::to_string(kept) + " non-flat patches (expected >= " +
                         std::to_string(std::max(1000, 4 * d)) + ")");
  x.conservativeResize(kept, d);
  vision::IcaParams ip;
  ip.max_components = o.max_components;
  ip.max_iter = o.max_iter;
  ip.seed = o.seed;
  auto ica = vision::fast_ica(x, ip);
  if (!ica) return ica.status();
  vision::AimBasis b;
  b.count = static_cast<int>(ica->filters.rows());
  b.patch = p;
  b.channels = 1;
  b.downscale = o.downscale;
  b.variance = static_cast<float>(ica->variance_kept);
  b.patches = static_cast<uint32_t>(kept);
  b.frames = static_cast<uint32_t>(greys.size());
  b.seed = o.seed;
  b.filters.resize(static_cast<size_t>(b.count) * d);
  for (int k = 0; k < b.count; ++k)
    for (int j = 0; j < d; ++j) b.filters[static_cast<size_t>(k) * d + j] = static_cast<float>(ica->filters(k, j));
  if (auto dir = std::filesystem::path(o.out_path).parent_path(); !dir.empty()) std::filesystem::create_directories(dir, ec);
  if (Status s = vision::save_aim_basis(b, o.out_path); !s) return s;
  Json j;
  j["out"] = o.out_path;
  j["frames"] = files.size();
  j["inputs"] = greys.size();
  j["patches"] = kept;
  j["components"] = b.count;
  j["variance_kept"] = ica->variance_kept;
  j["ica_converged"] = ica->converged;
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return j;
}

}  // namespace star::run
