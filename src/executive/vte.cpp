#include "executive/vte.h"

#include <algorithm>

namespace star::executive {

Status Vte::load(const std::string& task, const memory::MethodStore& store, const TaskBinding& binding) {
  auto src = store.fetch(task);
  if (!src) return src.status();
  auto prog = load_program(src->path, src->text, *reg_);
  if (!prog) return prog.status();
  auto script = bind_script(*prog, binding, *reg_);
  if (!script) return script.status();
  return load_script(std::move(*script));
}

Status Vte::load_script(Script script) {
  if (script.registry != reg_) return Status::error("vte: script '" + script.program.task + "' was bound with another registry");
  script_ = std::move(script);
  node_method_.assign(script_.program.nodes.size(), -1);
  // Nodes are owned by the method whose tree holds them.
  for (size_t m = 0; m < script_.program.methods.size(); ++m) {
    std::vector<int> stack{script_.program.methods[m].root};
    while (!stack.empty()) {
      int n = stack.back();
      stack.pop_back();
      if (n < 0) continue;
      node_method_[n] = static_cast<int>(m);
      const Node& nd = script_.program.nodes[n];
      if (nd.kind == Node::Kind::If) { stack.push_back(nd.then_node); stack.push_back(nd.else_node); }
    }
  }
  loaded_ = true;
  return Status::ok();
}

void Vte::reset(ExecutionContext& ctx) {
  if (ctx.notepad) ctx.notepad->reset();
  if (ctx.fhm) ctx.fhm->reset();
  if (ctx.twm) ctx.twm->clear();
  if (ctx.external) ctx.external->speed.reset();
  if (ctx.priming) ctx.priming->clear();
}

bool Vte::eval(const CallSite& c, ExecutionContext& ctx) {
  const Primitive& p = reg_->at(c.prim);
  const bool v = p.predicate(ctx, Args(c.bound.data(), static_cast<int>(c.bound.size())));
  return c.negate ? !v : v;
}

Status Vte::act(const CallSite& c, ExecutionContext& ctx) {
  const Primitive& p = reg_->at(c.prim);
  return p.action(ctx, Args(c.bound.data(), static_cast<int>(c.bound.size())));
}

Status Vte::run_steps(const std::vector<Step>& steps, ExecutionContext& ctx, int depth) {
  for (const auto& s : steps) {
    if (s.kind == Step::Kind::CallMethod) {
      Status st = run_node(script_.program.methods[s.method].root, ctx, depth + 1);
      if (!st) return st;
    } else {
      Status st = act(s.call, ctx);
      if (!st) return Status::error(script_.program.path + ":" + std::to_string(s.line) + ": " + st.message());
    }
  }
  return Status::ok();
}

Status Vte::run_node(int node, ExecutionContext& ctx, int depth) {
  // Programs are acyclic (checked at load); the bound only guards a corrupted script.
  if (node < 0) return Status::ok();
  if (depth > 64) return Status::error(script_.program.path + ": method calls nested deeper than 64");
  auto& np = *ctx.notepad;
  if (np.path.size() < np.path.capacity()) np.path.push_back(node);
  np.current_node = node;
  np.current_method = node_method_[node];
  const Node& n = script_.program.nodes[node];
  switch (n.kind) {
    case Node::Kind::If: return run_node(eval(n.cond, ctx) ? n.then_node : n.else_node, ctx, depth);
    case Node::Kind::Do: return run_steps(n.steps, ctx, depth);
    case Node::Kind::CallMethod: return run_node(script_.program.methods[n.method].root, ctx, depth + 1);
  }
  return Status::ok();
}

void Vte::monitor_before(ExecutionContext& ctx) {
  auto& np = *ctx.notepad;
  // The key timer: release once the planned hold is over.
  if (np.key.down && ctx.now_s >= np.key.release_at_s) np.key.down = false;
  // The expectation of the last action.
  if (np.expectation.predicate >= 0) {
    const Primitive& p = reg_->at(np.expectation.predicate);
    // Expectation predicates take their default arguments (checked at registration, see "expect").
    const auto& d = p.params;
    Value buf[8];
    const int n = std::min<int>(8, static_cast<int>(d.size()));
    for (int i = 0; i < n; ++i) buf[i] = d[i].fallback;
    bool v = p.predicate(ctx, Args(buf, n));
    if (np.expectation.negate) v = !v;
    if (v) {
      np.expectations_met++;
      np.expectation.predicate = -1;
    } else if (ctx.now_s > np.expectation.deadline_s) {
      np.expectations_failed++;
      np.expectation.predicate = -1;
    }
  }
}

FrameDecision Vte::step(ExecutionContext& ctx) {
  FrameDecision d;
  if (!loaded_) { d.status = Status::error("vte: no script loaded"); return d; }
  if (!ctx.notepad || !ctx.blackboard) { d.status = Status::error("vte: context without notepad or blackboard"); return d; }
  auto& np = *ctx.notepad;
  np.path.clear();
  ctx.gaze_moved = false;
  ctx.registry = reg_;
  const int presses_before = np.key.presses;
  if (!np.started) {
    d.status = run_steps(script_.program.start, ctx, 0);
    np.started = true;
  }
  if (d.status.is_ok()) {
    monitor_before(ctx);
    d.status = run_steps(script_.program.frame, ctx, 0);
  }
  np.frames++;
  if (np.key.down) d.keys.set(np.key.key, true);
  d.jumped = np.key.presses != presses_before;
  d.press_s = d.jumped ? np.key.release_at_s - np.key.pressed_at_s : 0;
  d.press_delay_s = d.jumped ? std::max(0.0, np.key.pressed_at_s - ctx.now_s) : 0;
  d.gaze_x = ctx.gaze_x;
  d.gaze_y = ctx.gaze_y;
  d.nodes_visited = static_cast<int>(np.path.size());
  return d;
}

std::string Vte::describe_path(const memory::ActiveScriptNotepad& np) const {
  std::string s;
  for (int n : np.path) {
    const int m = node_method_[n];
    s += (s.empty() ? "" : " ") + (m >= 0 ? script_.program.methods[m].name : std::string("?")) + ":" +
         std::to_string(script_.program.nodes[n].line);
  }
  return s;
}

Status ExecutiveMemory::init(int w, int h, const memory::FixationHistoryDef* def) {
  width = w;
  height = h;
  memory::FixationHistoryDef fd;
  if (def) fd = *def;
  fd.width = w;
  fd.height = h;
  Status s = fhm.init(fd);
  if (!s) return s;
  if (!(s = priming.init(w, h))) return s;
  FixationControlDef fc_def;
  fc_def.width = w;
  fc_def.height = h;
  if (!(s = fc.init(fc_def))) return s;
  gaze_x = w / 3.0f;
  gaze_y = h / 2.0f;
  return Status::ok();
}

ExecutionContext ExecutiveMemory::context(double now_s, double dt_s) {
  ExecutionContext c;
  c.now_s = now_s;
  c.dt_s = dt_s;
  c.frame_w = width;
  c.frame_h = height;
  c.blackboard = &blackboard;
  c.twm = &twm;
  c.notepad = &notepad;
  c.fhm = &fhm;
  c.priming = &priming;
  c.fc = &fc;
  c.external = &external;
  c.gaze_x = gaze_x;
  c.gaze_y = gaze_y;
  return c;
}

}  // namespace star::executive
