// A connection to an X server that never aborts the process: X protocol errors
// (BadWindow from a window that vanished, BadMatch from one that moved off
// screen) are recorded per connection and turned into a Status by the caller;
// a lost server connection marks the display broken instead of exit()ing.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "core/status.h"

namespace star::screen {

using WindowId = unsigned long;  // an X11 window XID (0 = none)

std::string window_hex(WindowId id);  // "0x1a00003"

struct XErrorRecord {
  int code = 0;               // BadWindow, BadMatch, ...
  int request = 0;            // major opcode of the failed request
  unsigned long resource = 0; // the XID it was about
  std::string text;           // XGetErrorText
};

class XDisplay {
 public:
  // name "" means $DISPLAY. Fails with one clear line if it is unset or no
  // server answers.
  static Result<std::unique_ptr<XDisplay>> open(const std::string& name = {});
  ~XDisplay();
  XDisplay(const XDisplay&) = delete;
  XDisplay& operator=(const XDisplay&) = delete;

  void* raw() const { return dpy_; }  // Display*, for src/screen's own files
  const std::string& name() const { return name_; }
  WindowId root() const;
  int screen_width() const;
  int screen_height() const;

  // Errors recorded since the last clear (the first one wins; later ones are
  // usually consequences).
  void clear_error();
  std::optional<XErrorRecord> take_error();
  // XSync, then: ok, or an error naming `what` and the X error.
  Status sync(const std::string& what);
  // The server connection was lost (server died or was killed).
  bool broken() const;
  Status check_alive() const;

 private:
  XDisplay() = default;
  void* dpy_ = nullptr;
  std::string name_;
};

}  // namespace star::screen
