// The rooftop roof-end rules on hand-made scenes (the frames traced in pixel
// games, seeds 2006 and 2012, reduced to the lines that mattered).
#include <gtest/gtest.h>

#include <cmath>

#include "executive/roof_end.h"

using namespace star::executive;
namespace mem = star::memory;
using Line = star::vision::LineSegment;

namespace {
mem::PlatformEstimate roof(float x1, float x2, float y, bool past_right = false) {
  mem::PlatformEstimate p;
  p.found = true;
  p.edge = Line{x1, y, x2, y};
  p.extends_past_right = past_right;
  return p;
}
}  // namespace

// Seed 2006: the next roof's top ran on left into a skyline edge (x1 221
// against a true 236) and moved at the skyline's speed; its building's left
// wall crosses it at 236 and runs down.
TEST(RoofEnd, ALineThatRanOnIntoTheSkylineStartsAtTheWallCrossingIt) {
  const std::vector<Line> lines = {{221, 104, 1022, 104}, {241, 68, 241, 254}, {236, 81, 236, 254},
                                   {1, 127, 134, 127},    {742, 94, 872, 94}};
  std::vector<uint8_t> slower = {1, 0, 0, 0, 1};
  std::vector<Line> out;
  cut_at_left_walls(lines, slower, out);
  ASSERT_EQ(out.size(), lines.size());
  EXPECT_FLOAT_EQ(out[0].x1, 236);  // the leftmost wall crossing it
  EXPECT_FLOAT_EQ(out[0].y1, 104);
  EXPECT_EQ(slower[0], 0);          // a platform again
  EXPECT_FLOAT_EQ(out[4].x1, 742);  // no wall crosses it: still the skyline's
  EXPECT_EQ(slower[4], 1);
  EXPECT_FLOAT_EQ(out[3].x1, 1);    // not slower: untouched

  // A vertical edge that ends just below the line (a sign's post) is no wall;
  // one that starts below it does not cross it.
  const std::vector<Line> posts = {{221, 104, 1022, 104}, {236, 81, 236, 120}, {300, 112, 300, 254}};
  std::vector<uint8_t> s2 = {1, 0, 0};
  cut_at_left_walls(posts, s2, out);
  EXPECT_FLOAT_EQ(out[0].x1, 221);
  EXPECT_EQ(s2[0], 1);
}

// Seed 2012: 26 px before the roof's end its top (80 px left in view) was too
// short for the lines stage, and a skyline edge across the frame 15 px above
// the feet became "the roof": it ran off the right, so the runner never jumped.
TEST(RoofEnd, TheRoofUnderTheRunnerStaysUntilItsEndHasPassed) {
  mem::SceneEstimate s;
  s.runner_x = 54;
  const float feet = 127, dx = -11;
  const mem::PlatformEstimate before = roof(0, 91, 127);
  s.current = roof(17, 1022, 112, true);
  keep_current_roof(s, before, feet, dx);
  EXPECT_FALSE(s.current.found);  // refused: carried and walled instead

  s.current = roof(0, 79, 128);  // the same roof at its own height
  keep_current_roof(s, before, feet, dx);
  EXPECT_TRUE(s.current.found);

  s.current = roof(17, 1022, 112, true);  // the old roof's end has passed: a new one
  keep_current_roof(s, roof(0, 40, 127), feet, dx);
  EXPECT_TRUE(s.current.found);

  // Seed 2000: the last frame's roof was a wrong edge 26 px under the feet;
  // the real one, at the feet, must not be refused.
  s.current = roof(0, 250, 154);
  keep_current_roof(s, roof(0, 262, 180), 154, dx);
  EXPECT_TRUE(s.current.found);
}

// The end wall's top may lie above the roof (a skyline edge joins it there):
// a vertical edge crossing the roof's height near its end and running down
// is the end; one that starts well below the roof's height is not.
TEST(RoofEnd, AWallCrossingTheRoofsHeightNearItsEndIsTheEnd) {
  RoofEndDef def;
  mem::SceneEstimate s;
  s.runner_x = 54;
  s.current = roof(0, 90, 127);
  end_at_wall(s, s.current, {{78, 112, 78, 254}}, -11, def);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 78);

  s.current = roof(0, 90, 127);
  end_at_wall(s, s.current, {{80, 140, 80, 254}}, -11, def);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 90);

  // Unseen this frame: the last frame's roof is carried with the scroll and the wall sets its end.
  s.current = mem::PlatformEstimate{};
  end_at_wall(s, roof(0, 90, 127), {{75, 100, 75, 254}}, -11, def);
  ASSERT_TRUE(s.current.found);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 75);
}

// Seed 2007: on a collapsing roof, keep_current_roof refused an edge and the
// next roof, found past the refused edge, began before the kept roof's end
// (x1 238 against an end at 644): the runner "jumped a gap" in mid-roof.
TEST(RoofEnd, ANextRoofStartingBeforeTheCurrentEndIsDropped) {
  mem::SceneEstimate s;
  s.runner_x = 70;
  s.current = roof(0, 644, 167);
  s.next = roof(238, 1022, 139, true);
  next_past_end(s);
  EXPECT_FALSE(s.next.found);
  s.next = roof(640, 1022, 139, true);  // within the tolerance: a roof just past a narrow gap
  next_past_end(s);
  EXPECT_TRUE(s.next.found);
  s.current = roof(0, 1022, 167, true);  // the current runs off the right: nothing to compare
  s.next = roof(238, 1022, 139, true);
  next_past_end(s);
  EXPECT_TRUE(s.next.found);
}

// Seed 2008: the roof's top edge broke under the runner, and its piece at the
// feet (28..151) won over the unbroken edge of the band 6 px below: the roof
// "ended" at 151 instead of 841, and the runner jumped a gap that was not
// there. An end that jumps nearer is held where the scroll carries the last
// one until it persists, moving with the scroll.
TEST(RoofEnd, AnEndThatJumpsNearerIsHeldUntilItPersists) {
  RoofEndDef def;
  def.near_gate_px = 48;
  const float dx = -14;
  mem::SceneEstimate s;
  s.runner_x = 62;
  mem::PlatformEstimate before = roof(1, 855, 152);
  s.current = roof(28, 151, 153);
  gate_end(s, before, true, dx, def);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 841);  // held where the scroll carries the old end
  // The near end persists, moving with the scroll: after confirm_frames it is believed.
  float end = 151;
  for (int i = 0; i < def.confirm_frames; ++i) {
    before = s.current;
    end += dx;
    s.current = roof(28, end, 153);
    gate_end(s, before, true, dx, def);
  }
  EXPECT_FLOAT_EQ(s.current.edge.x2, end);
  // Off (near_gate_px 0), the near end is taken at once.
  RoofEndDef off;
  mem::SceneEstimate t;
  t.runner_x = 62;
  t.current = roof(28, 151, 153);
  gate_end(t, roof(1, 855, 152), true, dx, off);
  EXPECT_FLOAT_EQ(t.current.edge.x2, 151);
}

// Seed 2013, ticks 860-880 (fixed 16 ms): the roof's top edge ran on into a
// skyline top at its height, so its end read 40-60 px long and drifted
// (265, 258, 253, 247 while the scroll moved it 15 px a frame), and the gates,
// carrying a long reading, held it long: the runner ran off the roof at 66 px
// while its end "was" at 156. The end is held where the world carries the
// nearest reading two frames agree on, if the roof's wall is under it.
TEST(RoofEnd, TheEndIsHeldWhereTheWorldCarriesTheNearestReadingWithAWallUnderIt) {
  RoofEndDef def;
  def.hold_tol_px = 4;
  const float dx = -15, top = 127;
  mem::SceneEstimate s;
  s.runner_known = true;
  s.runner_x = 64;
  // The wall under the true end (190 now, 175 next frame).
  auto wall_at = [&](float x) { return std::vector<Line>{{x, top + 2, x, top + 120}, {1, top, 1022, top}}; };
  s.current = roof(1, 206, top);
  hold_end_with_world(s, 206, top, wall_at(206), dx, def);  // one reading: nothing held yet
  EXPECT_TRUE(std::isnan(s.end_hold_x));
  s.current = roof(1, 300, top);  // the gates' long end
  hold_end_with_world(s, 190, top, wall_at(190), dx, def);  // 190 agrees with 206 carried (191)
  EXPECT_FLOAT_EQ(s.end_hold_x, 190);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 190);
  // Next frame the reading is long again (it drifts with the skyline): the hold, carried, stands.
  s.current = roof(1, 285, top);
  hold_end_with_world(s, 185, top, wall_at(175), dx, def);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 175);
  // A shorter end is taken only with a wall under it: a break in the top
  // edge where something stands on the roof moves with the world as well.
  s.current = roof(1, 160, top);
  hold_end_with_world(s, 100, top, {{1, top, 1022, top}}, dx, def);
  s.current = roof(1, 160, top);
  hold_end_with_world(s, 85, top, {{1, top, 1022, top}}, dx, def);
  EXPECT_FLOAT_EQ(s.end_hold_x, 145);
  EXPECT_FLOAT_EQ(s.current.edge.x2, 145);
  // A hold the runner has passed is a roof behind it: dropped.
  s.end_hold_x = 40;
  s.current = roof(1, 600, top);
  hold_end_with_world(s, 600, top, {}, dx, def);
  EXPECT_TRUE(std::isnan(s.end_hold_x));
  EXPECT_FLOAT_EQ(s.current.edge.x2, 600);
  // Off (hold_tol_px 0): untouched.
  mem::SceneEstimate t;
  t.current = roof(1, 300, top);
  hold_end_with_world(t, 190, top, wall_at(190), dx, RoofEndDef{});
  EXPECT_FLOAT_EQ(t.current.edge.x2, 300);
}

// Seed 5000, 31.7-32.3 s (fixed 16 ms): the playfield slowed from about 1,270
// to 900 px/s (a crate hit) while the tracked speed lagged; the held end,
// carried 20 px a frame while the true end moved 15, fell 40 px short of it
// and stayed there (the hold only takes nearer readings). A reading that
// moves steadily at 0.6-1.3 of the scroll carries the hold, and after three
// such frames moves it farther too; one that drifts at the skyline's 0.4 does not.
TEST(RoofEnd, AHoldFollowsAReadingThatMovesSteadilyWhenTheTrackedSpeedLags) {
  RoofEndDef def;
  def.hold_tol_px = 4;
  def.steady_min_share = 0.6f;
  const float top = 127, scroll = -20;  // the tracked speed's step; the world moves 15
  auto wall_at = [&](float x) { return std::vector<Line>{{x, top + 2, x, top + 120}}; };
  auto run = [&](float step, float share) {
    RoofEndDef d = def;
    d.steady_min_share = share;
    mem::SceneEstimate s;
    s.runner_known = true;
    s.runner_x = 62;
    s.end_hold_x = 560;  // held 40 px short of the true end
    float raw = 600 - step;
    s.end_read_x = raw;
    for (int i = 0; i < 6; ++i) {
      raw += step;
      s.current = roof(1, raw, top);
      hold_end_with_world(s, raw, top, wall_at(raw), scroll, d);
    }
    return std::pair<float, float>{s.current.edge.x2, raw};
  };
  auto [end, truth] = run(-15, 0.6f);
  EXPECT_FLOAT_EQ(end, truth);
  // Off: the hold is carried at the tracked speed and stays short.
  auto [end_off, truth_off] = run(-15, 0);
  EXPECT_LT(end_off, truth_off - 40);
  // A skyline edge's end at 0.4 of the scroll: not steady enough, the hold stands.
  auto [end_sky, raw_sky] = run(-8, 0.6f);
  EXPECT_LT(end_sky, raw_sky - 40);
}

TEST(RoofEnd, AFartherEndMovingSteadilyIsBelievedWhenTheTrackedSpeedLags) {
  const float scroll = -20;  // the tracked speed's step; the world (and the reading) moves 15
  // The end's reading, 40 px beyond the estimate, for confirm_frames + 1
  // frames: the end at the last one, and the reading then.
  auto run = [&](float share) {
    RoofEndDef def;
    def.steady_min_share = share;
    mem::SceneEstimate s;
    s.runner_x = 62;
    mem::PlatformEstimate before = roof(1, 560, 132);
    float raw = 600;
    s.current_end_seen = raw + 15;
    s.current_end_step = -15;
    for (int i = 0; i <= def.confirm_frames; ++i, raw -= 15) {
      s.current = roof(1, raw, 132);
      gate_end(s, before, true, scroll, def);
      before = s.current;
    }
    return std::pair<float, float>{s.current.edge.x2, raw + 15};
  };
  auto [end, raw] = run(0.6f);
  EXPECT_FLOAT_EQ(end, raw);
  // Without the rule the farther end is overruled each frame.
  auto [end_off, raw_off] = run(0);
  EXPECT_LT(end_off, raw_off - 30);
}

// Pixel agent, seed 1042 at 10.4 s: one frame read the roof's end at 142
// (a piece at another height: the near gate let it pass), and the far gate
// then held that phantom end against every true reading (636, 626, 614,
// 600, 588: the jitter of their steps, 2-3 px off the scroll, broke each
// confirmation) while the end hold, two frames and a wall agreeing, sat on
// the true end. The runner jumped at the phantom 80 px ahead, 500 px early.
// With trust_hold_px a reading at the hold passes the far gate.
TEST(RoofEnd, AnEndAtTheHoldIsBelievedOverAOneFrameMisreading) {
  const float dx = -12.75f;
  auto run = [&](float trust) {
    RoofEndDef def;
    def.near_gate_px = 48;
    def.trust_hold_px = trust;
    mem::SceneEstimate s;
    s.runner_x = 58;
    s.end_hold_x = 652.6f;  // the hold after the misreading's frame
    mem::PlatformEstimate before = roof(1, 142, 121);  // the misreading, believed
    const float readings[] = {636, 626, 614, 600, 588};
    for (float raw : readings) {
      s.current = roof(1, raw, 120);
      gate_end(s, before, true, dx, def);
      s.end_hold_x += dx;  // hold_end_with_world's carry (the readings agree with it)
      before = s.current;
    }
    return s.current.edge.x2;
  };
  EXPECT_LT(run(0), 100) << "without the rule the phantom end, carried by the scroll, stays";
  EXPECT_FLOAT_EQ(run(6), 588);
}

// perceive --player agent, seed 5000 tick 1024: the next roof's top ran on
// left into a skyline top at its height (x1 440 against a true 499), so the
// gap read 59 px too narrow. It starts at its building's wall.
TEST(RoofEnd, ANextRoofWithNoWallUnderItsStartStartsAtTheWallToItsRight) {
  const float top = 79;
  const std::vector<Line> lines = {{440, top, 1022, top}, {499, top + 1, 499, top + 150}, {600, top + 20, 600, top + 60}};
  auto start = [&](float x1, float max_px) {
    mem::SceneEstimate s;
    s.next = roof(x1, 1022, top, true);
    next_at_wall(s, lines, max_px);
    return s.next.edge.x1;
  };
  EXPECT_FLOAT_EQ(start(440, 80), 499);
  EXPECT_FLOAT_EQ(start(499, 80), 499);  // its own wall under its start: untouched
  // A wall farther than max_px, or a vertical that does not reach the top
  // (a window's edge), is not its start; 0 is off.
  EXPECT_FLOAT_EQ(start(400, 80), 400);
  EXPECT_FLOAT_EQ(start(560, 80), 560);
  EXPECT_FLOAT_EQ(start(440, 0), 440);
}

// A building taller than the view: its wall runs from the frame's top down.
TEST(RoofEnd, ATallWallAheadReachesTheFramesTop) {
  const std::vector<Line> lines = {{600, 0, 600, 255},  // a tall building's wall
                                   {400, 90, 400, 255}, // a wall under a roof at y 90
                                   {300, 0, 300, 20},   // too short
                                   {100, 104, 380, 104}};
  EXPECT_FLOAT_EQ(tall_wall_ahead(lines, 200, 1024, 4), 600);
  EXPECT_TRUE(std::isnan(tall_wall_ahead(lines, 610, 1024, 4)));
  EXPECT_FLOAT_EQ(tall_wall_ahead(lines, 200, 1024, 100), 400);  // the nearest that starts high enough
}

// A hallway's window rises from its floor's start; the ceiling is above the view.
TEST(RoofEnd, AHallwaysWindowRisesFromItsFloorsStart) {
  const std::vector<Line> lines = {{503, 0, 503, 102},   // the window, up out of the frame
                                   {500, 102, 500, 255}, // the wall below the floor
                                   {500, 102, 1023, 102}};
  EXPECT_FLOAT_EQ(window_above(lines, 500, 102), 0);
  EXPECT_TRUE(std::isnan(window_above(lines, 540, 102)));  // not at this start
  EXPECT_TRUE(std::isnan(window_above(lines, 500, 60)));   // not from this floor
}

// The hallway is remembered from the approach and the runner is in it from
// its start until its floor ends behind it.
TEST(RoofEnd, AHallwayIsRememberedFromTheApproachUntilItsFloorEnds) {
  mem::SceneEstimate s;
  s.runner_known = true;
  s.runner_x = 70;
  // One frame's ceiling over a next roof is no hallway (a skyline edge above it) ...
  s.current = roof(0, 300, 128);
  s.next = roof(536, 1023, 102, true);
  s.next.window_top_y = 0;  // the window up out of the frame: the ceiling is at least 102 px up
  track_hall(s, -18);
  s.next = roof(518, 1023, 102, true);
  track_hall(s, -18);
  s.next.window_top_y = std::nanf("");
  track_hall(s, -18);
  EXPECT_TRUE(std::isnan(s.hall_start_x));
  // ... three in a row at the same start are.
  for (float x1 : {536.0f, 518.0f, 500.0f}) {
    s.next = roof(x1, 1023, 102, true);
    s.next.window_top_y = 0;
    track_hall(s, -18);
  }
  EXPECT_FLOAT_EQ(s.hall_start_x, 500);
  EXPECT_FLOAT_EQ(s.hall_px, 102);
  EXPECT_FALSE(s.in_hall);
  // In the air over the gap: the old roof ends behind the runner, the hallway is still ahead.
  s.next = mem::PlatformEstimate{};
  s.current = roof(-100, 20, 128);
  for (int i = 0; i < 10; ++i) track_hall(s, -18);
  EXPECT_FLOAT_EQ(s.hall_start_x, 320);
  EXPECT_FALSE(s.in_hall);
  // Landed inside: its floor under the runner, until its end passes behind it.
  float end = 1000;
  for (int i = 0; i < 15; ++i) {
    end -= 18;
    s.current = roof(0, end, 104);
    track_hall(s, -18);
  }
  EXPECT_TRUE(s.in_hall);
  EXPECT_FLOAT_EQ(s.hall_px, 102);
  while (end >= s.runner_x - 24) {
    EXPECT_TRUE(s.in_hall) << "floor end " << end;
    end -= 18;
    s.current = roof(0, end, 104);
    track_hall(s, -18);
  }
  // Out at its end: forgotten.
  EXPECT_FALSE(s.in_hall);
  EXPECT_TRUE(std::isnan(s.hall_start_x));
}
