// The LUT expand (the per-frame hot path) against a plain per-pixel reference.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "games/kit/expand.h"

namespace star::kit {
namespace {

const uint8_t kColours[6][3] = {{255, 255, 255}, {176, 176, 191}, {134, 134, 150},
                                {100, 106, 125}, {77, 77, 89}, {53, 53, 61}};

// Reference: every output pixel looked up on its own.
void reference_expand(const Bitmap& src, int scale, RgbImage& out) {
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const uint8_t i = src.at(x / scale, y / scale);
      for (int k = 0; k < 3; ++k) out.pixels[(static_cast<size_t>(y) * out.width + x) * 3 + k] = i < 6 ? kColours[i][k] : 0;
    }
}

TEST(KitExpand, MatchesReferenceAtEveryScale) {
  Bitmap src(37, 11);
  Rng r(5);
  for (auto& p : src.px) p = static_cast<uint8_t>(r.range(0, 6));  // 6 = outside the palette -> black
  for (int s = 1; s <= kMaxScale; ++s) {
    auto lut = make_lut(kColours, 6, s);
    ASSERT_TRUE(lut) << lut.message();
    RgbImage got(src.w * s, src.h * s), want(src.w * s, src.h * s);
    ASSERT_TRUE(expand(src, *lut, got.view()));
    reference_expand(src, s, want);
    EXPECT_EQ(got.pixels, want.pixels) << "scale " << s;
  }
}

TEST(KitExpand, RespectsStrideAndLeavesPaddingAlone) {
  Bitmap src(4, 2, 1);
  auto lut = make_lut(kColours, 6, 2);
  ASSERT_TRUE(lut);
  std::vector<uint8_t> buf(4 * 40, 7);
  ImageView v{buf.data(), 8, 4, 40};  // 24 bytes of pixels + 16 of padding per row
  ASSERT_TRUE(expand(src, *lut, v));
  for (int y = 0; y < 4; ++y) {
    EXPECT_EQ(buf[y * 40 + 0], 176);
    EXPECT_EQ(buf[y * 40 + 23], 191);
    EXPECT_EQ(buf[y * 40 + 24], 7) << "padding written on row " << y;
  }
}

TEST(KitExpand, NoScaleWritesPastTheLastPixelOfARow) {
  // The 8-byte stores of scales 1 and 2 must stop before the row's end: with
  // no padding the end of the last row is the end of the buffer.
  for (int scale : {1, 2}) {
    for (int w : {1, 2, 3, 4, 9}) {
      Bitmap src(w, 2, 5);
      auto lut = make_lut(kColours, 6, scale);
      ASSERT_TRUE(lut);
      const int row = w * scale * 3;
      std::vector<uint8_t> buf(row * 2 * scale + 16, 7);
      ImageView v{buf.data(), w * scale, 2 * scale, row};
      ASSERT_TRUE(expand(src, *lut, v));
      for (size_t i = static_cast<size_t>(row) * 2 * scale; i < buf.size(); ++i)
        EXPECT_EQ(buf[i], 7) << "scale " << scale << " width " << w << ": byte " << i << " past the image written";
      EXPECT_EQ(buf[row * 2 * scale - 1], kColours[5][2]);
    }
  }
}

TEST(KitExpand, RejectsBadScaleAndSmallTarget) {
  EXPECT_FALSE(make_lut(kColours, 6, 0));
  EXPECT_FALSE(make_lut(kColours, 6, kMaxScale + 1));
  auto lut = make_lut(kColours, 6, 2);
  Bitmap src(10, 10, 0);
  RgbImage small(19, 20);
  Status s = expand(src, *lut, small.view());
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("19x20"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace star::kit
