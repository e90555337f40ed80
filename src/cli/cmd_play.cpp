// star-rt play: plays one game headless with a chosen player and prints the
// score. Players that read the ground truth (oracle, scripted) live in
// src/run; make_player() is where the pixel agent joins as another name.
#include <fstream>
#include <memory>

#include "cli/command.h"
#include "games/game.h"
#include "run/episode.h"
#include "run/oracle.h"
#include "run/scripted.h"

namespace {

struct Options {
  std::string game = "rooftop";
  uint64_t seed = 1;
  bool oracle = false;
  std::string player = "scripted";
  double max_seconds = 600;
  double max_distance = 0;
  std::string out;
  bool json = false;
};

star::Result<std::unique_ptr<star::run::TruthPlayer>> make_player(const std::string& name, const std::string& game) {
  if (name == "scripted") return std::unique_ptr<star::run::TruthPlayer>(new star::run::ScriptedJumper());
  if (name == "oracle") {
    if (game != "rooftop") return star::Status::error("--player oracle: game '" + game + "' (expected rooftop)");
    return std::unique_ptr<star::run::TruthPlayer>(new star::run::RooftopOracle());
  }
  return star::Status::error("--player: '" + name + "' (expected oracle or scripted)");
}

star::Status play(const Options& o) {
  auto game = star::make_game(o.game);
  if (!game) return game.status();
  auto player = make_player(o.oracle ? "oracle" : o.player, o.game);
  if (!player) return player.status();
  std::ofstream out;
  if (!o.out.empty()) {
    out.open(o.out);
    if (!out) return star::Status::error("--out: cannot write '" + o.out + "' (expected a writable file path)");
  }
  star::run::EpisodeOptions eo;
  eo.seed = o.seed;
  eo.max_seconds = o.max_seconds;
  eo.max_distance_m = o.max_distance;
  auto r = star::run::run_truth_episode(**game, **player, eo);
  star::Json j;
  j["game"] = o.game;
  j["player"] = std::string((*player)->name());
  j.update(star::run::to_json(r));
  if (out.is_open()) out << j.dump(2) << "\n";
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("play", "play one game headless and print its score");
  cmd->add_option("--game", opt->game, "game name (star-rt games)");
  cmd->add_option("--seed", opt->seed, "level seed");
  cmd->add_option("--player", opt->player, "who plays: scripted (fixed jump rhythm) or oracle (reads ground truth)");
  cmd->add_flag("--oracle", opt->oracle, "same as --player oracle");
  cmd->add_option("--max-seconds", opt->max_seconds, "truncate after this many game seconds")->check(CLI::Range(0.001, 1e7));
  cmd->add_option("--max-distance", opt->max_distance, "truncate once the score reaches this (0: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--out", opt->out, "also write the result as JSON to this file");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return play(*opt); }; });
}
STAR_REGISTER_COMMAND("play", reg);

}  // namespace
