// `star-rt train basis`: learns AIM's ICA basis from frames our game renders.
// Frames come from many seeds of real play with a simple key rhythm; patches
// are sampled at the AIM working scale (the prepared frame shrunk by
// `downscale`), flat ones dropped, then PCA whitening and FastICA (vision/ica.h).
// Repeatable from the seed.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "core/image.h"
#include "core/json.h"
#include "core/status.h"
#include "games/game.h"
#include "vision/aim_basis.h"

namespace star::tools {

// Real play without an agent: hold jump for `hold_ticks` every `period_ticks`
// (0.7 s at 60 Hz), restarting with the next seed when the runner dies.
struct PlayRhythm {
  int period_ticks = 42;
  int hold_ticks = 8;
  int frame_every_ticks = 6;  // keep one frame in this many ticks
  int max_ticks_per_run = 3600;
};

// Calls `on_frame(image, seed, tick)` for `frames` frames played from seeds
// first_seed, first_seed + 1, ... Returns the number of seeds used.
Result<int> play_frames(Game& game, uint64_t first_seed, int frames, const PlayRhythm& rhythm,
                        const std::function<void(const ImageView&, uint64_t, int64_t)>& on_frame);

struct TrainBasisOptions {
  std::string game = "rooftop";
  int frames = 2000;
  uint64_t seed = 1;
  std::string out_path;          // default: data/models/<game>/aim_basis.bin
  int patch = 7;                 // AIM patch side at the working scale
  float downscale = 8;           // prepared 1024x256 -> 128x32
  // 1 = grey (default): rooftop's palette is six near-greys with a faint blue
  // tint, so colour adds little information and would triple AIM's cost.
  // 0 = grey only if every sampled pixel is exactly grey, 3 = RGB.
  int channels = 1;
  int patches = 100000;          // patches kept (after dropping flat ones)
  double flat_std = 0.02;        // a patch with a pixel std below this (0..1 units) is flat
  double variance_kept = 0.95;
  int max_components = 32;
  int max_iter = 1000;           // FastICA iterations
  bool progress = true;          // progress lines on stderr
};

// Learns, saves and returns the figures (K, patches, variance, iterations, time).
Result<Json> train_basis(const TrainBasisOptions& options);

}  // namespace star::tools
