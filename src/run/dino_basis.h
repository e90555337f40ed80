// AIM's ICA basis for the dino game, learned from canvas frames captured from
// the real game (`star-rt collect screen --frames DIR`), as `star-rt train
// basis` learns one from our games' rendered frames (tools/train_basis.h: the
// same sampling of non-flat patches at the AIM scale, then vision::fast_ica).
// Each frame is also used inverted (night mode is `filter: invert(1)`).
#pragma once
#include <string>

#include "core/json.h"
#include "core/status.h"

namespace star::run {

struct FramesBasisDef {
  std::string frames_dir;     // *.png canvas captures
  std::string out_path;       // the basis file
  int patch = 9;              // as the shipped rooftop basis: 9x9 at 1/4 scale
  float downscale = 4;
  int patches = 60000;
  double flat_std = 0.02;
  int max_components = 32;
  int max_iter = 1000;
  uint64_t seed = 1;
};

Result<Json> learn_basis_from_frames(const FramesBasisDef& def);

}  // namespace star::run
