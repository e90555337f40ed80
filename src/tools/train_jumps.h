// Learns the jump model from logged jumps (paper, "EXTERNAL FUNCTIONS"): plays
// `rooftop` on one long flat roof (a tool may set the world up), presses the
// jump key for varied durations at varied speeds, logs the runner's height
// above the roof, the time, the key and the scroll speed from the ground truth
// (frame pixels), and fits executive::JumpModel by least squares.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "executive/jump_model.h"

namespace star::tools {

struct TrainJumpsDef {
  std::string game = "rooftop";
  int jumps = 400;
  uint64_t seed = 1;
  double min_speed = 100, max_speed = 800;  // world px/s (the frame is 2x)
  int max_press_ticks = 30;                 // up to 0.5 s: past the 350 ms cap on purpose
};

struct TrainJumpsResult {
  executive::JumpModel model;
  std::vector<executive::JumpSample> samples;
};

Result<TrainJumpsResult> train_jumps(const TrainJumpsDef& def);

// One row per logged tick: jump, t_s, height_px, key, speed_px_s, press_s.
Status write_jump_samples_csv(const std::vector<executive::JumpSample>& samples, const std::string& path);

}  // namespace star::tools
