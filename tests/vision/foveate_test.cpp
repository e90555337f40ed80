// Foveation against a plain per-pixel version of the blurred-mipmap rule.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/rng.h"
#include "vision/foveate.h"

namespace star::vision {
namespace {

cv::Mat noise_image(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_8UC3);
  Rng rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w * 3; ++x) m.ptr<uint8_t>(y)[x] = static_cast<uint8_t>(rng.range(0, 255));
  return m;
}

// Plain reference: its own pyramid, lod per pixel in double, linear blend.
cv::Mat reference_foveate(const cv::Mat& in, int gx, int gy, double radius, int max_level) {
  std::vector<cv::Mat> up(static_cast<size_t>(max_level) + 1);
  cv::Mat cur = in;
  up[0] = in;
  for (int k = 1; k <= max_level; ++k) {
    cv::Mat next;
    cv::pyrDown(cur, next);
    cv::resize(next, up[static_cast<size_t>(k)], in.size(), 0, 0, cv::INTER_LINEAR);
    cur = next;
  }
  cv::Mat out(in.size(), CV_8UC3);
  for (int y = 0; y < in.rows; ++y)
    for (int x = 0; x < in.cols; ++x) {
      const double d = std::hypot(x - gx, y - gy);
      double lod = d <= radius ? 0.0 : std::log2(d / radius);
      lod = std::min<double>(lod, max_level);
      const int l = static_cast<int>(lod);
      const double f = lod - l;
      for (int c = 0; c < 3; ++c) {
        const double a = up[static_cast<size_t>(l)].at<cv::Vec3b>(y, x)[c];
        const double b = l < max_level ? up[static_cast<size_t>(l) + 1].at<cv::Vec3b>(y, x)[c] : a;
        out.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>((1 - f) * a + f * b);
      }
    }
  return out;
}

TEST(Foveate, RadiusFromTheStudySetUp) {
  FoveationParams p;  // 2 deg at 57 cm on 95.77 ppi
  EXPECT_NEAR(fovea_radius_px(p), 37.5, 0.2);
  p.screen_ppi = 92;
  EXPECT_NEAR(fovea_radius_px(p), 36.0, 0.1);
}

TEST(Foveate, MatchesPlainPerPixelReference) {
  const cv::Mat in = noise_image(160, 64, 7);
  FoveationParams p;
  p.max_level = 4;
  p.screen_ppi = 30;  // radius ~11.7 px so several levels show on a small image
  Foveator f(p);
  for (cv::Point g : {cv::Point(40, 20), cv::Point(0, 0), cv::Point(159, 63), cv::Point(100, 50)}) {
    cv::Mat out;
    f.foveate(in, cv::Point2f(g), out);
    const cv::Mat ref = reference_foveate(in, g.x, g.y, f.radius_px(), p.max_level);
    cv::Mat diff;
    cv::absdiff(out, ref, diff);
    double worst = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
    EXPECT_LE(worst, 1.0) << "gaze " << g;  // 8-bit blend weights round by at most one level
  }
}

TEST(Foveate, FoveaIsTheInputAndBlurGrowsWithDistance) {
  const cv::Mat in = noise_image(1024, 256, 3);
  Foveator f;
  cv::Mat out;
  const cv::Point gaze(300, 128);
  f.foveate(in, cv::Point2f(gaze), out);
  const double r = f.radius_px();
  // inside the fovea every byte is the input's
  for (int y = 0; y < in.rows; ++y)
    for (int x = 0; x < in.cols; ++x)
      if (std::hypot(x - gaze.x, y - gaze.y) <= r) {
        ASSERT_EQ(out.at<cv::Vec3b>(y, x), in.at<cv::Vec3b>(y, x));
      }
  // blur = loss of local contrast: mean |Laplacian| falls ring by ring
  cv::Mat grey, lap;
  cv::cvtColor(out, grey, cv::COLOR_RGB2GRAY);
  cv::Laplacian(grey, lap, CV_32F);
  double prev = 1e9;
  for (double lo : {0.0, 2 * r, 4 * r, 8 * r}) {
    double sum = 0;
    int n = 0;
    for (int y = 1; y < in.rows - 1; ++y)
      for (int x = 1; x < in.cols - 1; ++x) {
        const double d = std::hypot(x - gaze.x, y - gaze.y);
        if (d >= lo && d < std::max(lo * 2, r)) { sum += std::abs(lap.at<float>(y, x)); ++n; }
      }
    ASSERT_GT(n, 0);
    const double contrast = sum / n;
    EXPECT_LT(contrast, prev * 0.8) << "ring from " << lo << " px";
    prev = contrast;
  }
}

TEST(Foveate, GazeMovesTheSharpRegion) {
  const cv::Mat in = noise_image(512, 128, 11);
  Foveator f;
  cv::Mat a, b;
  f.foveate(in, {100, 64}, a);
  f.foveate(in, {400, 64}, b);
  EXPECT_EQ(a.at<cv::Vec3b>(64, 100), in.at<cv::Vec3b>(64, 100));
  EXPECT_EQ(b.at<cv::Vec3b>(64, 400), in.at<cv::Vec3b>(64, 400));
  EXPECT_NE(cv::norm(a(cv::Rect(380, 50, 40, 28)), in(cv::Rect(380, 50, 40, 28))), 0.0);
}

}  // namespace
}  // namespace star::vision
