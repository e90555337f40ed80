// `star-rt perceive`: how well the VH feed-forward pass finds the runner and the
// obstacles, by the paper's criteria, on frames of oracle play from seeds not
// used for training. By default (attention "agent", perceive_agent.cpp) the
// agent itself drives the pass; with attention "program" the pass is driven as
// the rooftop program drives it, from
// the previous evaluated frame (every `frame_stride` ticks): priming of the
// runner's third and of a 90 px band above the lines, floor 0.25, and the
// runner's last detection attended (FeedForwardPass::run's `attended`).
// Two fixed gaze rules (no fixation controller); when no stage reads the
// foveated frame they give the same counts and the pass runs once:
//   start:    where the START rule looks, (w/3, h/2) of the prepared frame;
//   obstacle: the centre of the nearest crate/bomb ahead of the runner, else as start.
// Criteria (prepared-frame pixels):
//   runner found: a runner detection within 1/4 of the runner's height of the
//     centre of its torso (GroundTruth::player_torso; the box centre where a
//     game gives no torso: rooftop, dino);
//   crate/bomb found: a detection of its class inside its art box;
//   false positive: a non-"other" detection that matches no object of its class.
// Only objects at least half inside the frame count.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "core/json.h"
#include "core/status.h"
#include "run/collect.h"
#include "vision/types.h"

namespace star::run {

// Counts for one frame or summed over many, per class id (runner 0, crate 1, bomb 2).
struct PerceiveCounts {
  std::vector<int> present, found, false_positives;
  int frames = 0;
  explicit PerceiveCounts(int classes = 4) : present(classes, 0), found(classes, 0), false_positives(classes, 0) {}
};

// At least half of the box inside the frame (only such objects are scored).
bool mostly_inside(const cv::Rect2f& box, cv::Size frame);
// The criteria above for one truth box and one detection of any class.
bool detection_matches(const LabelBox& truth, const vision::Detection& detection);

// Scores one frame's detections against the truth boxes (prepared px) by the criteria above.
void score_frame(const std::vector<LabelBox>& truth, const std::vector<vision::Detection>& detections,
                 cv::Size frame, int other_class, PerceiveCounts& counts);

struct PerceiveOptions {
  std::string game = "rooftop";
  // "agent": the STAR-RT agent itself sees every frame of the oracle's play
  // (its program primes, attends and moves the gaze; its keys are ignored), and
  // every frame_stride-th is scored: perception as the agent has it, with its
  // scroll-speed estimate checked against the truth. "program": the pass alone,
  // driven by a fixed emulation of the rooftop program (see above).
  std::string attention = "agent";
  // Attention "agent": who plays. "oracle" (the ground-truth player; the
  // agent's keys are ignored) or "agent" (the STAR-RT agent plays its own
  // game at a fixed one-tick latency, and its program knows its own presses).
  std::string player = "oracle";
  int frames = 5000;            // evaluated frames (each under both gaze rules)
  uint32_t seed_base = 5000;    // seeds seed_base, seed_base+1, ... (collect uses 1000-1059 by default)
  int frame_stride = 4;         // evaluate every Nth tick of play
  double max_game_seconds = 120;// per seed, then the next seed
  std::string classifier_path;  // default: vision::default_classifier_path(game)
  // The refinement's verifier CNN: empty = data/models/<game>/verifier.bin if it
  // exists, "none" = no verifier (agent::StarRtConfig::verifier_path).
  std::string verifier_path;
  std::string basis_path;       // default: vision::default_basis_path(game)
  std::function<void(int, int)> progress;  // frames done, total
  // Attention "agent": when set, one JSON line per missed object and per false
  // detection of each scored frame is written here (see describe_events), and
  // one {"event":"speed","truth","estimate" (-1: none yet),"player_state"} line
  // per scored frame (frame px/s, leftward), for finding out why an object is
  // missed or the speed is off.
  std::string events_path;
};

// The scored frame's misses and false detections, one JSON object each:
// {"event":"miss"|"false", "class", "x","y" (centre) ,"w","h" (misses: the truth box),
//  "samples_in_box", "votes_in_box" (samples there of its class), "best_conf" (its
//  class's highest confidence there), "nearest_max_px", "nearest_det" {"class","dx","dy"}}.
// False detections give their "votes" and "confidence" and the nearest truth box of any class.
std::vector<Json> describe_events(const std::vector<LabelBox>& truth, const vision::VisionOutput& out, cv::Size frame,
                                  const std::vector<std::string>& names);

Result<Json> perceive(const PerceiveOptions& options);

// The rates of one set of counts (class names in id order, "other" last):
// <name>_rate, <name>_present, <name>_fp_per_frame, object_rate, false_positives_per_frame.
Json perceive_report(const PerceiveCounts& counts, const std::vector<std::string>& names);
// attention == "agent" (perceive() dispatches here).
Result<Json> perceive_with_agent(const PerceiveOptions& options);

}  // namespace star::run
