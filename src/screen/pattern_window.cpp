#include "screen/pattern_window.h"

#include <chrono>
#include <thread>

#include "screen/windows.h"
#include "screen/x11_includes.h"

namespace star::screen {

Result<std::unique_ptr<PatternWindow>> PatternWindow::open(XDisplay& d, const std::string& title, int x, int y,
                                                           int width, int height) {
  if (auto s = d.check_alive(); !s) return s;
  auto* dpy = static_cast<Display*>(d.raw());
  auto p = std::unique_ptr<PatternWindow>(new PatternWindow(d));
  int scr = DefaultScreen(dpy);
  XSetWindowAttributes a{};
  a.background_pixel = BlackPixel(dpy, scr);
  a.event_mask = ExposureMask | KeyPressMask | KeyReleaseMask | StructureNotifyMask;
  Window w = XCreateWindow(dpy, RootWindow(dpy, scr), x, y, width, height, 0, CopyFromParent, InputOutput,
                           CopyFromParent, CWBackPixel | CWEventMask, &a);
  p->win_ = w;
  p->w_ = width;
  p->h_ = height;
  XStoreName(dpy, w, title.c_str());
  Atom net_wm_name = XInternAtom(dpy, "_NET_WM_NAME", False);
  Atom utf8 = XInternAtom(dpy, "UTF8_STRING", False);
  XChangeProperty(dpy, w, net_wm_name, utf8, 8, PropModeReplace, reinterpret_cast<const unsigned char*>(title.data()),
                  static_cast<int>(title.size()));
  std::string inst = "star-pattern", cls = "StarPattern";
  XClassHint hint{inst.data(), cls.data()};
  XSetClassHint(dpy, w, &hint);
  XMapWindow(dpy, w);
  p->gc_ = XCreateGC(dpy, w, 0, nullptr);
  if (auto s = d.sync("pattern window '" + title + "'"); !s) return s;
  // Wait until it is viewable (MapNotify), so the first show() lands.
  for (int i = 0; i < 200; ++i) {
    auto info = window_info(d, w);
    if (info && info->viewable) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  p->buf_.reset(new uint8_t[static_cast<size_t>(width) * height * 4]);
  Visual* vis = DefaultVisual(dpy, scr);
  p->image_ = XCreateImage(dpy, vis, DefaultDepth(dpy, scr), ZPixmap, 0, reinterpret_cast<char*>(p->buf_.get()),
                           width, height, 32, width * 4);
  if (!p->image_) return Status::error("pattern window: XCreateImage failed");
  return p;
}

PatternWindow::~PatternWindow() {
  auto* dpy = static_cast<Display*>(d_.raw());
  if (auto* img = static_cast<XImage*>(image_)) {
    img->data = nullptr;  // buf_ owns the pixels
    XDestroyImage(img);
  }
  if (gc_ && !d_.broken()) XFreeGC(dpy, static_cast<GC>(gc_));
  destroy();
}

void PatternWindow::destroy() {
  if (!win_ || d_.broken()) return;
  auto* dpy = static_cast<Display*>(d_.raw());
  XDestroyWindow(dpy, static_cast<Window>(win_));
  XSync(dpy, False);
  d_.clear_error();
  win_ = 0;
}

Status PatternWindow::show(const ImageView& rgb) {
  if (rgb.width != w_ || rgb.height != h_) return Status::error("pattern window: image size differs from the window");
  auto* dpy = static_cast<Display*>(d_.raw());
  auto* img = static_cast<XImage*>(image_);
  const bool bgrx = img->bits_per_pixel == 32 && img->byte_order == LSBFirst && img->red_mask == 0xff0000 &&
                    img->green_mask == 0xff00 && img->blue_mask == 0xff;
  for (int y = 0; y < h_; ++y) {
    const uint8_t* s = rgb.row(y);
    if (bgrx) {  // the usual TrueColor layout: write bytes directly
      uint8_t* d = reinterpret_cast<uint8_t*>(img->data) + static_cast<long>(y) * img->bytes_per_line;
      for (int x = 0; x < w_; ++x, d += 4, s += 3) {
        d[0] = s[2];
        d[1] = s[1];
        d[2] = s[0];
        d[3] = 0;
      }
      continue;
    }
    for (int x = 0; x < w_; ++x) {
      unsigned long px = (static_cast<unsigned long>(s[3 * x]) << 16) | (s[3 * x + 1] << 8) | s[3 * x + 2];
      XPutPixel(img, x, y, px);
    }
  }
  XPutImage(dpy, static_cast<Window>(win_), static_cast<GC>(gc_), img, 0, 0, 0, 0, w_, h_);
  return d_.sync("pattern window draw");
}

Status PatternWindow::move(int x, int y) {
  XMoveWindow(static_cast<Display*>(d_.raw()), static_cast<Window>(win_), x, y);
  return d_.sync("pattern window move");
}

Status PatternWindow::resize(int width, int height) {
  XResizeWindow(static_cast<Display*>(d_.raw()), static_cast<Window>(win_), width, height);
  return d_.sync("pattern window resize");
}

int PatternWindow::next_key_event() {
  auto* dpy = static_cast<Display*>(d_.raw());
  XEvent ev;
  while (XCheckWindowEvent(dpy, static_cast<Window>(win_), KeyPressMask | KeyReleaseMask, &ev)) {
    if (ev.type == KeyPress) return static_cast<int>(ev.xkey.keycode);
    if (ev.type == KeyRelease) return -static_cast<int>(ev.xkey.keycode);
  }
  return 0;
}

}  // namespace star::screen
