#include "executive/registry.h"

#include <algorithm>

namespace star::executive {

int Primitive::param_index(const std::string& n) const {
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == n) return static_cast<int>(i);
  return -1;
}

void PrimitiveRegistry::add_predicate(std::string name, std::vector<ParamSpec> params, PredicateFn fn, std::string doc) {
  Primitive p;
  p.name = std::move(name);
  p.is_predicate = true;
  p.params = std::move(params);
  p.predicate = std::move(fn);
  p.doc = std::move(doc);
  int i = index_of(p.name);
  if (i >= 0) prims_[i] = std::move(p); else prims_.push_back(std::move(p));
}

void PrimitiveRegistry::add_action(std::string name, std::vector<ParamSpec> params, ActionFn fn, std::string doc) {
  Primitive p;
  p.name = std::move(name);
  p.params = std::move(params);
  p.action = std::move(fn);
  p.doc = std::move(doc);
  int i = index_of(p.name);
  if (i >= 0) prims_[i] = std::move(p); else prims_.push_back(std::move(p));
}

int PrimitiveRegistry::index_of(const std::string& name) const {
  for (size_t i = 0; i < prims_.size(); ++i)
    if (prims_[i].name == name) return static_cast<int>(i);
  return -1;
}

const Primitive* PrimitiveRegistry::find(const std::string& name) const {
  int i = index_of(name);
  return i < 0 ? nullptr : &prims_[i];
}

Primitive* PrimitiveRegistry::find_mutable(const std::string& name) {
  int i = index_of(name);
  return i < 0 ? nullptr : &prims_[i];
}

std::vector<std::string> PrimitiveRegistry::predicate_names() const {
  std::vector<std::string> v;
  for (const auto& p : prims_)
    if (p.is_predicate) v.push_back(p.name);
  return v;
}

static int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    prev.swap(cur);
  }
  return prev[b.size()];
}

std::string PrimitiveRegistry::nearest(const std::string& name) const {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& p : prims_) {
    int d = edit_distance(name, p.name);
    if (d < best_d) { best_d = d; best = p.name; }
  }
  return best_d <= std::max<int>(2, static_cast<int>(name.size()) / 3) ? best : "";
}

}  // namespace star::executive
