#include "games/kit/expand.h"

#include <cstring>
#include <string>

namespace star::kit {

Result<PaletteLut> make_lut(const uint8_t (*colours)[3], int n, int scale) {
  if (scale < 1 || scale > kMaxScale)
    return Status::error("palette scale: " + std::to_string(scale) + " (expected 1.." + std::to_string(kMaxScale) + ")");
  if (n < 0 || n > 256) return Status::error("palette size: " + std::to_string(n) + " (expected 0..256)");
  PaletteLut lut;
  lut.scale = scale;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < scale; ++k) std::memcpy(lut.pattern[i] + 3 * k, colours[i], 3);
  return lut;
}

namespace {
template <int S>
void expand_rows(const Bitmap& src, const PaletteLut& lut, ImageView out) {
  // For S <= 2 a pixel's pattern fits one 8-byte store; each store spills
  // 8 - 3S bytes that the next pixels overwrite, so the last ceil(8 / 3S)
  // pixels of a row (whose spill would pass the row's end) are copied exactly.
  constexpr int kExactTail = (8 + 3 * S - 1) / (3 * S);
  uint64_t wide[256] = {};
  if constexpr (S <= 2)
    for (int i = 0; i < 256; ++i) std::memcpy(&wide[i], lut.pattern[i], 3 * S);
  for (int y = 0; y < src.h; ++y) {
    const uint8_t* s = src.row(y);
    uint8_t* d = out.row(y * S);
    int x = 0;
    if constexpr (S <= 2)
      for (; x + kExactTail <= src.w; ++x, d += 3 * S) std::memcpy(d, &wide[s[x]], 8);
    for (; x < src.w; ++x, d += 3 * S) std::memcpy(d, lut.pattern[s[x]], 3 * S);
    // The other S-1 rows of the block are copies of the first.
    for (int k = 1; k < S; ++k) std::memcpy(out.row(y * S + k), out.row(y * S), static_cast<size_t>(src.w) * 3 * S);
  }
}
}  // namespace

Status expand(const Bitmap& src, const PaletteLut& lut, ImageView out) {
  const int s = lut.scale;
  if (out.data == nullptr || out.width < src.w * s || out.height < src.h * s || out.stride < out.width * 3)
    return Status::error("expand target: " + std::to_string(out.width) + "x" + std::to_string(out.height) +
                         " (expected at least " + std::to_string(src.w * s) + "x" + std::to_string(src.h * s) + ")");
  switch (s) {
    case 1: expand_rows<1>(src, lut, out); break;
    case 2: expand_rows<2>(src, lut, out); break;
    case 3: expand_rows<3>(src, lut, out); break;
    default: expand_rows<4>(src, lut, out); break;
  }
  return Status::ok();
}

}  // namespace star::kit
