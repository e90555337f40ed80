#include "executive/program.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "memory/method_store.h"

namespace star::executive {
namespace {

// Thrown inside the parser only, caught in load_program: carries "line: reason".
struct LoadError {
  int line;
  std::string reason;
};

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

[[noreturn]] void fail(const YAML::Node& n, std::string reason) { throw LoadError{line_of(n), std::move(reason)}; }
[[noreturn]] void fail_at(int line, std::string reason) { throw LoadError{line, std::move(reason)}; }

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "yes") { out = true; return true; }
  if (s == "false" || s == "False" || s == "no") { out = false; return true; }
  return false;
}
bool parse_int(const std::string& s, int64_t& out) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}
bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

std::string scalar_kind(const std::string& s) {
  bool b; int64_t i; double d;
  if (parse_bool(s, b)) return "bool";
  if (parse_int(s, i)) return "int";
  if (parse_number(s, d)) return "number";
  return "string";
}

// Converts a YAML scalar to `type`, or explains why not.
bool convert_scalar(const std::string& s, ValueType type, Value& out) {
  switch (type) {
    case ValueType::Bool: { bool b; if (!parse_bool(s, b)) return false; out = Value::boolean(b); return true; }
    case ValueType::Int: { int64_t i; if (!parse_int(s, i)) return false; out = Value::integer(i); return true; }
    case ValueType::Number: { double d; if (!parse_number(s, d)) return false; out = Value::number(d); return true; }
    case ValueType::String: out = Value::string(s); return true;
  }
  return false;
}

bool type_accepts(ValueType want, ValueType have) {
  return want == have || (want == ValueType::Number && have == ValueType::Int);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class Parser {
 public:
  Parser(const PrimitiveRegistry& reg, Program& prog) : reg_(reg), p_(prog) {}

  void parse(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "a program is a map with task, parameters, start, frame and methods");
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (k != "task" && k != "game" && k != "description" && k != "parameters" && k != "start" && k != "frame" &&
          k != "methods")
        fail(it->first, "unknown key '" + k + "' (expected task, game, description, parameters, start, frame, methods)");
    }
    if (!root["task"] || !root["task"].IsScalar()) fail(root, "missing 'task:' (the task name this program serves)");
    p_.task = root["task"].as<std::string>();
    if (root["game"]) p_.game = root["game"].as<std::string>();
    if (root["description"]) p_.description = root["description"].as<std::string>();
    if (root["parameters"]) parse_params(root["parameters"]);
    // Method names first, so calls may refer forward.
    const YAML::Node methods = root["methods"];
    if (methods) {
      if (!methods.IsMap()) fail(methods, "'methods' must map method names to decision trees");
      for (auto it = methods.begin(); it != methods.end(); ++it) {
        MethodDef m;
        m.name = it->first.as<std::string>();
        m.line = line_of(it->first);
        if (p_.method_index(m.name) >= 0) fail(it->first, "method '" + m.name + "' defined twice");
        p_.methods.push_back(m);
      }
      int i = 0;
      for (auto it = methods.begin(); it != methods.end(); ++it, ++i) {
        YAML::Node body = it->second;
        if (body.IsMap() && body["doc"]) {
          p_.methods[i].doc = body["doc"].as<std::string>();
        }
        p_.methods[i].root = parse_node(body, /*allow_doc=*/true);
      }
    }
    if (!root["frame"]) fail(root, "missing 'frame:' (the steps run on every frame)");
    p_.start = root["start"] ? parse_steps(root["start"]) : std::vector<Step>{};
    p_.frame = parse_steps(root["frame"]);
  }

 private:
  void parse_params(const YAML::Node& n) {
    if (!n.IsMap()) fail(n, "'parameters' must map names to {type, bind, default}");
    for (auto it = n.begin(); it != n.end(); ++it) {
      ParamDecl d;
      d.name = it->first.as<std::string>();
      d.line = line_of(it->first);
      const YAML::Node v = it->second;
      if (!v.IsMap() || !v["type"]) fail(it->first, "parameter '" + d.name + "' needs {type: bool|int|number|string}");
      for (auto kv = v.begin(); kv != v.end(); ++kv) {
        std::string k = kv->first.as<std::string>();
        if (k != "type" && k != "bind" && k != "default" && k != "doc")
          fail(kv->first, "parameter '" + d.name + "': unknown key '" + k + "' (expected type, bind, default, doc)");
      }
      const std::string t = v["type"].as<std::string>();
      if (t == "bool") d.type = ValueType::Bool;
      else if (t == "int") d.type = ValueType::Int;
      else if (t == "number") d.type = ValueType::Number;
      else if (t == "string") d.type = ValueType::String;
      else fail(v["type"], "parameter '" + d.name + "': type '" + t + "' (expected bool, int, number or string)");
      if (v["bind"]) d.bind = v["bind"].as<std::string>();
      if (v["default"]) {
        if (!v["default"].IsScalar()) fail(v["default"], "parameter '" + d.name + "': default must be a scalar");
        const std::string s = v["default"].Scalar();
        if (!convert_scalar(s, d.type, d.fallback))
          fail(v["default"], "type error: parameter '" + d.name + "' is " + type_name(d.type) + " but its default '" + s +
                                 "' is " + scalar_kind(s));
        d.has_default = true;
      }
      if (d.bind.empty() && !d.has_default)
        fail(it->first, "parameter '" + d.name + "' has neither 'bind' nor 'default'");
      for (const auto& o : p_.params)
        if (o.name == d.name) fail(it->first, "parameter '" + d.name + "' declared twice");
      p_.params.push_back(d);
    }
  }

  int param_index(const std::string& n) const {
    for (size_t i = 0; i < p_.params.size(); ++i)
      if (p_.params[i].name == n) return static_cast<int>(i);
    return -1;
  }

  const Primitive& lookup(const std::string& name, const YAML::Node& at, bool want_predicate) {
    int i = reg_.index_of(name);
    if (i < 0) {
      std::string hint = reg_.nearest(name);
      fail(at, std::string("unknown ") + (want_predicate ? "predicate" : "action") + " '" + name + "'" +
                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    const Primitive& p = reg_.at(i);
    if (want_predicate && !p.is_predicate) fail(at, "'" + name + "' is an action, not a predicate (used in 'if:')");
    if (!want_predicate && p.is_predicate) fail(at, "'" + name + "' is a predicate, not an action (used as a step)");
    return p;
  }

  // `name`, `{name: {arg: value, ...}}`, and for predicates `{not: <call>}`.
  // (yaml-cpp's Node::operator= writes through to the document, so nodes are never reassigned here.)
  CallSite parse_call(const YAML::Node& n, bool want_predicate) {
    if (n.IsScalar()) return finish_call(n.Scalar(), n, YAML::Node(), want_predicate);
    if (n.IsMap() && n.size() == 1) {
      auto it = n.begin();
      const std::string name = it->first.as<std::string>();
      if (want_predicate && name == "not") {
        CallSite inner = parse_call(it->second, true);
        inner.negate = !inner.negate;
        return inner;
      }
      return finish_call(name, it->first, it->second, want_predicate);
    }
    fail(n, std::string("expected a ") + (want_predicate ? "predicate" : "action") +
                " call: 'name' or {name: {param: value}}");
  }

  CallSite finish_call(const std::string& name, const YAML::Node& name_node, const YAML::Node& args,
                       bool want_predicate) {
    CallSite c;
    const Primitive& prim = lookup(name, name_node, want_predicate);
    c.prim = reg_.index_of(name);
    c.line = line_of(name_node);
    c.args.resize(prim.params.size());
    std::vector<bool> given(prim.params.size(), false);
    if (args && !args.IsNull()) {
      if (!args.IsMap()) fail(args, "arguments of '" + name + "' must be a map {param: value}");
      for (auto it = args.begin(); it != args.end(); ++it) {
        const std::string an = it->first.as<std::string>();
        int pi = prim.param_index(an);
        if (pi < 0) {
          std::vector<std::string> names;
          for (const auto& s : prim.params) names.push_back(s.name);
          fail(it->first, "'" + name + "' has no parameter '" + an + "' (expected: " +
                              (names.empty() ? "none" : join(names)) + ")");
        }
        const ParamSpec& spec = prim.params[pi];
        const YAML::Node v = it->second;
        if (!v.IsScalar()) fail(v, "type error: '" + name + "." + an + "' expects a " + type_name(spec.type) + " scalar");
        const std::string s = v.Scalar();
        CallSite::Arg& a = c.args[pi];
        if (!s.empty() && s[0] == '$') {
          const std::string ref = s.substr(1);
          int r = param_index(ref);
          if (r < 0) fail(v, "unknown parameter '$" + ref + "' (declare it under 'parameters:')");
          if (!type_accepts(spec.type, p_.params[r].type))
            fail(v, "type error: '" + name + "." + an + "' expects " + type_name(spec.type) + " but '$" + ref + "' is " +
                        type_name(p_.params[r].type));
          a.param_ref = r;
        } else {
          if (!convert_scalar(s, spec.type, a.literal))
            fail(v, "type error: '" + name + "." + an + "' expects " + type_name(spec.type) + ", got '" + s + "' (" +
                        scalar_kind(s) + ")");
          if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
            fail(v, "'" + name + "." + an + "' is '" + s + "' (expected one of: " + join(spec.choices) + ")");
          if (spec.valid && !spec.valid(a.literal))
            fail(v, "'" + name + "." + an + "' is '" + s + "' (expected " + spec.expected + ")");
        }
        given[pi] = true;
      }
    }
    for (size_t i = 0; i < prim.params.size(); ++i) {
      if (given[i]) continue;
      if (prim.params[i].required)
        fail(name_node, "missing parameter '" + prim.params[i].name + "' of '" + name + "' (" +
                            type_name(prim.params[i].type) + (prim.params[i].doc.empty() ? "" : ", " + prim.params[i].doc) +
                            ")");
      c.args[i].literal = prim.params[i].fallback;
    }
    return c;
  }

  int method_ref(const YAML::Node& n) {
    if (!n.IsScalar()) fail(n, "'call:' takes a method name");
    int m = p_.method_index(n.Scalar());
    if (m < 0) fail(n, "unknown method '" + n.Scalar() + "'");
    return m;
  }

  Step parse_step(const YAML::Node& n) {
    Step s;
    s.line = line_of(n);
    if (n.IsMap() && n.size() == 1 && n.begin()->first.as<std::string>() == "call") {
      s.kind = Step::Kind::CallMethod;
      s.method = method_ref(n.begin()->second);
      s.line = line_of(n.begin()->first);
      return s;
    }
    s.call = parse_call(n, false);
    s.line = s.call.line;
    return s;
  }

  std::vector<Step> parse_steps(const YAML::Node& n) {
    std::vector<Step> out;
    if (n.IsSequence()) {
      for (const auto& e : n) out.push_back(parse_step(e));
    } else if (n.IsScalar() || n.IsMap()) {
      out.push_back(parse_step(n));
    } else if (!n.IsNull()) {
      fail(n, "expected a list of steps");
    }
    return out;
  }

  int parse_node(const YAML::Node& n, bool allow_doc = false) {
    Node node;
    node.line = line_of(n);
    if (n.IsSequence()) {
      node.kind = Node::Kind::Do;
      node.steps = parse_steps(n);
    } else if (n.IsMap()) {
      bool has_if = false, has_do = false, has_call = false;
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string k = it->first.as<std::string>();
        if (k == "if") has_if = true;
        else if (k == "do") has_do = true;
        else if (k == "call") has_call = true;
        else if (k == "then" || k == "else") {
        } else if (k == "doc" && allow_doc) {
        } else {
          fail(it->first, "unexpected key '" + k + "' in a tree node (expected if/then/else, do or call)");
        }
      }
      if (has_if + has_do + has_call != 1) fail(n, "a tree node has exactly one of 'if', 'do' or 'call'");
      if (!has_if && (n["then"] || n["else"])) fail(n, "'then'/'else' without 'if'");
      if (has_if) {
        node.kind = Node::Kind::If;
        node.line = line_of(n["if"]);
        node.cond = parse_call(n["if"], true);
        if (!n["then"]) fail(n["if"], "'if' without 'then'");
        node.then_node = parse_node(n["then"]);
        if (n["else"]) node.else_node = parse_node(n["else"]);
      } else if (has_do) {
        node.kind = Node::Kind::Do;
        node.line = line_of(n["do"]);
        node.steps = parse_steps(n["do"]);
      } else {
        node.kind = Node::Kind::CallMethod;
        node.line = line_of(n["call"]);
        node.method = method_ref(n["call"]);
      }
    } else {
      fail(n, "expected a tree node: {if, then, else}, {do: [...]} or {call: method}");
    }
    p_.nodes.push_back(std::move(node));
    return static_cast<int>(p_.nodes.size()) - 1;
  }

  const PrimitiveRegistry& reg_;
  Program& p_;
};

// Calls made by a method's tree: (method, line of the call).
void collect_calls(const Program& p, int node, std::vector<std::pair<int, int>>& out) {
  if (node < 0) return;
  const Node& n = p.nodes[node];
  switch (n.kind) {
    case Node::Kind::If:
      collect_calls(p, n.then_node, out);
      collect_calls(p, n.else_node, out);
      break;
    case Node::Kind::Do:
      for (const auto& s : n.steps)
        if (s.kind == Step::Kind::CallMethod) out.emplace_back(s.method, s.line);
      break;
    case Node::Kind::CallMethod: out.emplace_back(n.method, n.line); break;
  }
}

void check_graph(const Program& p) {
  const int m = static_cast<int>(p.methods.size());
  std::vector<std::vector<std::pair<int, int>>> edges(m);
  for (int i = 0; i < m; ++i) collect_calls(p, p.methods[i].root, edges[i]);
  std::vector<int> color(m, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<int> stack;
  std::function<void(int)> dfs = [&](int u) {
    color[u] = 1;
    stack.push_back(u);
    for (auto [v, line] : edges[u]) {
      if (color[v] == 1) {
        std::string cyc;
        bool on = false;
        for (int w : stack) {
          if (w == v) on = true;
          if (on) cyc += p.methods[w].name + " -> ";
        }
        cyc += p.methods[v].name;
        fail_at(line, "cycle between methods: " + cyc);
      }
      if (color[v] == 0) dfs(v);
    }
    stack.pop_back();
    color[u] = 2;
  };
  for (const auto* steps : {&p.start, &p.frame})
    for (const auto& s : *steps)
      if (s.kind == Step::Kind::CallMethod && color[s.method] == 0) dfs(s.method);
  for (int i = 0; i < m; ++i)
    if (color[i] == 0)
      fail_at(p.methods[i].line, "method '" + p.methods[i].name + "' is unreachable (never called from start or frame)");
}

}  // namespace

int Program::method_index(const std::string& name) const {
  for (size_t i = 0; i < methods.size(); ++i)
    if (methods[i].name == name) return static_cast<int>(i);
  return -1;
}

const Value* TaskBinding::find(const std::string& k) const {
  auto it = values.find(k);
  return it == values.end() ? nullptr : &it->second;
}

double StarParameters::fovea_radius_px() const {
  return monitor_distance_cm * std::tan(fovea_radius_deg * 3.14159265358979 / 180.0) * monitor_ppi / 2.54;
}

TaskBinding make_task_binding(const std::string& game, int w, int h, const StarParameters& p) {
  TaskBinding t;
  t.set("game", Value::string(game));
  t.set("screen.width", Value::integer(w));
  t.set("screen.height", Value::integer(h));
  t.set("params.fovea_radius_deg", Value::number(p.fovea_radius_deg));
  t.set("params.monitor_ppi", Value::number(p.monitor_ppi));
  t.set("params.monitor_distance_cm", Value::number(p.monitor_distance_cm));
  t.set("params.fovea_radius_px", Value::number(p.fovea_radius_px()));
  t.set("params.max_lines", Value::integer(p.max_lines));
  t.set("params.min_line_px", Value::number(p.min_line_px));
  t.set("params.max_salient_points", Value::integer(p.max_salient_points));
  t.set("params.aim_threshold", Value::number(p.aim_threshold));
  t.set("params.patches_per_point", Value::integer(p.patches_per_point));
  t.set("params.patch_px", Value::integer(p.patch_px));
  t.set("params.meanshift_bandwidth_px", Value::number(p.meanshift_bandwidth_px));
  t.set("params.speed_frames", Value::integer(p.speed_frames));
  if (p.jump_gravity_px_s2 > 0) t.set("params.jump_gravity_px_s2", Value::number(p.jump_gravity_px_s2));
  if (p.jump_rise_speed_px_s > 0) t.set("params.jump_rise_speed_px_s", Value::number(p.jump_rise_speed_px_s));
  return t;
}

Result<Program> load_program(const std::string& path, const std::string& text, const PrimitiveRegistry& reg) {
  Program p;
  p.path = path;
  try {
    YAML::Node root = YAML::Load(text);
    Parser(reg, p).parse(root);
    check_graph(p);
  } catch (const LoadError& e) {
    return Status::error(path + ":" + std::to_string(e.line) + ": " + e.reason);
  } catch (const YAML::Exception& e) {
    return Status::error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return p;
}

Result<Program> load_program_file(const std::string& path, const PrimitiveRegistry& reg) {
  auto text = memory::read_text_file(path);
  if (!text) return text.status();
  return load_program(path, *text, reg);
}

Result<Script> bind_script(const Program& program, const TaskBinding& task, const PrimitiveRegistry& reg) {
  Script s;
  s.program = program;
  s.registry = &reg;
  for (const auto& d : program.params) {
    const Value* v = d.bind.empty() ? nullptr : task.find(d.bind);
    if (v) {
      if (type_accepts(d.type, v->type)) {
        s.param_values.push_back(d.type == ValueType::Number ? Value::number(v->num) : *v);
      } else if (d.type == ValueType::Int && v->type == ValueType::Number && v->num == std::floor(v->num)) {
        s.param_values.push_back(Value::integer(static_cast<int64_t>(v->num)));
      } else {
        return Status::error(program.path + ":" + std::to_string(d.line) + ": type error: parameter '" + d.name +
                             "' is " + type_name(d.type) + " but the task's '" + d.bind + "' is " + type_name(v->type));
      }
    } else if (d.has_default) {
      s.param_values.push_back(d.fallback);
    } else {
      return Status::error(program.path + ":" + std::to_string(d.line) + ": parameter '" + d.name +
                           "' is not bound: the task has no '" + d.bind + "' and there is no default");
    }
  }
  // Resolve every call's arguments into final values (the script constructor).
  std::string err;
  auto bind_call = [&](CallSite& c) {
    const Primitive& prim = reg.at(c.prim);
    c.bound.clear();
    for (size_t i = 0; i < c.args.size(); ++i) {
      Value v = c.args[i].param_ref >= 0 ? s.param_values[c.args[i].param_ref] : c.args[i].literal;
      const ParamSpec& spec = prim.params[i];
      if (spec.type == ValueType::Number) v = Value::number(v.num);
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), v.str) == spec.choices.end() &&
          err.empty())
        err = program.path + ":" + std::to_string(c.line) + ": '" + prim.name + "." + spec.name + "' is bound to '" +
              v.str + "' (expected one of: " + join(spec.choices) + ")";
      if (spec.valid && !spec.valid(v) && err.empty())
        err = program.path + ":" + std::to_string(c.line) + ": '" + prim.name + "." + spec.name + "' is bound to '" +
              v.str + "' (expected " + spec.expected + ")";
      c.bound.push_back(std::move(v));
    }
  };
  for (auto& n : s.program.nodes) {
    if (n.kind == Node::Kind::If) bind_call(n.cond);
    for (auto& st : n.steps)
      if (st.kind == Step::Kind::Action) bind_call(st.call);
  }
  for (auto* steps : {&s.program.start, &s.program.frame})
    for (auto& st : *steps)
      if (st.kind == Step::Kind::Action) bind_call(st.call);
  if (!err.empty()) return Status::error(err);
  return s;
}

}  // namespace star::executive
