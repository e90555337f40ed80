// star-rt bench game: headless step + render of a game on one thread, the
// way the virtual-time runner drives it. The oracle picks the keys (so the
// run reaches high speeds and busy scenes) outside the timed part.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <vector>

#include "cli/command.h"
#include "core/stats.h"
#include "core/image.h"
#include "games/game.h"
#include "run/oracle.h"
#include "run/unicorn_oracle.h"
#include "run/scripted.h"

namespace {

struct Options {
  std::string game = "rooftop";
  int64_t frames = 20000;
  uint64_t seed = 1;
  std::string out;
  bool json = false;
};

star::Status bench(const Options& o) {
  auto made = star::make_game(o.game);
  if (!made) return made.status();
  star::Game& game = **made;
  std::ofstream out;
  if (!o.out.empty()) {
    out.open(o.out);
    if (!out) return star::Status::error("--out: cannot write '" + o.out + "' (expected a writable file path)");
  }
  std::unique_ptr<star::run::TruthPlayer> player;
  if (o.game == "rooftop") player.reset(new star::run::RooftopOracle());
  else if (o.game == "unicorn") player.reset(new star::run::UnicornOracle());
  else player.reset(new star::run::ScriptedJumper());

  star::RgbImage frame(game.frame_width(), game.frame_height());
  star::GroundTruth truth;
  std::vector<double> total_us, step_us, render_us;
  total_us.reserve(o.frames);
  step_us.reserve(o.frames);
  render_us.reserve(o.frames);
  uint64_t seed = o.seed;
  game.reset(seed);
  player->reset();
  int64_t episode_frames = 0, episodes = 1;
  using Clock = std::chrono::steady_clock;
  double sum_us = 0;
  for (int64_t f = 0; f < o.frames; ++f) {
    if (game.over()) {
      game.reset(++seed);
      player->reset();
      episode_frames = 0;
      ++episodes;
    }
    game.truth(truth);
    star::KeySet keys = player->act(truth, episode_frames * game.tick_seconds());
    auto t0 = Clock::now();
    game.step(keys);
    auto t1 = Clock::now();
    game.render(frame.view());
    auto t2 = Clock::now();
    ++episode_frames;
    double s = std::chrono::duration<double, std::micro>(t1 - t0).count();
    double r = std::chrono::duration<double, std::micro>(t2 - t1).count();
    step_us.push_back(s);
    render_us.push_back(r);
    total_us.push_back(s + r);
    sum_us += s + r;
  }
  star::Json j;
  j["game"] = o.game;
  j["frames"] = o.frames;
  j["episodes"] = episodes;
  j["fps"] = sum_us > 0 ? o.frames / (sum_us * 1e-6) : 0.0;
  j["median_frame_us"] = star::percentile_of(total_us, 0.5);
  j["p99_frame_us"] = star::percentile_of(total_us, 0.99);
  j["median_step_us"] = star::percentile_of(step_us, 0.5);
  j["median_render_us"] = star::percentile_of(render_us, 0.5);
  if (out.is_open()) out << j.dump(2) << "\n";
  star::cli::print_result(j, o.json);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* g = star::cli::group(root, "bench", "benchmarks");
  auto* cmd = g->add_subcommand("game", "headless step+render speed of a game on one thread");
  cmd->add_option("--game", opt->game, "game name (star-rt games)");
  cmd->add_option("--frames", opt->frames, "frames to time")->check(CLI::Range(int64_t{1}, int64_t{100000000}));
  cmd->add_option("--seed", opt->seed, "first level seed (the next ones follow after each death)");
  cmd->add_option("--out", opt->out, "also write the figures as JSON to this file");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return bench(*opt); }; });
}
STAR_REGISTER_COMMAND("bench_game", reg);

}  // namespace
