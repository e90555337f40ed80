// Shared by the executive tests: the rooftop jump physics as a JumpModel, and
// a fixture that calls a game's registered primitives the way the vTE does, on
// an ExecutiveMemory the test fills by hand.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "executive/context.h"
#include "executive/jump_model.h"
#include "executive/primitive_sets.h"
#include "executive/program.h"
#include "executive/vte.h"

namespace star::executive::testing {

// The rooftop physics at 2x (frame px): gravity 1200 -> 2400, max vy 300 -> 600.
inline JumpModel rooftop_like_model() {
  JumpModel j;
  j.game = "rooftop";
  j.gravity_px_s2 = 2400;
  j.rise_px_s = 600;
  j.early_rise_px_s = 390;
  j.early_s = 0.08;
  j.max_fall_px_s = 600;
  j.press_cap_s = 0.35;
  j.limit_s_per_px_s = 1.0 / 4000;
  return j;
}

// A game's registry and memories at a frame size, with a jump model; pred()
// and act() call a primitive with its declared defaults, the first arguments
// replaced by `args` (pred_named, and act's `named`: the arguments of those names).
class PrimitiveFixture : public ::testing::Test {
 protected:
  void init(const std::string& game, int w, int h, const JumpModel& model) {
    auto r = make_registry(game);
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    reg_ = std::move(r.value());
    ASSERT_TRUE(mem_.init(w, h).is_ok());
    jm_ = model;
  }
  ExecutionContext ctx(double t) {
    ExecutionContext c = mem_.context(t, 1.0 / 60);
    c.jump_model = &jm_;
    c.registry = &reg_;
    c.latency_s = 1.0 / 60;
    return c;
  }
  std::vector<Value> arguments(const Primitive& p, const std::vector<Value>& args) const {
    std::vector<Value> all;
    for (size_t i = 0; i < p.params.size(); ++i) all.push_back(i < args.size() ? args[i] : p.params[i].fallback);
    return all;
  }
  bool pred(const std::string& name, ExecutionContext& c, const std::vector<Value>& args = {}) {
    const Primitive* p = reg_.find(name);
    EXPECT_NE(p, nullptr) << name;
    if (!p) return false;
    std::vector<Value> all = arguments(*p, args);
    return p->predicate(c, Args(all.data(), static_cast<int>(all.size())));
  }
  // The declared defaults, the arguments of the names given replaced.
  std::vector<Value> named_arguments(const std::string& name, const Primitive& p,
                                     const std::map<std::string, Value>& named) const {
    std::vector<Value> all = arguments(p, {});
    for (const auto& [n, v] : named) {
      size_t i = 0;
      while (i < p.params.size() && p.params[i].name != n) ++i;
      EXPECT_LT(i, p.params.size()) << name << " has no parameter " << n;
      if (i < p.params.size()) all[i] = v;
    }
    return all;
  }
  bool pred_named(const std::string& name, ExecutionContext& c, const std::map<std::string, Value>& named) {
    const Primitive* p = reg_.find(name);
    EXPECT_NE(p, nullptr) << name;
    if (!p) return false;
    std::vector<Value> all = named_arguments(name, *p, named);
    return p->predicate(c, Args(all.data(), static_cast<int>(all.size())));
  }
  Status act(const std::string& name, ExecutionContext& c, const std::map<std::string, Value>& named = {}) {
    const Primitive* p = reg_.find(name);
    EXPECT_NE(p, nullptr) << name;
    if (!p) return Status::error("no primitive " + name);
    std::vector<Value> all = named_arguments(name, *p, named);
    return p->action(c, Args(all.data(), static_cast<int>(all.size())));
  }
  PrimitiveRegistry reg_;
  ExecutiveMemory mem_;
  JumpModel jm_;
};

}  // namespace star::executive::testing
