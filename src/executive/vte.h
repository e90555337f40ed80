// vTE, the visual Task Executive: runs a Cognitive Program.
//
//   PrimitiveRegistry reg = make_registry("rooftop");       // primitive_sets.h
//   memory::MethodStore store; store.open("data/programs");  // mLTM
//   Vte vte(reg);
//   Status s = vte.load("rooftop", store, make_task_binding("rooftop", 960, 320, StarParameters{}));
//   ExecutiveMemory mem; mem.init(960, 320);                  // memories, vAE, FC, externals
//   each frame: fill mem.blackboard (or give a Perception), then
//   ExecutionContext ctx = mem.context(now_s, dt_s); ctx.jump_model = &model;
//   FrameDecision d = vte.step(ctx);    // d.keys to hold, (d.gaze_x, d.gaze_y) for the next frame
//
// load(): fetches the task's method from the mLTM, validates it (path:line:
// reason), binds its parameters into a script (the script constructor) and
// defines the notepad's slots. step(): the script monitor releases a key whose
// hold is over and checks the expectation of the last action, runs START on
// the first frame, then the frame steps (LOAD NEW FRAME, FEED-FORWARD PASS,
// EXTERNAL FUNCTIONS, the decision tree), recording the path walked in the
// notepad, and returns the keys and the next gaze. No allocation per frame.
#pragma once
#include <string>

#include "executive/context.h"
#include "executive/program.h"
#include "memory/method_store.h"

namespace star::executive {

class Vte {
 public:
  explicit Vte(const PrimitiveRegistry& reg) : reg_(&reg) {}
  Status load(const std::string& task, const memory::MethodStore& store, const TaskBinding& task_binding);
  Status load_script(Script script);  // an already bound script (tests)
  bool loaded() const { return loaded_; }
  const Script& script() const { return script_; }
  // Back to START (new game); the loaded script stays.
  void reset(ExecutionContext& ctx);
  FrameDecision step(ExecutionContext& ctx);
  // The node path of the last step as "method:line" entries, for debugging and tests.
  std::string describe_path(const memory::ActiveScriptNotepad& np) const;

 private:
  Status run_steps(const std::vector<Step>& steps, ExecutionContext& ctx, int depth);
  Status run_node(int node, ExecutionContext& ctx, int depth);
  bool eval(const CallSite& c, ExecutionContext& ctx);
  Status act(const CallSite& c, ExecutionContext& ctx);
  void monitor_before(ExecutionContext& ctx);

  const PrimitiveRegistry* reg_;
  Script script_;
  bool loaded_ = false;
  std::vector<int> node_method_;  // owning method of each node
};

// The memories and executives one agent owns, preallocated for a frame size.
struct ExecutiveMemory {
  memory::Blackboard blackboard;
  memory::TaskWorkingMemory twm{10};
  memory::ActiveScriptNotepad notepad;
  memory::FixationHistoryMap fhm;
  Priming priming;
  FixationController fc;
  ExternalState external;
  float gaze_x = 0, gaze_y = 0;
  int width = 0, height = 0;
  Status init(int width, int height, const memory::FixationHistoryDef* fhm_def = nullptr);
  // A context over these memories for one frame; the gaze comes from the previous decision.
  ExecutionContext context(double now_s, double dt_s);
  void keep(const FrameDecision& d) { gaze_x = d.gaze_x; gaze_y = d.gaze_y; }
};

}  // namespace star::executive
