// Clipped drawing and blits of the game kit.
#include <gtest/gtest.h>

#include <cmath>

#include "games/kit/bitmap.h"
#include "games/kit/font.h"

namespace star::kit {
namespace {

int count(const Bitmap& b, uint8_t c) {
  int n = 0;
  for (uint8_t p : b.px) n += p == c;
  return n;
}

TEST(KitBitmap, FillRectClipsAtEveryEdge) {
  Bitmap b(10, 8, 0);
  fill_rect(b, -3, -2, 6, 5, 1);  // 3 x 3 visible
  EXPECT_EQ(count(b, 1), 9);
  fill_rect(b, 8, 6, 10, 10, 2);  // 2 x 2 visible
  EXPECT_EQ(count(b, 2), 4);
  fill_rect(b, 20, 0, 5, 5, 3);   // wholly outside
  fill_rect(b, 0, 0, -4, 5, 3);   // negative width
  EXPECT_EQ(count(b, 3), 0);
}

TEST(KitBitmap, LineHitsBothEndsAndClips) {
  Bitmap b(16, 16, 0);
  line(b, 1, 2, 12, 9, 5);
  EXPECT_EQ(b.at(1, 2), 5);
  EXPECT_EQ(b.at(12, 9), 5);
  EXPECT_EQ(count(b, 5), 12);  // max(|dx|, |dy|) + 1 pixels
  Bitmap c(8, 8, 0);
  line(c, -100, 4, 100, 4, 1);  // long line through: just the visible row
  EXPECT_EQ(count(c, 1), 8);
}

TEST(KitBitmap, CircleAndPolygonAreasAreRight) {
  Bitmap b(64, 64, 0);
  fill_circle(b, 32, 32, 20, 1);
  const double area = 3.14159265 * 20 * 20;
  EXPECT_NEAR(count(b, 1), area, area * 0.06);
  Bitmap p(64, 64, 0);
  Point tri[] = {{10, 10}, {50, 10}, {10, 50}};  // area 800
  fill_polygon(p, tri, 3, 2);
  EXPECT_NEAR(count(p, 2), 800, 40);
  Point sq[] = {{-10, -10}, {20, -10}, {20, 20}, {-10, 20}};  // clipped to 20 x 20
  Bitmap q(64, 64, 0);
  fill_polygon(q, sq, 4, 3);
  EXPECT_EQ(count(q, 3), 400);
}

TEST(KitBitmap, BlitSkipsTransparentAndMirrors) {
  Bitmap s(3, 2);  // all kClear
  s.set(0, 0, 4);
  s.set(2, 1, 5);
  Bitmap d(5, 5, 1);
  blit(d, s, 1, 1);
  EXPECT_EQ(d.at(1, 1), 4);
  EXPECT_EQ(d.at(3, 2), 5);
  EXPECT_EQ(d.at(2, 1), 1);  // transparent left the background
  EXPECT_EQ(count(d, 1), 23);
  Bitmap m(5, 5, 1);
  blit(m, s, 1, 1, true);
  EXPECT_EQ(m.at(3, 1), 4);
  EXPECT_EQ(m.at(1, 2), 5);
  Bitmap e(5, 5, 1);
  blit(e, s, -2, 3);  // only column 2 of the sprite, row 1 lands on y 4
  EXPECT_EQ(e.at(0, 4), 5);
  EXPECT_EQ(count(e, 1), 24);
}

TEST(KitBitmap, WrappedStripRepeats) {
  Bitmap s(4, 1);
  for (int x = 0; x < 4; ++x) s.set(x, 0, static_cast<uint8_t>(x));
  Bitmap d(10, 1, 9);
  blit_wrapped(d, s, 6, 0);  // starts at column 6 mod 4 = 2
  for (int x = 0; x < 10; ++x) EXPECT_EQ(d.at(x, 0), (x + 2) % 4) << x;
  blit_wrapped(d, s, -1, 0);  // negative offsets wrap too
  EXPECT_EQ(d.at(0, 0), 3);
}

// Reference for rotation by a quarter turn: exact pixel permutation.
TEST(KitBitmap, RotatedBlitQuarterTurnMatchesReference) {
  Bitmap s(6, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) s.set(x, y, static_cast<uint8_t>(y * 6 + x));
  Bitmap d(20, 20, 200);
  blit_rotated(d, s, 10, 10, 3.14159265f / 2);  // clockwise on screen (y down)
  // Clockwise: source (x, y) -> dest (cx + hh - 1 - y, cy - hw + x) with hw = 3, hh = 2.
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) EXPECT_EQ(d.at(10 + 2 - 1 - y, 10 - 3 + x), s.at(x, y)) << x << "," << y;
  int drawn = 0;
  for (uint8_t p : d.px) drawn += p != 200;
  EXPECT_EQ(drawn, 24);
  Bitmap z(20, 20, 200);
  blit_rotated(z, s, 10, 10, 0);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) EXPECT_EQ(z.at(7 + x, 8 + y), s.at(x, y));
}

TEST(KitFont, DigitsAreDistinctAndWidthsAdd) {
  EXPECT_EQ(text_width("123m"), 4 * kGlyphAdvance - 1);
  EXPECT_EQ(text_width("AB", 2), 2 * (2 * kGlyphAdvance - 1));
  std::vector<std::vector<uint8_t>> seen;
  for (char ch : std::string("0123456789m")) {
    Bitmap b(kGlyphW, kGlyphH, 0);
    draw_text(b, std::string(1, ch), 0, 0, 1);
    EXPECT_GT(count(b, 1), 3) << ch;
    for (const auto& s : seen) EXPECT_NE(s, b.px) << ch;
    seen.push_back(b.px);
  }
  Bitmap big(30, 30, 0), one(30, 30, 0);
  draw_text(one, "8", 0, 0, 1, 1);
  draw_text(big, "8", 0, 0, 1, 3);
  EXPECT_EQ(count(big, 1), 9 * count(one, 1));
}

}  // namespace
}  // namespace star::kit
