#include "screen/x11.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>

#include "screen/x11_includes.h"

namespace star::screen {

namespace {
// Xlib's error handlers are process-wide; this maps each Display to what went
// wrong on it. Handlers run inside Xlib calls on the calling thread.
struct DisplayState {
  std::optional<XErrorRecord> error;
  bool broken = false;
};
std::mutex g_mu;
std::map<Display*, DisplayState>& states() {
  static std::map<Display*, DisplayState> s;
  return s;
}

int on_x_error(Display* dpy, XErrorEvent* e) {
  char text[256] = {0};
  XGetErrorText(dpy, e->error_code, text, sizeof(text));
  std::lock_guard<std::mutex> lock(g_mu);
  auto it = states().find(dpy);
  if (it != states().end() && !it->second.error) {
    it->second.error = XErrorRecord{e->error_code, e->request_code, e->resourceid, text};
  }
  return 0;
}

int on_io_error(Display*) { return 0; }  // the exit handler below decides

// Called when the connection breaks. Returning (instead of exit()) is allowed
// since libX11 1.7; Xlib then fails every later request on this display.
void on_io_exit(Display* dpy, void*) {
  std::lock_guard<std::mutex> lock(g_mu);
  auto it = states().find(dpy);
  if (it != states().end()) it->second.broken = true;
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    XInitThreads();  // several connections on several threads (bench, tests)
    XSetErrorHandler(on_x_error);
    XSetIOErrorHandler(on_io_error);
  });
}
}  // namespace

std::string window_hex(WindowId id) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "0x%lx", id);
  return buf;
}

Result<std::unique_ptr<XDisplay>> XDisplay::open(const std::string& name) {
  install_handlers_once();
  std::string n = name;
  if (n.empty()) {
    const char* env = std::getenv("DISPLAY");
    if (!env || !*env)
      return Status::error("X display: DISPLAY is unset (expected a running X server: start one with "
                           "'star-rt launch xvfb' or run under Xvfb)");
    n = env;
  }
  Display* dpy = XOpenDisplay(n.c_str());
  if (!dpy) return Status::error("X display '" + n + "': cannot connect (expected a running X server there)");
  {
    std::lock_guard<std::mutex> lock(g_mu);
    states()[dpy] = DisplayState{};
  }
  XSetIOErrorExitHandler(dpy, on_io_exit, nullptr);
  auto d = std::unique_ptr<XDisplay>(new XDisplay());
  d->dpy_ = dpy;
  d->name_ = n;
  return d;
}

XDisplay::~XDisplay() {
  auto* dpy = static_cast<Display*>(dpy_);
  if (!dpy) return;
  XCloseDisplay(dpy);
  std::lock_guard<std::mutex> lock(g_mu);
  states().erase(dpy);
}

WindowId XDisplay::root() const {
  auto* dpy = static_cast<Display*>(dpy_);
  return DefaultRootWindow(dpy);
}
int XDisplay::screen_width() const {
  auto* dpy = static_cast<Display*>(dpy_);
  return DisplayWidth(dpy, DefaultScreen(dpy));
}
int XDisplay::screen_height() const {
  auto* dpy = static_cast<Display*>(dpy_);
  return DisplayHeight(dpy, DefaultScreen(dpy));
}

void XDisplay::clear_error() {
  std::lock_guard<std::mutex> lock(g_mu);
  states()[static_cast<Display*>(dpy_)].error.reset();
}

std::optional<XErrorRecord> XDisplay::take_error() {
  std::lock_guard<std::mutex> lock(g_mu);
  auto& s = states()[static_cast<Display*>(dpy_)];
  auto e = s.error;
  s.error.reset();
  return e;
}

bool XDisplay::broken() const {
  std::lock_guard<std::mutex> lock(g_mu);
  auto it = states().find(static_cast<Display*>(dpy_));
  return it != states().end() && it->second.broken;
}

Status XDisplay::check_alive() const {
  if (broken()) return Status::error("X display '" + name_ + "': connection lost (the server exited?)");
  return Status::ok();
}

Status XDisplay::sync(const std::string& what) {
  if (auto s = check_alive(); !s) return s;
  XSync(static_cast<Display*>(dpy_), False);
  if (auto s = check_alive(); !s) return s;
  if (auto e = take_error())
    return Status::error(what + ": X error " + e->text + " (resource " + window_hex(e->resource) + ")");
  return Status::ok();
}

}  // namespace star::screen
