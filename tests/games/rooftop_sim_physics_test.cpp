// The runner physics against the fact sheet's numbers.
#include <gtest/gtest.h>

#include "games/rooftop/physics.h"

namespace star::rooftop::physics {
namespace {

TEST(RooftopPhysics, JumpLimitGrowsWithSpeedUpToTheCap) {
  EXPECT_DOUBLE_EQ(jump_limit(100), 0.05);
  EXPECT_DOUBLE_EQ(jump_limit(400), 0.2);
  EXPECT_DOUBLE_EQ(jump_limit(700), 0.35);
  EXPECT_DOUBLE_EQ(jump_limit(800), 0.35);
}

TEST(RooftopPhysics, AccelerationSteps) {
  EXPECT_EQ(acceleration(100), 30);
  EXPECT_EQ(acceleration(300), 20);
  EXPECT_EQ(acceleration(500), 10);
  EXPECT_EQ(acceleration(700), 4);
}

// The sheet's 134 px ignores gravity during the hold ticks (Flixel applies
// half of it before each position step), so the tick-exact rise is ~127 px.
TEST(RooftopPhysics, FullHoldApexIsAbout134px) {
  EXPECT_NEAR(apex_height(800, 1.0), 134, 8);
  // Holding longer than the limit changes nothing; a tap is far lower.
  EXPECT_DOUBLE_EQ(apex_height(800, 0.5), apex_height(800, 1.0));
  EXPECT_LT(apex_height(800, kDt), 30);
  EXPECT_GT(apex_height(800, kDt), 10);
}

// Reference: Euler steps of the same rules written out plainly, compared
// with the half-before/half-after integration of runner_tick.
TEST(RooftopPhysics, HalfAndHalfIntegrationMatchesTheExactParabola) {
  Body b;
  b.vx = 0;
  b.vy = -200;
  b.max_vy = 10000;
  double y = 0;
  for (int t = 1; t <= 30; ++t) {
    b.alive = true;
    runner_tick(b, false, nullptr, 0);
    double time = t * kDt;
    y = -200 * time + 0.5 * kGravity * time * time;  // exact for constant acceleration
    EXPECT_NEAR(b.y, y, 1e-9);
  }
}

TEST(RooftopPhysics, TerminalFallSpeed) {
  Body b;
  for (int t = 0; t < 120; ++t) runner_tick(b, false, nullptr, 0);
  EXPECT_DOUBLE_EQ(b.vy, kMaxFallVy);
}

TEST(RooftopPhysics, ReachGrowsWithHoldAndDrop) {
  EXPECT_LT(jump_reach(600, kDt, 0), jump_reach(600, 0.2, 0));
  EXPECT_LT(jump_reach(600, 0.2, 0), jump_reach(600, 0.2, 80));
  EXPECT_LT(jump_reach(600, 0.35, -200), 0);  // never that high
  EXPECT_GT(max_reach(800, 0), 800);          // about a second in the air at full speed
}

TEST(RooftopPhysics, LandingAndWallContacts) {
  Block floor{0, 100, 1000, 400, false, 0};
  Body b;
  b.x = 10;
  b.y = 100 - kHitH - 0.1;
  b.vx = 100;
  EXPECT_EQ(runner_tick(b, false, &floor, 1), Contact::Landed);
  EXPECT_TRUE(b.on_floor);
  EXPECT_DOUBLE_EQ(b.y, 100 - kHitH);
  Block wall{30, 50, 1000, 400, false, 0};
  Body c;
  c.x = 30 - kHitW - 0.5;
  c.y = 60;
  c.vx = 300;
  EXPECT_EQ(runner_tick(c, false, &wall, 1), Contact::Wall);
  EXPECT_DOUBLE_EQ(c.x, 30 - kHitW);
  EXPECT_EQ(c.vx, 0);
  EXPECT_FALSE(c.alive);
}

}  // namespace
}  // namespace star::rooftop::physics
