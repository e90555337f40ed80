// star-rt play: plays one game headless with a chosen player and prints the
// score. The default player is the STAR-RT pixel agent with the shipped models;
// --oracle reads the ground truth (the upper-bound baseline). The players and
// the timing modes are those of `star-rt eval` (src/run/eval.h).
#include <fstream>
#include <memory>

#include "cli/command.h"
#include "core/paths.h"
#include "games/game.h"
#include "run/eval.h"
#include "run/results.h"

namespace {

struct Options {
  std::string game = "rooftop";
  uint64_t seed = 1;
  bool oracle = false;
  std::string player = "star-rt";
  std::string mode = "virtual";
  double latency_ms = 8;
  double max_seconds = 600;
  std::string data;
  std::string out;
  bool json = false;
};

star::Status play(const Options& o) {
  auto game = star::make_game(o.game);
  if (!game) return game.status();
  auto timing = star::run::parse_mode(o.mode);
  if (!timing) return timing.status();
  const std::string player = o.oracle ? "oracle" : o.player;
  auto factory = star::run::make_player_factory(player, o.game, o.data.empty() ? star::default_data_dir() : o.data);
  if (!factory) return factory.status();
  auto p = (*factory)();
  if (!p) return p.status();
  std::ofstream out;
  if (!o.out.empty()) {
    out.open(o.out);
    if (!out) return star::Status::error("--out: cannot write '" + o.out + "' (expected a writable file path)");
  }
  star::run::EvalOptions eo;
  eo.game = o.game;
  eo.player = player;
  eo.timing = timing.value();
  eo.latency_s = o.latency_ms / 1000.0;
  eo.max_seconds = o.max_seconds;
  auto r = star::run::play_one(**game, p.value(), o.seed, eo);
  star::Json j = star::run::to_json(r);
  if (out.is_open()) out << j.dump(2) << "\n";
  if (o.json) {
    star::cli::print_result(j, true);
  } else {
    star::Json brief;
    for (const char* k : {"game", "player", "mode", "seed", "score", "distance_m", "frames", "cause", "agent_ms_median",
                          "agent_ms_p99"})
      if (j.contains(k)) brief[k] = j[k];
    star::cli::print_result(brief, false);
  }
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("play", "play one game headless and print its score");
  cmd->add_option("--game", opt->game, "game name (star-rt games)");
  cmd->add_option("--seed", opt->seed, "level seed");
  cmd->add_option("--player", opt->player, "who plays: star-rt (the pixel agent), oracle (reads ground truth), scripted");
  cmd->add_flag("--oracle", opt->oracle, "same as --player oracle");
  cmd->add_option("--mode", opt->mode, "virtual (measured latency), fixed (--latency-ms), realtime (wall clock)");
  cmd->add_option("--latency-ms", opt->latency_ms, "mode fixed: the latency charged per agent step")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--max-seconds", opt->max_seconds, "truncate after this many game seconds")->check(CLI::Range(0.001, 1e7));
  cmd->add_option("--data", opt->data, "data folder with programs/ and models/ (default: the shipped data/)");
  cmd->add_option("--out", opt->out, "also write the result as JSON to this file");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return play(*opt); }; });
}
STAR_REGISTER_COMMAND("play", reg);

}  // namespace
