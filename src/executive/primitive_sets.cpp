#include "executive/primitive_sets.h"

namespace star::executive {

void register_unicorn_primitives(PrimitiveRegistry& reg);  // unicorn_primitives.cpp: curved platforms

namespace {
struct GameSet {
  const char* game;
  void (*add)(PrimitiveRegistry&);
};
// One line per game.
constexpr GameSet kSets[] = {
    {"rooftop", register_rooftop_primitives},
    {"dino", register_dino_primitives},
    {"unicorn", register_unicorn_primitives},
};
}  // namespace

std::vector<std::string> primitive_games() {
  std::vector<std::string> v;
  for (const auto& s : kSets) v.push_back(s.game);
  return v;
}

Result<PrimitiveRegistry> make_registry(const std::string& game) {
  PrimitiveRegistry reg;
  register_common_primitives(reg);
  bool found = false;
  for (const auto& s : kSets)
    if (game == s.game) { s.add(reg); found = true; }
  if (!found) {
    std::string known;
    for (const auto& s : kSets) known += (known.empty() ? "" : ", ") + std::string(s.game);
    return Status::error("primitives: no set for game '" + game + "' (expected one of: " + known + ")");
  }
  // `expect` names a predicate: now that all are registered, restrict it to them.
  // Only predicates whose parameters all have defaults can be expected (the monitor calls them without arguments).
  if (Primitive* e = reg.find_mutable("expect")) {
    e->params[0].choices.clear();
    for (int i = 0; i < reg.size(); ++i) {
      const Primitive& p = reg.at(i);
      bool all_optional = p.is_predicate;
      for (const auto& s : p.params) all_optional &= !s.required;
      if (all_optional) e->params[0].choices.push_back(p.name);
    }
  }
  return reg;
}

}  // namespace star::executive
