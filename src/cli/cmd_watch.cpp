// star-rt watch: the visual debugger (docs/watch.md). The STAR-RT agent plays
// one game; after every agent step the debugger view (tools/debug_view.h) is
// drawn and shown in an SDL window, piped to ffmpeg (--record), and/or saved as
// a PNG (--snapshot). Window keys toggle the overlays. The runner is eval's
// (run/agent_runner.h) in the chosen timing mode; in virtual and fixed time the
// view costs the agent nothing (it runs between steps, outside the measured
// time); in real time it is part of the agent's latency.
#include <SDL2/SDL.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "agent/star_rt.h"
#include "cli/command.h"
#include "core/image_io.h"
#include "core/paths.h"
#include "core/stats.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "run/agent_runner.h"
#include "run/eval.h"
#include "run/truth_vision.h"
#include "tools/debug_view.h"
#include "tools/recorder.h"
#include "tools/window.h"

namespace {

using star::Status;
namespace tools = star::tools;

struct Options {
  std::string game = "rooftop";
  uint64_t seed = 1;
  std::string mode = "virtual";
  double latency_ms = 8;
  double max_seconds = 600;
  std::string record;
  std::string snapshot;
  int64_t at_frame = 0;
  int scale = 1;
  bool no_window = false;
  bool window = false;
  std::string overlays = "default";
  std::string background = "game";
  double pace = -1;  // -1: 1 with a window in virtual/fixed time, else 0
  std::string data;
  bool oracle = false;
  bool json = false;
};

// Forwards to a game and reports it over once the user asked to stop, so that
// the runner ends the episode the ordinary way.
class StoppableGame final : public star::Game {
 public:
  explicit StoppableGame(star::Game& g) : g_(g) {}
  void stop() { stop_ = true; }
  bool stopped() const { return stop_ && !g_.over(); }
  std::string_view name() const override { return g_.name(); }
  int frame_width() const override { return g_.frame_width(); }
  int frame_height() const override { return g_.frame_height(); }
  double tick_seconds() const override { return g_.tick_seconds(); }
  void reset(uint64_t seed) override { stop_ = false; g_.reset(seed); }
  void step(star::KeySet keys) override { g_.step(keys); }
  void render(star::ImageView out) const override { g_.render(out); }
  double score() const override { return g_.score(); }
  bool over() const override { return stop_ || g_.over(); }
  std::string cause() const override { return g_.over() ? g_.cause() : (stop_ ? "stopped" : ""); }
  int64_t ticks() const override { return g_.ticks(); }
  std::vector<uint8_t> save() const override { return g_.save(); }
  Status restore(const std::vector<uint8_t>& b) override { return g_.restore(b); }
  void truth(star::GroundTruth& out) const override { g_.truth(out); }

 private:
  star::Game& g_;
  bool stop_ = false;
};

// Window keys beyond tools::Window's fixed set: an SDL event watch sees every
// key-down while Window::poll() drains the queue.
struct KeyQueue {
  char keys[64];
  int n = 0;
  static int watch(void* self, SDL_Event* e) {
    auto* q = static_cast<KeyQueue*>(self);
    if (e->type == SDL_KEYDOWN && !e->key.repeat && q->n < 64) {
      const SDL_Keycode k = e->key.keysym.sym;
      if (k >= 32 && k < 127) q->keys[q->n++] = static_cast<char>(k);
    }
    return 1;
  }
};

Status watch(const Options& o) {
  auto timing = star::run::parse_mode(o.mode);
  if (!timing) return timing.status();
  auto overlays = tools::parse_overlays(o.overlays);
  if (!overlays) return overlays.status();
  auto background = tools::parse_background(o.background);
  if (!background) return background.status();
  if (o.at_frame < 0) return Status::error("--at-frame: " + std::to_string(o.at_frame) + " (expected a frame >= 0)");
  if (o.window && o.no_window) return Status::error("--window and --no-window: pick one (expected at most one)");
  const bool use_window = o.window || (!o.no_window && o.record.empty() && o.snapshot.empty());
  auto inner = star::make_game(o.game);
  if (!inner) return inner.status();
  StoppableGame game(**inner);

  // The pixel agent, or the same agent on ground-truth perception (--oracle).
  const std::string data_dir = o.data.empty() ? star::default_data_dir() : o.data;
  std::unique_ptr<star::agent::StarRt> pixel;
  std::unique_ptr<star::run::OracleStarRt> oracle;
  if (o.oracle) {
    if (o.game != "rooftop" && o.game != "unicorn")
      return Status::error("--oracle: no oracle plays '" + o.game + "' (expected --game rooftop or unicorn)");
    auto made = star::run::make_oracle_star_rt(o.game, data_dir);
    if (!made) return made.status();
    oracle = std::move(made.value());
    oracle->bind(game);
  } else {
    star::agent::StarRtConfig cfg;
    cfg.game = o.game;
    cfg.data_dir = data_dir;
    auto made = star::agent::make_star_rt(cfg);
    if (!made) return made.status();
    pixel = std::move(made.value());
  }
  const star::agent::StarRt& agent = oracle ? oracle->star_rt() : *pixel;
  star::FrameAgent& player = oracle ? static_cast<star::FrameAgent&>(*oracle) : *pixel;

  tools::DebugViewDef vd;
  vd.scale = o.scale;
  vd.background = background.value();
  tools::DebugView view;
  const cv::Size prep = agent.config().vision.prep.output;
  if (Status s = view.init(vd, game.frame_width(), game.frame_height(), prep.width, prep.height); !s) return s;

  std::unique_ptr<tools::Window> window;
  KeyQueue keys;
  if (use_window) {
    tools::WindowDef wd;
    wd.title = "star-rt watch " + o.game;
    wd.width = view.width();
    wd.height = view.height();
    auto w = tools::Window::open(wd);
    if (!w) return Status::error(w.message() + "; or run headless with --no-window, --record or --snapshot");
    window = std::move(w.value());
    SDL_AddEventWatch(&KeyQueue::watch, &keys);
  }
  tools::Recorder recorder;
  if (!o.record.empty()) {
    tools::RecorderDef rd;
    rd.path = o.record;
    rd.width = view.width();
    rd.height = view.height();
    rd.fps = static_cast<int>(std::lround(1.0 / game.tick_seconds()));
    if (Status s = recorder.open(rd); !s) return s;
  }

  const double pace = o.pace >= 0 ? o.pace : (use_window && timing.value() != star::run::Timing::Realtime ? 1.0 : 0.0);
  tools::OverlaySet ov = overlays.value();
  star::GroundTruth truth;
  std::vector<double> view_ms;
  Status failure;  // the first error inside the loop stops the game
  bool snapped = false, paused = false, have_view = false;
  int64_t last_index = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  const bool headless_snapshot_only = !use_window && o.record.empty() && !o.snapshot.empty();

  auto draw = [&](const star::Frame& f) -> Status {
    if (ov.on(tools::Overlay::Truth)) game.truth(truth);
    Status s = view.render(f, agent, ov, ov.on(tools::Overlay::Truth) ? &truth : nullptr);
    if (s) view_ms.push_back(view.last_render_ms());
    return s;
  };
  auto handle_keys = [&]() {
    window->poll();
    if (window->close_requested() || window->pressed(tools::Window::KeyName::Escape)) game.stop();
    for (int i = 0; i < keys.n; ++i) {
      const char k = keys.keys[i];
      if (k == ' ') paused = !paused;
      else if (k == 'q') game.stop();
      else if (k == '1') ov = tools::OverlaySet::all();
      else if (k == '0') ov = tools::OverlaySet::none();
      else if (tools::overlay_for_key(k) != tools::Overlay::Count) {
        const tools::Overlay id = tools::overlay_for_key(k);
        ov.toggle(id);
        std::fprintf(stderr, "star-rt watch: %s %s\n", tools::overlay_table()[static_cast<size_t>(id)].name,
                     ov.on(id) ? "on" : "off");
      }
    }
    const bool changed = keys.n > 0;
    keys.n = 0;
    return changed;
  };

  star::run::AgentRunOptions ro;
  ro.seed = o.seed;
  ro.timing = timing.value();
  ro.fixed_latency_s = o.latency_ms / 1000.0;
  ro.max_seconds = o.max_seconds;
  ro.on_frame = [&](const star::Game&, const star::Frame& f, const star::AgentDecision&) {
    if (failure.is_ok()) {
      // The buffer still holds the previous step's view: it stood for the ticks until this frame.
      if (recorder.is_open() && have_view) failure = recorder.write(view.view(), static_cast<int>(f.index - last_index));
    }
    view.update(f, agent);
    if (failure.is_ok()) failure = draw(f);
    have_view = true;
    last_index = f.index;
    if (!failure.is_ok()) {
      game.stop();
      return;
    }
    if (!o.snapshot.empty() && !snapped && f.index >= o.at_frame) {
      snapped = true;
      if (Status s = star::write_png(o.snapshot, view.view()); !s) failure = s;
      if (headless_snapshot_only) game.stop();
    }
    if (window) {
      if (handle_keys()) (void)draw(f);
      if (Status s = window->show(view.view()); !s) failure = s;
      while (paused && !game.over() && failure.is_ok()) {
        SDL_Delay(15);
        if (handle_keys()) (void)draw(f);
        if (Status s = window->show(view.view()); !s) failure = s;
      }
    }
    if (pace > 0) {
      const auto due = wall0 + std::chrono::duration<double>(f.time_s / pace);
      std::this_thread::sleep_until(std::chrono::time_point_cast<std::chrono::steady_clock::duration>(due));
    }
    if (!failure.is_ok()) game.stop();
  };
  star::run::AgentRunResult r = star::run::run_agent_episode(game, player, ro);
  if (window) SDL_DelEventWatch(&KeyQueue::watch, &keys);
  if (recorder.is_open()) {
    if (failure.is_ok() && have_view) failure = recorder.write(view.view(), 1);  // the last view, once
    if (Status s = recorder.close(); !s.is_ok() && failure.is_ok()) failure = s;
  }
  if (!failure.is_ok()) return failure;
  if (!o.snapshot.empty() && !snapped)
    return Status::error("--snapshot: the game ended at frame " + std::to_string(r.episode.frames) +
                         " before --at-frame " + std::to_string(o.at_frame) + " (expected an earlier frame)");

  star::Json j;
  j["game"] = o.game;
  j["seed"] = o.seed;
  j["mode"] = star::run::mode_name(timing.value());
  j["distance_m"] = r.episode.distance_m;
  j["frames"] = r.episode.frames;
  j["cause"] = game.stopped() ? std::string("stopped") : (r.episode.truncated ? std::string("truncated") : r.episode.cause);
  j["agent_steps"] = r.agent_steps;
  j["agent_ms_median"] = r.agent_ms_median;
  j["view"] = std::to_string(view.width()) + "x" + std::to_string(view.height());
  j["view_ms_median"] = star::median_of(view_ms);
  j["view_ms_p99"] = star::percentile_of(view_ms, 0.99);
  j["overlays"] = ov.names();
  if (!o.record.empty()) {
    j["record"] = o.record;
    j["record_frames"] = recorder.frames();
  }
  if (!o.snapshot.empty()) j["snapshot"] = o.snapshot;
  star::cli::print_result(j, o.json);
  return Status::ok();
}

std::string keys_help() {
  std::string s = "window keys: space pause, Escape or q quit, 1 all overlays, 0 none;";
  for (const auto& o : tools::overlay_table()) s += std::string(" ") + o.key + " " + o.name + ",";
  s.back() = '.';
  return s;
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("watch", "watch the STAR-RT agent play with its perception and decisions drawn on top");
  cmd->footer(keys_help() + "\noverlays: see docs/watch.md for what each draws and its colours.");
  cmd->add_option("--game", opt->game, "game name (star-rt games)");
  cmd->add_option("--seed", opt->seed, "level seed");
  cmd->add_option("--mode", opt->mode, "virtual (measured latency), fixed (--latency-ms), realtime (wall clock)");
  cmd->add_option("--latency-ms", opt->latency_ms, "mode fixed: the latency charged per agent step")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--max-seconds", opt->max_seconds, "stop after this many game seconds")->check(CLI::Range(0.001, 1e7));
  cmd->add_option("--record", opt->record, "write the view as an MP4 (ffmpeg, libx264, yuv420p, 60 fps of game time)");
  cmd->add_option("--snapshot", opt->snapshot, "write the view as a PNG at --at-frame");
  cmd->add_option("--at-frame", opt->at_frame, "--snapshot: the first agent step at or after this game frame (tick)");
  cmd->add_option("--scale", opt->scale, "view pixels per frame pixel, 1 to 4")->check(CLI::Range(1, 4));
  cmd->add_flag("--no-window", opt->no_window, "no window (headless)");
  cmd->add_flag("--window", opt->window, "show the window also with --record or --snapshot");
  std::string names;
  for (const auto& o : tools::overlay_table()) names += (names.empty() ? "" : ",") + std::string(o.name);
  cmd->add_option("--overlays", opt->overlays,
                  "default (all but truth), all, none, a list (" + names + ") or a list of -names to drop");
  cmd->add_option("--background", opt->background,
                  "game (the frame it saw, agent coordinates mapped back), prepared or foveated (the agent's 1024x256)");
  cmd->add_option("--pace", opt->pace,
                  "game seconds per wall second (0: as fast as it runs; default 1 with a window, else 0)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--data", opt->data, "data folder with programs/ and models/ (default: the shipped data/)");
  cmd->add_flag("--oracle", opt->oracle, "the same agent on ground-truth perception plays (rooftop, unicorn)");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return watch(*opt); }; });
}
STAR_REGISTER_COMMAND("watch", reg);

}  // namespace
