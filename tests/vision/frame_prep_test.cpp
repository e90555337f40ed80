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

}  // namespace
}  // namespace star::vision
