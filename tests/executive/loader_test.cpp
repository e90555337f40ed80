// The CP loader on good and bad programs: every refusal names file, line and reason.
#include <gtest/gtest.h>

#include "executive/primitive_sets.h"
#include "executive/program.h"

using namespace star::executive;

namespace {

const PrimitiveRegistry& rooftop_registry() {
  static PrimitiveRegistry reg = std::move(make_registry("rooftop").value());
  return reg;
}

std::string load_error(const std::string& text) {
  auto p = load_program("t.yaml", text, rooftop_registry());
  return p.is_ok() ? "OK" : p.message();
}

// A program that loads, bound to the rooftop task: "OK" or the binder's refusal.
std::string bind_error(const std::string& text) {
  auto p = load_program("t.yaml", text, rooftop_registry());
  if (!p.is_ok()) return "load: " + p.message();
  auto s = bind_script(*p, make_task_binding("rooftop", 960, 320, StarParameters{}), rooftop_registry());
  return s.is_ok() ? "OK" : s.message();
}

}  // namespace

TEST(Loader, AcceptsTheRooftopProgram) {
  auto p = load_program_file(STAR_SOURCE_DIR "/data/programs/rooftop.yaml", rooftop_registry());
  ASSERT_TRUE(p.is_ok()) << p.message();
  EXPECT_EQ(p->task, "rooftop");
  EXPECT_GE(p->methods.size(), 6u);
  EXPECT_GE(p->method_index("gap_jump"), 0);
  auto s = bind_script(*p, make_task_binding("rooftop", 960, 320, StarParameters{}), rooftop_registry());
  ASSERT_TRUE(s.is_ok()) << s.message();
}

TEST(Loader, UnknownPredicate) {
  EXPECT_EQ(load_error("task: t\n"
                       "frame:\n"
                       "  - call: m\n"
                       "methods:\n"
                       "  m:\n"
                       "    if: runer_found\n"
                       "    then: {do: [load_new_frame]}\n"),
            "t.yaml:6: unknown predicate 'runer_found' (did you mean 'runner_found'?)");
}

TEST(Loader, UnknownAction) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - load_new_frame\n  - jump_now\n"), "t.yaml:4: unknown action 'jump_now'");
}

TEST(Loader, PredicateUsedAsAction) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - runner_found\n"),
            "t.yaml:3: 'runner_found' is a predicate, not an action (used as a step)");
}

TEST(Loader, MissingParameter) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - shift_gaze_right: {margin_px: 10}\n"),
            "t.yaml:3: missing parameter 'step_px' of 'shift_gaze_right' (number, frame px per frame)");
}

TEST(Loader, UnknownArgument) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - press: {key: jump, ms: 100, force: 3}\n"),
            "t.yaml:3: 'press' has no parameter 'force' (expected: key, ms)");
}

TEST(Loader, TypeErrorInALiteral) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - shift_gaze_right:\n      step_px: fast\n"),
            "t.yaml:4: type error: 'shift_gaze_right.step_px' expects number, got 'fast' (string)");
}

TEST(Loader, TypeErrorInAReference) {
  EXPECT_EQ(load_error("task: t\n"
                       "parameters:\n"
                       "  flag: {type: bool, default: true}\n"
                       "frame:\n"
                       "  - shift_gaze_right: {step_px: $flag}\n"),
            "t.yaml:5: type error: 'shift_gaze_right.step_px' expects number but '$flag' is bool");
}

TEST(Loader, TypeErrorInADefault) {
  EXPECT_EQ(load_error("task: t\nparameters:\n  n: {type: int, default: 2.5}\nframe: []\n"),
            "t.yaml:3: type error: parameter 'n' is int but its default '2.5' is number");
}

TEST(Loader, ChoiceOutOfRange) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - press: {key: space, ms: 100}\n"),
            "t.yaml:3: 'press.key' is 'space' (expected one of: jump, dash, down)");
}

// A value with a format of its own (the runner's acceleration law) is
// checked when the program is loaded (a literal) or bound (a parameter's
// default), not left to fail every frame while the agent plays on.
TEST(Loader, AMalformedAccelerationLawIsRefused) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - external_functions: {run_accel: fast}\n"),
            "t.yaml:3: 'external_functions.run_accel' is 'fast' (expected \"below:accel ...\" pairs with rising bounds, "
            "e.g. \"500:60 inf:30\")");
  EXPECT_EQ(load_error("task: t\nframe:\n  - external_functions: {run_accel: \"500:60 inf:30\"}\n"), "OK");
  EXPECT_EQ(bind_error("task: t\n"
                       "parameters:\n"
                       "  law: {type: string, default: \"600:10 500:20\"}\n"
                       "frame:\n"
                       "  - external_functions: {run_accel: $law}\n"),
            "t.yaml:5: 'external_functions.run_accel' is bound to '600:10 500:20' (expected \"below:accel ...\" pairs "
            "with rising bounds, e.g. \"500:60 inf:30\")");
}

TEST(Loader, UndeclaredReference) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - shift_gaze_right: {step_px: $step}\n"),
            "t.yaml:3: unknown parameter '$step' (declare it under 'parameters:')");
}

TEST(Loader, CycleBetweenMethods) {
  EXPECT_EQ(load_error("task: t\n"
                       "frame:\n"
                       "  - call: a\n"
                       "methods:\n"
                       "  a:\n"
                       "    if: runner_found\n"
                       "    then: {call: b}\n"
                       "  b:\n"
                       "    do:\n"
                       "      - load_new_frame\n"
                       "      - call: a\n"),
            "t.yaml:11: cycle between methods: a -> b -> a");
}

TEST(Loader, SelfCycle) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - call: a\nmethods:\n  a: {call: a}\n"),
            "t.yaml:5: cycle between methods: a -> a");
}

TEST(Loader, UnreachableMethod) {
  EXPECT_EQ(load_error("task: t\n"
                       "frame:\n"
                       "  - call: a\n"
                       "methods:\n"
                       "  a: {do: [load_new_frame]}\n"
                       "  orphan: {do: [load_new_frame]}\n"),
            "t.yaml:6: method 'orphan' is unreachable (never called from start or frame)");
}

TEST(Loader, UnknownMethod) {
  EXPECT_EQ(load_error("task: t\nframe:\n  - call: nowhere\n"), "t.yaml:3: unknown method 'nowhere'");
}

TEST(Loader, MalformedNodeAndTopLevel) {
  EXPECT_EQ(load_error("task: t\nframe: []\nmethod: {}\n"),
            "t.yaml:3: unknown key 'method' (expected task, game, description, parameters, start, frame, methods)");
  EXPECT_EQ(load_error("task: t\nframe:\n  - call: a\nmethods:\n  a:\n    if: runner_found\n"),
            "t.yaml:6: 'if' without 'then'");
  EXPECT_EQ(load_error("frame: []\n"), "t.yaml:1: missing 'task:' (the task name this program serves)");
}

TEST(Loader, YamlSyntaxErrorHasALine) {
  std::string e = load_error("task: t\nframe:\n  - [unclosed\n");
  EXPECT_EQ(e.rfind("t.yaml:", 0), 0u) << e;
  EXPECT_NE(e, "OK");
}

TEST(Binder, UnboundParameterIsRefused) {
  EXPECT_EQ(bind_error("task: t\nparameters:\n  w: {type: number, bind: screen.depth}\n"
                       "frame:\n  - shift_gaze_right: {step_px: $w}\n"),
            "t.yaml:3: parameter 'w' is not bound: the task has no 'screen.depth' and there is no default");
}

TEST(Binder, BindsFromTheTaskAndFallsBackToDefaults) {
  auto p = load_program("t.yaml",
                        "task: t\nparameters:\n"
                        "  w: {type: number, bind: screen.width}\n"
                        "  step: {type: number, bind: params.none, default: 12}\n"
                        "frame:\n  - shift_gaze_right: {step_px: $step, margin_px: $w}\n",
                        rooftop_registry());
  ASSERT_TRUE(p.is_ok()) << p.message();
  auto s = bind_script(*p, make_task_binding("rooftop", 640, 480, StarParameters{}), rooftop_registry());
  ASSERT_TRUE(s.is_ok()) << s.message();
  const auto& call = s->program.frame[0].call;
  ASSERT_EQ(call.bound.size(), 2u);
  EXPECT_DOUBLE_EQ(call.bound[0].num, 12);
  EXPECT_DOUBLE_EQ(call.bound[1].num, 640);
}

TEST(Binder, FoveaRadiusFromThePapersSetup) {
  // 57 cm, 92 ppi, 2 degrees: 57 * tan(2 deg) * 92 / 2.54 = 72.1 px.
  EXPECT_NEAR(StarParameters{}.fovea_radius_px(), 72.1, 0.1);
}

TEST(Registry, UnknownGameListsTheKnownOnes) {
  auto r = make_registry("pong");
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.message(), "primitives: no set for game 'pong' (expected one of: rooftop, dino, unicorn)");
}
