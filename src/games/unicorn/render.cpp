// render_world: World -> 512x512 RGB. Draws into a palette-indexed canvas,
// back to front (sky, platforms, stars and fairies, trail, unicorn,
// explosions, sparkles, dolphins, HUD), then expands it through the LUT.
// Pure: the output depends only on the World; the only state is a
// per-thread scratch canvas.
#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <cstdio>

#include "games/kit/font.h"
#include "games/unicorn/art.h"
#include "games/unicorn/render_parts.h"
#include "games/unicorn/sim_internal.h"
#include "games/unicorn/unicorn.h"

namespace star::unicorn {

namespace {
using kit::Bitmap;

// Canvas to RGB at 1x. Not kit::expand: at scale 1 its 8-byte stores run
// 2 bytes past the end of the last row (its comment assumes the spill is
// overwritten by a next pixel, which the last row lacks). Here each pixel is
// one 4-byte store (its spill byte is the next pixel's first), and the last
// pixel of every row is copied exactly.
void expand_1x(const Bitmap& src, ImageView out) {
  if (out.data == nullptr || out.width < src.w || out.height < src.h || out.stride < 3 * out.width) return;
  static const auto wide = [] {
    std::array<uint32_t, 256> t{};
    const uint8_t (*rgb)[3] = palette();
    for (int i = 0; i < kColours; ++i) std::memcpy(&t[i], rgb[i], 3);
    return t;
  }();
  for (int y = 0; y < src.h; ++y) {
    const uint8_t* s = src.row(y);
    uint8_t* d = out.row(y);
    int x = 0;
    for (; x + 1 < src.w; ++x, d += 3) std::memcpy(d, &wide[s[x]], 4);
    std::memcpy(d, &wide[s[x]], 3);
  }
}

void wish_icon(Bitmap& c, int x, int y, bool left) {
  const uint8_t body = left ? kWhite : kBandLight, edge = kInk;
  kit::Point head[] = {{0, 10}, {4, 3}, {10, 0}, {18, 4}, {20, 9}, {14, 10}, {12, 16}, {4, 18}};
  kit::Point horn[] = {{10, 1}, {16, -8}, {13, 2}};
  kit::Point h2[8], hh[3];
  for (int i = 0; i < 8; ++i) h2[i] = {head[i].x + x, head[i].y + y};
  for (int i = 0; i < 3; ++i) hh[i] = {horn[i].x + x, horn[i].y + y};
  kit::Point o[8];
  for (int k = 0; k < 4; ++k) {
    const int dx = k == 0 ? -1 : k == 1 ? 1 : 0, dy = k == 2 ? -1 : k == 3 ? 1 : 0;
    for (int i = 0; i < 8; ++i) o[i] = {h2[i].x + dx, h2[i].y + dy};
    kit::fill_polygon(c, o, 8, edge);
  }
  kit::fill_polygon(c, h2, 8, body);
  kit::fill_polygon(c, hh, 3, left ? kGold : kBandLight);
}

const char* wish_message(const World& w) {
  static const char* kLines[] = {"YOU WILL FAIL!", "FOLLOW YOUR DREAMS!", "NEVER GIVE UP!", "HARMONY IS YOURS!",
                                 "ALWAYS BELIEVE!"};
  return kLines[(w.seed + static_cast<uint64_t>(w.wish) * 3) % 5];
}

void centred(Bitmap& c, const char* text, int y, uint8_t col, int scale) {
  kit::draw_text_outlined(c, text, (c.w - kit::text_width(text, scale)) / 2, y, col, kInk, scale);
}

void draw_hud(Bitmap& c, const World& w, double total) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%d", static_cast<int>(total));
  kit::draw_text_outlined(c, buf, 10, 10, kWhite, kInk, 3);
  for (int i = 0; i < kWishes; ++i) wish_icon(c, c.w - 34 - 28 * (kWishes - 1 - i), 14, i >= w.wish + (w.dead ? 1 : 0));
  // Bonus points pop up in the centre, apart from the total (fact sheet).
  if (w.popup.age < detail::kPopupSeconds && !w.dead) {
    std::snprintf(buf, sizeof buf, "%d", w.popup.points);
    const int scale = 4, tw = kit::text_width(buf, scale) + 8 * scale;
    const int x = (c.w - tw) / 2, y = 150 - static_cast<int>(w.popup.age * 30);
    kit::fill_rect(c, x - 1, y + 3 * scale - 1, 5 * scale + 2, scale + 2, kInk);
    kit::fill_rect(c, x + 2 * scale - 1, y + scale - 1, scale + 2, 5 * scale + 2, kInk);
    kit::fill_rect(c, x, y + 3 * scale, 5 * scale, scale, kGold);
    kit::fill_rect(c, x + 2 * scale, y + scale, scale, 5 * scale, kGold);
    kit::draw_text_outlined(c, buf, x + 8 * scale, y, kGold, kInk, scale);
  }
}

void draw_messages(Bitmap& c, const World& w, double total) {
  if (!w.dead || w.dead_t < 0.6) return;
  char buf[48];
  if (!w.over) {
    kit::fill_rect(c, 0, 206, c.w, 92, kBand);
    kit::hline(c, 0, c.w - 1, 206, kBandLight);
    kit::hline(c, 0, c.w - 1, 297, kBandLight);
    centred(c, wish_message(w), 218, kWhite, 3);
    std::snprintf(buf, sizeof buf, "WISH %d: %d", w.wish + 1, static_cast<int>(w.wish_scores[w.wish]));
    centred(c, buf, 252, kGold, 2);
    if (w.dead_t >= detail::kRespawnMin && static_cast<int>(w.dead_t * 3) % 2 == 0) centred(c, "PRESS Z", 276, kWhite, 2);
    return;
  }
  kit::fill_rect(c, 0, 150, c.w, 200, kBand);
  kit::hline(c, 0, c.w - 1, 150, kBandLight);
  kit::hline(c, 0, c.w - 1, 349, kBandLight);
  const bool star = total >= 100000;
  centred(c, star ? "YOU ARE A STAR!" : "YOUR DREAMS", 170, kWhite, 3);
  if (!star) centred(c, "DID NOT COME TRUE", 200, kWhite, 3);
  for (int i = 0; i < kWishes; ++i) {
    std::snprintf(buf, sizeof buf, "WISH %d  %d", i + 1, static_cast<int>(w.wish_scores[i]));
    centred(c, buf, 240 + 18 * i, kBandLight == 0 ? kWhite : kCloudShade, 2);
  }
  std::snprintf(buf, sizeof buf, "SCORE %d", static_cast<int>(total));
  centred(c, buf, 304, kGold, 3);
}

}  // namespace

void render_world(const World& w, ImageView out) {
  thread_local Bitmap canvas(kFrameW, kFrameH, 0);
  draw::View v;
  v.cam_x = w.cam_x;
  v.cam_y = w.cam_y;
  v.s = w.scale;
  v.t = static_cast<double>(w.tick) * physics::kDt;
  draw::sky(canvas, v);
  draw::dolphins(canvas, w);  // they leap far below, behind the platforms
  draw::platforms(canvas, v, w);
  draw::fairies(canvas, v, w);
  draw::stars(canvas, v, w);
  draw::trail(canvas, v, w);
  draw::unicorn(canvas, v, w);
  draw::explosions(canvas, v, w);
  draw::particles(canvas, v, w);
  double total = 0;
  for (int i = 0; i < w.wish; ++i) total += w.wish_scores[i];
  total += wish_score(w);
  draw_hud(canvas, w, total);
  draw_messages(canvas, w, total);
  expand_1x(canvas, out);  // a too-small view is left untouched
}

}  // namespace star::unicorn
