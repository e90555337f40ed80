#include "screen/capture.h"

#include <sys/ipc.h>
#include <sys/shm.h>

#include <chrono>
#include <cstdlib>
#include <cstring>

#include "screen/pixels.h"
#include "screen/windows.h"
#include "screen/x11_includes.h"

namespace star::screen {

double steady_now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

namespace {
int byte_of_mask(unsigned long mask, int byte_order) {
  int lsb_index = -1;
  for (int i = 0; i < 4; ++i)
    if (mask == (0xfful << (8 * i))) lsb_index = i;
  if (lsb_index < 0) return -1;
  return byte_order == LSBFirst ? lsb_index : 3 - lsb_index;
}
std::string size_str(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
}  // namespace

Result<std::unique_ptr<WindowCapture>> WindowCapture::open(XDisplay& d, const CaptureDef& def) {
  auto c = std::unique_ptr<WindowCapture>(new WindowCapture(d));
  if (auto s = c->init(def); !s) return s;
  return c;
}

Status WindowCapture::init(const CaptureDef& def) {
  auto* dpy = static_cast<Display*>(d_.raw());
  if (auto s = d_.check_alive(); !s) return s;
  is_root_ = def.window == 0 || def.window == d_.root();
  win_ = is_root_ ? d_.root() : def.window;
  auto info = window_info(d_, win_);
  if (!info) return info.status();
  if (!info->viewable && !is_root_)
    return Status::error("window " + window_hex(win_) + " ('" + info->title + "'): not visible (unmapped or minimised)");
  if (info->depth != 24 && info->depth != 32)
    return Status::error("window " + window_hex(win_) + ": colour depth " + std::to_string(info->depth) +
                         " (expected 24 or 32 bits)");
  win_w_ = info->width;
  win_h_ = info->height;
  win_x_ = info->x;
  win_y_ = info->y;
  x_ = def.region.x;
  y_ = def.region.y;
  w_ = def.region.width > 0 ? def.region.width : win_w_ - x_;
  h_ = def.region.height > 0 ? def.region.height : win_h_ - y_;
  if (x_ < 0 || y_ < 0 || w_ <= 0 || h_ <= 0 || x_ + w_ > win_w_ || y_ + h_ > win_h_)
    return Status::error("capture region " + std::to_string(x_) + "," + std::to_string(y_) + "," + size_str(w_, h_) +
                         ": outside window " + window_hex(win_) + " of " + size_str(win_w_, win_h_));
  // Structure events tell us about moves, resizes, unmaps and destruction
  // without an extra round trip per grab.
  if (!is_root_) XSelectInput(dpy, static_cast<Window>(win_), StructureNotifyMask);
  if (auto s = d_.sync("window " + window_hex(win_)); !s) return s;

  std::string why_not;
  int major = 0, minor = 0, pixmaps = 0;
  if (!def.allow_shm) why_not = "XShm disabled by the caller";
  else if (!XShmQueryExtension(dpy)) why_not = "the server has no MIT-SHM extension";
  else if (!XShmQueryVersion(dpy, &major, &minor, &pixmaps)) why_not = "MIT-SHM version query failed";
  if (why_not.empty()) {
    if (auto s = init_shm(); !s) why_not = s.message();
  }
  if (!why_not.empty()) {
    shm_ = false;
    method_ = "xgetimage (" + why_not + ")";
    XWindowAttributes a;
    d_.clear_error();
    if (!XGetWindowAttributes(dpy, static_cast<Window>(win_), &a) || d_.take_error())
      return Status::error("window " + window_hex(win_) + ": gone while opening the capture (closed or re-created)");
    // Describes the pixel layout for the fallback (XGetImage returns the same one).
    char* buf = static_cast<char*>(std::malloc(static_cast<size_t>(w_) * h_ * 4));
    auto* img = XCreateImage(dpy, a.visual, a.depth, ZPixmap, 0, buf, w_, h_, 32, 0);
    if (!img) {
      std::free(buf);
      return Status::error("capture: XCreateImage failed for " + size_str(w_, h_));
    }
    image_ = img;
  } else {
    shm_ = true;
    method_ = "xshm";
  }
  auto* img = static_cast<XImage*>(image_);
  if (img->bits_per_pixel != 32)
    return Status::error("capture: " + std::to_string(img->bits_per_pixel) + " bits per pixel (expected 32)");
  layout_r_ = byte_of_mask(img->red_mask, img->byte_order);
  layout_g_ = byte_of_mask(img->green_mask, img->byte_order);
  layout_b_ = byte_of_mask(img->blue_mask, img->byte_order);
  if (layout_r_ < 0 || layout_g_ < 0 || layout_b_ < 0)
    return Status::error("capture: unsupported visual masks (expected 8 bits per colour)");
  return Status::ok();
}

Status WindowCapture::init_shm() {
  auto* dpy = static_cast<Display*>(d_.raw());
  XWindowAttributes a;
  if (!XGetWindowAttributes(dpy, static_cast<Window>(win_), &a)) return Status::error("window attributes failed");
  auto* info = new XShmSegmentInfo{};
  auto* img = XShmCreateImage(dpy, a.visual, a.depth, ZPixmap, nullptr, info, w_, h_);
  if (!img) {
    delete info;
    return Status::error("XShmCreateImage failed");
  }
  info->shmid = shmget(IPC_PRIVATE, static_cast<size_t>(img->bytes_per_line) * img->height, IPC_CREAT | 0600);
  if (info->shmid < 0) {
    XDestroyImage(img);
    delete info;
    return Status::error("shmget failed");
  }
  info->shmaddr = img->data = static_cast<char*>(shmat(info->shmid, nullptr, 0));
  info->readOnly = False;
  d_.clear_error();
  bool attached = XShmAttach(dpy, info);
  XSync(dpy, False);
  // Marked for removal now: the segment goes away with the last detach, even
  // if this process is killed.
  shmctl(info->shmid, IPC_RMID, nullptr);
  if (!attached || d_.take_error()) {
    shmdt(info->shmaddr);
    img->data = nullptr;
    XDestroyImage(img);
    delete info;
    return Status::error("XShmAttach failed (a remote display?)");
  }
  image_ = img;
  shm_info_ = info;
  return Status::ok();
}

WindowCapture::~WindowCapture() {
  auto* dpy = static_cast<Display*>(d_.raw());
  auto* img = static_cast<XImage*>(image_);
  auto* info = static_cast<XShmSegmentInfo*>(shm_info_);
  if (info) {
    if (!d_.broken()) {
      XShmDetach(dpy, info);
      XSync(dpy, False);
    }
    shmdt(info->shmaddr);
    img->data = nullptr;
    delete info;
  }
  if (img) XDestroyImage(img);  // frees the fallback buffer too
  if (!is_root_ && !d_.broken()) {
    XSelectInput(dpy, static_cast<Window>(win_), 0);
    XSync(dpy, False);
    d_.clear_error();
  }
}

Status WindowCapture::check_events(bool& moved) {
  if (is_root_) return Status::ok();
  auto* dpy = static_cast<Display*>(d_.raw());
  XEvent ev;
  while (XCheckWindowEvent(dpy, static_cast<Window>(win_), StructureNotifyMask, &ev)) {
    switch (ev.type) {
      case DestroyNotify:
        return Status::error("window " + window_hex(win_) + ": closed (it vanished during capture)");
      case UnmapNotify:
        return Status::error("window " + window_hex(win_) + ": unmapped (hidden or closed) during capture");
      case ConfigureNotify: {
        const auto& c = ev.xconfigure;
        if (c.width != win_w_ || c.height != win_h_)
          return Status::error("window " + window_hex(win_) + ": resized from " + size_str(win_w_, win_h_) + " to " +
                               size_str(c.width, c.height) + " (expected a fixed size; restart the capture)");
        int rx = 0, ry = 0;
        Window child = 0;
        XTranslateCoordinates(dpy, static_cast<Window>(win_), DefaultRootWindow(dpy), 0, 0, &rx, &ry, &child);
        if (rx != win_x_ || ry != win_y_) moved = true;
        win_x_ = rx;
        win_y_ = ry;
        break;
      }
      default: break;
    }
  }
  return Status::ok();
}

Result<CaptureStamp> WindowCapture::grab(ImageView out) {
  if (out.width != w_ || out.height != h_ || !out.data)
    return Status::error("capture into " + size_str(out.width, out.height) + ": expected a " + size_str(w_, h_) +
                         " RGB view");
  if (auto s = d_.check_alive(); !s) return s;
  auto* dpy = static_cast<Display*>(d_.raw());
  auto* img = static_cast<XImage*>(image_);
  CaptureStamp st;
  bool moved = false;
  if (auto s = check_events(moved); !s) return s;
  d_.clear_error();
  st.t_start_s = steady_now_s();
  // The fallback asks XGetImage for a fresh image each time: XGetSubImage into
  // our buffer would be allocation-free but copies pixel by pixel (30x slower).
  XImage* fresh = nullptr;
  bool ok = false;
  if (shm_) {
    ok = XShmGetImage(dpy, static_cast<Window>(win_), img, x_, y_, AllPlanes);
  } else {
    fresh = XGetImage(dpy, static_cast<Window>(win_), x_, y_, w_, h_, AllPlanes, ZPixmap);
    ok = fresh != nullptr && fresh->bits_per_pixel == 32;
  }
  struct FreeImage {
    XImage* p;
    ~FreeImage() { if (p) XDestroyImage(p); }
  } free_fresh{fresh};
  const XImage* src = fresh ? fresh : img;
  if (auto s = d_.check_alive(); !s) return s;
  auto err = d_.take_error();
  // Events queued before the reply describe changes the pixels already show.
  if (auto s = check_events(moved); !s) return s;
  if (!ok || err) {
    if (err && (err->code == BadWindow || err->code == BadDrawable))
      return Status::error("window " + window_hex(win_) + ": closed (it vanished during capture)");
    if (err && err->code == BadMatch)
      return Status::error("window " + window_hex(win_) + ": not fully on screen or not visible (moved off screen, "
                           "unmapped or resized?)");
    return Status::error("capture of window " + window_hex(win_) + " failed" + (err ? ": " + err->text : ""));
  }
  convert_pixel32_to_rgb(reinterpret_cast<const uint8_t*>(src->data), src->bytes_per_line, w_, h_,
                         Pixel32Layout{layout_r_, layout_g_, layout_b_}, out);
  st.t_end_s = steady_now_s();
  st.index = index_++;
  st.moved = moved;
  st.window_x = win_x_;
  st.window_y = win_y_;
  return st;
}

Status WindowCapture::grab(Frame& frame) {
  auto st = grab(frame.image);
  if (!st) return st.status();
  frame.time_s = st->t_end_s;
  frame.index = st->index;
  return Status::ok();
}

}  // namespace star::screen
