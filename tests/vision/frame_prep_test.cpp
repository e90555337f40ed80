#include <gtest/gtest.h>

#include "vision/frame_prep.h"

namespace star::vision {
namespace {

TEST(FramePrep, CropsAndResizesToTheWorkingSize) {
  RgbImage img(960, 320);
  for (int y = 0; y < 320; ++y)
    for (int x = 0; x < 960; ++x) {
      uint8_t* p = img.pixels.data() + (y * 960 + x) * 3;
      p[0] = x < 480 ? 10 : 200;  // left half dark red, right half bright
      p[1] = p[2] = static_cast<uint8_t>(y < 160 ? 50 : 100);
    }
  FramePrep prep;
  cv::Mat out;
  ASSERT_TRUE(prep.prepare(img.view(), out));
  EXPECT_EQ(out.cols, 1024);
  EXPECT_EQ(out.rows, 256);
  EXPECT_EQ(out.at<cv::Vec3b>(10, 100)[0], 10);
  EXPECT_EQ(out.at<cv::Vec3b>(10, 900)[0], 200);
  EXPECT_EQ(out.at<cv::Vec3b>(250, 900)[1], 100);
  const cv::Point2f back = prep.to_frame({512, 128}, img.view());
  EXPECT_NEAR(back.x, 480, 1e-3);
  EXPECT_NEAR(back.y, 160, 1e-3);

  FramePrepParams p;
  p.crop = {480, 0, 480, 320};  // right half only: all bright
  FramePrep right(p);
  ASSERT_TRUE(right.prepare(img.view(), out));
  EXPECT_EQ(out.at<cv::Vec3b>(10, 5)[0], 200);
}

TEST(FramePrep, RefusesACropOutsideTheFrame) {
  RgbImage img(100, 50);
  FramePrepParams p;
  p.crop = {50, 0, 100, 50};
  cv::Mat out;
  const Status s = FramePrep(p).prepare(img.view(), out);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("expected inside the 100x50 frame"), std::string::npos) << s.message();
}

// A two-tone scene (background, one ink rectangle, a lighter cloud) in the given levels.
RgbImage two_tone(uint8_t bg, uint8_t ink, uint8_t cloud) {
  RgbImage img(600, 150);
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 600; ++x) {
      uint8_t v = bg;
      if (y >= 100 && x >= 40 && x < 200) v = ink;
      if (y < 30 && x >= 300 && x < 340) v = cloud;
      uint8_t* p = img.pixels.data() + (y * 600 + x) * 3;
      p[0] = p[1] = p[2] = v;
    }
  return img;
}

TEST(FramePrep, LevelNormalisationMapsInvertedAndFadedFramesOntoTheDayPalette) {
  FramePrepParams p;
  p.output = {600, 150};  // no resampling: every pixel keeps its level
  p.levels.on = true;
  const FramePrep prep(p);
  cv::Mat day, night, fade, off;
  RgbImage d = two_tone(255, 83, 218), n = two_tone(0, 172, 37), f = two_tone(150, 110, 140);
  ASSERT_TRUE(prep.prepare(d.view(), day));
  ASSERT_TRUE(prep.prepare(n.view(), night));
  ASSERT_TRUE(prep.prepare(f.view(), fade));
  EXPECT_EQ(day.at<cv::Vec3b>(10, 10)[0], 255);
  EXPECT_EQ(day.at<cv::Vec3b>(120, 100)[0], 83);
  EXPECT_EQ(day.at<cv::Vec3b>(10, 320)[0], 218);  // the day frame is left as it is
  // Night (inverted): background 0 -> 255, ink 172 -> 83, the cloud back to 218.
  EXPECT_EQ(night.at<cv::Vec3b>(10, 10)[1], 255);
  EXPECT_EQ(night.at<cv::Vec3b>(120, 100)[1], 83);
  EXPECT_EQ(night.at<cv::Vec3b>(10, 320)[2], 218);
  // Mid-fade, 40 levels of contrast: stretched back to 255 / 83.
  EXPECT_EQ(fade.at<cv::Vec3b>(10, 10)[0], 255);
  EXPECT_EQ(fade.at<cv::Vec3b>(120, 100)[0], 83);

  // Below the contrast floor, and with normalisation off, the levels stay.
  RgbImage flat = two_tone(128, 124, 126);
  ASSERT_TRUE(prep.prepare(flat.view(), fade));
  EXPECT_EQ(fade.at<cv::Vec3b>(120, 100)[0], 124);
  p.levels.on = false;
  ASSERT_TRUE(FramePrep(p).prepare(n.view(), off));
  EXPECT_EQ(off.at<cv::Vec3b>(10, 10)[0], 0);
  EXPECT_EQ(off.at<cv::Vec3b>(120, 100)[0], 172);
}

}  // namespace
}  // namespace star::vision
