// Capturing a window, or a region of it, into the caller's RGB view with XShm
// (XShmGetImage into a shared segment; the conversion to RGB is the one copy).
// Falls back to XGetImage where XShm is missing (a remote display), and says so.
// Every grab is time-stamped on the steady clock. A window that vanished, was
// unmapped or resized gives an error, never a garbage frame; a moved window is
// followed (window-relative capture) and reported in the stamp.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/image.h"
#include "core/status.h"
#include "screen/x11.h"

namespace star::screen {

struct CaptureRegion {
  int x = 0, y = 0;           // in window coordinates
  int width = 0, height = 0;  // 0: the rest of the window
};

struct CaptureDef {
  WindowId window = 0;        // 0: the root window (the whole screen)
  CaptureRegion region;
  bool allow_shm = true;      // false forces the XGetImage path (tests)
};

struct CaptureStamp {
  double t_start_s = 0;  // steady clock, just before the request
  double t_end_s = 0;    // steady clock, when the pixels were in `out`
  int64_t index = 0;     // grabs so far, from 0
  bool moved = false;    // the window moved since the previous grab
  int window_x = 0, window_y = 0;  // its position (root coordinates) as last reported
};

class WindowCapture {
 public:
  static Result<std::unique_ptr<WindowCapture>> open(XDisplay& d, const CaptureDef& def);
  ~WindowCapture();
  WindowCapture(const WindowCapture&) = delete;
  WindowCapture& operator=(const WindowCapture&) = delete;

  int width() const { return w_; }
  int height() const { return h_; }
  WindowId window() const { return win_; }
  bool uses_shm() const { return shm_; }
  // "xshm", or "xgetimage (<why XShm is not used>)".
  const std::string& method() const { return method_; }

  // Writes width() x height() RGB pixels into out (which must be that size).
  // Allocates nothing on the XShm path.
  Result<CaptureStamp> grab(ImageView out);
  // The same, into a Frame (image must be preallocated; time_s = t_end_s).
  Status grab(Frame& frame);

 private:
  WindowCapture(XDisplay& d) : d_(d) {}
  Status init(const CaptureDef& def);
  Status init_shm();
  Status check_events(bool& moved);
  XDisplay& d_;
  WindowId win_ = 0;
  bool is_root_ = false;
  int x_ = 0, y_ = 0, w_ = 0, h_ = 0;        // region in the window
  int win_w_ = 0, win_h_ = 0;                 // window size at open
  int win_x_ = 0, win_y_ = 0;
  bool shm_ = false;
  std::string method_;
  void* image_ = nullptr;       // XImage*
  void* shm_info_ = nullptr;    // XShmSegmentInfo*
  int layout_r_ = 2, layout_g_ = 1, layout_b_ = 0;
  int64_t index_ = 0;
};

double steady_now_s();

}  // namespace star::screen
