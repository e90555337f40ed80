// Grid mean-shift against a brute-force sklearn-style mean-shift, and the
// per-class clustering rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "vision/cluster.h"

namespace star::vision {
namespace {

// Brute force: every neighbour test against every point.
std::vector<Mode> reference_mean_shift(const std::vector<float>& xy, const MeanShiftParams& p) {
  const int n = static_cast<int>(xy.size() / 2);
  const float h = p.bandwidth, h2 = h * h;
  std::vector<std::pair<float, float>> seeds;
  if (p.bin_seeding) {
    for (int i = 0; i < n; ++i) {
      const std::pair<float, float> s{std::round(xy[2 * i] / h) * h, std::round(xy[2 * i + 1] / h) * h};
      if (std::find(seeds.begin(), seeds.end(), s) == seeds.end()) seeds.push_back(s);
    }
  } else {
    for (int i = 0; i < n; ++i) seeds.emplace_back(xy[2 * i], xy[2 * i + 1]);
  }
  const bool gaussian = p.kernel == MeanShiftKernel::Gaussian;
  std::vector<Mode> raw;
  for (auto [mx, my] : seeds) {
    int within = 0;
    for (int it = 0;; ++it) {
      double sx = 0, sy = 0, sw = 0;
      int cnt = 0;
      for (int i = 0; i < n; ++i) {
        const float d2 = (xy[2 * i] - mx) * (xy[2 * i] - mx) + (xy[2 * i + 1] - my) * (xy[2 * i + 1] - my);
        if (d2 > (gaussian ? 9 * h2 : h2)) continue;
        const double w = gaussian ? std::exp(-d2 / (2.0 * h2)) : 1.0;
        sx += w * xy[2 * i]; sy += w * xy[2 * i + 1]; sw += w;
        if (d2 <= h2) ++cnt;
      }
      if (sw == 0) break;
      within = cnt;
      const float nx = static_cast<float>(sx / sw), ny = static_cast<float>(sy / sw);
      const float moved = std::hypot(nx - mx, ny - my);
      mx = nx; my = ny;
      if (moved <= p.stop_fraction * h || it + 1 >= p.max_iter) break;
    }
    if (within > 0) raw.push_back({mx, my, within});
  }
  std::sort(raw.begin(), raw.end(), [](const Mode& a, const Mode& b) {
    if (a.support != b.support) return a.support > b.support;
    if (a.x != b.x) return a.x > b.x;
    return a.y > b.y;
  });
  std::vector<Mode> out;
  for (const auto& m : raw) {
    bool near = false;
    for (const auto& k : out) near = near || (k.x - m.x) * (k.x - m.x) + (k.y - m.y) * (k.y - m.y) <= h2;
    if (!near) out.push_back(m);
  }
  return out;
}

std::vector<float> blobs(uint64_t seed, const std::vector<cv::Point2f>& centres, int per, float sigma) {
  Rng rng(seed);
  std::vector<float> xy;
  for (const auto& c : centres)
    for (int i = 0; i < per; ++i) {
      xy.push_back(c.x + sigma * static_cast<float>(rng.normal()));
      xy.push_back(c.y + sigma * static_cast<float>(rng.normal()));
    }
  for (int i = 0; i < 30; ++i) {  // scattered noise
    xy.push_back(static_cast<float>(rng.uniform(0, 1024)));
    xy.push_back(static_cast<float>(rng.uniform(0, 256)));
  }
  return xy;
}

TEST(MeanShift, GridMatchesBruteForce) {
  const std::vector<cv::Point2f> c = {{100, 100}, {160, 110}, {500, 60}, {900, 200}, {520, 80}};
  for (uint64_t seed = 1; seed <= 4; ++seed)
    for (auto kernel : {MeanShiftKernel::Flat, MeanShiftKernel::Gaussian})
      for (bool bins : {true, false}) {
        MeanShiftParams p;
        p.kernel = kernel;
        p.bin_seeding = bins;
        const auto xy = blobs(seed, c, 50, 10);
        MeanShift ms(p);
        std::vector<Mode> got;
        ms.fit(xy.data(), static_cast<int>(xy.size() / 2), got);
        const auto ref = reference_mean_shift(xy, p);
        ASSERT_EQ(got.size(), ref.size()) << seed;
        for (size_t i = 0; i < ref.size(); ++i) {
          EXPECT_NEAR(got[i].x, ref[i].x, 1e-3f);
          EXPECT_NEAR(got[i].y, ref[i].y, 1e-3f);
          EXPECT_EQ(got[i].support, ref[i].support);
        }
      }
}

TEST(MeanShift, FindsBlobCentres) {
  const std::vector<cv::Point2f> c = {{100, 100}, {400, 50}, {800, 200}};
  const auto xy = blobs(9, c, 100, 6);
  MeanShift ms;
  std::vector<Mode> modes;
  ms.fit(xy.data(), static_cast<int>(xy.size() / 2), modes);
  ASSERT_GE(modes.size(), 3u);
  for (int i = 0; i < 3; ++i) {  // the three strongest are the blobs
    bool hit = false;
    for (const auto& cc : c) hit = hit || std::hypot(modes[static_cast<size_t>(i)].x - cc.x, modes[static_cast<size_t>(i)].y - cc.y) < 3;
    EXPECT_TRUE(hit) << modes[static_cast<size_t>(i)].x << "," << modes[static_cast<size_t>(i)].y;
  }
}

TEST(ObjectClusterer, PerClassAndOtherRule) {
  // classes: 0 runner, 1 crate, 2 other
  std::vector<SampledPoint> s;
  Rng rng(4);
  auto add = [&](float x, float y, int cls, int n) {
    for (int i = 0; i < n; ++i)
      s.push_back({x + 5 * static_cast<float>(rng.normal()), y + 5 * static_cast<float>(rng.normal()), 0, cls, 0.9f});
  };
  add(100, 100, 0, 40);  // a runner
  add(100, 100, 2, 10);  //   with some "other" votes around it
  add(600, 150, 1, 30);  // a crate
  add(300, 50, 1, 10);   // crate votes drowned in "other": ignored
  add(300, 50, 2, 40);
  ClusterParams majority;
  majority.max_other_share = 0.5f;  // the paper's rule (the default is looser, see cluster.h)
  ObjectClusterer oc(majority);
  std::vector<Detection> d;
  oc.cluster(s, 3, 2, d);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].class_id, 0);
  EXPECT_NEAR(d[0].x, 100, 3);
  EXPECT_NEAR(d[0].y, 100, 3);
  EXPECT_GT(d[0].confidence, 0.7f);
  EXPECT_EQ(d[1].class_id, 1);
  EXPECT_NEAR(d[1].x, 600, 3);
  EXPECT_EQ(d[1].votes, 30);

  // The default share (0.9) keeps the drowned crate (80% other around it); a
  // vote floor above its 10 votes drops it again.
  ObjectClusterer loose;
  loose.cluster(s, 3, 2, d);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NEAR(d[2].x, 300, 4);
  ClusterParams floor10;
  floor10.min_votes = 11;
  ObjectClusterer floored(floor10);
  floored.cluster(s, 3, 2, d);
  EXPECT_EQ(d.size(), 2u);
}

TEST(ObjectClusterer, SplitsTwoObjectsSideBySideButNotOne) {
  // classes: 0 runner, 1 crate, 2 other. Crate votes fall uniformly inside each
  // 30x22 box, as the CNN gives them; two boxes side by side are one mode at h = 20.
  Rng rng(9);
  auto crate = [&](std::vector<SampledPoint>& s, float cx, float cy, int n) {
    for (int i = 0; i < n; ++i)
      s.push_back({cx + static_cast<float>(rng.uniform(-15, 15)), cy + static_cast<float>(rng.uniform(-11, 11)), 0, 1, 0.9f});
  };
  ClusterParams merged_params;
  ObjectClusterer merged(merged_params);
  ClusterParams split_params;
  split_params.split_width_px = {0, 30, 0};
  ObjectClusterer split(split_params);
  std::vector<Detection> d;
  int merged_pairs = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const float x = 200 + 20.0f * static_cast<float>(trial), y = 120;
    std::vector<SampledPoint> pair, one, far;
    crate(pair, x, y, 60);
    crate(pair, x + 30, y, 60);
    merged.cluster(pair, 3, 2, d);
    merged_pairs += d.size() == 1;
    split.cluster(pair, 3, 2, d);
    ASSERT_EQ(d.size(), 2u) << "trial " << trial;
    std::sort(d.begin(), d.end(), [](const Detection& a, const Detection& b) { return a.x < b.x; });
    EXPECT_NEAR(d[0].x, x, 5) << "trial " << trial;  // each inside its own box
    EXPECT_NEAR(d[1].x, x + 30, 5) << "trial " << trial;
    EXPECT_NEAR(d[0].y, y, 4);
    EXPECT_GE(std::min(d[0].votes, d[1].votes), 20);
    // One crate, however many votes, stays one detection.
    crate(one, x, y, 120);
    split.cluster(one, 3, 2, d);
    ASSERT_EQ(d.size(), 1u) << "trial " << trial;
    EXPECT_NEAR(d[0].x, x, 4);
    // Two crates far apart are two modes anyway, and neither is split again.
    crate(far, x, y, 60);
    crate(far, x + 200, y, 60);
    split.cluster(far, 3, 2, d);
    EXPECT_EQ(d.size(), 2u) << "trial " << trial;
  }
  EXPECT_GE(merged_pairs, 10) << "without a split width most pairs are one mode";
  // A class without a width (the runner, class 0) is never split.
  std::vector<SampledPoint> runners;
  crate(runners, 300, 100, 60);
  crate(runners, 330, 100, 60);
  for (auto& p : runners) p.class_id = 0;
  split.cluster(runners, 3, 2, d);
  EXPECT_EQ(d.size(), 1u);
}

}  // namespace
}  // namespace star::vision
