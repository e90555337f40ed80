// The shared 2-D game kit: a palette-indexed 8-bit bitmap (the logical canvas
// of a game, and every sprite), clipped drawing into it, and blits of sprites
// with transparency, mirrored or rotated. Games draw at their logical
// resolution into one Bitmap, then kit::expand() scales it to RGB.
// Written by hand because OpenCV and Cairo draw into RGB(A) with antialiasing;
// these games need exact palette indices (6 greys) and hard pixel edges.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace star::kit {

inline constexpr uint8_t kClear = 0xff;  // transparent index in sprites

struct Bitmap {
  int w = 0, h = 0;
  std::vector<uint8_t> px;  // w * h palette indices, row-major
  Bitmap() = default;
  Bitmap(int width, int height, uint8_t fill = kClear)
      : w(width), h(height), px(static_cast<size_t>(width) * height, fill) {}
  uint8_t* row(int y) { return px.data() + static_cast<long>(y) * w; }
  const uint8_t* row(int y) const { return px.data() + static_cast<long>(y) * w; }
  uint8_t at(int x, int y) const { return px[static_cast<size_t>(y) * w + x]; }
  void set(int x, int y, uint8_t c) {  // clipped
    if (x >= 0 && y >= 0 && x < w && y < h) px[static_cast<size_t>(y) * w + x] = c;
  }
  bool empty() const { return w <= 0 || h <= 0; }
};

struct Point {
  float x = 0, y = 0;
};

// Every function clips to the destination; coordinates may lie anywhere.
void clear(Bitmap& dst, uint8_t c);
void fill_rect(Bitmap& dst, int x, int y, int w, int h, uint8_t c);
void hline(Bitmap& dst, int x0, int x1, int y, uint8_t c);  // inclusive ends
void vline(Bitmap& dst, int x, int y0, int y1, uint8_t c);
void rect_outline(Bitmap& dst, int x, int y, int w, int h, uint8_t c);
// Bresenham line; `thick` > 1 stamps a thick x thick square at each step.
void line(Bitmap& dst, int x0, int y0, int x1, int y1, uint8_t c, int thick = 1);
void fill_circle(Bitmap& dst, int cx, int cy, int r, uint8_t c);
void circle_outline(Bitmap& dst, int cx, int cy, int r, uint8_t c);
// Even-odd scanline fill, sampled at pixel centres (n >= 3, any shape).
void fill_polygon(Bitmap& dst, const Point* pts, int n, uint8_t c);
// Every pixel of the rectangle whose parity of (x + y), counted from the
// rectangle's corner, is `parity` (a 50% dither that moves with the rectangle).
void dither_rect(Bitmap& dst, int x, int y, int w, int h, uint8_t c, int parity = 0);

// Copies src's opaque pixels (!= kClear) with its top-left at (x, y).
void blit(Bitmap& dst, const Bitmap& src, int x, int y, bool flip_x = false);
// As blit, but every opaque pixel is drawn in colour c (silhouettes, flicker).
void blit_mask(Bitmap& dst, const Bitmap& src, int x, int y, uint8_t c, bool flip_x = false);
// Copies a horizontally repeating strip: destination column x shows
// src column (x + offset) mod src.w; rows y .. y + src.h - 1.
void blit_wrapped(Bitmap& dst, const Bitmap& src, int offset, int y);
// Rotates src by `radians` (clockwise on screen, y down) about its centre and
// draws it centred at (cx, cy): nearest-neighbour inverse mapping.
void blit_rotated(Bitmap& dst, const Bitmap& src, float cx, float cy, float radians);

}  // namespace star::kit
