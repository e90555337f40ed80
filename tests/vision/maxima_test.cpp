// Salient maxima against the paper's literal procedure: rescan the whole map
// for the strongest uninhibited cell after every pick.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "vision/maxima.h"

namespace star::vision {
namespace {

// The peak rule, written plainly: no neighbour in the 3x3 box is larger.
bool is_peak(const cv::Mat& m, int x, int y, const MaximaParams& p) {
  if (!p.peaks_only) return true;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      int xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= m.cols || yy >= m.rows) continue;
      if (m.at<float>(yy, xx) > m.at<float>(y, x)) return false;
    }
  return true;
}

std::vector<cv::Point> reference_maxima(const cv::Mat& m, float cw, float ch, const MaximaParams& p) {
  double lo, hi;
  cv::minMaxLoc(m, &lo, &hi);
  const float thr = static_cast<float>(lo + p.threshold_fraction * (hi - lo));
  cv::Mat inhibited = cv::Mat::zeros(m.size(), CV_8U);
  std::vector<cv::Point> out;
  while (static_cast<int>(out.size()) < p.max_points) {
    cv::Point best(-1, -1);
    float bv = 0;
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x)
        if (!inhibited.at<uint8_t>(y, x) && is_peak(m, x, y, p) && (best.x < 0 || m.at<float>(y, x) > bv)) {
          best = {x, y};
          bv = m.at<float>(y, x);
        }
    if (best.x < 0 || !(bv > thr)) break;
    out.push_back(best);
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x)
        if (std::abs((x - best.x) * cw) < p.inhibition_px / 2 && std::abs((y - best.y) * ch) < p.inhibition_px / 2)
          inhibited.at<uint8_t>(y, x) = 1;
  }
  return out;
}

cv::Mat random_map(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_32F);
  Rng rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<float>(y, x) = static_cast<float>(rng.uniform());
  return m;
}

TEST(Maxima, SameAsIterativeRescan) {
  for (uint64_t seed = 1; seed <= 6; ++seed)
    for (float cell : {1.f, 4.f, 8.f}) {
      const cv::Mat m = random_map(64, 24, seed);
      MaximaParams p;
      p.peaks_only = seed % 2 == 0;
      p.max_points = seed == 3 ? 7 : 100;
      MaximaFinder f(p);
      std::vector<SalientPoint> got;
      f.find(m, cell, cell, got);
      const auto ref = reference_maxima(m, cell, cell, p);
      ASSERT_EQ(got.size(), ref.size()) << "seed " << seed << " cell " << cell;
      for (size_t i = 0; i < ref.size(); ++i) {
        EXPECT_NEAR(got[i].x, (ref[i].x + 0.5f) * cell, 0.5f * cell + 1e-4f);
        EXPECT_NEAR(got[i].y, (ref[i].y + 0.5f) * cell, 0.5f * cell + 1e-4f);
        EXPECT_FLOAT_EQ(got[i].saliency, m.at<float>(ref[i]));
      }
    }
}

TEST(Maxima, RulesThresholdInhibitionAndCap) {
  cv::Mat m(32, 128, CV_32F, cv::Scalar(1.f));
  m.at<float>(10, 20) = 10.f;  // strongest
  m.at<float>(10, 21) = 9.f;   // inside its 20x20 box at 8 px cells: inhibited
  m.at<float>(20, 60) = 7.f;
  m.at<float>(5, 100) = 5.4f;  // above 50% of the range (1..10 -> 5.5)? no: below
  m.at<float>(25, 110) = 6.f;  // above
  MaximaFinder f;
  std::vector<SalientPoint> out;
  f.find(m, 8, 8, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_FLOAT_EQ(out[0].saliency, 10.f);
  EXPECT_FLOAT_EQ(out[1].saliency, 7.f);
  EXPECT_FLOAT_EQ(out[2].saliency, 6.f);
  // refined towards the 9 on its right, in prepared pixels
  EXPECT_GT(out[0].x, 20.5f * 8);
  EXPECT_LT(out[0].x, 21.0f * 8);
  EXPECT_NEAR(out[0].y, 10.5f * 8, 1e-4f);

  MaximaParams one;
  one.max_points = 1;
  MaximaFinder f1(one);
  f1.find(m, 8, 8, out);
  EXPECT_EQ(out.size(), 1u);
  const cv::Mat flat(8, 8, CV_32F, cv::Scalar(3.f));
  f.find(flat, 8, 8, out);
  EXPECT_TRUE(out.empty());
}

TEST(Maxima, APlateauGivesOnePickOnlyAtItsPeak) {
  // A broad ramp above the threshold: without the peak rule every inhibition
  // box along it becomes a pick; with it only the top does.
  cv::Mat m(16, 128, CV_32F);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<float>(y, x) = 5.f + x / 128.f - std::abs(y - 8) / 64.f;
  m.at<float>(0, 0) = 0.f;  // the map's minimum, far below
  MaximaParams plain;
  plain.peaks_only = false;
  std::vector<SalientPoint> out;
  MaximaFinder(plain).find(m, 8, 8, out);
  EXPECT_GT(out.size(), 10u);
  MaximaFinder().find(m, 8, 8, out);
  EXPECT_LE(out.size(), 2u);
}

}  // namespace
}  // namespace star::vision
