// The screen runner (DESIGN.md section 3, "Screen"): frames come from a real X
// window through the screen adapter (XShm capture, time-stamped), keys go out
// through XTest to the focused window, all on the wall clock. The agent takes
// the newest frame whenever it is free; its key events land when it sends
// them, and timed releases (press(jump, 90 ms)) are sent at their time, also
// while the next frame is being captured or processed.
//
// A window that vanishes, is unmapped or resized ends the run with a clear
// Status (never a garbage frame); a moved window is followed (the capture is
// window-relative) and counted.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/frame_agent.h"
#include "core/image.h"
#include "core/json.h"
#include "core/status.h"
#include "screen/capture.h"
#include "screen/keyboard.h"
#include "screen/windows.h"
#include "screen/x11.h"

namespace star::run {

struct ScreenRunDef {
  std::string display;            // "" = $DISPLAY
  std::string window;             // a screen::WindowQuery spec: title, "id:0x..", "class:C", "contains:T"
  double wait_window_s = 0;       // wait this long for the window to appear (0: it must be there)
  screen::KeyMap keys;            // which keysyms the agent's jump / down / dash are
  bool focus = true;              // give the window the keyboard focus first (the dino pauses without it)
  // A jump press releases Down first (the dino: a jump is ignored while Down
  // ducks, and the speed drop's timed Down can outlast the landing).
  bool jump_ends_down = false;
};

// What one run measured. Times in ms; `stage_ms_median` is the per-stage table:
// capture, then the agent's own stages.
struct ScreenRunResult {
  std::string window;             // "0x..."
  std::string title;
  std::string capture_method;     // "xshm" or "xgetimage (...)"
  int width = 0, height = 0;      // captured region
  int64_t frames = 0;             // captured and processed
  double seconds = 0;             // wall clock
  double frames_per_s = 0;
  double capture_ms_median = 0, capture_ms_p99 = 0;
  double agent_ms_median = 0, agent_ms_p99 = 0;
  double loop_ms_median = 0;      // capture + agent + keys: the agent's reaction period
  int64_t key_events = 0, window_moves = 0, jumps = 0;
  std::vector<double> press_ms;   // measured jump holds (down to up as sent)
  Json stage_ms_median = Json::object();
  std::string stop;               // "max_seconds", "stopped" (the frame hook), or the error
};
Json to_json(const ScreenRunResult& r);

// Called after each step with the frame (time_s on the run's clock, seconds
// since its start) and the decision; return false to end the run.
using ScreenFrameHook = std::function<bool(const Frame&, const AgentDecision&)>;

class ScreenRunner {
 public:
  static Result<std::unique_ptr<ScreenRunner>> open(const ScreenRunDef& def);
  ~ScreenRunner();  // releases every key it holds

  const screen::WindowInfo& window() const { return window_; }
  screen::XDisplay& display() { return *dpy_; }
  screen::XTestKeyboard& keyboard() { return *kb_; }
  Status focus();

  // The whole window, once (e.g. to find a game area in it).
  Status grab_window(RgbImage& out);
  // Captures only this region of the window from now on (width/height 0: the rest).
  Status set_region(const screen::CaptureRegion& region);
  int frame_width() const { return cap_ ? cap_->width() : 0; }
  int frame_height() const { return cap_ ? cap_->height() : 0; }

  // Plays in real time for max_seconds of wall clock (or until the hook says
  // stop). The error of a vanished or resized window comes back as the Status;
  // keys are released either way.
  Result<ScreenRunResult> run(FrameAgent& agent, double max_seconds, const ScreenFrameHook& hook = {});

 private:
  ScreenRunner() = default;
  struct Pending {
    double due_s;
    KeyEvent e;
  };
  Status apply_due(double now_s, ScreenRunResult& r);
  std::unique_ptr<screen::XDisplay> dpy_;
  std::unique_ptr<screen::XTestKeyboard> kb_;
  std::unique_ptr<screen::WindowCapture> cap_;
  screen::WindowInfo window_;
  std::vector<Pending> pending_;
  bool jump_ends_down_ = false;
  KeySet held_;
  double jump_down_s_ = 0;
  RgbImage frame_;
};

}  // namespace star::run
