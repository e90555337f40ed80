// The primitives Cognitive Programs are made of: PREDICATES (the diamonds of the
// paper's Figure 5: "runner found?") and ACTIONS (its grey boxes: press a key,
// move the gaze). Each is a C++ function registered by name with typed
// parameters; a program names them and gives (possibly unbound, `$name`)
// arguments, which the loader checks against the ParamSpecs here. A new game
// adds a register_<game>_primitives() function (see primitive_sets.h); the
// interpreter never changes.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/status.h"
#include "memory/value.h"

namespace star::executive {

using memory::Value;
using memory::ValueType;

struct ExecutionContext;

struct ParamSpec {
  std::string name;
  ValueType type = ValueType::Number;
  bool required = true;
  Value fallback;                     // used when !required and the program gives none
  std::vector<std::string> choices;   // for strings: the allowed values (empty: any)
  std::string doc;                    // units and range
  // For values with a format of their own: false refuses the value when the
  // program is loaded or bound, with `expected` in the message (null: any).
  bool (*valid)(const Value&) = nullptr;
  std::string expected;
  ParamSpec&& checked(bool (*f)(const Value&), std::string what) && {
    valid = f;
    expected = std::move(what);
    return std::move(*this);
  }

  static ParamSpec req(std::string n, ValueType t, std::string doc = "") {
    ParamSpec p; p.name = std::move(n); p.type = t; p.doc = std::move(doc); return p;
  }
  static ParamSpec opt(std::string n, Value def, std::string doc = "") {
    ParamSpec p; p.name = std::move(n); p.type = def.type; p.required = false; p.fallback = std::move(def);
    p.doc = std::move(doc); return p;
  }
  static ParamSpec one_of(std::string n, std::vector<std::string> c, std::string doc = "") {
    ParamSpec p; p.name = std::move(n); p.type = ValueType::String; p.choices = std::move(c); p.doc = std::move(doc);
    return p;
  }
  static ParamSpec one_of_opt(std::string n, std::vector<std::string> c, std::string def, std::string doc = "") {
    ParamSpec p = one_of(std::move(n), std::move(c), std::move(doc)); p.required = false;
    p.fallback = Value::string(std::move(def)); return p;
  }
};

// A call's bound arguments, in the order of the primitive's ParamSpecs.
class Args {
 public:
  Args(const Value* v, int n) : v_(v), n_(n) {}
  int size() const { return n_; }
  double num(int i) const { return v_[i].num; }
  int64_t integer(int i) const { return v_[i].i; }
  bool flag(int i) const { return v_[i].b; }
  const std::string& str(int i) const { return v_[i].str; }
  const Value& at(int i) const { return v_[i]; }

 private:
  const Value* v_;
  int n_;
};

using PredicateFn = std::function<bool(ExecutionContext&, const Args&)>;
using ActionFn = std::function<Status(ExecutionContext&, const Args&)>;

struct Primitive {
  std::string name;
  bool is_predicate = false;
  std::vector<ParamSpec> params;
  PredicateFn predicate;
  ActionFn action;
  std::string doc;
  int param_index(const std::string& n) const;
};

class PrimitiveRegistry {
 public:
  void add_predicate(std::string name, std::vector<ParamSpec> params, PredicateFn fn, std::string doc = "");
  void add_action(std::string name, std::vector<ParamSpec> params, ActionFn fn, std::string doc = "");
  const Primitive* find(const std::string& name) const;
  Primitive* find_mutable(const std::string& name);
  std::vector<std::string> predicate_names() const;
  int index_of(const std::string& name) const;  // -1 if unknown
  const Primitive& at(int i) const { return prims_[i]; }
  int size() const { return static_cast<int>(prims_.size()); }
  // The closest registered name (edit distance), for "did you mean" hints.
  std::string nearest(const std::string& name) const;

 private:
  std::vector<Primitive> prims_;
};

}  // namespace star::executive
