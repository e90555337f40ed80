// The vTE walks the right branches: a generic program over test primitives,
// then the real rooftop program on hand-built blackboards.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "executive/primitive_sets.h"
#include "executive/vte.h"
#include "primitive_fixture.h"

using namespace star::executive;
namespace mem = star::memory;

namespace {

struct Generic {
  PrimitiveRegistry reg;
  std::vector<int> log;
  Generic() {
    reg.add_predicate("flag", {ParamSpec::req("name", ValueType::String)}, [](ExecutionContext& c, const Args& a) {
      int s = c.notepad->find(a.str(0));
      return s >= 0 && c.notepad->var(s).b;
    });
    reg.add_action("mark", {ParamSpec::req("id", ValueType::Int)}, [this](ExecutionContext&, const Args& a) {
      log.push_back(static_cast<int>(a.integer(0)));
      return star::Status::ok();
    });
    reg.add_action("fail", {}, [](ExecutionContext&, const Args&) { return star::Status::error("it broke"); });
  }
};

const char* kGeneric =
    "task: t\n"
    "start: [{mark: {id: 0}}]\n"
    "frame:\n"
    "  - call: root\n"
    "  - mark: {id: 99}\n"
    "methods:\n"
    "  root:\n"
    "    if: {flag: {name: a}}\n"
    "    then:\n"
    "      if: {not: {flag: {name: b}}}\n"
    "      then: {do: [{mark: {id: 1}}]}\n"
    "      else: {call: leaf}\n"
    "    else: [{mark: {id: 3}}]\n"
    "  leaf: {do: [{mark: {id: 2}}, {call: broken}]}\n"
    "  broken:\n"
    "    if: {flag: {name: c}}\n"
    "    then: {do: [fail, {mark: {id: 7}}]}\n";

}  // namespace

TEST(Vte, WalksTheBranchesOfAGenericTree) {
  Generic g;
  auto prog = load_program("g.yaml", kGeneric, g.reg);
  ASSERT_TRUE(prog.is_ok()) << prog.message();
  auto script = bind_script(*prog, TaskBinding{}, g.reg);
  ASSERT_TRUE(script.is_ok()) << script.message();
  Vte vte(g.reg);
  ASSERT_TRUE(vte.load_script(std::move(*script)).is_ok());
  ExecutiveMemory m;
  ASSERT_TRUE(m.init(960, 320).is_ok());
  const int a = m.notepad.define("a", mem::Value::boolean(false));
  const int b = m.notepad.define("b", mem::Value::boolean(false));
  const int c = m.notepad.define("c", mem::Value::boolean(false));
  auto run = [&] {
    g.log.clear();
    ExecutionContext ctx = m.context(0, 1.0 / 60);
    return vte.step(ctx);
  };
  EXPECT_TRUE(run().status.is_ok());
  EXPECT_EQ(g.log, (std::vector<int>{0, 3, 99}));  // START once, then the else branch
  EXPECT_EQ(vte.describe_path(m.notepad), "root:8 root:13");
  m.notepad.var(a) = mem::Value::boolean(true);
  run();
  EXPECT_EQ(g.log, (std::vector<int>{1, 99}));
  m.notepad.var(b) = mem::Value::boolean(true);
  run();
  EXPECT_EQ(g.log, (std::vector<int>{2, 99}));
  // A failing action stops the frame and names its line.
  m.notepad.var(c) = mem::Value::boolean(true);
  FrameDecision d = run();
  EXPECT_EQ(g.log, (std::vector<int>{2}));
  ASSERT_FALSE(d.status.is_ok());
  EXPECT_EQ(d.status.message(), "g.yaml:17: it broke");
  EXPECT_EQ(m.notepad.frames, 4);
}

namespace {

using star::executive::testing::rooftop_like_model;

// The shipped rooftop program with its runner's acceleration law off: these
// synthetic worlds scroll at a constant speed, where the law would predict a
// rise the measurements then pull back (a bias of 3 px/s at 600 px/s).
std::string constant_speed_programs() {
  const std::string dir = ::testing::TempDir() + "/programs_constant_speed";
  std::filesystem::create_directories(dir);
  std::ifstream in(STAR_SOURCE_DIR "/data/programs/rooftop.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string y = std::regex_replace(text.str(), std::regex("(\\n  run_accel: *\\{type: string, default: )\"[^\"]*\""),
                                           "$1\"\"");
  EXPECT_NE(y, text.str()) << "rooftop.yaml has no run_accel parameter";
  std::ofstream(dir + "/rooftop.yaml") << y;
  return dir;
}

struct Rig {
  PrimitiveRegistry reg = std::move(make_registry("rooftop").value());
  Vte vte{reg};
  ExecutiveMemory m;
  JumpModel jm = rooftop_like_model();
  double t = 0;
  int64_t n = 0;
  Rig() {
    EXPECT_TRUE(m.init(960, 320).is_ok());
    mem::MethodStore store;
    EXPECT_TRUE(store.open(constant_speed_programs()).is_ok());
    star::Status s = vte.load("rooftop", store, make_task_binding("rooftop", 960, 320, StarParameters{}));
    EXPECT_TRUE(s.is_ok()) << s.message();
  }
  FrameDecision frame(const std::vector<star::vision::LineSegment>& lines,
                      const std::vector<star::vision::Detection>& dets) {
    auto& bb = m.blackboard;
    bb.clear();
    bb.frame_index = n++;
    bb.time_s = t;
    bb.width = 960;
    bb.height = 320;
    bb.lines = lines;
    bb.detections = dets;
    ExecutionContext ctx = m.context(t, 1.0 / 60);
    ctx.jump_model = &jm;
    FrameDecision d = vte.step(ctx);
    EXPECT_TRUE(d.status.is_ok()) << d.status.message();
    m.keep(d);
    t += 1.0 / 60;
    return d;
  }
  std::string path() const { return vte.describe_path(m.notepad); }
  bool visited(const std::string& method) const { return path().find(method + ":") != std::string::npos; }
};

using Line = star::vision::LineSegment;
using Det = star::vision::Detection;
Det runner_at(float x, float y) { return Det{0, x, y, 0.9f, 40}; }

}  // namespace

TEST(RooftopProgram, StartLooksForTheRunnerInTheLeftThird) {
  Rig r;
  FrameDecision d = r.frame({}, {});
  EXPECT_NEAR(d.gaze_x, 320, 0.5);
  EXPECT_NEAR(d.gaze_y, 160, 0.5);
  EXPECT_FALSE(r.visited("on_roof"));
  EXPECT_FALSE(d.keys.has(star::Key::Jump));
  // The runner's third is primed, the rest at the floor (0.25) except the band over platforms.
  EXPECT_FLOAT_EQ(r.m.priming.at(100, 100), 1.0f);
  EXPECT_FLOAT_EQ(r.m.priming.at(800, 100), 0.25f);
}

TEST(RooftopProgram, SweepsTheGazeRightAlongALongRoofAndStopsAtTheEdge) {
  Rig r;
  const std::vector<Line> roof = {{0, 200, 960, 200}};
  // A runner first seen is not on the roof until its feet have been seen to settle there (two frames).
  r.frame(roof, {runner_at(150, 186)});
  float last = 0;
  for (int i = 0; i < 30; ++i) {
    FrameDecision d = r.frame(roof, {runner_at(150, 186)});
    ASSERT_TRUE(r.visited("roof_end")) << r.path();
    EXPECT_GE(d.gaze_x, last);
    last = d.gaze_x;
    EXPECT_FALSE(d.keys.has(star::Key::Jump));
  }
  EXPECT_FLOAT_EQ(last, 960 - 48);  // stopped at the image edge
  // Objects are primed in a band above the platform.
  EXPECT_FLOAT_EQ(r.m.priming.at(700, 150), 1.0f);
  EXPECT_FLOAT_EQ(r.m.priming.at(700, 60), 0.25f);
}

TEST(RooftopProgram, TracksTheRoofEndThenJumpsTheGapAndLooksAhead) {
  Rig r;
  float end = 760;         // current roof's right end
  const float dx = -10;    // 600 px/s at 60 Hz
  float runner_y = 186;
  bool jumped = false, tracked = false;
  double release_at = 0;
  int frames_after = 0;
  for (int i = 0; i < 120 && frames_after < 30; ++i) {
    std::vector<Line> lines = {{0, 200, end, 200}, {end + 180, 190, 960, 190}};
    FrameDecision d = r.frame(lines, {runner_at(150, runner_y)});
    if (!jumped) {
      if (r.visited("gap_jump") && !d.jumped) {
        tracked = true;
        EXPECT_NEAR(d.gaze_x, end, 1.0);  // tracking the roof end
        EXPECT_FALSE(r.m.fhm.inhibition_on());
      }
      if (d.jumped) {
        jumped = true;
        EXPECT_GT(d.press_s, 0);
        EXPECT_LE(d.press_s, 0.35);
        EXPECT_TRUE(d.keys.has(star::Key::Jump));
        EXPECT_GT(end, 150 - 12);  // still on the roof
        release_at = r.t - 1.0 / 60 + d.press_s;
        // The planned jump clears the next roof's wall with the model.
        const double v = 600, hold = r.jm.effective_hold(d.press_s, v);
        const double t_wall = (end + 180 - 162) / v;
        EXPECT_GE(r.jm.height(t_wall, hold), 10 + 8 - 0.5);
        EXPECT_NEAR(d.gaze_x, end + 180, 1.0);  // looking for the next edge
      }
    } else {
      ++frames_after;
      runner_y -= 5;  // in the air
      const double now = r.t - 1.0 / 60;
      EXPECT_EQ(d.keys.has(star::Key::Jump), now < release_at) << "t=" << now << " release " << release_at;
    }
    end += dx;
  }
  EXPECT_TRUE(tracked);
  ASSERT_TRUE(jumped);
  EXPECT_NEAR(r.m.notepad.scene.speed_px_s, 600, 1.0);
  EXPECT_EQ(r.m.notepad.expectations_met, 1);  // the monitor saw the runner leave the roof
  EXPECT_EQ(r.m.notepad.expectations_failed, 0);
}

// The oracle, seeds 2000 and 2013: nothing in view after the roof's end. The
// next roof is then below the view (the game drops up to 10 tiles, the view
// shows 6.8 under the runner), within the game's widest gap (crossed in
// 0.5625 s at the speed it was made at). Taken to be at the frame's edge at
// the runner's height, it was jumped with a long press that came down late on
// a short roof below. Now the program (unseen_gap_s 0.6) takes the shortest
// press that passes a wall 0.6 s of run past the end at the view's bottom.
TEST(RooftopProgram, NothingInViewAfterTheRoofIsJumpedAsARoofBelowTheView) {
  Rig r;
  float end = 760;
  const float dx = -10;  // 600 px/s
  double press = 0;
  float end_at_jump = 0;
  for (int i = 0; i < 120 && press == 0; ++i, end += dx) {
    FrameDecision d = r.frame({{0, 200, end, 200}, {end, 200, end, 320}}, {runner_at(150, 186)});
    if (d.jumped) {
      press = d.press_s;
      end_at_jump = end;
    }
  }
  ASSERT_GT(press, 0) << r.path();
  EXPECT_LT(end_at_jump, 150 + 12 + 30) << "at the last moment";
  const double v = 600, front = 162;
  auto lowest_press = [&](double wall_x, double need) {
    for (double p = 1.0 / 60; p < 0.35; p += 1.0 / 60)
      if (r.jm.height((wall_x - front) / v, r.jm.effective_hold(p, v)) >= need) return p;
    return 0.35;
  };
  const double below = lowest_press(end_at_jump + 0.6 * v, (200 - 320) + 8);
  const double level = lowest_press(960, 8);  // the old guess: at the frame's edge, at the runner's height
  EXPECT_NEAR(press, below, 1.0 / 60 + 1e-9);
  EXPECT_LT(press, level - 1e-9);
}

TEST(RooftopProgram, TheRoofEndMovesWithTheScrollWhenItsLineRunsOnOrGoes) {
  Rig r;
  float end = 760;       // the current roof's right end (and its wall)
  const float dx = -10;  // 600 px/s
  auto roof = [&](float x2, bool top) {
    std::vector<Line> lines = {{end + 180, 190, 960, 190}, {end, 200, end, 320}};
    if (top) lines.push_back({0, 200, x2, 200});
    return lines;
  };
  for (int i = 0; i < 30; ++i, end += dx) r.frame(roof(end, true), {runner_at(150, 186)});
  const auto& sc = r.m.notepad.scene;
  ASSERT_TRUE(r.m.external.tracker.locked());
  EXPECT_NEAR(sc.speed_px_s, 600, 6);
  ASSERT_TRUE(sc.current.found);
  EXPECT_NEAR(sc.current.edge.x2, end - dx, 0.5);
  // The roof's top is a band of edges; one of them broken where something
  // stands on the roof: the end is the band's, not the broken piece's.
  for (int k = 0; k < 3; ++k, end += dx) {
    std::vector<Line> lines = {{end + 180, 190, 960, 190}, {0, 200, end - 150, 200}, {end - 90, 200, end, 200},
                               {0, 196, end, 196}};
    r.frame(lines, {runner_at(150, 186)});
    ASSERT_TRUE(sc.current.found);
    EXPECT_NEAR(sc.current.edge.x2, end, 0.5) << "frame " << k;
  }
  // The roof's top runs on into a slower skyline edge at the same height: its
  // line "ends" 5 px farther right each frame. No wall in view either.
  for (int k = 1; k <= 6; ++k, end += dx) {
    std::vector<Line> lines = {{end + 180, 190, 960, 190}, {0, 200, end + 5.0f * k, 200}};
    r.frame(lines, {runner_at(150, 186)});
    ASSERT_TRUE(sc.current.found);
    EXPECT_NEAR(sc.current.edge.x2, end, 3.5) << "frame " << k;
  }
  // The top goes (shorter than the lines stage keeps), the wall stays: the
  // end is the wall's, frame after frame, past the carry's few frames.
  for (int k = 0; k < 12; ++k, end += dx) {
    r.frame(roof(end, false), {runner_at(150, 186)});
    ASSERT_TRUE(sc.current.found) << "frame " << k;
    EXPECT_NEAR(sc.current.edge.x2, end, 0.5) << "frame " << k;
  }
}

TEST(RooftopProgram, JumpsOverACrateOnTheRoof) {
  Rig r;
  const std::vector<Line> roof = {{0, 200, 960, 200}, {0, 260, 960, 260}};
  float crate_x = 720;
  bool jumped = false, saw_obstacle = false;
  for (int i = 0; i < 90 && !jumped; ++i) {
    // Both lines run past the frame on both sides: the crate alone gives the speed.
    FrameDecision d = r.frame(roof, {runner_at(150, 186), Det{1, crate_x, 186, 0.8f, 30}});
    if (r.visited("obstacle_jump")) saw_obstacle = true;
    if (d.jumped) {
      jumped = true;
      EXPECT_GT(crate_x - 14, 162);  // before the crate
      EXPECT_LE(d.press_s, 0.35);
    }
    crate_x -= 9;
  }
  EXPECT_TRUE(saw_obstacle);
  EXPECT_TRUE(jumped);
  EXPECT_NEAR(r.m.notepad.scene.speed_px_s, 540, 1.0);
}

TEST(RooftopProgram, RunnerAssumedWhereItWasWhileTheGazeIsElsewhere) {
  Rig r;
  const std::vector<Line> roof = {{0, 200, 960, 200}};
  r.frame(roof, {runner_at(150, 186)});
  r.frame(roof, {runner_at(150, 186)});
  // Not detected, last seen outside the fovea (gaze has moved right): still "found".
  r.frame(roof, {});
  EXPECT_TRUE(r.visited("on_roof")) << r.path();
  // Undetected with the gaze on its last place: not found, the gaze goes back to the left third.
  r.m.gaze_x = 150;
  r.m.gaze_y = 186;
  FrameDecision d = r.frame(roof, {});
  EXPECT_FALSE(r.visited("on_roof")) << r.path();
  EXPECT_NEAR(d.gaze_x, 320, 0.5);
}

TEST(RooftopProgram, ARunnerFallingOntoTheRoofIsNotOnItUntilItHasLanded) {
  Rig r;
  const std::vector<Line> roof = {{0, 200, 960, 200}};
  // Feet (centre + 20) falling 8 px a frame towards the roof at 200: within the
  // 14 px tolerance for the last frames, but still falling, so a press would be lost.
  for (float y = 140; y <= 178; y += 8) {
    FrameDecision d = r.frame(roof, {runner_at(150, y)});
    EXPECT_FALSE(r.visited("obstacles")) << "feet " << y + 20 << ": " << r.path();
    EXPECT_FALSE(d.jumped);
  }
  // Landed: the feet stay at the roof.
  r.frame(roof, {runner_at(150, 180)});
  r.frame(roof, {runner_at(150, 180)});
  EXPECT_TRUE(r.visited("obstacles")) << r.path();
  // Hovering at the apex of a jump 13 px above a roof is not landing either,
  // however slowly it moves.
  Rig h;
  for (float y = 100; y <= 167; y += 2) h.frame(roof, {runner_at(150, y > 167 ? 167 : y)});
  h.frame(roof, {runner_at(150, 167)});
  EXPECT_FALSE(h.visited("obstacles")) << h.path();
}
