// Batch evaluation (`star-rt eval`): N games with seeds S..S+N-1, or one shard
// of them, on J worker threads (each with its own game and player), one
// GameRecord per game delivered in seed order. A player is either a
// ground-truth player (played by run_truth_episode) or a pixel agent (played by
// run_agent_episode in virtual, fixed-latency or real time); a factory makes one
// per worker, so the pixel agent plugs in as one more factory.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "agent/frame_agent.h"
#include "core/status.h"
#include "games/game.h"
#include "run/agent_runner.h"
#include "run/episode.h"
#include "run/results.h"

namespace star::run {

// ---- shards: the i-th of n disjoint contiguous seed ranges ------------------------
struct Shard {
  int index = 1;  // 1-based
  int count = 1;
};
// Parses "i/n" (1 <= i <= n).
Result<Shard> parse_shard(std::string_view text);
struct SeedRange {
  uint64_t first = 0;
  int count = 0;
};
// The seeds of `shard` out of `games` seeds from `seed`: the first games % n
// shards get one game more, so sizes differ by at most one. Needs games >= n.
Result<SeedRange> shard_range(uint64_t seed, int games, Shard shard);

// ---- players --------------------------------------------------------------------
// Scores the agent's perception against the truth after each agent step (the
// game still shows the frame the agent saw).
using PerceptionProbe = std::function<void(const Game& game, const Frame& frame, const FrameAgent& agent,
                                           PerceptionTally& tally)>;

struct EvalPlayer {
  std::unique_ptr<TruthPlayer> truth;  // reads the ground truth, or
  std::unique_ptr<FrameAgent> agent;   // sees only pixels
  PerceptionProbe probe;               // optional, agents only
  std::vector<std::string> perception_classes;  // the probe's class names
  // Called once with the game before each episode (the oracle reads its truth); may be empty.
  std::function<void(const Game&)> bind_game;
};
// Makes one player per worker thread (so it must be callable from any thread).
using PlayerFactory = std::function<Result<EvalPlayer>()>;

// The players this build knows: "oracle" (the STAR-RT agent's program on
// ground-truth perception, run/truth_vision.h), "planner" (a hand-written
// ground-truth player: the game's upper bound, used to collect data), "scripted" (a pixel
// agent that ignores the pixels and jumps to a rhythm: exercises the latency
// path), "star-rt" (the STAR-RT pixel agent, data from `data_dir`).
Result<PlayerFactory> make_player_factory(const std::string& player, const std::string& game,
                                          const std::string& data_dir = "");

// ---- the batch ----------------------------------------------------------------------
struct EvalOptions {
  std::string game = "rooftop";
  std::string player = "star-rt";  // recorded in each line
  SeedRange seeds{1, 10};
  int jobs = 1;
  Timing timing = Timing::Measured;  // pixel agents only
  double latency_s = 0.008;          // Timing::Fixed
  double max_seconds = 600;          // game seconds per game (truncated there)
};

// Mode name recorded in the results: virtual, fixed, realtime; truth for ground-truth players.
std::string mode_name(Timing t);
Result<Timing> parse_mode(const std::string& name);

// Plays one game.
GameRecord play_one(Game& game, EvalPlayer& player, uint64_t seed, const EvalOptions& options);

// Plays every seed; `on_record` sees each record in seed order (a failed
// Status stops the batch), `on_done` each record as soon as it is finished.
// Both are called under one lock. Returns the records in seed order.
Result<std::vector<GameRecord>> run_eval(const EvalOptions& options, const PlayerFactory& factory,
                                         const std::function<Status(const GameRecord&)>& on_record = {},
                                         const std::function<void(const GameRecord&)>& on_done = {});

}  // namespace star::run
