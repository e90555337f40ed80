// star-rt eval: plays a batch of seeded games (or one shard of them) on J
// threads, writes one JSON line per game in seed order and prints a summary.
#include <fstream>
#include <memory>

#include "agent/star_rt.h"
#include "cli/command.h"
#include "run/dino_eval.h"
#include "run/eval.h"
#include "run/progress.h"
#include "tools/dino_labels.h"

namespace {

struct Options {
  std::string game = "rooftop";
  int games = 10;
  uint64_t seed = 1;
  std::string shard = "1/1";
  int jobs = 1;
  bool oracle = false;
  std::string player = "star-rt";
  std::string mode = "virtual";
  double latency_ms = 8;
  double max_minutes = 10;
  std::string data_dir;
  std::string out;
  bool json = false;
  bool quiet = false;
  std::string screen;              // "dino": Chromium's game in real time through the screen
  std::string program;             // --screen: CP task (default: the game's)
  std::string chromium = "chromium";
};

// --screen dino: N games of Chromium's dino in real time, one JSON line per game to --out.
star::Status eval_screen(const Options& o) {
  using namespace star;
  if (o.screen != "dino") return Status::error("--screen: " + o.screen + " (expected dino)");
  std::unique_ptr<FrameAgent> agent;
  if (o.player == "rules") {
    agent = std::make_unique<tools::DinoRuleAgent>(2);
  } else if (o.player == "star-rt") {
    agent::StarRtConfig cfg;
    cfg.game = "dino";
    cfg.data_dir = o.data_dir;
    if (!o.program.empty()) cfg.task = o.program;
    // Measured in `collect screen`'s logged jumps: the dino rises 67 ms after
    // the XTest press (capture, Chromium's input and its next frame).
    cfg.latency_s = (o.latency_ms == 8 ? 60 : o.latency_ms) / 1000.0;
    // The canvas is captured at 1200x300 (arcade scale 2 in the launcher's 1200x500 window).
    cfg.model_frame_w = 1200;
    cfg.model_frame_h = 300;
    auto a = agent::make_star_rt(cfg);
    if (!a) return a.status();
    agent = std::move(a.value());
  } else {
    return Status::error("--player: " + o.player + " (expected star-rt or rules with --screen dino)");
  }
  std::ofstream out;
  if (!o.out.empty()) {
    out.open(o.out, std::ios::binary | std::ios::trunc);
    if (!out) return Status::error("--out: cannot write '" + o.out + "' (expected a writable file path)");
  }
  run::DinoEvalDef def;
  def.games = o.games;
  def.max_minutes = o.max_minutes;
  def.chromium = o.chromium;
  if (!o.data_dir.empty()) def.digits_path = o.data_dir + "/models/dino/digits.txt";
  def.on_game = [&](const Json& g) {
    if (out.is_open()) out << g.dump() << "\n" << std::flush;
    if (!o.quiet) std::fprintf(stderr, "game %d: %d points in %.0f s%s\n", g["game"].get<int>(), g["score"].get<int>(),
                               g["seconds"].get<double>(), g["truncated"].get<bool>() ? " (truncated)" : "");
  };
  auto r = run::eval_dino_screen(*agent, def);
  if (!r) return r.status();
  Json j = r.value();
  j["player"] = o.player;
  j["mode"] = "screen";
  if (!o.out.empty()) j["out"] = o.out;
  cli::print_result(j, o.json);
  return Status::ok();
}

star::Status eval(const Options& o) {
  using namespace star::run;
  if (!o.screen.empty()) return eval_screen(o);
  auto shard = parse_shard(o.shard);
  if (!shard) return shard.status();
  auto seeds = shard_range(o.seed, o.games, shard.value());
  if (!seeds) return seeds.status();
  auto timing = parse_mode(o.mode);
  if (!timing) return timing.status();
  const std::string player = o.oracle ? "oracle" : o.player;
  auto factory = make_player_factory(player, o.game, o.data_dir);
  if (!factory) return factory.status();
  std::ofstream out;
  if (!o.out.empty()) {
    out.open(o.out, std::ios::binary | std::ios::trunc);
    if (!out) return star::Status::error("--out: cannot write '" + o.out + "' (expected a writable file path)");
  }
  EvalOptions eo;
  eo.game = o.game;
  eo.player = player;
  eo.seeds = seeds.value();
  eo.jobs = o.jobs;
  eo.timing = timing.value();
  eo.latency_s = o.latency_ms / 1000.0;
  eo.max_seconds = o.max_minutes * 60.0;
  ProgressBar bar(eo.seeds.count, !o.quiet);
  auto records = run_eval(
      eo, factory.value(),
      [&](const GameRecord& r) -> star::Status {
        if (!out.is_open()) return star::Status::ok();
        out << to_json(r).dump() << "\n";
        out.flush();  // a killed run keeps every finished game
        return out ? star::Status::ok() : star::Status::error("--out: writing '" + o.out + "' failed (expected free disk space)");
      },
      // A game of several runs (unicorn's wishes) scores points; one run, metres.
      [&](const GameRecord& r) { bar.add(r.score, r.runs.empty() ? "m" : "points"); });
  bar.finish();
  if (!records) return records.status();
  star::Json j = summarize(records.value());
  j["shard"] = o.shard;
  if (!o.out.empty()) j["out"] = o.out;
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("eval", "play a batch of seeded games and write one JSON line per game");
  cmd->add_option("--game", opt->game, "game name (star-rt games)");
  cmd->add_option("--games", opt->games, "games in the whole batch (all shards together)");
  cmd->add_option("--seed", opt->seed, "first seed of the batch: seeds S..S+N-1");
  cmd->add_option("--shard", opt->shard, "play only the i-th of n disjoint contiguous seed ranges (i/n, 1-based)");
  cmd->add_option("--jobs", opt->jobs, "worker threads, each with its own game and agent");
  cmd->add_option("--player", opt->player, "star-rt (pixel agent), oracle (ground truth) or scripted (fixed rhythm); --screen dino: star-rt or rules");
  cmd->add_flag("--oracle", opt->oracle, "same as --player oracle (oracle:PARTS, e.g. oracle:objects: only those of player, objects, lines from the truth, the rest from pixels)");
  cmd->add_option("--mode", opt->mode, "pixel agents: virtual (measured latency), fixed (--latency-ms) or realtime");
  cmd->add_option("--latency-ms", opt->latency_ms, "--mode fixed: the latency charged per agent step, ms");
  cmd->add_option("--max-minutes", opt->max_minutes, "truncate each game after this many game minutes");
  cmd->add_option("--data", opt->data_dir, "data folder (programs, models); default: the shipped data/");
  cmd->add_option("--out", opt->out, "write one JSON line per game to this file (JSONL)");
  cmd->add_flag("--json", opt->json, "machine-readable summary");
  cmd->add_flag("--quiet", opt->quiet, "no progress (a bar on a terminal, else a line a minute on stderr)");
  cmd->add_option("--screen", opt->screen, "play a real game through the screen in real time: dino (Chromium)");
  cmd->add_option("--program", opt->program, "--screen: the CP task (default: the game's)");
  cmd->add_option("--chromium", opt->chromium, "--screen dino: the Chromium executable");
  cmd->callback([&run, opt] { run = [opt] { return eval(*opt); }; });
}
STAR_REGISTER_COMMAND("eval", reg);

}  // namespace
