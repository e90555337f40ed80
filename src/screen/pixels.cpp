#include "screen/pixels.h"

#include <cstring>

namespace star::screen {

namespace {

// BGRX -> RGB, 4 pixels (16 bytes in, 12 out) per step with 32-bit words:
// about 3x faster than a byte loop at -O2 and needs no special instructions.
void row_bgrx(const uint8_t* s, uint8_t* d, int w) {
  int x = 0;
  for (; x + 4 <= w; x += 4, s += 16, d += 12) {
    uint32_t p0, p1, p2, p3;
    std::memcpy(&p0, s, 4);
    std::memcpy(&p1, s + 4, 4);
    std::memcpy(&p2, s + 8, 4);
    std::memcpy(&p3, s + 12, 4);
    // p = 0xXXRRGGBB (little-endian bytes B,G,R,X); out bytes R0 G0 B0 R1 | G1 B1 R2 G2 | B2 R3 G3 B3
    auto swap = [](uint32_t p) {  // 0xXXRRGGBB -> 0x00BBGGRR (bytes R,G,B,0)
      return ((p >> 16) & 0xffu) | (p & 0xff00u) | ((p & 0xffu) << 16);
    };
    uint32_t a = swap(p0), b = swap(p1), c = swap(p2), e = swap(p3);
    uint32_t w0 = a | (b << 24);
    uint32_t w1 = (b >> 8) | (c << 16);
    uint32_t w2 = (c >> 16) | (e << 8);
    std::memcpy(d, &w0, 4);
    std::memcpy(d + 4, &w1, 4);
    std::memcpy(d + 8, &w2, 4);
  }
  for (; x < w; ++x, s += 4, d += 3) {
    d[0] = s[2];
    d[1] = s[1];
    d[2] = s[0];
  }
}

void row_generic(const uint8_t* s, uint8_t* d, int w, Pixel32Layout l) {
  for (int x = 0; x < w; ++x, s += 4, d += 3) {
    d[0] = s[l.r];
    d[1] = s[l.g];
    d[2] = s[l.b];
  }
}

}  // namespace

void convert_pixel32_to_rgb(const uint8_t* src, int src_stride, int w, int h, Pixel32Layout layout,
                            ImageView out) {
  const bool bgrx = layout.r == 2 && layout.g == 1 && layout.b == 0;
  for (int y = 0; y < h; ++y) {
    const uint8_t* s = src + static_cast<long>(y) * src_stride;
    if (bgrx) row_bgrx(s, out.row(y), w);
    else row_generic(s, out.row(y), w, layout);
  }
}

}  // namespace star::screen
