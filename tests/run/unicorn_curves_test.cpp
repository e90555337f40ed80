// Curve tracing (vision/curves) on rendered `unicorn` frames against the
// truth platform tops: the mean vertical error in frame px and the share of
// the true tops' columns that a traced top covers. Frames from oracle play
// over several seeds, so arches, ramps, step-ups, ledges and pillars, stars,
// the unicorn and explosions all appear.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "games/ground_truth.h"
#include "games/unicorn/unicorn.h"
#include "run/unicorn_oracle.h"
#include "vision/curves.h"

namespace star::run {
namespace {

TEST(UnicornCurves, TracedTopsMatchTheTruthSurfaces) {
  unicorn::Unicorn g;
  vision::CurveTracer tracer;
  std::vector<vision::TracedCurve> curves;
  RgbImage img(g.frame_width(), g.frame_height());
  GroundTruth t;
  double err_sum = 0;
  int64_t err_n = 0, cols = 0, covered = 0;
  int frames = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    UnicornOracle o;
    g.reset(seed);
    o.reset();
    for (int f = 0; f < 60 * 90 && !g.over(); ++f) {
      g.truth(t);
      g.step(o.act(t, f / 60.0));
      if (f % 90 != 45 || g.world().dead) continue;
      g.truth(t);
      g.render(img.view());
      tracer.trace(img.view(), curves);
      ++frames;
      for (const TruthSurface& s : t.surfaces) {
        for (size_t i = 0; i + 1 < s.top.size(); ++i) {
          const auto [xa, ya] = s.top[i];
          const auto [xb, yb] = s.top[i + 1];
          for (double x = std::ceil(xa / 4) * 4; x < xb; x += 4) {
            const double yt = ya + (x - xa) / std::max(1e-9, xb - xa) * (yb - ya);
            if (yt < 40 || yt >= 512) continue;  // under the HUD or below the frame
            ++cols;
            double best = 1e9;
            for (const auto& c : curves) {
              float y;
              if (c.top_at(static_cast<float>(x), &y)) best = std::min(best, std::abs(y - yt));
            }
            if (best > 40) continue;  // another shape's top (a ledge above), not this one
            ++covered;
            err_sum += best;
            ++err_n;
          }
        }
      }
    }
  }
  ASSERT_GT(frames, 100);
  const double mean = err_sum / std::max<int64_t>(1, err_n), share = static_cast<double>(covered) / std::max<int64_t>(1, cols);
  std::printf("curve tracing on %d unicorn frames: mean |dy| %.2f px over %.1f%% of the true top columns\n", frames, mean,
              100 * share);
  EXPECT_LT(mean, 8.0);
  EXPECT_GT(share, 0.85);
}

}  // namespace
}  // namespace star::run
