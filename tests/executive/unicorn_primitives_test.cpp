// The curved-platform primitives (executive/unicorn_primitives.cpp,
// curve_platforms.h) on hand-made blackboards: surfaces chained from
// segments, the scroll from the surfaces' ends, the flight predictor on the
// jump model, and the predicates the unicorn CP branches on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "executive/context.h"
#include "executive/curve_platforms.h"
#include "executive/primitive_sets.h"
#include "executive/program.h"
#include "executive/vte.h"
#include "primitive_fixture.h"

namespace star::executive {
namespace {

using vision::LineSegment;

// The shape of the learned unicorn model (data/models/unicorn/jump_model.json), at zoom 1.
JumpModel unicorn_like_model() {
  JumpModel m;
  m.game = "unicorn";
  m.gravity_px_s2 = 2200;
  m.rise_px_s = m.early_rise_px_s = 520;
  m.release_px_s = 500;
  m.max_fall_px_s = 950;
  m.press_cap_s = 0.3;
  m.tick_s = 1.0 / 60;
  return m;
}

// A flat platform [x0, x1] at height y, as the tracer gives it: a chain of 40 px segments.
void platform(std::vector<LineSegment>& lines, float x0, float x1, float y) {
  for (float x = x0; x < x1; x += 40) lines.push_back({x, y, std::min(x + 40, x1), y});
}

TEST(CurvePlatforms, ChainsSegmentsThatShareAPoint) {
  std::vector<LineSegment> lines;
  platform(lines, 0, 200, 300);
  platform(lines, 260, 512, 280);
  lines.push_back({400, 100, 420, 100});  // a short blob: not a platform
  SurfaceSet set;
  chain_surfaces(lines, SurfaceDef{}, set);
  ASSERT_EQ(set.n, 2);
  EXPECT_FLOAT_EQ(set.s[0].x0(), 0);
  EXPECT_FLOAT_EQ(set.s[0].x1(), 200);
  EXPECT_FLOAT_EQ(set.s[1].x0(), 260);
  float y = 0;
  ASSERT_TRUE(set.s[1].y_at(300, &y));
  EXPECT_FLOAT_EQ(y, 280);
  EXPECT_FALSE(set.s[0].y_at(230, &y));
  EXPECT_EQ(surface_below(set, 100, 290, 4), 0);
  EXPECT_EQ(surface_below(set, 230, 290, 4), -1);
}

TEST(CurvePlatforms, ASteepSegmentIsAWallBetweenTwoSurfaces) {
  // A step-up: flat, a 40 px rise over 10 px, flat again higher.
  std::vector<LineSegment> lines = {{0, 300, 100, 300}, {100, 300, 110, 260}, {110, 260, 300, 260}};
  SurfaceSet set;
  chain_surfaces(lines, SurfaceDef{}, set);
  ASSERT_EQ(set.n, 2);
  EXPECT_FLOAT_EQ(set.s[0].x1(), 100);
  EXPECT_FLOAT_EQ(set.s[1].x0(), 110);
}

TEST(CurvePlatforms, EndsShiftFindsTheScrollAndIgnoresStillBlobs) {
  std::vector<LineSegment> prev, cur;
  platform(prev, 0, 230, 300);
  platform(prev, 330, 512, 280);
  platform(cur, 0, 206, 302);   // moved 24 px left, the camera 2 px up
  platform(cur, 306, 512, 282);
  // The score in the corner, the same in both frames.
  prev.push_back({8, 8, 64, 8});
  cur.push_back({8, 8, 64, 8});
  std::vector<float> scratch;
  ProfileShift v = ends_shift(cur, prev, 512, 4, 80, 40, scratch);
  ASSERT_TRUE(v.valid);
  EXPECT_NEAR(v.dx, -24, 1.01);
  // Without the lower bound the still score (and nothing else) would decide when no end moves.
  std::vector<LineSegment> still = {{8, 8, 64, 8}};
  EXPECT_FALSE(ends_shift(still, still, 512, 4, 80, 40, scratch).valid);
}

TEST(CurvePlatforms, ReleaseOverAGapLandsHoldingFloatsAndTooFarFalls) {
  const JumpModel jm = unicorn_like_model();
  const FlightModel m = flight_model(jm, 450, 70, 1.6);
  EXPECT_DOUBLE_EQ(m.gravity, 2200);  // no zoom without a learned height_vs_speed
  std::vector<LineSegment> lines;
  platform(lines, 300, 512, 300);
  SurfaceSet set;
  chain_surfaces(lines, SurfaceDef{}, set);
  FlightQuery q;
  q.x = 110;
  q.feet_y = 60;   // 240 px above the next platform, 190 px before it
  q.speed_px_s = 450;
  q.vy = 70;       // floating
  q.press_t = 0.8;
  q.hold = false;
  Landing l = predict_flight(m, q, set);
  EXPECT_EQ(l.kind, Landing::Kind::Lands);
  EXPECT_EQ(l.surface, 0);
  EXPECT_GE(l.x, 300);
  // Released low and far: it drops into the gap (down past the frame, or into the platform's side).
  q.x = 0;
  q.feet_y = 280;
  EXPECT_NE(predict_flight(m, q, set).kind, Landing::Kind::Lands);
  // With no platform at all it falls out of the frame.
  SurfaceSet none;
  EXPECT_EQ(predict_flight(m, q, none).kind, Landing::Kind::Falls);
  // Held on, the float carries it on (it is still in the air when it leaves the frame, or lands).
  q.hold = true;
  q.feet_y = 240;
  const Landing h = predict_flight(m, q, set);
  EXPECT_TRUE(h.kind == Landing::Kind::Lands || h.kind == Landing::Kind::Unknown);
  // Below the platform's top when it arrives: into its side.
  q.hold = false;
  q.x = 200;
  q.feet_y = 320;
  q.vy = 0;
  q.press_t = -1;
  EXPECT_EQ(predict_flight(m, q, set).kind, Landing::Kind::Wall);
}

class UnicornPrimitives : public testing::PrimitiveFixture {
 protected:
  void SetUp() override { init("unicorn", 512, 512, unicorn_like_model()); }
  // The scene the external functions would leave: the player at (110, y), the world scrolling at v.
  void scene(float y, double v) {
    auto& sc = mem_.notepad.scene;
    sc.runner_known = sc.runner_detected = true;
    sc.runner_x = 110;
    sc.runner_y = y;
    sc.speed_valid = true;
    sc.speed_px_s = v;
  }
};

TEST_F(UnicornPrimitives, EdgeAheadOnlyNearThePlatformsEnd) {
  // Feet at 266 + 34 = 300, on a platform that ends at x = 420.
  scene(266, 450);
  platform(mem_.blackboard.lines, 0, 420, 300);
  ExecutionContext c = ctx(1.0);
  EXPECT_FALSE(pred("edge_ahead", c));  // 290 px away: 0.6 s at 450 px/s
  mem_.blackboard.lines.clear();
  platform(mem_.blackboard.lines, 0, 180, 300);
  EXPECT_TRUE(pred("edge_ahead", c));   // 70 px: the back leaves the end within the lead
  // The same end continued by a platform just after it at about the height: no edge.
  platform(mem_.blackboard.lines, 186, 512, 304);
  EXPECT_FALSE(pred("edge_ahead", c));
}

TEST_F(UnicornPrimitives, AWallAheadIsAnEdgeEarlierTheHigherItIs) {
  scene(266, 450);
  // A step-up 60 px high starting 90 px ahead of the front (the rise to clear it takes 0.12 s).
  mem_.blackboard.lines = {{0, 300, 220, 300}, {220, 300, 230, 240}, {230, 240, 512, 240}};
  ExecutionContext c = ctx(1.0);
  EXPECT_TRUE(pred("edge_ahead", c));
  // Farther away, it is not yet time.
  mem_.blackboard.lines = {{0, 300, 440, 300}, {440, 300, 450, 240}, {450, 240, 512, 240}};
  EXPECT_FALSE(pred("edge_ahead", c));
}

TEST_F(UnicornPrimitives, HoldReleaseAndAirJumpKeys) {
  scene(266, 450);
  platform(mem_.blackboard.lines, 0, 512, 300);
  ExecutionContext c = ctx(2.0);
  ASSERT_TRUE(act("curve_external_functions", c).is_ok());
  EXPECT_TRUE(pred("on_ground", c));
  ASSERT_TRUE(act("hold_jump", c).is_ok());
  EXPECT_TRUE(mem_.notepad.key.down);
  EXPECT_EQ(mem_.notepad.key.key, Key::Jump);
  EXPECT_GE(mem_.notepad.key.release_at_s - 2.0, 1.5);  // a hold, not a 350 ms press
  EXPECT_FALSE(pred("on_ground", c));
  EXPECT_TRUE(pred("jumps_left", c));
  // The air jump: the key goes up first, then down again on the next frame, and no press is left.
  ASSERT_TRUE(act("air_jump", c).is_ok());
  EXPECT_FALSE(mem_.notepad.key.down);
  ExecutionContext c2 = ctx(2.1);
  ASSERT_TRUE(act("air_jump", c2).is_ok());
  EXPECT_TRUE(mem_.notepad.key.down);
  EXPECT_FALSE(pred("jumps_left", c2));
  ASSERT_TRUE(act("release_jump", c2).is_ok());
  EXPECT_FALSE(mem_.notepad.key.down);
}

TEST_F(UnicornPrimitives, ReleaseLandsOnlyOnceTheNextPlatformIsReachable) {
  ExecutionContext c = ctx(3.0);
  // Floating 120 px above the take-off height over a gap; nothing ahead yet.
  scene(146, 450);
  platform(mem_.blackboard.lines, 0, 60, 300);
  ASSERT_TRUE(act("hold_jump", c).is_ok());
  mem_.notepad.var(mem_.notepad.find("curve.press_t")).num = 2.2;  // pressed 0.8 s ago
  mem_.notepad.var(mem_.notepad.find("curve.vy")).num = 70;
  EXPECT_FALSE(pred("release_lands", c));
  EXPECT_FALSE(pred("surface_ahead", c));
  // The next platform appears 110 px ahead at the take-off height: releasing lands on it.
  platform(mem_.blackboard.lines, 220, 512, 300);
  EXPECT_TRUE(pred("surface_ahead", c));
  EXPECT_TRUE(pred("release_lands", c));
  EXPECT_FALSE(pred("hold_falls_short", c));
  // A platform far above: neither releasing nor floating reaches it.
  mem_.blackboard.lines.clear();
  platform(mem_.blackboard.lines, 0, 60, 300);
  platform(mem_.blackboard.lines, 240, 512, 150);
  EXPECT_FALSE(pred("release_lands", c));
  EXPECT_TRUE(pred("hold_falls_short", c));
}

TEST_F(UnicornPrimitives, TargetAheadAndDash) {
  scene(266, 450);
  memory::TrackedObject star;
  star.class_id = 1;
  star.x = 220;
  star.y = 270;
  star.seen = 3;
  mem_.notepad.objects = {star};
  ExecutionContext c = ctx(5.0);
  EXPECT_TRUE(pred("target_ahead", c, {Value::integer(1)}));
  EXPECT_FALSE(pred("target_ahead", c, {Value::integer(2)}));  // no fairy
  mem_.notepad.objects[0].y = 150;                              // far above: not in the way
  EXPECT_FALSE(pred("target_ahead", c, {Value::integer(1)}));
  EXPECT_TRUE(pred("dash_ready", c));
  ASSERT_TRUE(act("dash_now", c).is_ok());
  EXPECT_TRUE(mem_.notepad.key.down);
  EXPECT_EQ(mem_.notepad.key.key, Key::Dash);
  ExecutionContext c2 = ctx(5.5);
  EXPECT_FALSE(pred("dash_ready", c2));
  ExecutionContext c3 = ctx(6.1);
  EXPECT_TRUE(pred("dash_ready", c3));
}

TEST_F(UnicornPrimitives, ADashHoldsTheGroundUntilItEndsOrAPressEndsIt) {
  scene(266, 450);  // feet at 300, on the platform
  platform(mem_.blackboard.lines, 0, 512, 300);
  ExecutionContext c = ctx(2.0);
  ASSERT_TRUE(act("curve_external_functions", c).is_ok());
  ASSERT_TRUE(pred("on_ground", c));
  ASSERT_TRUE(act("dash_now", c).is_ok());
  EXPECT_TRUE(pred("dashing", c));
  // The dash sprite moves the detected centre 26 px up: feet off the top, but
  // the dash holds the altitude, so the player still runs on the ground.
  scene(240, 450);
  ExecutionContext c2 = ctx(2.2);
  ASSERT_TRUE(act("curve_external_functions", c2).is_ok());
  EXPECT_TRUE(pred("dashing", c2));
  EXPECT_TRUE(pred("on_ground", c2));
  // Once the dash is over (0.35 s), the same reading is off the ground.
  ExecutionContext c3 = ctx(2.5);
  EXPECT_FALSE(pred("dashing", c3));
  ASSERT_TRUE(act("curve_external_functions", c3).is_ok());
  EXPECT_FALSE(pred("on_ground", c3));
  // A jump press during a dash ends it (the game starts a rise instead).
  ExecutionContext c4 = ctx(4.0);
  ASSERT_TRUE(act("dash_now", c4).is_ok());
  ExecutionContext c5 = ctx(4.1);
  ASSERT_TRUE(pred("dashing", c5));
  ASSERT_TRUE(act("hold_jump", c5).is_ok());
  EXPECT_FALSE(pred("dashing", c5));
}

// The scroll speed from platform ends, frame by frame as the agent runs it:
// the blackboard's lines (platforms 150 px long every 256 px, scrolled left
// by x_px) and the unicorn (detected where the camera's pull the agent
// predicts has carried it ahead of its home at x = 110), recorded in tWM,
// then the external functions with `args`.
class UnicornScroll : public UnicornPrimitives {
 protected:
  ExecutionContext frame(double t, double x_px, const std::map<std::string, Value>& args) {
    auto& bb = mem_.blackboard;
    bb.time_s = t;
    bb.detections.clear();
    vision::Detection unicorn;
    unicorn.x = static_cast<float>(110 + mem_.external.pull.offset_px());
    unicorn.y = 266;
    unicorn.confidence = 1;
    unicorn.votes = 50;
    bb.detections.push_back(unicorn);
    bb.lines.clear();
    const double phase = std::fmod(x_px, 256.0);
    for (double x0 = -phase; x0 < 512; x0 += 256) {
      const float a = static_cast<float>(std::max(x0, 0.0)), b = static_cast<float>(std::min(x0 + 150, 512.0));
      if (b - a >= 40) platform(bb.lines, a, b, 300);
    }
    mem_.twm.push(bb);
    ExecutionContext c = ctx(t);
    EXPECT_TRUE(act("curve_external_functions", c, args).is_ok());
    return c;
  }
  std::map<std::string, Value> args_ = {{"min_speed_px_s", Value::number(390)},
                                        {"speed_frames", Value::integer(45)},
                                        {"camera_return_per_s", Value::number(4)},
                                        {"dash_push_px_s", Value::number(520)},
                                        {"start_speed_px_s", Value::number(420)},
                                        {"max_pull_share", Value::number(0.3)}};
};

TEST_F(UnicornScroll, AWishStartsAtItsStartSpeedUntilAShiftIsMeasured) {
  // No platform end has moved yet: the start speed, not "no speed".
  ExecutionContext c = frame(1.0, 0, args_);
  EXPECT_FALSE(mem_.external.speed.valid());
  EXPECT_TRUE(mem_.notepad.scene.speed_valid);
  EXPECT_DOUBLE_EQ(mem_.notepad.scene.speed_px_s, 420);
  // Without a start speed there is none until a shift.
  auto none = args_;
  none["start_speed_px_s"] = Value::number(0);
  mem_.twm.clear();
  frame(1.0, 0, none);
  EXPECT_FALSE(mem_.notepad.scene.speed_valid);
  // Once the ends have moved, the measured speed: 450 px/s.
  for (int i = 1; i <= 20; ++i) frame(1.0 + i / 60.0, 450.0 * i / 60, args_);
  EXPECT_TRUE(mem_.external.speed.valid());
  EXPECT_NEAR(mem_.notepad.scene.speed_px_s, 450, 15);
}

TEST_F(UnicornScroll, NoShiftCountsWhileTheDashsPullIsLarge) {
  // The world scrolls at 450 px/s plus the pull the agent's own dash predicts,
  // so every shift, less that pull, reads 450: with max_pull_share, those
  // under a pull over 0.3 of the running speed are not counted (a pull's
  // error would be theirs); without it, all are.
  auto count_in_dash = [&](double share) {
    mem_.twm.clear();
    mem_.external = ExternalState{};
    mem_.notepad.reset();
    auto a = args_;
    a["max_pull_share"] = Value::number(share);
    double t = 1.0, x = 0;
    for (int i = 0; i < 30; ++i, t += 1.0 / 60, x += 450.0 / 60) frame(t, x, a);
    const int before = mem_.external.speed.samples();
    EXPECT_GE(before, 15);
    ExecutionContext d = ctx(t);
    EXPECT_TRUE(act("dash_now", d).is_ok());
    int large = 0;
    for (int i = 0; i < 30; ++i, t += 1.0 / 60) {
      x += 450.0 / 60 + mem_.external.pull.pull_px_s() / 60;
      frame(t, x, a);
      large += mem_.external.pull.pull_px_s() > 0.3 * 450;
    }
    EXPECT_GE(large, 10);  // the dash's pull is over the share for a third of a second
    EXPECT_NEAR(mem_.external.speed.speed_px_s(), 450, 15);
    return mem_.external.speed.samples() - before;
  };
  const int with_share = count_in_dash(0.3), without = count_in_dash(0);
  // The shifts span 9 frames: those whose frames' mean pull is over the share
  // (6 of the 16 the dash leaves with a vote) are the ones dropped.
  EXPECT_GE(without - with_share, 5) << with_share << " counted with the share, " << without << " without";
}

TEST(UnicornProgram, LoadsAndValidates) {
  auto reg = make_registry("unicorn");
  ASSERT_TRUE(reg.is_ok());
  auto p = load_program_file(STAR_SOURCE_DIR "/data/programs/unicorn.yaml", reg.value());
  ASSERT_TRUE(p.is_ok()) << p.status().message();
  // The rooftop set lacks the curved-platform primitives: the same file is refused.
  auto roof = make_registry("rooftop");
  ASSERT_TRUE(roof.is_ok());
  EXPECT_FALSE(load_program_file(STAR_SOURCE_DIR "/data/programs/unicorn.yaml", roof.value()).is_ok());
}

}  // namespace
}  // namespace star::executive
