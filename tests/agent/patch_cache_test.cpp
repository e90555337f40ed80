// The caching classifier against the plain rule: every centre gets the inner
// classifier's answer at its cell's centre, each distinct cell asked once.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "agent/patch_cache.h"
#include "core/rng.h"

namespace star::agent {
namespace {

class PositionClassifier final : public vision::PatchClassifier {
 public:
  const std::vector<std::string>& class_names() const override { return names_; }
  int other_class() const override { return 2; }
  int patch_size() const override { return 30; }
  void classify(const cv::Mat&, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override {
    ++calls;
    asked = centres;
    classes.resize(centres.size());
    confidences.resize(centres.size());
    for (size_t i = 0; i < centres.size(); ++i) {
      classes[i] = answer(centres[i]);
      confidences[i] = 0.01f * centres[i].x + 0.001f * centres[i].y;
    }
  }
  static int answer(cv::Point2f p) { return (static_cast<int>(p.x) * 7 + static_cast<int>(p.y) * 3) % 3; }
  int calls = 0;
  std::vector<cv::Point2f> asked;

 private:
  std::vector<std::string> names_{"a", "b", "other"};
};

TEST(PatchCache, MatchesThePlainRuleAndAsksEachCellOnce) {
  PositionClassifier inner;
  CachingPatchClassifier cache(inner, 2);
  cv::Mat image(256, 1024, CV_8UC3, cv::Scalar(0, 0, 0));
  Rng rng(5);
  std::vector<cv::Point2f> centres;
  for (int m = 0; m < 20; ++m) {  // clouds around nearby maxima, as the pass samples them
    const float mx = 100 + 15 * m, my = 120;
    for (int i = 0; i < 50; ++i)
      centres.emplace_back(std::clamp(mx + 10 * static_cast<float>(rng.normal()), 0.f, 1023.f),
                           std::clamp(my + 10 * static_cast<float>(rng.normal()), 0.f, 255.f));
  }
  std::vector<int> cls;
  std::vector<float> conf;
  cache.classify(image, centres, cls, conf);
  EXPECT_EQ(inner.calls, 1);
  std::set<std::pair<int, int>> cells;
  for (size_t i = 0; i < centres.size(); ++i) {
    const cv::Point2f snapped(2 * std::round(centres[i].x / 2), 2 * std::round(centres[i].y / 2));
    cells.insert({static_cast<int>(snapped.x), static_cast<int>(snapped.y)});
    EXPECT_EQ(cls[i], PositionClassifier::answer(snapped)) << i;
    EXPECT_FLOAT_EQ(conf[i], 0.01f * snapped.x + 0.001f * snapped.y) << i;
  }
  EXPECT_EQ(static_cast<size_t>(cache.last_classified()), cells.size());
  EXPECT_EQ(inner.asked.size(), cells.size());
  EXPECT_EQ(cache.last_requested(), 1000);
  EXPECT_LT(cache.last_classified(), 1000);  // overlapping clouds share cells
  // An empty request asks nothing.
  std::vector<cv::Point2f> none;
  cache.classify(image, none, cls, conf);
  EXPECT_EQ(inner.calls, 1);
  EXPECT_TRUE(cls.empty());
}

}  // namespace
}  // namespace star::agent
