#include <gtest/gtest.h>

#include "agent/key_events.h"

namespace star::agent {
namespace {

TEST(KeyEvents, APlannedPressIsOneTimedPress) {
  KeyEventConverter c;
  AgentDecision d;
  c.convert(KeySet::of(Key::Jump), true, Key::Jump, 0.12, 1.0, d);
  ASSERT_EQ(d.n_events, 2);
  EXPECT_EQ(d.events[0].key, Key::Jump);
  EXPECT_TRUE(d.events[0].down);
  EXPECT_EQ(d.events[0].delay_s, 0);
  EXPECT_FALSE(d.events[1].down);
  EXPECT_DOUBLE_EQ(d.events[1].delay_s, 0.12);
  // While the press runs the vTE still holds the key: no more events.
  AgentDecision d2;
  c.convert(KeySet::of(Key::Jump), false, Key::Jump, 0, 1.05, d2);
  EXPECT_EQ(d2.n_events, 0);
  EXPECT_TRUE(c.held().has(Key::Jump));
  // After it, the key is up without another event.
  AgentDecision d3;
  c.convert(KeySet{}, false, Key::Jump, 0, 1.13, d3);
  EXPECT_EQ(d3.n_events, 0);
  EXPECT_FALSE(c.held().has(Key::Jump));
}

TEST(KeyEvents, UntimedHoldsAreDownAndUpOnChange) {
  KeyEventConverter c;
  AgentDecision d;
  c.convert(KeySet::of(Key::Dash), false, Key::Jump, 0, 0.0, d);
  ASSERT_EQ(d.n_events, 1);
  EXPECT_EQ(d.events[0].key, Key::Dash);
  EXPECT_TRUE(d.events[0].down);
  AgentDecision same;
  c.convert(KeySet::of(Key::Dash), false, Key::Jump, 0, 0.1, same);
  EXPECT_EQ(same.n_events, 0);
  AgentDecision up;
  c.convert(KeySet{}, false, Key::Jump, 0, 0.2, up);
  ASSERT_EQ(up.n_events, 1);
  EXPECT_EQ(up.events[0].key, Key::Dash);
  EXPECT_FALSE(up.events[0].down);
}

TEST(KeyEvents, ANewPressDuringAPressReleasesFirst) {
  KeyEventConverter c;
  AgentDecision d;
  c.convert(KeySet::of(Key::Jump), true, Key::Jump, 0.3, 1.0, d);
  AgentDecision d2;
  c.convert(KeySet::of(Key::Jump), true, Key::Jump, 0.2, 1.1, d2);
  ASSERT_EQ(d2.n_events, 3);
  EXPECT_FALSE(d2.events[0].down);
  EXPECT_TRUE(d2.events[1].down);
  EXPECT_FALSE(d2.events[2].down);
  EXPECT_DOUBLE_EQ(d2.events[2].delay_s, 0.2);
  c.reset();
  EXPECT_FALSE(c.held().has(Key::Jump));
}

}  // namespace
}  // namespace star::agent
