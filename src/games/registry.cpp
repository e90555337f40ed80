#include <functional>
#include <map>

#include "games/game.h"
#include "games/rooftop/rooftop.h"
#include "games/unicorn/unicorn.h"

namespace star {

namespace {
const std::map<std::string, std::function<std::unique_ptr<Game>()>, std::less<>>& factories() {
  static const std::map<std::string, std::function<std::unique_ptr<Game>()>, std::less<>> f = {
      {"rooftop", [] { return std::unique_ptr<Game>(new rooftop::Rooftop()); }},
      {"unicorn", [] { return std::unique_ptr<Game>(new unicorn::Unicorn()); }},
  };
  return f;
}
}  // namespace

std::vector<std::string> game_names() {
  std::vector<std::string> names;
  for (const auto& [n, _] : factories()) names.push_back(n);
  return names;
}

Result<std::unique_ptr<Game>> make_game(std::string_view name) {
  auto it = factories().find(name);
  if (it == factories().end()) {
    std::string known;
    for (const auto& n : game_names()) known += (known.empty() ? "" : ", ") + n;
    return Status::error("unknown game '" + std::string(name) + "' (expected one of: " + known + ")");
  }
  return it->second();
}

}  // namespace star
