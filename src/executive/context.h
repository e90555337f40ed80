// What predicates and actions operate on: the ExecutionContext the vTE passes
// to every primitive. It points at the memories (vWM blackboard and fixation
// history, tWM ring and notepad), the vAE's priming maps, the FC, the external
// functions' state and the jump model; it carries this frame's peripheral AIM
// map; and it collects the frame's outputs (keys, next gaze).
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "core/keys.h"
#include "core/status.h"
#include "executive/camera_pull.h"
#include "executive/external.h"
#include "executive/fixation_control.h"
#include "executive/jump_model.h"
#include "executive/priming.h"
#include "memory/blackboard.h"
#include "memory/fixation_history.h"
#include "memory/notepad.h"
#include "memory/task_memory.h"

namespace star::executive {

struct ExecutionContext;
class PrimitiveRegistry;

// The VH stages the vAE starts when a program says LOAD NEW FRAME and
// FEED-FORWARD PASS. The agent implements them (grab the frame, foveate at
// ctx.gaze, run the pass with ctx.priming, fill ctx.blackboard). If the context
// has none, the caller has already done both before step(), and the two
// steps only mark the stage as done.
class Perception {
 public:
  virtual ~Perception() = default;
  virtual Status load_new_frame(ExecutionContext& ctx) = 0;
  virtual Status feed_forward_pass(ExecutionContext& ctx) = 0;
};

// State of the external functions kept between frames (scratch buffers included).
struct ExternalState {
  SpeedEstimator speed;   // the median of the per-frame votes
  SpeedTracker tracker;   // the playfield's speed (games whose external functions run it)
  CameraPull pull;        // the camera's pull after the agent's own pushes (games whose external functions run it)
  std::vector<float> vote_candidates;
  std::vector<float> baseline_candidates;  // the tracker's longer baseline
  // The runner's acceleration law as parsed (run_accel), and the text it came
  // from: parsed again only when the program's text changes, not every frame.
  std::string accel_text;
  SpeedTrackDef accel_law;
  bool accel_ok = true;
  std::vector<int> vote_hist;
  std::vector<uint8_t> line_background;  // per blackboard line: moves slower than the playfield
  std::vector<vision::LineSegment> platform_lines;  // the blackboard's lines as platforms (cut at roofs' left walls)
  ExternalState() {
    vote_candidates.reserve(4096);
    baseline_candidates.reserve(4096);
    vote_hist.reserve(128);
    line_background.reserve(64);
    platform_lines.reserve(64);
    speed.init(15);
  }
  // The scroll speed the agent plays with (prepared px/s, leftward): the
  // tracker's once it is locked, else the median's.
  bool speed_valid() const { return tracker.locked() || speed.valid(); }
  double speed_px_s() const { return tracker.locked() ? tracker.speed_px_s() : speed.speed_px_s(); }
};

struct ExecutionContext {
  double now_s = 0;         // observation time of this frame
  double dt_s = 1.0 / 60;   // since the previous frame
  int frame_w = 0, frame_h = 0;

  memory::Blackboard* blackboard = nullptr;
  memory::TaskWorkingMemory* twm = nullptr;
  memory::ActiveScriptNotepad* notepad = nullptr;
  memory::FixationHistoryMap* fhm = nullptr;
  Priming* priming = nullptr;
  FixationController* fc = nullptr;
  ExternalState* external = nullptr;
  const JumpModel* jump_model = nullptr;  // null: jump planning actions fail
  Perception* perception = nullptr;       // null: see Perception
  cv::Mat saliency;                       // this frame's AIM map (CV_32F, may be empty)
  const PrimitiveRegistry* registry = nullptr;  // set by the vTE (the `expect` action looks predicates up)

  // Outputs. The gaze persists from frame to frame; actions move it.
  float gaze_x = 0, gaze_y = 0;
  bool gaze_moved = false;  // set by actions this frame
  double latency_s = 0;     // expected delay until a key lands (the runner's measure)
};

// What one vTE step decided.
struct FrameDecision {
  KeySet keys;               // to hold from now on
  float gaze_x = 0, gaze_y = 0;
  bool jumped = false;       // a press started this frame
  double press_s = 0;        // its planned duration
  double press_delay_s = 0;  // it goes down this long after the decision (a press timed between frames)
  int nodes_visited = 0;
  Status status;             // an action failed: the frame's steps stopped there
};

}  // namespace star::executive
