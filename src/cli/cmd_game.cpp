// star-rt game <name>: human play in an SDL2 window at real time. The game
// ticks at its fixed rate on the wall clock and every tick is shown; X or
// space is the jump key (hold for higher). Retry after game over is the game's
// own business: keys are simply passed on. For tests: --log-state prints one
// JSON line per tick (with the runner's true y: this is a tool, not the agent),
// after one {"window":"shown"} line once the window is first drawn,
// and --start-paused holds the reset frame until a key or --pause-timeout.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/command.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "tools/window.h"

namespace {
struct Options {
  std::string game;
  uint64_t seed = 1;
  int scale = 1;
  bool log_state = false;
  bool start_paused = false;
  double pause_timeout_s = 0;  // 0: wait for a key
  double max_seconds = 0;      // 0: until Escape or close
  bool json = false;
};

star::Status run_game(const Options& o) {
  using star::tools::Window;
  auto game = star::make_game(o.game);
  if (!game) return game.status();
  star::Game& g = **game;
  const bool two_keys = o.game == "unicorn";
  g.reset(o.seed);
  star::tools::WindowDef wd;
  wd.title = "star-rt " + o.game;
  wd.width = g.frame_width();
  wd.height = g.frame_height();
  wd.scale = o.scale;
  auto win = Window::open(wd);
  if (!win) return win.status();
  star::RgbImage frame(g.frame_width(), g.frame_height());
  star::GroundTruth truth;
  g.render(frame.view());
  if (auto s = (*win)->show(frame.view()); !s) return s;
  if (o.log_state) {  // the window is up and drawn: tools may look for it now (no "tick" key)
    std::printf("{\"window\":\"shown\",\"width\":%d,\"height\":%d}\n", g.frame_width() * o.scale,
                g.frame_height() * o.scale);
    std::fflush(stdout);
  }

  using clock = std::chrono::steady_clock;
  const double dt = g.tick_seconds();
  auto t_open = clock::now();
  auto seconds_since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  bool quit = false;
  if (o.start_paused) {
    while (!quit) {
      (*win)->poll();
      if ((*win)->close_requested() || (*win)->held(Window::KeyName::Escape)) quit = true;
      if ((*win)->presses() > 0) break;  // the key also reaches the first tick below
      if (o.pause_timeout_s > 0 && seconds_since(t_open) >= o.pause_timeout_s) break;
      if (o.max_seconds > 0 && seconds_since(t_open) >= o.max_seconds) quit = true;
      if (auto s = (*win)->show(frame.view()); !s) return s;  // keeps the window drawn after exposes
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  auto t0 = clock::now();
  int64_t ticks_done = 0;
  bool first_poll = true;
  while (!quit) {
    if (!first_poll) (*win)->poll();
    first_poll = false;
    // pressed(): a tap (down and up between two polls) must quit too.
    if ((*win)->close_requested() || (*win)->held(Window::KeyName::Escape) || (*win)->pressed(Window::KeyName::Escape))
      break;
    if (o.max_seconds > 0 && seconds_since(t_open) >= o.max_seconds) break;
    // unicorn: Z (or space) jumps and X dashes, as in the original; other games jump with X or space.
    const Window::KeyName jump_key = two_keys ? Window::KeyName::Z : Window::KeyName::X;
    const bool jump = (*win)->held(jump_key) || (*win)->held(Window::KeyName::Space) ||
                      (*win)->pressed(jump_key) || (*win)->pressed(Window::KeyName::Space);
    star::KeySet keys;
    keys.set(star::Key::Jump, jump);
    if (two_keys) keys.set(star::Key::Dash, (*win)->held(Window::KeyName::X) || (*win)->pressed(Window::KeyName::X));
    keys.set(star::Key::Down, (*win)->held(Window::KeyName::Down));
    // Fixed ticks on the wall clock: catch up at most 4 ticks after a stall
    // (a dragged window), then drop the backlog rather than run fast.
    int64_t due = static_cast<int64_t>(seconds_since(t0) / dt) + 1;
    if (due - ticks_done > 4) ticks_done = due - 4;
    for (; ticks_done < due; ++ticks_done) {
      g.step(keys);
      if (o.log_state) {
        g.truth(truth);
        // t_s: wall-clock seconds since ticking began, to check the real-time rate.
        std::printf("{\"tick\":%lld,\"t_s\":%.4f,\"score\":%.3f,\"over\":%s,\"y\":%.3f,\"jump\":%s}\n",
                    static_cast<long long>(g.ticks()), seconds_since(t0), g.score(), g.over() ? "true" : "false",
                    truth.player.y, jump ? "true" : "false");
      }
      // Render every tick; the newest one is shown.
      g.render(frame.view());
    }
    if (o.log_state) std::fflush(stdout);
    if (auto s = (*win)->show(frame.view()); !s) return s;
    auto next = t0 + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(ticks_done * dt));
    std::this_thread::sleep_until(next);
  }
  star::Json j;
  j["game"] = o.game;
  j["seed"] = o.seed;
  j["distance_m"] = g.score();
  j["ticks"] = g.ticks();
  j["over"] = g.over();
  j["cause"] = g.cause();
  star::cli::print_result(j, o.json || o.log_state);
  return star::Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("game", "play a game yourself in a window (X or space jumps; unicorn: Z jumps, X dashes; Escape quits)");
  cmd->add_option("name", opt->game, "game to play (see star-rt games)")->required();
  cmd->add_option("--seed", opt->seed, "level seed");
  cmd->add_option("--scale", opt->scale, "window pixels per frame pixel")->check(CLI::Range(1, 4));
  cmd->add_flag("--log-state", opt->log_state, "print one JSON line per tick (tick, score, over, runner y, jump)");
  cmd->add_flag("--start-paused", opt->start_paused, "show the reset frame until a key is pressed");
  cmd->add_option("--pause-timeout", opt->pause_timeout_s, "with --start-paused: start anyway after S seconds")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-seconds", opt->max_seconds, "quit after S seconds (tests)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", opt->json, "machine-readable result");
  cmd->callback([&run, opt] { run = [opt] { return run_game(*opt); }; });
}
STAR_REGISTER_COMMAND("game", reg);
}  // namespace
