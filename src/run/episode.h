// Playing one episode of a game with a player that reads the ground truth
// (the oracle, a scripted jumper): for evaluation baselines, data collection
// and tests. The pixel agent has its own runners; this loop never renders.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"
#include "core/keys.h"
#include "games/game.h"
#include "games/ground_truth.h"

namespace star::run {

// A player that sees the ground truth (never the pixels) and holds keys.
class TruthPlayer {
 public:
  virtual ~TruthPlayer() = default;
  virtual std::string_view name() const = 0;
  virtual void reset() {}
  // The keys to hold during the next tick, given the truth of the frame
  // shown at game_time (seconds since the episode began).
  virtual KeySet act(const GroundTruth& truth, double game_time) = 0;
};

struct EpisodeOptions {
  uint64_t seed = 1;
  double max_seconds = 600;     // game seconds; the episode is truncated there
  double max_distance_m = 0;    // > 0: truncate once the score reaches this
};

struct EpisodeResult {
  uint64_t seed = 0;
  double score = 0;
  double distance_m = 0;
  int64_t frames = 0;
  double game_seconds = 0;
  std::string cause;            // why it ended: the game's cause, or "" when truncated
  bool truncated = false;       // stopped by max_seconds / max_distance_m, not by a death
  std::vector<double> press_ms; // each jump key press, in ms of game time
};

EpisodeResult run_truth_episode(Game& game, TruthPlayer& player, const EpisodeOptions& options);

Json to_json(const EpisodeResult& r);

}  // namespace star::run
