// Starts Chromium's built-in dino game (chrome://dino) in a fixed window:
// Xvfb first if no display is set, a fresh profile, then the sequence verified
// on Debian 12 (facts sheet section 7): focus, Ctrl+L, type chrome://dino,
// Return, keep the focus on it. On any failure everything started is stopped.
#pragma once
#include <memory>
#include <string>

#include "core/status.h"
#include "screen/process.h"
#include "screen/windows.h"
#include "screen/xvfb.h"

namespace star::screen {

struct DinoLaunchDef {
  std::string chromium = "chromium";  // executable name or path
  std::string display;                // "" = $DISPLAY, or a private Xvfb when that is unset
  // Outer window size. Arcade mode scales the 600x150 canvas by
  // min(innerH/150, innerW/600): 1200 wide gives a clean 2x (see the facts sheet).
  int window_width = 1200, window_height = 500;
  double timeout_s = 40;  // for the browser window and the page
  std::string log_path = "/dev/null";  // Chromium's stdout/stderr
  // Stop Xvfb and Chromium if this process dies (eval, collect): nothing is
  // left behind even after a crash. False for `star-rt launch dino`, whose
  // children must outlive it.
  bool die_with_parent = false;
};

struct DinoSession {
  std::unique_ptr<XvfbServer> xvfb;  // null when an existing display was used
  ChildProcess chromium;
  std::string display;
  std::string profile_dir;
  WindowInfo window;
  bool detached = false;
  // Leaves Xvfb, Chromium and the profile in place (star-rt launch dino).
  void detach();
  ~DinoSession();
};

Result<std::unique_ptr<DinoSession>> launch_dino(const DinoLaunchDef& def);

}  // namespace star::screen
