#include "games/kit/bitmap.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace star::kit {

void clear(Bitmap& dst, uint8_t c) { std::memset(dst.px.data(), c, dst.px.size()); }

void fill_rect(Bitmap& dst, int x, int y, int w, int h, uint8_t c) {
  int x0 = std::max(x, 0), y0 = std::max(y, 0);
  int x1 = std::min(x + w, dst.w), y1 = std::min(y + h, dst.h);
  if (x0 >= x1 || y0 >= y1) return;
  for (int yy = y0; yy < y1; ++yy) std::memset(dst.row(yy) + x0, c, x1 - x0);
}

void hline(Bitmap& dst, int x0, int x1, int y, uint8_t c) {
  if (x1 < x0) std::swap(x0, x1);
  fill_rect(dst, x0, y, x1 - x0 + 1, 1, c);
}

void vline(Bitmap& dst, int x, int y0, int y1, uint8_t c) {
  if (y1 < y0) std::swap(y0, y1);
  fill_rect(dst, x, y0, 1, y1 - y0 + 1, c);
}

void rect_outline(Bitmap& dst, int x, int y, int w, int h, uint8_t c) {
  if (w <= 0 || h <= 0) return;
  hline(dst, x, x + w - 1, y, c);
  hline(dst, x, x + w - 1, y + h - 1, c);
  vline(dst, x, y, y + h - 1, c);
  vline(dst, x + w - 1, y, y + h - 1, c);
}

void line(Bitmap& dst, int x0, int y0, int x1, int y1, uint8_t c, int thick) {
  // Reject lines wholly outside (cheap, keeps long off-screen lines fast).
  int m = thick;
  if (std::max(x0, x1) < -m || std::min(x0, x1) >= dst.w + m || std::max(y0, y1) < -m ||
      std::min(y0, y1) >= dst.h + m)
    return;
  int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  int off = (thick - 1) / 2;
  for (;;) {
    if (thick <= 1) dst.set(x0, y0, c);
    else fill_rect(dst, x0 - off, y0 - off, thick, thick, c);
    if (x0 == x1 && y0 == y1) break;
    int e2 = 2 * err;
    if (e2 >= dy) { err += dy; x0 += sx; }
    if (e2 <= dx) { err += dx; y0 += sy; }
  }
}

void fill_circle(Bitmap& dst, int cx, int cy, int r, uint8_t c) {
  if (r < 0) return;
  for (int dy = -r; dy <= r; ++dy) {
    int half = static_cast<int>(std::sqrt(static_cast<float>(r * r - dy * dy) + 0.25f * r));
    hline(dst, cx - half, cx + half, cy + dy, c);
  }
}

void circle_outline(Bitmap& dst, int cx, int cy, int r, uint8_t c) {
  // Midpoint circle.
  int x = r, y = 0, err = 1 - r;
  while (x >= y) {
    const int pts[8][2] = {{x, y}, {y, x}, {-y, x}, {-x, y}, {-x, -y}, {-y, -x}, {y, -x}, {x, -y}};
    for (auto& p : pts) dst.set(cx + p[0], cy + p[1], c);
    ++y;
    if (err < 0) err += 2 * y + 1;
    else { --x; err += 2 * (y - x) + 1; }
  }
}

void fill_polygon(Bitmap& dst, const Point* pts, int n, uint8_t c) {
  if (n < 3) return;
  float ymin = pts[0].y, ymax = pts[0].y;
  for (int i = 1; i < n; ++i) { ymin = std::min(ymin, pts[i].y); ymax = std::max(ymax, pts[i].y); }
  int y0 = std::max(0, static_cast<int>(std::floor(ymin))), y1 = std::min(dst.h - 1, static_cast<int>(std::ceil(ymax)));
  float xs[64];
  for (int y = y0; y <= y1; ++y) {
    float sy = y + 0.5f;
    int k = 0;
    for (int i = 0, j = n - 1; i < n && k < 64; j = i++) {
      const Point& a = pts[i];
      const Point& b = pts[j];
      if ((a.y <= sy) != (b.y <= sy)) xs[k++] = a.x + (sy - a.y) * (b.x - a.x) / (b.y - a.y);
    }
    std::sort(xs, xs + k);
    for (int i = 0; i + 1 < k; i += 2) {
      // Pixel centres x + 0.5 inside [xs[i], xs[i+1]).
      int xa = static_cast<int>(std::ceil(xs[i] - 0.5f)), xb = static_cast<int>(std::ceil(xs[i + 1] - 0.5f)) - 1;
      if (xb >= xa) hline(dst, xa, xb, y, c);
    }
  }
}

void dither_rect(Bitmap& dst, int x, int y, int w, int h, uint8_t c, int parity) {
  int x0 = std::max(x, 0), y0 = std::max(y, 0);
  int x1 = std::min(x + w, dst.w), y1 = std::min(y + h, dst.h);
  for (int yy = y0; yy < y1; ++yy) {
    uint8_t* r = dst.row(yy);
    // Parity relative to the rectangle, so a moved rectangle keeps its pattern.
    for (int xx = x0 + ((x0 - x + yy - y + parity) & 1); xx < x1; xx += 2) r[xx] = c;
  }
}

namespace {
// Clip a w-wide span placed at x to [0, dst_w): first source column and count.
inline bool clip_span(int x, int w, int dst_w, int& s0, int& d0, int& n) {
  d0 = std::max(x, 0);
  int d1 = std::min(x + w, dst_w);
  n = d1 - d0;
  s0 = d0 - x;
  return n > 0;
}
}  // namespace

void blit(Bitmap& dst, const Bitmap& src, int x, int y, bool flip_x) {
  int s0, d0, n;
  if (!clip_span(x, src.w, dst.w, s0, d0, n)) return;
  int ya = std::max(y, 0), yb = std::min(y + src.h, dst.h);
  for (int yy = ya; yy < yb; ++yy) {
    const uint8_t* s = src.row(yy - y);
    uint8_t* d = dst.row(yy) + d0;
    if (!flip_x) {
      s += s0;
      // Branch-free select so the compiler vectorises it.
      for (int i = 0; i < n; ++i) d[i] = s[i] == kClear ? d[i] : s[i];
    } else {
      for (int i = 0; i < n; ++i) {
        uint8_t v = s[src.w - 1 - (s0 + i)];
        d[i] = v == kClear ? d[i] : v;
      }
    }
  }
}

void blit_mask(Bitmap& dst, const Bitmap& src, int x, int y, uint8_t c, bool flip_x) {
  int s0, d0, n;
  if (!clip_span(x, src.w, dst.w, s0, d0, n)) return;
  int ya = std::max(y, 0), yb = std::min(y + src.h, dst.h);
  for (int yy = ya; yy < yb; ++yy) {
    const uint8_t* s = src.row(yy - y);
    uint8_t* d = dst.row(yy) + d0;
    for (int i = 0; i < n; ++i) {
      uint8_t v = flip_x ? s[src.w - 1 - (s0 + i)] : s[s0 + i];
      d[i] = v == kClear ? d[i] : c;
    }
  }
}

void blit_wrapped(Bitmap& dst, const Bitmap& src, int offset, int y) {
  if (src.w <= 0) return;
  int start = ((offset % src.w) + src.w) % src.w;
  int ya = std::max(y, 0), yb = std::min(y + src.h, dst.h);
  for (int yy = ya; yy < yb; ++yy) {
    const uint8_t* s = src.row(yy - y);
    uint8_t* d = dst.row(yy);
    int sx = start, dx = 0;
    while (dx < dst.w) {
      int n = std::min(src.w - sx, dst.w - dx);
      for (int i = 0; i < n; ++i) d[dx + i] = s[sx + i] == kClear ? d[dx + i] : s[sx + i];
      dx += n;
      sx = 0;
    }
  }
}

void blit_rotated(Bitmap& dst, const Bitmap& src, float cx, float cy, float radians) {
  float c = std::cos(radians), s = std::sin(radians);
  float hw = src.w * 0.5f, hh = src.h * 0.5f;
  // The rotated bounding box's half extents.
  float ex = std::abs(c) * hw + std::abs(s) * hh, ey = std::abs(s) * hw + std::abs(c) * hh;
  int x0 = std::max(0, static_cast<int>(std::floor(cx - ex))), x1 = std::min(dst.w - 1, static_cast<int>(std::ceil(cx + ex)));
  int y0 = std::max(0, static_cast<int>(std::floor(cy - ey))), y1 = std::min(dst.h - 1, static_cast<int>(std::ceil(cy + ey)));
  for (int y = y0; y <= y1; ++y) {
    float dy = y + 0.5f - cy;
    uint8_t* d = dst.row(y);
    for (int x = x0; x <= x1; ++x) {
      float dx = x + 0.5f - cx;
      // Inverse rotation back into the source's frame.
      float u = c * dx + s * dy + hw, v = -s * dx + c * dy + hh;
      int iu = static_cast<int>(std::floor(u)), iv = static_cast<int>(std::floor(v));
      if (iu < 0 || iv < 0 || iu >= src.w || iv >= src.h) continue;
      uint8_t p = src.at(iu, iv);
      if (p != kClear) d[x] = p;
    }
  }
}

}  // namespace star::kit
