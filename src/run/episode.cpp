#include "run/episode.h"

#include <algorithm>

namespace star::run {

EpisodeResult run_truth_episode(Game& game, TruthPlayer& player, const EpisodeOptions& options) {
  game.reset(options.seed);
  player.reset();
  EpisodeResult r;
  r.seed = options.seed;
  const double dt = game.tick_seconds();
  GroundTruth truth;
  int64_t held = 0;  // ticks the jump key has been down
  while (!game.over()) {
    double t = r.frames * dt;
    if (options.max_seconds > 0 && t >= options.max_seconds) { r.truncated = true; break; }
    if (options.max_distance_m > 0 && game.score() >= options.max_distance_m) { r.truncated = true; break; }
    game.truth(truth);
    KeySet keys = player.act(truth, t);
    if (keys.has(Key::Jump)) {
      ++held;
    } else if (held > 0) {
      r.press_ms.push_back(held * dt * 1000);
      held = 0;
    }
    game.step(keys);
    ++r.frames;
  }
  if (held > 0) r.press_ms.push_back(held * dt * 1000);
  r.score = game.score();
  r.distance_m = game.score();
  r.game_seconds = r.frames * dt;
  r.cause = game.over() ? game.cause() : "";
  return r;
}

Json to_json(const EpisodeResult& r) {
  Json j;
  j["seed"] = r.seed;
  j["score"] = r.score;
  j["distance_m"] = r.distance_m;
  j["frames"] = r.frames;
  j["game_seconds"] = r.game_seconds;
  j["cause"] = r.truncated ? "truncated" : r.cause;
  j["truncated"] = r.truncated;
  j["presses"] = r.press_ms.size();
  if (!r.press_ms.empty()) {
    std::vector<double> p = r.press_ms;
    std::sort(p.begin(), p.end());
    j["press_ms_median"] = p[p.size() / 2];
    j["press_ms_max"] = p.back();
  }
  return j;
}

}  // namespace star::run
