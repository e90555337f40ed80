// The unicorn's scroll speed from shifts measured on the curve tracer's 8 px
// grid: a true shift of 92 px over 0.15 s (613 px/s) is seen as 88 or 96 px
// (the ends jump a cell at a time), half the time each. The window's median
// snaps to one of them (587 or 640 px/s); the mean of its middle half keeps
// the mix.
#include <gtest/gtest.h>

#include <cmath>

#include "executive/external.h"

namespace star::executive {
namespace {

void feed(SpeedEstimator& s) {
  for (int i = 0; i < 40; ++i) s.push(i % 2 == 1 ? -96.0f : -88.0f, 0.15);
  s.push(-300.0f, 0.15);  // a wrong pairing of ends
}

TEST(UnicornSpeed, MiddleShareMeanKeepsTheMixOfGridShifts) {
  SpeedEstimator median;
  median.init(15);
  feed(median);
  EXPECT_NEAR(median.speed_px_s(), 96 / 0.15, 1e-6);  // 27 px/s fast
  SpeedEstimator mid;
  mid.init(15);
  mid.middle_share = 0.5;
  feed(mid);
  // Of the last 15 (seven of 96, seven of 88, the bad 300), the middle 9 hold
  // four of 88 and five of 96: 92.4 px, 616 px/s; the bad vote is dropped.
  EXPECT_NEAR(mid.speed_px_s(), (4 * 88.0 + 5 * 96.0) / 9 / 0.15, 1e-6);
  EXPECT_LT(std::abs(mid.speed_px_s() - 92 / 0.15), 5);
}

TEST(UnicornSpeed, MiddleShareOfOneIsTheMean) {
  SpeedEstimator s;
  s.init(4);
  s.middle_share = 1;
  for (float dx : {-10.0f, -11.0f, -12.0f, -15.0f}) s.push(dx, 0.1);
  EXPECT_NEAR(s.speed_px_s(), 120, 1e-6);
}

}  // namespace
}  // namespace star::executive
