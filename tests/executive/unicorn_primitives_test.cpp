// The curved-platform primitives (executive/unicorn_primitives.cpp,
// curve_platforms.h) on hand-made blackboards: surfaces chained from
// segments, the scroll from the surfaces' ends, the flight predictor on the
// jump model, and the predicates the unicorn CP branches on.
#include <gtest/gtest.h>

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
