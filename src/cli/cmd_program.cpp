// star-rt program check FILE...: validates Cognitive Program files (parse,
// primitives, parameters, types, method graph, binding to the game's task) and
// prints "FILE: OK" or "FILE:LINE: reason" for each.
// star-rt program primitives --game G: the primitives a program for G may use.
#include <yaml-cpp/yaml.h>

#include <iostream>
#include <memory>

#include "cli/command.h"
#include "executive/primitive_sets.h"
#include "executive/program.h"
#include "games/game.h"
#include "memory/method_store.h"

namespace {

struct Options {
  std::vector<std::string> files;
  std::string game = "rooftop";
  bool json = false;
};

// The game a program is written for: its `game:` key, else its `task:`.
std::string game_of(const std::string& text) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsMap() && root["game"] && root["game"].IsScalar()) return root["game"].as<std::string>();
    if (root.IsMap() && root["task"] && root["task"].IsScalar()) return root["task"].as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return "";
}

star::Status check_one(const std::string& path) {
  using namespace star::executive;
  auto text = star::memory::read_text_file(path);
  if (!text) return text.status();
  const std::string game = game_of(*text);
  auto reg = make_registry(game.empty() ? "rooftop" : game);
  if (!reg) return star::Status::error(path + ":1: " + reg.message());
  auto prog = load_program(path, *text, *reg);
  if (!prog) return prog.status();
  // Bind to the game's task as the agent would: screen size from the game itself.
  int w = 960, h = 320;
  if (auto g = star::make_game(game); g.is_ok()) {
    w = (*g)->frame_width();
    h = (*g)->frame_height();
  }
  auto script = bind_script(*prog, make_task_binding(game, w, h, StarParameters{}), *reg);
  if (!script) return script.status();
  return star::Status::ok();
}

star::Json primitive_json(const star::executive::Primitive& p) {
  star::Json j;
  j["name"] = p.name;
  j["kind"] = p.is_predicate ? "predicate" : "action";
  j["doc"] = p.doc;
  star::Json params = star::Json::array();
  for (const auto& s : p.params) {
    star::Json q;
    q["name"] = s.name;
    q["type"] = star::memory::type_name(s.type);
    q["required"] = s.required;
    if (!s.required) q["default"] = s.fallback.to_string();
    if (!s.choices.empty()) q["choices"] = s.choices;
    if (!s.doc.empty()) q["doc"] = s.doc;
    params.push_back(q);
  }
  j["params"] = params;
  return j;
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto* group = star::cli::group(root, "program", "Cognitive Program files (the mLTM)");
  auto opt = std::make_shared<Options>();
  auto* check = group->add_subcommand("check", "validate CP files: prints OK or file:line: reason");
  check->add_option("files", opt->files, "program files (.yaml)")->required();
  check->add_flag("--json", opt->json, "machine-readable output");
  check->callback([&run, opt] {
    run = [opt] {
      star::Json files = star::Json::array();
      int bad = 0;
      for (const auto& f : opt->files) {
        star::Status s = check_one(f);
        star::Json e;
        e["path"] = f;
        e["ok"] = s.is_ok();
        if (!s.is_ok()) { e["error"] = s.message(); ++bad; }
        files.push_back(e);
        if (!opt->json) std::cout << (s.is_ok() ? f + ": OK" : s.message()) << "\n";
      }
      if (opt->json) {
        star::Json j;
        j["files"] = files;
        j["failed"] = bad;
        star::cli::print_result(j, true);
      }
      std::cout.flush();
      if (bad) return star::Status::error("program check: " + std::to_string(bad) + " of " +
                                          std::to_string(opt->files.size()) + " files refused");
      return star::Status::ok();
    };
  });
  auto popt = std::make_shared<Options>();
  auto* prims = group->add_subcommand("primitives", "list the predicates and actions a program may use");
  prims->add_option("--game", popt->game, "game whose primitive set to list")->capture_default_str();
  prims->add_flag("--json", popt->json, "machine-readable output");
  prims->callback([&run, popt] {
    run = [popt] {
      auto r = star::executive::make_registry(popt->game);
      if (!r) return r.status();
      star::Json list = star::Json::array();
      for (int i = 0; i < r->size(); ++i) list.push_back(primitive_json(r->at(i)));
      if (popt->json) {
        star::Json j;
        j["game"] = popt->game;
        j["primitives"] = list;
        star::cli::print_result(j, true);
        return star::Status::ok();
      }
      for (const auto& p : list) {
        std::cout << p["kind"].get<std::string>() << " " << p["name"].get<std::string>() << "(";
        bool first = true;
        for (const auto& q : p["params"]) {
          std::cout << (first ? "" : ", ") << q["name"].get<std::string>() << ": " << q["type"].get<std::string>();
          if (!q["required"].get<bool>()) std::cout << " = " << q["default"].get<std::string>();
          first = false;
        }
        std::cout << ")  " << p["doc"].get<std::string>() << "\n";
      }
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("program", reg);

}  // namespace
