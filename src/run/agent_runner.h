// Runners for a pixel agent (DESIGN.md section 3): the agent sees only
// rendered frames; its keys land when its processing is over.
//
// - Virtual time (Timing::Measured): the game ticks in fixed steps; every agent
//   step is charged its measured processing time: its keys take effect at the
//   observation time plus that time (rounded up to the next tick), and the next
//   frame it sees is the one current when it finished. Never more forgiving
//   than real time, only faster because the agent is.
// - Fixed latency (Timing::Fixed): as above with a constant charge, so runs
//   are bit-for-bit repeatable (tests).
// - Real time (Timing::Realtime): the game ticks on the wall clock at 60 Hz;
//   the agent takes the newest frame whenever it is free.
#pragma once
#include <functional>

#include "agent/frame_agent.h"
#include "core/clock.h"
#include "games/game.h"
#include "run/episode.h"

namespace star::run {

enum class Timing { Measured, Fixed, Realtime };

struct AgentRunOptions {
  uint64_t seed = 1;
  Timing timing = Timing::Measured;
  double fixed_latency_s = 0.008;  // Timing::Fixed: the charge per agent step
  double max_seconds = 600;        // game seconds; truncated there
  // Called with each frame the agent is shown (recorders, windows); may be empty.
  std::function<void(const Game&, const Frame&, const AgentDecision&)> on_frame;
  const Clock* clock = nullptr;    // Realtime: the wall clock (a SteadyClock when null)
};

struct AgentRunResult {
  EpisodeResult episode;
  int64_t agent_steps = 0;        // frames the agent processed
  double agent_ms_median = 0;     // measured processing time per step
  double agent_ms_p99 = 0;
  double agent_ms_mean = 0;
  Json stage_ms;                  // median per stage, from the agent's timings
};

AgentRunResult run_agent_episode(Game& game, FrameAgent& agent, const AgentRunOptions& options);

Json to_json(const AgentRunResult& r);

}  // namespace star::run
