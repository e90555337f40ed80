// star-rt play: plays one game headless with a chosen player and prints the
// score. The default player is the STAR-RT pixel agent with the shipped models;
// --oracle reads the ground truth (the upper-bound baseline). The players and
// the timing modes are those of `star-rt eval` (src/run/eval.h).
//
// --screen plays whatever window is there instead (run/screen_runner.h): the
// StarRt agent with the models and primitives of --game and the program
// --program, frames captured from --window, keys sent through XTest, in real
// time. For --game dino the capture is the game's canvas (found from its
// pixels). --show opens a window that shows what the agent sees.
#include <filesystem>
#include <fstream>
#include <memory>

#include "agent/star_rt.h"
#include "cli/command.h"
#include "core/paths.h"
#include "games/game.h"
#include "run/agent_runner.h"
#include "run/dino_canvas.h"
#include "run/dino_game.h"
#include "run/eval.h"
#include "run/results.h"
#include "run/screen_runner.h"
#include "tools/window.h"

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
  bool show = false;
  bool trace = false;
  // --screen
  bool screen = false;
  std::string window;
  std::string program;
  std::string display;
  std::vector<int> region;
  double wait_window_s = 0;
  double screen_latency_ms = 60;
};

// Shows frames in an SDL window of the first frame's size (halved while wider than 1280).
struct Shower {
  std::unique_ptr<star::tools::Window> win;
  star::Status status = star::Status::ok();
  void show(const star::ImageView& img, const std::string& title) {
    if (!status) return;
    if (!win) {
      star::tools::WindowDef wd;
      wd.title = title;
      wd.width = img.width;
      wd.height = img.height;
      auto w = star::tools::Window::open(wd);
      if (!w) { status = w.status(); return; }
      win = std::move(w.value());
    }
    win->poll();
    status = win->show(img);
  }
};

// --program: a task name in <data>/programs, or a path to a program file.
star::Status program_of(const Options& o, star::agent::StarRtConfig& c) {
  if (o.program.empty()) return star::Status::ok();
  std::filesystem::path p(o.program);
  if (p.has_extension() || o.program.find('/') != std::string::npos) {
    if (!std::filesystem::is_regular_file(p))
      return star::Status::error("--program: " + o.program + " (expected a task name or an existing .yaml file)");
    c.programs_dir = p.parent_path().empty() ? "." : p.parent_path().string();
    c.task = p.stem().string();
  } else {
    c.task = o.program;
  }
  return star::Status::ok();
}

star::Status play_screen(const Options& o) {
  using namespace star;
  if (o.window.empty()) return Status::error("play --screen: --window is required (a title, id:0x.. or class:C)");
  agent::StarRtConfig cfg;
  cfg.game = o.game;
  cfg.data_dir = o.data;
  cfg.latency_s = o.screen_latency_ms / 1000.0;
  if (Status s = program_of(o, cfg); !s) return s;
  run::ScreenRunDef sd;
  sd.display = o.display;
  sd.window = o.window;
  sd.wait_window_s = o.wait_window_s;
  sd.jump_ends_down = o.game == "dino";  // as eval --screen dino plays (run/screen_runner.h)
  // Everything the agent needs must load before any key is sent.
  auto runner = run::ScreenRunner::open(sd);
  if (!runner) return runner.status();
  run::ScreenRunner& rn = **runner;
  if (!o.region.empty()) {
    if (o.region.size() != 4) return Status::error("--region: expected X Y W H");
    if (Status s = rn.set_region({o.region[0], o.region[1], o.region[2], o.region[3]}); !s) return s;
  } else if (o.game == "dino") {
    RgbImage whole;
    if (Status s = rn.grab_window(whole); !s) return s;
    auto c = run::find_dino_canvas(whole.view());
    if (!c) c = run::start_dino_and_find_canvas(rn);
    if (!c) return c.status();
    if (Status s = rn.set_region({c->x, c->y, c->width, c->height}); !s) return s;
  }
  // The jump model is learned in the captured frame's pixels.
  cfg.model_frame_w = rn.frame_width();
  cfg.model_frame_h = rn.frame_height();
  if (o.game == "rooftop") cfg.model_frame_w = 960, cfg.model_frame_h = 320;
  auto a = agent::make_star_rt(cfg);
  if (!a) return a.status();
  Shower shower;
  auto hook = [&](const Frame& f, const AgentDecision& d) {
    if (o.show) shower.show(f.image, "star-rt sees " + rn.window().title);
    if (o.trace) {
      // One line per frame on stderr: what the agent saw and decided (prepared-frame px).
      const auto& sc = (*a)->executive_memory().notepad.scene;
      std::string dets;
      for (const auto& det : (*a)->vision_output().detections)
        dets += std::to_string(det.class_id) + "@" + std::to_string(static_cast<int>(det.x)) + "," +
                std::to_string(static_cast<int>(det.y)) + " ";
      std::fprintf(stderr, "t %.3f path %s | dino %d %.0f,%.0f speed %d %.0f obst %d %d %.0f,%.0f | events %d | %s\n",
                   f.time_s, (*a)->vte_path().c_str(), sc.runner_known, sc.runner_x, sc.runner_y, sc.speed_valid,
                   sc.speed_px_s, sc.obstacle_found, sc.obstacle_class, sc.obstacle_x, sc.obstacle_y, d.n_events,
                   dets.c_str());
    }
    return static_cast<bool>(shower.status);
  };
  auto r = rn.run(**a, o.max_seconds, hook);
  if (!r) return r.status();
  if (!shower.status) return shower.status;
  Json j = run::to_json(*r);
  j["game"] = o.game;
  j["task"] = (*a)->config().task;
  j["mode"] = "screen";
  const auto& np = (*a)->executive_memory().notepad;
  j["agent_jumps"] = np.key.presses;
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    if (!out) return Status::error("--out: cannot write '" + o.out + "' (expected a writable file path)");
    out << j.dump(2) << "\n";
  }
  if (o.json) {
    cli::print_result(j, true);
  } else {
    Json brief;
    for (const char* k : {"game", "task", "window", "title", "width", "height", "capture_method", "frames", "seconds",
                          "frames_per_s", "jumps", "capture_ms_median", "agent_ms_median", "loop_ms_median", "stop"})
      brief[k] = j[k];
    cli::print_result(brief, false);
    std::printf("per-stage median ms:");
    for (auto& [k, v] : r->stage_ms_median.items()) std::printf(" %s %.2f", k.c_str(), v.get<double>());
    std::printf("\n");
  }
  return Status::ok();
}

star::Status play(const Options& o) {
  if (o.screen) return play_screen(o);
  if (!o.window.empty() || !o.program.empty())
    return star::Status::error("play: --window and --program need --screen (a real window)");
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
  star::Json j;
  if (o.show) {
    // The in-process agent, with each frame it is shown drawn in a window.
    if (!p->agent) return star::Status::error("--show: player '" + player + "' does not look at frames (expected a pixel agent)");
    Shower shower;
    star::run::AgentRunOptions ro;
    ro.seed = o.seed;
    ro.timing = timing.value();
    ro.fixed_latency_s = o.latency_ms / 1000.0;
    ro.max_seconds = o.max_seconds;
    ro.on_frame = [&](const star::Game&, const star::Frame& f, const star::AgentDecision&) {
      shower.show(f.image, "star-rt " + o.game + " (agent view)");
    };
    auto r = star::run::run_agent_episode(**game, *p->agent, ro);
    if (!shower.status) return shower.status;
    j = star::run::to_json(r);
    j["game"] = o.game;
    j["player"] = player;
    j["mode"] = star::run::mode_name(timing.value());
  } else {
    star::run::EvalOptions eo;
    eo.game = o.game;
    eo.player = player;
    eo.timing = timing.value();
    eo.latency_s = o.latency_ms / 1000.0;
    eo.max_seconds = o.max_seconds;
    auto r = star::run::play_one(**game, p.value(), o.seed, eo);
    j = star::run::to_json(r);
  }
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
  auto* cmd = root.add_subcommand("play", "play one game (headless, or a real window with --screen) and print its score");
  cmd->add_option("--game", opt->game, "game name (star-rt games); with --screen: whose models and primitives");
  cmd->add_option("--seed", opt->seed, "level seed");
  cmd->add_option("--player", opt->player, "who plays: star-rt (the pixel agent), oracle (reads ground truth), scripted");
  cmd->add_flag("--oracle", opt->oracle, "same as --player oracle (oracle:PARTS, e.g. oracle:objects: only those of player, objects, lines from the truth, the rest from pixels)");
  cmd->add_option("--mode", opt->mode, "virtual (measured latency), fixed (--latency-ms), realtime (wall clock)");
  cmd->add_option("--latency-ms", opt->latency_ms, "mode fixed: the latency charged per agent step")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--max-seconds", opt->max_seconds, "truncate after this many game (--screen: wall-clock) seconds")
      ->check(CLI::Range(0.001, 1e7));
  cmd->add_option("--data", opt->data, "data folder with programs/ and models/ (default: the shipped data/)");
  cmd->add_option("--out", opt->out, "also write the result as JSON to this file");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->add_flag("--show", opt->show, "show the frames the agent sees in a window (SDL2)");
  cmd->add_flag("--trace", opt->trace, "--screen: one line per frame on stderr (path, dino, speed, obstacle, detections)");
  cmd->add_flag("--screen", opt->screen, "play a real window through the screen adapter (XShm + XTest), in real time");
  cmd->add_option("--window", opt->window, "--screen: the window (title, contains:T, class:C or id:0x..)");
  cmd->add_option("--program", opt->program, "--screen: the CP (task name or .yaml path; default: the game's)");
  cmd->add_option("--display", opt->display, "--screen: X display (default $DISPLAY)");
  cmd->add_option("--region", opt->region, "--screen: capture X Y W H of the window only")->expected(4);
  cmd->add_option("--wait-window", opt->wait_window_s, "--screen: wait this many seconds for the window to appear");
  cmd->add_option("--screen-latency-ms", opt->screen_latency_ms, "--screen: what the program assumes a key takes to land");
  cmd->callback([&run, opt] { run = [opt] { return play(*opt); }; });
}
STAR_REGISTER_COMMAND("play", reg);

}  // namespace
