// The camera's pull predicted from the agent's own push (CameraPull), against
// a reference camera written out here tick by tick: the body runs ahead at
// the push's extra speed while it lasts, and each tick the camera closes
// 1 - e^{-k dt} of the gap to its home. The scroll beyond the running speed
// is what the camera moved to close the gap.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "executive/camera_pull.h"

namespace star::executive {
namespace {

constexpr double kDt = 1.0 / 60, kK = 4, kPush = 500;

struct Reference {
  double offset = 0;                // the body ahead of home, px
  std::vector<double> moved, off;   // per tick: the camera's catch-up, px; the offset after it
  void tick(bool pushing) {
    const double ahead = offset + (pushing ? kPush * kDt : 0);
    const double catch_up = ahead * (1 - std::exp(-kK * kDt));
    offset = ahead - catch_up;
    moved.push_back(catch_up);
    off.push_back(offset);
  }
};

TEST(CameraPull, MatchesTheSpringCameraTickByTick) {
  // A push from tick 10 to tick 31 (0.35 s), then the spring back.
  const double on = 10 * kDt, off = 31 * kDt;
  Reference ref;
  CameraPull pull;
  pull.step(0, kK, kPush, on, off);
  for (int i = 1; i <= 90; ++i) {
    ref.tick(i > 10 && i <= 31);
    pull.step(i * kDt, kK, kPush, on, off);
    ASSERT_NEAR(pull.offset_px(), ref.off.back(), 1e-9) << "tick " << i;
    ASSERT_NEAR(pull.pull_px_s(), ref.moved.back() / kDt, 1e-7) << "tick " << i;
    if (i == 36) {
      // Over the 9 ticks up to this one: the sum of the reference's catch-ups.
      double sum = 0, mean = 0;
      for (int j = 28; j <= 36; ++j) {
        sum += ref.moved[static_cast<size_t>(j - 1)];
        mean += ref.off[static_cast<size_t>(j - 1)] / 9;
      }
      EXPECT_NEAR(pull.moved_px(27 * kDt, 36 * kDt), sum, 1e-9);
      EXPECT_NEAR(pull.mean_offset_px(27 * kDt, 36 * kDt), mean, 1e-9);
    }
  }
  // 32 frames are kept: tick 36 is long gone.
  EXPECT_EQ(pull.moved_px(27 * kDt, 36 * kDt), 0);
  // At the push's end the camera scrolls the world 377 px/s faster (0.75 of the push).
  EXPECT_NEAR(ref.moved[30] / kDt, 377, 1);
}

TEST(CameraPull, APushOverPartOfAFrameCountsOnlyThatPart) {
  CameraPull whole, part;
  whole.step(0, kK, kPush, 0, 0.1);
  part.step(0, kK, kPush, 0.05, 0.1);
  whole.step(0.1, kK, kPush, 0, 0.1);
  part.step(0.1, kK, kPush, 0.05, 0.1);
  // Half the push's distance, decayed alike: half the offset.
  EXPECT_NEAR(part.offset_px(), whole.offset_px() / 2, 1e-9);
  EXPECT_GT(whole.offset_px(), 0);
}

TEST(CameraPull, WithoutAPushNothingMovesAndResetForgets) {
  CameraPull p;
  for (int i = 0; i < 5; ++i) p.step(i * kDt, kK, kPush, -1, -1);
  EXPECT_EQ(p.offset_px(), 0);
  EXPECT_EQ(p.pull_px_s(), 0);
  EXPECT_EQ(p.moved_px(0, 4 * kDt), 0);
  for (int i = 5; i < 30; ++i) p.step(i * kDt, kK, kPush, 5 * kDt, 20 * kDt);
  EXPECT_GT(p.offset_px(), 10);
  EXPECT_GT(p.moved_px(5 * kDt, 29 * kDt), 10);
  p.reset();
  EXPECT_EQ(p.offset_px(), 0);
  EXPECT_EQ(p.moved_px(5 * kDt, 29 * kDt), 0);  // the ring is empty
}

TEST(CameraPull, ACancelledPushDropsTheOffsetButKeepsWhatItMoved) {
  CameraPull p;
  for (int i = 0; i <= 12; ++i) p.step(i * kDt, kK, kPush, 0, 0.35);
  const double moved = p.moved_px(0, 12 * kDt);
  ASSERT_GT(p.offset_px(), 18);
  p.cancel();  // the player does not show it: the key went nowhere
  EXPECT_EQ(p.offset_px(), 0);
  EXPECT_NEAR(p.moved_px(0, 12 * kDt), moved, 1e-12);
  // The rest of that push is ignored; the next one counts.
  p.step(13 * kDt, kK, kPush, 0, 0.35);
  EXPECT_EQ(p.offset_px(), 0);
  p.step(14 * kDt, kK, kPush, 13 * kDt, 0.6);
  EXPECT_NEAR(p.offset_px(), kPush * kDt * std::exp(-kK * kDt), 1e-9);
}

}  // namespace
}  // namespace star::executive
