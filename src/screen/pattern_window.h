// A plain X11 window that shows an RGB image we choose: a known target for the
// capture tests and for `star-rt bench screen` (which animates it). It lives in
// src/screen because it needs nothing but X11.
#pragma once
#include <memory>
#include <string>

#include "core/image.h"
#include "core/status.h"
#include "screen/x11.h"

namespace star::screen {

class PatternWindow {
 public:
  // A top-level window of width x height at (x, y), titled `title`, with
  // WM_CLASS ("star-pattern", "StarPattern"), mapped and drawn once visible.
  static Result<std::unique_ptr<PatternWindow>> open(XDisplay& d, const std::string& title, int x, int y, int width,
                                                     int height);
  ~PatternWindow();
  WindowId id() const { return win_; }
  int width() const { return w_; }
  int height() const { return h_; }
  // Puts an RGB image (width x height) on the window and waits until the server has it.
  Status show(const ImageView& rgb);
  Status move(int x, int y);
  Status resize(int width, int height);
  void destroy();  // the window vanishes (tests of a closed window)
  // Reads key events that reached this window: +keycode for a press,
  // -keycode for a release, 0 if none is pending.
  int next_key_event();

 private:
  explicit PatternWindow(XDisplay& d) : d_(d) {}
  XDisplay& d_;
  WindowId win_ = 0;
  int w_ = 0, h_ = 0;
  void* gc_ = nullptr;
  void* image_ = nullptr;  // XImage over buf_
  std::unique_ptr<uint8_t[]> buf_;
};

}  // namespace star::screen
