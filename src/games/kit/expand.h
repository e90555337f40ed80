// Canvas to screen: each palette index becomes an RGB colour, each logical
// pixel a scale x scale block. The per-frame hot path of every kit game.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/image.h"
#include "core/status.h"
#include "games/kit/bitmap.h"

namespace star::kit {

inline constexpr int kMaxScale = 4;

// Precomputed byte patterns: index -> `scale` RGB pixels in a row.
struct PaletteLut {
  int scale = 1;
  uint8_t pattern[256][3 * kMaxScale] = {};
};

// colours: n RGB triples for indices 0..n-1 (others map to black).
// scale must be 1..kMaxScale.
Result<PaletteLut> make_lut(const uint8_t (*colours)[3], int n, int scale);

// Writes src scaled by lut.scale into out, which must be at least
// (src.w * scale) x (src.h * scale). Checked once; no allocation.
Status expand(const Bitmap& src, const PaletteLut& lut, ImageView out);

}  // namespace star::kit
