#include "run/dino_eval.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/paths.h"
#include "run/dino_canvas.h"
#include "run/dino_game.h"
#include "run/screen_runner.h"
#include "screen/dino_launcher.h"

namespace star::run {

Json to_json(const DinoGameRecord& r) {
  return Json{{"game", r.game}, {"score", r.score}, {"seconds", r.seconds}, {"truncated", r.truncated},
              {"night_frames", r.night_frames}};
}

Result<Json> eval_dino_screen(FrameAgent& agent, const DinoEvalDef& def) {
  if (def.games < 1) return Status::error("--games: " + std::to_string(def.games) + " (expected >= 1)");
  if (!(def.max_minutes > 0)) return Status::error("--max-minutes: " + std::to_string(def.max_minutes) + " (expected > 0)");
  const std::string dpath = def.digits_path.empty() ? default_data_dir() + "/models/dino/digits.txt" : def.digits_path;
  // The templates of `collect screen`; without them they are learned from the
  // counter during the first games (scores read as -1 until then).
  DigitReader learned;
  auto loaded = DigitReader::load(dpath);
  const bool learning = !loaded;
  Result<DigitReader> digits = loaded ? std::move(loaded) : Result<DigitReader>(learned);
  screen::DinoLaunchDef ld;
  ld.chromium = def.chromium;
  ld.die_with_parent = true;
  const double launched_s = screen::steady_now_s();
  auto session = screen::launch_dino(ld);
  if (!session) return session.status();
  ScreenRunDef sd;
  sd.display = (*session)->display;
  sd.window = "id:" + screen::window_hex((*session)->window.id);
  sd.jump_ends_down = true;
  auto runner = ScreenRunner::open(sd);
  if (!runner) return runner.status();
  ScreenRunner& rn = **runner;
  const double settle_left = launched_s + def.settle_s - screen::steady_now_s();
  if (settle_left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(settle_left));

  std::vector<DinoGameRecord> games;
  Json last_run;
  int harness_restarts = 0, reloads = 0;
  while (static_cast<int>(games.size()) < def.games) {
    auto canvas = start_dino_and_find_canvas(rn);
    if (!canvas) return canvas.status();
    DinoGameTracker tracker(canvas->scale, &digits.value());
    double over_at = screen::steady_now_s();
    bool truncated = false;
    agent.reset();
    auto hook = [&](const Frame& f, const AgentDecision&) -> bool {
      if (def.show) def.show(f);
      if (learning && !digits->complete() && tracker.running()) digits->learn(f.image, canvas->scale);
      const auto ev = tracker.update(f.image, f.time_s);
      const double now = screen::steady_now_s();
      if (ev == DinoGameTracker::Event::Over) {
        DinoGameRecord g;
        g.game = static_cast<int>(games.size()) + 1;
        g.score = tracker.score();
        g.seconds = f.time_s - tracker.started_s();
        g.night_frames = tracker.night_frames();
        games.push_back(g);
        if (def.on_game) def.on_game(to_json(g));
        over_at = now;
        return static_cast<int>(games.size()) < def.games;
      }
      if (tracker.running() && f.time_s - tracker.started_s() > def.max_minutes * 60) {
        DinoGameRecord g;
        g.game = static_cast<int>(games.size()) + 1;
        g.score = tracker.score();
        g.seconds = f.time_s - tracker.started_s();
        g.truncated = true;
        g.night_frames = tracker.night_frames();
        games.push_back(g);
        if (def.on_game) def.on_game(to_json(g));
        truncated = true;
        return false;
      }
      if (!tracker.running() && now - over_at > def.restart_wait_s) {
        (void)rn.keyboard().tap("space", 0.05);
        ++harness_restarts;
        over_at = now;
      }
      return true;
    };
    const double budget = (def.games - static_cast<double>(games.size())) * (def.max_minutes * 60 + 15);
    auto r = rn.run(agent, budget, hook);
    if (!r) return r.status();
    last_run = to_json(*r);
    if (r->stop == "max_seconds") break;
    if (truncated && static_cast<int>(games.size()) < def.games) {
      // A running game cannot be ended by keys short of crashing: reload the page.
      if (Status s = rn.focus(); !s) return s;
      if (Status s = rn.keyboard().tap("F5", 0.05); !s) return s;
      ++reloads;
      std::this_thread::sleep_for(std::chrono::seconds(3));
    }
  }
  Json j;
  Json arr = Json::array();
  int best = -1;
  double sum = 0;
  for (const auto& g : games) {
    arr.push_back(to_json(g));
    best = std::max(best, g.score);
    sum += std::max(0, g.score);
  }
  j["game"] = "dino";
  j["games"] = arr;
  j["scores"] = Json::array();
  for (const auto& g : games) j["scores"].push_back(g.score);
  j["best"] = best;
  j["mean"] = games.empty() ? 0.0 : sum / games.size();
  j["harness_restarts"] = harness_restarts;
  j["reloads"] = reloads;
  j["run"] = last_run;
  j["digits"] = learning ? (digits->complete() ? "learned during this run" : "not learned (scores -1)") : dpath;
  return j;
}

}  // namespace star::run
