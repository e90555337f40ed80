// Cognitive Programs as data (DESIGN.md section 4; format: data/programs/README.md).
//
// A Program is a METHOD set as loaded from the mLTM: decision trees over
// registered primitives whose arguments may still be unbound (`$name`
// references to the program's declared parameters). load_program() parses and
// validates it: unknown primitive, predicate used as an action (or the other
// way round), unknown or missing argument, type error, unknown `$name`,
// unknown method, a cycle between methods, or an unreachable method is refused
// as "path:line: reason".
// A Script is a Program bound to one task (bind_script): every `$name` gets a
// value from the TaskBinding (game, screen geometry, the paper's 13 parameters)
// or from its declared default, and every call holds its final argument values.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/status.h"
#include "executive/registry.h"

namespace star::executive {

// A primitive call as written: arguments in ParamSpec order, each a literal or
// a reference to a program parameter.
struct CallSite {
  int prim = -1;       // index in the registry
  bool negate = false; // `not:` around a predicate
  int line = 0;        // 1-based, for messages
  struct Arg {
    int param_ref = -1;  // >= 0: the program parameter it is bound from
    Value literal;
  };
  std::vector<Arg> args;
  std::vector<Value> bound;  // filled by bind_script, same order as args
};

struct Step {
  enum class Kind { Action, CallMethod } kind = Kind::Action;
  CallSite call;    // Action
  int method = -1;  // CallMethod
  int line = 0;
};

struct Node {
  enum class Kind { If, Do, CallMethod } kind = Kind::Do;
  CallSite cond;              // If: a predicate
  int then_node = -1, else_node = -1;  // If; -1: nothing
  std::vector<Step> steps;    // Do
  int method = -1;            // CallMethod
  int line = 0;
};

struct MethodDef {
  std::string name;
  std::string doc;
  int root = -1;  // node index
  int line = 0;
};

struct ParamDecl {
  std::string name;
  ValueType type = ValueType::Number;
  std::string bind;      // key in the TaskBinding ("" if none)
  bool has_default = false;
  Value fallback;
  int line = 0;
};

struct Program {
  std::string path;  // for messages
  std::string task, game, description;
  std::vector<ParamDecl> params;
  std::vector<MethodDef> methods;
  std::vector<Node> nodes;
  std::vector<Step> start;  // runs once (START)
  std::vector<Step> frame;  // runs every frame
  int method_index(const std::string& name) const;
};

// The task a script is bound to: values by key ("game", "screen.width", "params.speed_frames", ...).
struct TaskBinding {
  std::map<std::string, Value> values;
  void set(const std::string& k, Value v) { values[k] = std::move(v); }
  const Value* find(const std::string& k) const;
};

// The paper's 13 parameters ("Parameters" section), with its values.
struct StarParameters {
  // foveation: the human-study setup
  double fovea_radius_deg = 2.0;
  double monitor_ppi = 92.0;
  double monitor_distance_cm = 57.0;
  // visual hierarchy and WM
  int max_lines = 10;
  double min_line_px = 100;
  int max_salient_points = 100;
  double aim_threshold = 0.5;  // of the max saliency
  int patches_per_point = 50;
  int patch_px = 30;
  double meanshift_bandwidth_px = 20;
  // external functions
  int speed_frames = 15;
  double jump_gravity_px_s2 = 0;   // the 2 learned parabola parameters (from the jump model; 0: not loaded)
  double jump_rise_speed_px_s = 0;
  // The fovea radius in screen pixels: distance * tan(angle) * ppi / 2.54.
  double fovea_radius_px() const;
};

TaskBinding make_task_binding(const std::string& game, int frame_width, int frame_height, const StarParameters& p);

Result<Program> load_program(const std::string& path, const std::string& yaml_text, const PrimitiveRegistry& reg);
Result<Program> load_program_file(const std::string& path, const PrimitiveRegistry& reg);

struct Script {
  Program program;
  std::vector<Value> param_values;  // one per program parameter
  const PrimitiveRegistry* registry = nullptr;
};
Result<Script> bind_script(const Program& program, const TaskBinding& task, const PrimitiveRegistry& reg);

}  // namespace star::executive
