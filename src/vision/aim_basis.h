// The learned ICA basis AIM codes patches in, and its file.
//
// File layout (".bin", all little-endian; written by `star-rt train basis`):
//   offset size  field
//   0      8     magic "STARAIM1"
//   8      4     u32 version (1)
//   12     4     u32 count K     (filters, 1..256)
//   16     4     u32 patch p     (odd, 3..31: filters are p x p)
//   20     4     u32 channels C  (1 = grey, 3 = RGB)
//   24     4     f32 downscale   (prepared-frame pixels per AIM pixel, >= 1)
//   28     4     f32 variance    (share of the patch variance the K whitened components keep)
//   32     4     u32 patches     (training patches used)
//   36     4     u32 frames      (training frames used)
//   40     8     u64 seed        (training seed)
//   48     4*K*C*p*p  f32 filters, ordered [filter][channel][row][col];
//                each row is one ICA unmixing filter applied to a patch of
//                pixel values in [0, 1] (R, G, B planes for C = 3)
//   end-8  8     u64 FNV-1a of every byte before it
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"

namespace star::vision {

struct AimBasis {
  int count = 0;        // K
  int patch = 0;        // p
  int channels = 1;     // C
  float downscale = 8;  // AIM works on the prepared frame shrunk by this factor
  float variance = 0;
  uint32_t patches = 0, frames = 0;
  uint64_t seed = 0;
  std::vector<float> filters;  // K * C * p * p

  int dims() const { return channels * patch * patch; }
  const float* filter(int k) const { return filters.data() + static_cast<size_t>(k) * dims(); }
  Status validate() const;
};

Status save_aim_basis(const AimBasis& b, const std::string& path);
Result<AimBasis> load_aim_basis(const std::string& path);

}  // namespace star::vision

namespace star::vision {
// Where a game's learned basis lives by default: data/models/<game>/aim_basis.bin,
// relative to the working directory, else to this source tree.
std::string default_basis_path(const std::string& game);
}  // namespace star::vision
