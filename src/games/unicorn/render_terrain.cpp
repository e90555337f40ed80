// The sky (gradient, a pale rainbow arc, clouds, far islands) and the
// platforms. Platforms are drawn column by column: each frame column crosses
// a platform's top and underside once, so a column is a few solid runs
// (outline, grass, rock strata, shadow) instead of a polygon fill.
#include <algorithm>
#include <cmath>

#include "games/unicorn/art.h"
#include "games/unicorn/render_parts.h"

namespace star::unicorn::draw {

using kit::Bitmap;

void fill_ellipse(Bitmap& c, double cx, double cy, double rx, double ry, uint8_t col) {
  if (rx <= 0 || ry <= 0) return;
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - ry))), y1 = std::min(c.h - 1, static_cast<int>(std::ceil(cy + ry)));
  for (int y = y0; y <= y1; ++y) {
    const double dy = (y + 0.5 - cy) / ry;
    if (dy * dy >= 1) continue;
    const double hw = rx * std::sqrt(1 - dy * dy);
    const int xa = static_cast<int>(std::ceil(cx - hw - 0.5)), xb = static_cast<int>(std::floor(cx + hw - 0.5));
    if (xb >= xa) kit::hline(c, xa, xb, y, col);
  }
}

void sparkle(Bitmap& c, int x, int y, int r, uint8_t col) {
  kit::hline(c, x - r, x + r, y, col);
  kit::vline(c, x, y - r, y + r, col);
  if (r >= 3) kit::fill_rect(c, x - 1, y - 1, 3, 3, col);
}

namespace {

// A vertical run [y0, y1) of colour col in column x.
inline void run(Bitmap& c, int x, int y0, int y1, uint8_t col) {
  y0 = std::max(y0, 0);
  y1 = std::min(y1, c.h);
  if (y0 >= y1 || x < 0 || x >= c.w) return;
  uint8_t* p = c.px.data() + static_cast<size_t>(y0) * c.w + x;
  for (int y = y0; y < y1; ++y, p += c.w) *p = col;
}

void rainbow_arc(Bitmap& c, const View& v) {
  // A huge pale arc far away (parallax 0.02), rising from below the horizon.
  const double period = 3200;
  const double cx = 900 - std::fmod(v.cam_x * 0.05 * v.s + 1e6 * period, period);
  const double cy = 600, r_out = 420, band = 10;
  if (cx + r_out < 0 || cx - r_out > c.w) return;
  for (int y = std::max(0, static_cast<int>(cy - r_out)); y < std::min(c.h, static_cast<int>(cy)); ++y) {
    const double dy = y + 0.5 - cy;
    for (int k = 0; k < 6; ++k) {
      const double ro = r_out - k * band, ri = ro - band;
      if (std::abs(dy) >= ro) continue;
      const double ho = std::sqrt(ro * ro - dy * dy), hi = std::abs(dy) < ri ? std::sqrt(ri * ri - dy * dy) : 0;
      const uint8_t col = static_cast<uint8_t>(kPaleRainbowFirst + k);
      kit::hline(c, static_cast<int>(cx - ho), static_cast<int>(cx - hi), y, col);
      kit::hline(c, static_cast<int>(cx + hi), static_cast<int>(cx + ho), y, col);
    }
  }
}

void clouds(Bitmap& c, const View& v) {
  // Tiles of 360 frame px at parallax 0.12; each tile holds one cloud.
  const double off = v.cam_x * 0.12 * v.s + v.t * 6;  // they also drift
  const int tile = 360;
  const int first = static_cast<int>(std::floor(off / tile)) - 1;
  for (int k = first; k <= first + 3; ++k) {
    const uint32_t h = hash32(static_cast<uint32_t>(k) * 2654435761u + 17);
    const double x0 = k * tile - off + (h % 160);
    const double y0 = 40 + ((h >> 8) % 200);
    const int puffs = 4 + static_cast<int>((h >> 16) % 4);
    for (int layer = 0; layer < 2; ++layer) {
      for (int i = 0; i < puffs; ++i) {
        const uint32_t g = hash32(h + static_cast<uint32_t>(i) * 7919u);
        const double px = x0 + i * 26 + (g % 12), r = 16 + (g >> 8) % 22;
        const double py = y0 - r * 0.5 + ((g >> 16) % 10);
        if (layer == 0) fill_ellipse(c, px, py + 6, r * 1.15, r * 0.8, kCloudDeep);
        else fill_ellipse(c, px, py, r * 1.1, r * 0.75, i % 2 ? kCloud : kCloudShade);
      }
    }
  }
}

void far_islands(Bitmap& c, const View& v) {
  // Pale floating islands at parallax 0.3, drawn as columns.
  const double par = 0.3;
  const double off = v.cam_x * par * v.s;
  const int tile = 300;
  const double base = 330 - (v.cam_y - 100) * 0.15 * v.s;
  const int first = static_cast<int>(std::floor(off / tile)) - 1;
  for (int k = first; k <= first + 3; ++k) {
    const uint32_t h = hash32(static_cast<uint32_t>(k) * 40503u + 911);
    if (h % 3 == 0) continue;
    const double w = 120 + (h >> 4) % 140, x0 = k * tile - off + (h >> 12) % 120;
    const double top = base + ((h >> 20) % 90) - 40, depth = 40 + (h >> 8) % 60;
    const int xa = std::max(0, static_cast<int>(x0)), xb = std::min(c.w - 1, static_cast<int>(x0 + w));
    for (int x = xa; x <= xb; ++x) {
      const double u = std::clamp((x - x0) / w, 0.0, 1.0);
      const double bump = 3 * std::sin(u * 17 + k), sn = std::sin(3.14159265 * u);
      const int yt = static_cast<int>(top + bump - 6 * sn), yb = static_cast<int>(top + 6 + depth * std::pow(sn, 1.5));
      run(c, x, yt, yt + 2, kFarIsleRim);
      run(c, x, yt + 2, yb - 5, kFarIsle);
      run(c, x, std::max(yt + 2, yb - 5), yb, kFarIsleDark);
    }
  }
}

}  // namespace

void sky(Bitmap& c, const View& v) {
  for (int y = 0; y < c.h; ++y) std::fill_n(c.row(y), c.w, static_cast<uint8_t>(y * kSkySteps / c.h));
  rainbow_arc(c, v);
  clouds(c, v);
  far_islands(c, v);
}

void platforms(Bitmap& c, const View& v, const World& w) {
  const uint8_t strata[4] = {kRock, kRockLight, kRock, kRockDark};
  for (const Platform& p : w.platforms) {
    if (!p.exists || p.s.n < 2) continue;
    const physics::Surface& s = p.s;
    const int xa = std::max(0, static_cast<int>(std::ceil(v.fx(s.x0())))), xb = std::min(c.w - 1, static_cast<int>(v.fx(s.x1())));
    const bool ledge = p.kind == PlatformKind::Ledge;
    const double ss = v.s;
    for (int x = xa; x <= xb; ++x) {
      const double wx = v.cam_x + (x + 0.5) / ss;
      double top, bot;
      if (!physics::edges_at(s, wx, &top, &bot)) continue;
      const int y0 = static_cast<int>(std::floor(v.fy(top))), y1 = static_cast<int>(std::floor(v.fy(bot)));
      if (y1 < 0 || y0 >= c.h) continue;
      // Grass thickness varies along the edge: little drips of violet.
      const uint32_t h = hash32(static_cast<uint32_t>(static_cast<int>(wx) / 5) ^ p.art_seed);
      const int grass = static_cast<int>((ledge ? 7 : 11 + (h % 7 == 0 ? 6 : h % 4)) * ss);
      const int o = std::max(2, static_cast<int>(2 * ss + 0.5));
      const int g_end = std::min(y1 - o, y0 + o + grass);
      run(c, x, y0, y0 + o, kOutline);
      run(c, x, y0 + o, y0 + o + std::max(1, static_cast<int>(2 * ss)), kGrassLight);
      run(c, x, y0 + o + std::max(1, static_cast<int>(2 * ss)), g_end - o, kGrass);
      run(c, x, g_end - o, g_end, kGrassDark);
      // Rock strata: bands whose depth wanders with x.
      const double wander = 5 * std::sin(wx * 0.013 + (p.art_seed & 63)) + 3 * std::sin(wx * 0.041);
      const bool crack = (h % 29) == 3;
      int y = g_end;
      const int shadow = y1 - std::max(2, static_cast<int>(9 * ss));
      while (y < shadow) {
        const double d = (y - y0) / ss + wander;
        const int band = static_cast<int>(std::floor(d / 14));
        const int next = std::min(shadow, static_cast<int>(std::ceil(y0 + ((band + 1) * 14 - wander) * ss)));
        const int yn = std::max(y + 1, next);
        run(c, x, y, std::min(yn, shadow), crack && band % 2 ? static_cast<uint8_t>(kRockCrack) : strata[((band % 4) + 4) % 4]);
        y = yn;
      }
      run(c, x, std::max(shadow, g_end), y1 - o, kRockDeep);
      run(c, x, std::max(y1 - o, g_end), y1, kOutline);
    }
    // Dark outlines down the two ends.
    for (int e = 0; e < 2; ++e) {
      const int x = e == 0 ? xa : xb;
      if ((e == 0 && v.fx(s.x0()) < 0) || (e == 1 && v.fx(s.x1()) >= c.w)) continue;
      const int i = e == 0 ? 0 : s.n - 1;
      run(c, x, static_cast<int>(v.fy(s.top[i])), static_cast<int>(v.fy(s.bottom[i])), kOutline);
      if (x + (e == 0 ? 1 : -1) >= 0 && x + (e == 0 ? 1 : -1) < c.w)
        run(c, x + (e == 0 ? 1 : -1), static_cast<int>(v.fy(s.top[i])), static_cast<int>(v.fy(s.bottom[i])), kOutline);
    }
  }
}

}  // namespace star::unicorn::draw
