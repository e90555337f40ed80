// The capture conversion kernel against a plain per-pixel reference, and the
// window query syntax. No X server needed.
#include <gtest/gtest.h>

#include <vector>

#include "core/rng.h"
#include "screen/pixels.h"
#include "screen/windows.h"

namespace star::screen {
namespace {

// Reference: one byte at a time, straight from the layout.
void reference_convert(const uint8_t* src, int stride, int w, int h, Pixel32Layout l, ImageView out) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = src + y * stride + 4 * x;
      out.row(y)[3 * x] = p[l.r];
      out.row(y)[3 * x + 1] = p[l.g];
      out.row(y)[3 * x + 2] = p[l.b];
    }
}

void check(int w, int h, int pad, Pixel32Layout l, uint64_t seed) {
  Rng rng(seed);
  int stride = w * 4 + pad;
  std::vector<uint8_t> src(static_cast<size_t>(stride) * h);
  for (auto& b : src) b = static_cast<uint8_t>(rng.next_u64());
  // Output views with a stride larger than 3w and a guard byte pattern.
  int out_stride = w * 3 + 5;
  std::vector<uint8_t> a(static_cast<size_t>(out_stride) * h, 0xAB), b(a);
  ImageView va{a.data(), w, h, out_stride}, vb{b.data(), w, h, out_stride};
  convert_pixel32_to_rgb(src.data(), stride, w, h, l, va);
  reference_convert(src.data(), stride, w, h, l, vb);
  ASSERT_EQ(a, b) << "w=" << w << " h=" << h << " layout " << l.r << l.g << l.b;
}

TEST(Pixels, BgrxFastPathMatchesReference) {
  for (int w : {1, 2, 3, 4, 5, 7, 8, 13, 960, 961})
    for (int pad : {0, 4, 12}) check(w, 3, pad, Pixel32Layout{2, 1, 0}, w * 31 + pad);
}

TEST(Pixels, OtherLayoutsMatchReference) {
  check(37, 5, 8, Pixel32Layout{1, 2, 3}, 7);  // MSB-first XRGB
  check(37, 5, 0, Pixel32Layout{0, 1, 2}, 8);  // RGBX
}

TEST(Pixels, KnownPixel) {
  const uint8_t bgrx[8] = {10, 20, 30, 0, 40, 50, 60, 255};
  uint8_t out[6] = {0};
  convert_pixel32_to_rgb(bgrx, 8, 2, 1, Pixel32Layout{}, ImageView{out, 2, 1, 6});
  EXPECT_EQ(out[0], 30);
  EXPECT_EQ(out[1], 20);
  EXPECT_EQ(out[2], 10);
  EXPECT_EQ(out[3], 60);
  EXPECT_EQ(out[5], 40);
}

TEST(WindowQuery, ParsesEveryForm) {
  auto q = WindowQuery::parse("id:0x1a00003");
  ASSERT_TRUE(q.is_ok()) << q.message();
  EXPECT_EQ(q->by, WindowQuery::By::Id);
  EXPECT_EQ(q->id, 0x1a00003ul);
  q = WindowQuery::parse("0x2c");
  ASSERT_TRUE(q.is_ok());
  EXPECT_EQ(q->id, 0x2cul);
  q = WindowQuery::parse("title:star-rt rooftop");
  ASSERT_TRUE(q.is_ok());
  EXPECT_EQ(q->by, WindowQuery::By::Title);
  EXPECT_EQ(q->text, "star-rt rooftop");
  q = WindowQuery::parse("class:Chromium");
  ASSERT_TRUE(q.is_ok());
  EXPECT_EQ(q->by, WindowQuery::By::Class);
  q = WindowQuery::parse("contains:dino");
  ASSERT_TRUE(q.is_ok());
  EXPECT_EQ(q->by, WindowQuery::By::TitleContains);
  q = WindowQuery::parse("0xbeef dino");  // not an id: a title
  ASSERT_TRUE(q.is_ok());
  EXPECT_EQ(q->by, WindowQuery::By::TitleAuto);
}

TEST(WindowQuery, RejectsBadInput) {
  EXPECT_FALSE(WindowQuery::parse("").is_ok());
  EXPECT_FALSE(WindowQuery::parse("id:zz").is_ok());
  EXPECT_FALSE(WindowQuery::parse("id:0").is_ok());
  EXPECT_FALSE(WindowQuery::parse("class:").is_ok());
  EXPECT_NE(WindowQuery::parse("id:zz").message().find("zz"), std::string::npos);
}

}  // namespace
}  // namespace star::screen
