// The dense CNN against the per-patch LibTorch network: on the 4-px lattice
// of patch corners both must give the same classes and probabilities.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "vision/dense_cnn.h"

namespace star::vision {
namespace {

cv::Mat random_frame(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_8UC3);
  Rng rng(seed);
  // Blocky content (like pixel art) plus noise, so that patches differ.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t g = static_cast<uint8_t>(((x / 7 + y / 5) % 3) * 80 + rng.range(0, 40));
      m.at<cv::Vec3b>(y, x) = {g, g, g};
    }
  return m;
}

TEST(DenseCnn, EqualsThePerPatchNetworkOnTheLattice) {
  PatchNetConfig config;
  auto net = CnnPatchClassifier::create(config, 7);
  ASSERT_TRUE(net.is_ok()) << net.message();
  auto dense = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(dense.is_ok()) << dense.message();
  const cv::Mat frame = random_frame(256, 96, 3);
  Rng rng(11);
  std::vector<cv::Point2f> centres, lattice;
  for (int i = 0; i < 300; ++i) {
    cv::Point2f c(static_cast<float>(rng.uniform(-10, 266)), static_cast<float>(rng.uniform(-10, 106)));
    centres.push_back(c);
    cv::Point o = (*dense)->quantised_origin(c, frame.cols, frame.rows);
    EXPECT_EQ(o.x % 4, 0);
    EXPECT_EQ(o.y % 4, 0);
    lattice.emplace_back(o.x + 15.f, o.y + 15.f);  // the per-patch net's patch at that corner
  }
  std::vector<int> dc, rc;
  std::vector<float> dp, rp;
  (*dense)->classify(frame, centres, dc, dp);
  (*net)->classify(frame, lattice, rc, rp);
  ASSERT_EQ(dc.size(), rc.size());
  for (size_t i = 0; i < dc.size(); ++i) {
    EXPECT_EQ(dc[i], rc[i]) << "patch " << i;
    EXPECT_NEAR(dp[i], rp[i], 1e-4) << "patch " << i;
  }
  EXPECT_GT((*dense)->tiles_computed(), 0);
}

TEST(DenseCnn, OnlyTilesThatPatchesNeedAreComputed) {
  PatchNetConfig config;
  auto net = CnnPatchClassifier::create(config, 1);
  ASSERT_TRUE(net.is_ok());
  auto dense = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(dense.is_ok());
  const cv::Mat frame = random_frame(1024, 256, 5);
  std::vector<int> c;
  std::vector<float> p;
  (*dense)->classify(frame, {{100.f, 100.f}}, c, p);
  EXPECT_LE((*dense)->tiles_computed(), 4);  // one 30-px patch touches at most 2x2 tiles
}

TEST(DenseCnn, RefusesWeightsOfTheWrongShape) {
  PatchNetConfig config;
  PatchNetWeights w;
  auto dense = DensePatchClassifier::create(config, w);
  ASSERT_FALSE(dense.is_ok());
  EXPECT_NE(dense.message().find("weight sizes"), std::string::npos);
}

}  // namespace
}  // namespace star::vision
