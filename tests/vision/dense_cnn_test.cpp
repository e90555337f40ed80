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

class DenseCnnWidth : public ::testing::TestWithParam<bool> {};

// Both the 4-lane SSE2 and (where the CPU has it) the 8-lane AVX2 kernels.
TEST_P(DenseCnnWidth, EqualsThePerPatchNetworkOnTheLattice) {
  PatchNetConfig config;
  auto net = CnnPatchClassifier::create(config, 7);
  ASSERT_TRUE(net.is_ok()) << net.message();
  auto dense = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(dense.is_ok()) << dense.message();
  (*dense)->set_wide(GetParam());
  if (GetParam() && !(*dense)->wide()) GTEST_SKIP() << "no AVX2 on this CPU";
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
  EXPECT_GT((*dense)->cells_computed(), 0);
  EXPECT_LE((*dense)->distinct_patches(), 300);
}
INSTANTIATE_TEST_SUITE_P(Kernels, DenseCnnWidth, ::testing::Values(false, true));

// Within begin_frame()/end_frame() a second batch on the same image computes
// only the cells the first did not, and gives what a fresh classifier gives.
TEST(DenseCnn, ASecondBatchOfTheFrameReusesTheCells) {
  PatchNetConfig config;
  auto net = CnnPatchClassifier::create(config, 9);
  ASSERT_TRUE(net.is_ok()) << net.message();
  auto shared = DensePatchClassifier::create(config, (*net)->weights());
  auto fresh = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(shared.is_ok() && fresh.is_ok());
  const cv::Mat frame = random_frame(256, 96, 5), other = random_frame(256, 96, 6);
  Rng rng(3);
  std::vector<cv::Point2f> first, second;
  for (int i = 0; i < 200; ++i) first.emplace_back(60.f + 12.f * float(rng.normal()), 40.f + 12.f * float(rng.normal()));
  for (int i = 0; i < 200; ++i)  // overlaps the first cloud, and reaches past it
    second.emplace_back(80.f + 12.f * float(rng.normal()), 45.f + 12.f * float(rng.normal()));
  std::vector<int> c1, c2, f2;
  std::vector<float> p1, p2, q2;
  (*fresh)->classify(frame, second, f2, q2);
  const int fresh_cells = (*fresh)->cells_computed();
  (*shared)->begin_frame();
  (*shared)->classify(frame, first, c1, p1);
  (*shared)->classify(frame, second, c2, p2);
  const int reused_cells = (*shared)->cells_computed();
  (*shared)->end_frame();
  EXPECT_LT(reused_cells, fresh_cells);
  EXPECT_GT(reused_cells, 0);
  ASSERT_EQ(c2.size(), f2.size());
  for (size_t i = 0; i < c2.size(); ++i) {
    EXPECT_EQ(c2[i], f2[i]) << i;
    EXPECT_EQ(p2[i], q2[i]) << i;  // the same cells, computed the same way
  }
  // Outside a frame, and on another image, nothing is kept.
  (*shared)->classify(frame, second, c2, p2);
  EXPECT_EQ((*shared)->cells_computed(), fresh_cells);
  (*shared)->begin_frame();
  (*shared)->classify(frame, first, c1, p1);
  cv::Mat other_copy = other.clone();
  (*shared)->classify(other_copy, second, c2, p2);
  (*fresh)->classify(other_copy, second, f2, q2);
  (*shared)->end_frame();
  for (size_t i = 0; i < c2.size(); ++i) EXPECT_EQ(p2[i], q2[i]) << i;
}

// Another shape (3x3 kernels, map counts that fill no register block, 5
// classes so that the read-out needs two class vectors), a grey input, and
// several frames through one classifier: the need masks and stale buffers of
// one frame must not leak into the next.
TEST(DenseCnn, OtherShapesGreyInputAndSuccessiveFrames) {
  PatchNetConfig config;
  config.class_names = {"a", "b", "c", "d", "other"};
  config.other_class = 4;
  config.patch_size = 26;
  config.conv1_maps = 4;
  config.conv1_kernel = 3;
  config.conv2_maps = 7;
  config.conv2_kernel = 3;
  ASSERT_TRUE(config.validate().is_ok());
  auto net = CnnPatchClassifier::create(config, 21);
  ASSERT_TRUE(net.is_ok()) << net.message();
  auto dense = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(dense.is_ok()) << dense.message();
  for (int frame = 0; frame < 3; ++frame) {
    cv::Mat rgb = random_frame(150 + 7 * frame, 70 + 3 * frame, 40 + frame), grey;
    cv::extractChannel(rgb, grey, 0);
    const cv::Mat& image = frame == 1 ? grey : rgb;
    Rng rng(100 + frame);
    std::vector<cv::Point2f> centres, lattice;
    for (int i = 0; i < 120; ++i) {
      // Clustered like the pass's samples: a few centres, a normal cloud around each.
      const float mx = static_cast<float>(30 + 40 * (i % 3 + frame)), my = static_cast<float>(20 + 15 * (i % 2));
      cv::Point2f c(mx + 8.f * static_cast<float>(rng.normal()), my + 8.f * static_cast<float>(rng.normal()));
      centres.push_back(c);
      cv::Point o = (*dense)->quantised_origin(c, image.cols, image.rows);
      lattice.emplace_back(o.x + 13.f, o.y + 13.f);
    }
    std::vector<int> dc, rc;
    std::vector<float> dp, rp;
    (*dense)->classify(image, centres, dc, dp);
    (*net)->classify(image, lattice, rc, rp);
    ASSERT_EQ(dc.size(), rc.size());
    for (size_t i = 0; i < dc.size(); ++i) {
      EXPECT_EQ(dc[i], rc[i]) << "frame " << frame << " patch " << i;
      EXPECT_NEAR(dp[i], rp[i], 1e-4) << "frame " << frame << " patch " << i;
    }
  }
}

TEST(DenseCnn, OnlyCellsThatPatchesNeedAreComputed) {
  PatchNetConfig config;
  auto net = CnnPatchClassifier::create(config, 1);
  ASSERT_TRUE(net.is_ok());
  auto dense = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(dense.is_ok());
  const cv::Mat frame = random_frame(1024, 256, 5);
  std::vector<int> c;
  std::vector<float> p;
  (*dense)->classify(frame, {{100.f, 100.f}}, c, p);
  EXPECT_EQ((*dense)->cells_computed(), 25);  // one 30-px patch reads 5x5 pool2 cells
  // conv2 (4x4) on a 10x10 output reads 13x13 pool1 cells
  EXPECT_EQ((*dense)->pool1_cells_computed(), 13 * 13);
  EXPECT_EQ((*dense)->distinct_patches(), 1);
  // Two centres on one lattice corner are one patch; one 4 px right adds a column of cells.
  (*dense)->classify(frame, {{100.f, 100.f}, {100.4f, 101.f}, {104.f, 100.f}}, c, p);
  EXPECT_EQ((*dense)->distinct_patches(), 2);
  EXPECT_EQ((*dense)->cells_computed(), 30);
  EXPECT_EQ(c[0], c[1]);
  EXPECT_EQ(p[0], p[1]);
}

TEST(DenseCnn, RefusesWeightsOfTheWrongShape) {
  PatchNetConfig config;
  PatchNetWeights w;
  auto dense = DensePatchClassifier::create(config, w);
  ASSERT_FALSE(dense.is_ok());
  EXPECT_NE(dense.message().find("weight sizes"), std::string::npos);
}

// The 8-lane kernels multiply and add unfused, in the 4-lane kernels' order:
// the same verdicts and the same probabilities, bit for bit, so play does not
// depend on the CPU.
TEST(DenseCnn, WideKernelsGiveTheNarrowOnesResultsBitForBit) {
  PatchNetConfig config;
  auto net = CnnPatchClassifier::create(config, 21);
  ASSERT_TRUE(net.is_ok()) << net.message();
  auto narrow = DensePatchClassifier::create(config, (*net)->weights());
  auto wide = DensePatchClassifier::create(config, (*net)->weights());
  ASSERT_TRUE(narrow.is_ok() && wide.is_ok());
  (*narrow)->set_wide(false);
  (*wide)->set_wide(true);
  if (!(*wide)->wide()) GTEST_SKIP() << "no AVX2 on this CPU";
  const cv::Mat frame = random_frame(320, 128, 8);
  Rng rng(12);
  std::vector<cv::Point2f> centres;
  for (int i = 0; i < 500; ++i)
    centres.emplace_back(static_cast<float>(rng.uniform(0, 320)), static_cast<float>(rng.uniform(0, 128)));
  std::vector<int> nc, wc;
  std::vector<float> np, wp;
  (*narrow)->classify(frame, centres, nc, np);
  (*wide)->classify(frame, centres, wc, wp);
  ASSERT_EQ(nc.size(), wc.size());
  for (size_t i = 0; i < nc.size(); ++i) {
    ASSERT_EQ(nc[i], wc[i]) << "patch " << i;
    ASSERT_EQ(np[i], wp[i]) << "patch " << i;
  }
}

}  // namespace
}  // namespace star::vision
