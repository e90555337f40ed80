#include "tools/train_basis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>

#include "core/rng.h"
#include "vision/frame_prep.h"
#include "vision/ica.h"
#include "vision/saliency.h"

namespace star::tools {

Result<int> play_frames(Game& game, uint64_t first_seed, int frames, const PlayRhythm& r,
                        const std::function<void(const ImageView&, uint64_t, int64_t)>& on_frame) {
  if (frames < 1) return Status::error("frames: " + std::to_string(frames) + " (expected >= 1)");
  if (r.period_ticks < 1 || r.hold_ticks < 0 || r.frame_every_ticks < 1 || r.max_ticks_per_run < 1)
    return Status::error("play rhythm: periods must be >= 1 tick");
  RgbImage img(game.frame_width(), game.frame_height());
  int seeds = 0, done = 0;
  while (done < frames) {
    const uint64_t seed = first_seed + static_cast<uint64_t>(seeds++);
    game.reset(seed);
    for (int64_t t = 0; t < r.max_ticks_per_run && !game.over() && done < frames; ++t) {
      KeySet k;
      k.set(Key::Jump, t % r.period_ticks < r.hold_ticks);
      game.step(k);
      if (t % r.frame_every_ticks == 0) {
        game.render(img.view());
        on_frame(img.view(), seed, game.ticks());
        ++done;
      }
    }
  }
  return seeds;
}

Result<Json> train_basis(const TrainBasisOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (o.patch < 3 || o.patch > 31 || o.patch % 2 == 0)
    return Status::error("--patch: " + std::to_string(o.patch) + " (expected odd, 3..31)");
  if (!(o.downscale >= 1 && o.downscale <= 64)) return Status::error("--downscale: " + std::to_string(o.downscale) + " (expected 1..64)");
  if (o.channels != 0 && o.channels != 1 && o.channels != 3)
    return Status::error("--channels: " + std::to_string(o.channels) + " (expected 0 = auto, 1 or 3)");
  if (o.patches < 1000) return Status::error("--patches: " + std::to_string(o.patches) + " (expected >= 1000)");
  auto made = make_game(o.game);
  if (!made) return made.status();
  Game& game = **made;

  // Pass 1 keeps the small RGB AIM inputs (128x32x3 bytes each: 12 KB a frame).
  vision::FramePrep prep;
  cv::Mat prepared;
  vision::AimInput in;
  std::vector<cv::Mat> smalls;
  smalls.reserve(static_cast<size_t>(o.frames));
  bool grey = true;
  Status failed = Status::ok();
  auto played = play_frames(game, o.seed, o.frames, PlayRhythm{},
                            [&](const ImageView& f, uint64_t seed, int64_t) {
    if (!failed) return;
    if (Status s = prep.prepare(f, prepared); !s) { failed = s; return; }
    in.make(prepared, 3, o.downscale);
    const cv::Mat& v = in.small;
    for (int y = 0; y < v.rows && grey; ++y)
      for (int x = 0; x < v.cols; ++x) {
        const cv::Vec3b p = v.at<cv::Vec3b>(y, x);
        if (p[0] != p[1] || p[1] != p[2]) { grey = false; break; }
      }
    smalls.push_back(v.clone());
    if (o.progress && smalls.size() % 250 == 0)
      std::fprintf(stderr, "train basis: %zu/%d frames (seed %llu)\n", smalls.size(), o.frames,
                   static_cast<unsigned long long>(seed));
  });
  if (!played) return played.status();
  if (!failed) return failed;
  const int c = o.channels != 0 ? o.channels : (grey ? 1 : 3);
  const int p = o.patch, d = c * p * p;

  // Pass 2: random patches, flat ones dropped, as rows of [channel][row][col] in [0, 1].
  Rng rng(o.seed * 0x9E3779B97F4A7C15ull + 17);
  Eigen::MatrixXd x(o.patches, d);
  int kept = 0, tried = 0;
  const long max_tries = 50L * o.patches;
  std::vector<double> patch(static_cast<size_t>(d));
  cv::Mat value;
  while (kept < o.patches && tried < max_tries) {
    ++tried;
    const cv::Mat& s = smalls[static_cast<size_t>(rng.range(0, static_cast<int>(smalls.size()) - 1))];
    if (s.cols < p || s.rows < p) return Status::error("--downscale: AIM input smaller than the patch");
    const int px = rng.range(0, s.cols - p), py = rng.range(0, s.rows - p);
    double spread = 0;  // summed per-channel variance: a flat patch of a tinted colour is still flat
    for (int ch = 0; ch < c; ++ch) {
      double sum = 0, sum2 = 0;
      for (int i = 0; i < p; ++i)
        for (int j = 0; j < p; ++j) {
          const cv::Vec3b v = s.at<cv::Vec3b>(py + i, px + j);
          // grey as cv::COLOR_RGB2GRAY weighs it, so training sees AIM's own input
          const double g = c == 1 ? (0.299 * v[0] + 0.587 * v[1] + 0.114 * v[2]) : v[ch];
          const double val = g / 255.0;
          patch[static_cast<size_t>((ch * p + i) * p + j)] = val;
          sum += val;
          sum2 += val * val;
        }
      const double mean = sum / (p * p);
      spread += std::max(0.0, sum2 / (p * p) - mean * mean);
    }
    if (std::sqrt(spread / c) < o.flat_std) continue;
    for (int k = 0; k < d; ++k) x(kept, k) = patch[static_cast<size_t>(k)];
    ++kept;
    if (o.progress && kept % 20000 == 0) std::fprintf(stderr, "train basis: %d/%d patches\n", kept, o.patches);
  }
  if (kept < std::max(1000, 4 * d))
    return Status::error("train basis: only " + std::to_string(kept) + " non-flat patches in " +
                         std::to_string(tried) + " tries (expected >= " + std::to_string(std::max(1000, 4 * d)) + ")");
  x.conservativeResize(kept, d);
  if (o.progress) std::fprintf(stderr, "train basis: FastICA on %d patches of %d dims\n", kept, d);
  vision::IcaParams ip;
  ip.variance_kept = o.variance_kept;
  ip.max_components = o.max_components;
  ip.seed = o.seed;
  ip.max_iter = o.max_iter;
  auto ica = vision::fast_ica(x, ip);
  if (!ica) return ica.status();

  vision::AimBasis b;
  b.count = static_cast<int>(ica->filters.rows());
  b.patch = p;
  b.channels = c;
  b.downscale = o.downscale;
  b.variance = static_cast<float>(ica->variance_kept);
  b.patches = static_cast<uint32_t>(kept);
  b.frames = static_cast<uint32_t>(smalls.size());
  b.seed = o.seed;
  b.filters.resize(static_cast<size_t>(b.count) * d);
  for (int k = 0; k < b.count; ++k)
    for (int j = 0; j < d; ++j) b.filters[static_cast<size_t>(k) * d + j] = static_cast<float>(ica->filters(k, j));
  const std::string out = o.out_path.empty() ? "data/models/" + o.game + "/aim_basis.bin" : o.out_path;
  std::error_code ec;
  if (auto dir = std::filesystem::path(out).parent_path(); !dir.empty()) std::filesystem::create_directories(dir, ec);
  if (Status s = vision::save_aim_basis(b, out); !s) return s;

  Json j;
  j["game"] = o.game;
  j["out"] = out;
  j["frames"] = b.frames;
  j["seeds"] = played.value();
  j["patches"] = kept;
  j["patches_tried"] = tried;
  j["patch"] = p;
  j["channels"] = c;
  j["downscale"] = o.downscale;
  j["aim_grid"] = std::to_string(smalls.front().cols) + "x" + std::to_string(smalls.front().rows);
  j["components"] = b.count;
  j["variance_kept"] = ica->variance_kept;
  j["ica_iterations"] = ica->iterations;
  j["ica_converged"] = ica->converged;
  j["seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
  return j;
}

}  // namespace star::tools
