// AIM against a naive implementation on a tiny image; the basis file; FastICA.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "core/rng.h"
#include "vision/aim_basis.h"
#include "vision/ica.h"
#include "vision/saliency.h"

namespace star::vision {
namespace {

AimBasis random_basis(int k, int p, int c, float downscale, uint64_t seed) {
  AimBasis b;
  b.count = k; b.patch = p; b.channels = c; b.downscale = downscale;
  Rng rng(seed);
  b.filters.resize(static_cast<size_t>(k) * c * p * p);
  for (auto& f : b.filters) f = static_cast<float>(rng.normal());
  return b;
}

cv::Mat scene(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::rectangle(m, cv::Rect(w / 8, h / 2, w / 2, h / 2), cv::Scalar(40, 40, 40), cv::FILLED);
  cv::rectangle(m, cv::Rect(3 * w / 4, h / 4, w / 16, h / 8), cv::Scalar(200, 180, 60), cv::FILLED);
  Rng rng(seed);
  for (int i = 0; i < w * h / 20; ++i)
    m.at<cv::Vec3b>(rng.range(0, h - 1), rng.range(0, w - 1)) = cv::Vec3b(static_cast<uint8_t>(rng.range(0, 255)), 20, 200);
  return m;
}

// Naive AIM on the AIM input: direct correlation in double, per-map min/max,
// histogram, -log(count/N) summed, padded with the minimum; no blur.
cv::Mat naive_aim(const cv::Mat& in, const AimBasis& b, int bins, std::vector<cv::Mat>& coef) {
  const int p = b.patch, c = b.channels, vw = in.cols - p + 1, vh = in.rows - p + 1;
  coef.assign(static_cast<size_t>(b.count), cv::Mat());
  cv::Mat acc = cv::Mat::zeros(vh, vw, CV_64F);
  for (int k = 0; k < b.count; ++k) {
    cv::Mat a(vh, vw, CV_64F);
    for (int y = 0; y < vh; ++y)
      for (int x = 0; x < vw; ++x) {
        double s = 0;
        for (int ch = 0; ch < c; ++ch)
          for (int i = 0; i < p; ++i)
            for (int j = 0; j < p; ++j)
              s += b.filter(k)[(ch * p + i) * p + j] * in.ptr<float>(y + i)[(x + j) * c + ch];
        a.at<double>(y, x) = s;
      }
    coef[static_cast<size_t>(k)] = a;
    double lo, hi;
    cv::minMaxLoc(a, &lo, &hi);
    if (!(hi > lo)) continue;
    std::vector<int> count(static_cast<size_t>(bins), 0);
    cv::Mat bin(vh, vw, CV_32S);
    for (int y = 0; y < vh; ++y)
      for (int x = 0; x < vw; ++x) {
        const int bb = std::min(bins - 1, static_cast<int>(std::floor((a.at<double>(y, x) - lo) / (hi - lo) * bins)));
        bin.at<int>(y, x) = bb;
        ++count[static_cast<size_t>(bb)];
      }
    for (int y = 0; y < vh; ++y)
      for (int x = 0; x < vw; ++x)
        acc.at<double>(y, x) -= std::log(static_cast<double>(count[static_cast<size_t>(bin.at<int>(y, x))]) / (vw * vh));
  }
  double mn;
  cv::minMaxLoc(acc, &mn, nullptr);
  cv::Mat out(in.size(), CV_64F, cv::Scalar(mn));
  acc.copyTo(out(cv::Rect((p - 1) / 2, (p - 1) / 2, vw, vh)));
  return out;
}

TEST(Aim, MatchesNaiveImplementation) {
  // K = 6 and 14: part of one register block of 12 filters, and one and a part.
  // Both the 4-lane SSE2 and (where the CPU has it) the 8-lane AVX2 correlation.
  for (bool wide : {false, true})
  for (int c : {1, 3})
  for (int k : {6, 14}) {
    const AimBasis b = random_basis(k, 5, c, 4, 10 + c + k);
    const cv::Mat rgb = scene(160, 96, 2);
    SaliencyParams sp;
    sp.bins = 32;
    sp.blur_sigma_px = 0;
    AimSaliency aim(b, sp);
    aim.set_wide(wide);
    if (wide && !aim.wide()) GTEST_SKIP() << "no AVX2 on this CPU";
    cv::Mat info;
    aim.compute(rgb, info);
    AimInput in;
    in.make(rgb, c, b.downscale);
    ASSERT_EQ(info.size(), in.value.size());
    std::vector<cv::Mat> coef;
    const cv::Mat ref = naive_aim(in.value, b, sp.bins, coef);
    // coefficients: same correlation, up to float rounding
    for (int k = 0; k < b.count; ++k)
      for (int y = 0; y < aim.valid_rows(); ++y)
        for (int x = 0; x < aim.valid_cols(); ++x)
          ASSERT_NEAR(aim.coefficient(k, y, x), coef[static_cast<size_t>(k)].at<double>(y, x), 1e-4);
    // information: identical except where float rounding moves a value across a
    // bin edge (rare)
    int close = 0;
    for (int y = 0; y < info.rows; ++y)
      for (int x = 0; x < info.cols; ++x) close += std::abs(info.at<float>(y, x) - ref.at<double>(y, x)) < 1e-3 ? 1 : 0;
    EXPECT_GE(close, static_cast<int>(0.98 * info.total())) << "channels " << c;
  }
}

// The 8-lane correlation multiplies and adds unfused in the 4-lane order: the
// same map bit for bit (see vision/simd.h).
TEST(Aim, WideKernelGivesTheNarrowMapBitForBit) {
  for (int c : {1, 3}) {
    const AimBasis b = random_basis(14, 5, c, 4, 40 + c);
    const cv::Mat rgb = scene(200, 120, 4);
    SaliencyParams sp;
    sp.blur_sigma_px = 0;
    AimSaliency narrow(b, sp), wide(b, sp);
    narrow.set_wide(false);
    wide.set_wide(true);
    if (!wide.wide()) GTEST_SKIP() << "no AVX2 on this CPU";
    cv::Mat a, w;
    narrow.compute(rgb, a);
    wide.compute(rgb, w);
    ASSERT_EQ(a.size(), w.size());
    EXPECT_EQ(cv::countNonZero(a != w), 0) << "channels " << c;
  }
}

TEST(Aim, OddPatchIsMostInformative) {
  // A flat field with one blob: AIM's maximum sits on the blob.
  cv::Mat rgb(128, 512, CV_8UC3, cv::Scalar(100, 100, 100));
  for (int x = 0; x < 512; x += 16) cv::line(rgb, {x, 0}, {x, 127}, cv::Scalar(140, 140, 140), 2);  // a texture
  cv::circle(rgb, {300, 60}, 8, cv::Scalar(20, 20, 20), cv::FILLED);
  AimBasis b = random_basis(8, 5, 1, 4, 3);
  AimSaliency aim(b);
  cv::Mat info;
  aim.compute(rgb, info);
  cv::Point at;
  cv::minMaxLoc(info, nullptr, nullptr, nullptr, &at);
  EXPECT_NEAR((at.x + 0.5f) * aim.cell_w(), 300, 12);
  EXPECT_NEAR((at.y + 0.5f) * aim.cell_h(), 60, 12);
}

std::string tmp_path(const char* name) { return std::string(STAR_BINARY_DIR) + "/" + name; }

TEST(AimBasisFile, RoundTripsAndRefusesBadFiles) {
  AimBasis b = random_basis(5, 7, 1, 8, 1);
  b.variance = 0.95f; b.patches = 1234; b.frames = 10; b.seed = 77;
  const std::string path = tmp_path("aim_basis_test.bin");
  ASSERT_TRUE(save_aim_basis(b, path));
  auto r = load_aim_basis(path);
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->count, 5);
  EXPECT_EQ(r->patch, 7);
  EXPECT_EQ(r->seed, 77u);
  EXPECT_EQ(r->filters, b.filters);

  auto missing = load_aim_basis(tmp_path("no_such_basis.bin"));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("cannot open"), std::string::npos);

  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  auto write = [&](const std::string& s) { std::ofstream(path, std::ios::binary | std::ios::trunc) << s; };
  std::string flipped = bytes;
  flipped[60] ^= 0x40;  // a filter weight
  write(flipped);
  EXPECT_NE(load_aim_basis(path).message().find("checksum"), std::string::npos);
  write(bytes.substr(0, bytes.size() - 12));
  EXPECT_NE(load_aim_basis(path).message().find("bytes (expected"), std::string::npos);
  std::string magic = bytes;
  magic[0] = 'X';
  write(magic);
  EXPECT_NE(load_aim_basis(path).message().find("bad magic"), std::string::npos);
  std::string shape = bytes;
  shape[16] = 8;  // even patch size
  write(shape);
  EXPECT_NE(load_aim_basis(path).message().find("expected odd"), std::string::npos);
  std::remove(path.c_str());
}

TEST(FastIca, UnmixesIndependentSources) {
  // three non-Gaussian sources (uniform, Laplace, binary) mixed linearly in 5-D
  const int n = 20000;
  Rng rng(5);
  Eigen::MatrixXd s(n, 3);
  for (int i = 0; i < n; ++i) {
    s(i, 0) = rng.uniform(-1.7, 1.7);
    const double u = rng.uniform(-0.5, 0.5);
    s(i, 1) = -std::copysign(std::log(1 - 2 * std::abs(u)), u) / std::sqrt(2.0);
    s(i, 2) = rng.chance(0.5) ? 1.0 : -1.0;
  }
  Eigen::MatrixXd a(5, 3);
  a << 1, 0.5, 0.2, 0.3, 1, -0.4, -0.6, 0.2, 1, 0.9, -0.3, 0.1, 0.2, 0.8, 0.5;
  const Eigen::MatrixXd x = s * a.transpose();  // rank 3 in 5-D
  IcaParams p;
  p.variance_kept = 0.999;
  auto r = fast_ica(x, p);
  ASSERT_TRUE(r) << r.message();
  ASSERT_EQ(r->filters.rows(), 3);  // the two empty directions are dropped
  EXPECT_TRUE(r->converged);
  // filters * A should be a scaled permutation: one dominant entry per row
  const Eigen::MatrixXd pm = r->filters * a;
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd row = pm.row(i).cwiseAbs();
    Eigen::Index j;
    const double big = row.maxCoeff(&j);
    for (int k = 0; k < 3; ++k)
      if (k != j) {
        EXPECT_LT(row(k), 0.05 * big) << pm;
      }
  }
  auto bad = fast_ica(Eigen::MatrixXd::Ones(100, 4), p);
  EXPECT_FALSE(bad);
}

}  // namespace
}  // namespace star::vision
