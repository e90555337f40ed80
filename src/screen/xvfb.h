// A private virtual X server (Xvfb) on a free display number (:97 and up), for
// tests, benchmarks and the Chromium launcher when no display is set. Stopped
// on destruction unless detached.
#pragma once
#include <memory>
#include <string>

#include "core/status.h"
#include "screen/process.h"

namespace star::screen {

struct XvfbDef {
  int first_display = 97;
  int last_display = 199;
  int width = 1280, height = 720, depth = 24;
  double timeout_s = 10;    // to come up
  bool die_with_parent = true;
};

class XvfbServer {
 public:
  static Result<std::unique_ptr<XvfbServer>> start(const XvfbDef& def = {});
  ~XvfbServer();
  const std::string& display() const { return display_; }  // ":97"
  pid_t pid() const { return proc_.pid(); }
  bool running() { return proc_.running(); }
  void detach() { proc_.detach(); }
  void stop() { proc_.stop(); }

 private:
  XvfbServer() = default;
  ChildProcess proc_;
  std::string display_;
};

// Uses $DISPLAY when it is set, else starts an Xvfb (then `server` holds it).
// `display` receives the name to connect to.
Status ensure_display(const XvfbDef& def, std::unique_ptr<XvfbServer>& server, std::string& display);

}  // namespace star::screen
