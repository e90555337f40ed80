#include "tools/window.h"

#include <SDL2/SDL.h>
#include <SDL2/SDL_syswm.h>  // pulls in Xlib, which #defines Status
#undef Status

#include <cstdlib>
#include <cstring>

namespace star::tools {

namespace {
int key_index(SDL_Keycode k) {
  using K = Window::KeyName;
  switch (k) {
    case SDLK_x: return static_cast<int>(K::X);
    case SDLK_z: return static_cast<int>(K::Z);
    case SDLK_SPACE: return static_cast<int>(K::Space);
    case SDLK_UP: return static_cast<int>(K::Up);
    case SDLK_DOWN: return static_cast<int>(K::Down);
    case SDLK_LEFT: return static_cast<int>(K::Left);
    case SDLK_RIGHT: return static_cast<int>(K::Right);
    case SDLK_ESCAPE: return static_cast<int>(K::Escape);
    case SDLK_RETURN: return static_cast<int>(K::Return);
    default: return -1;
  }
}
}  // namespace

Result<std::unique_ptr<Window>> Window::open(const WindowDef& def) {
  if (def.scale < 1 || def.scale > 4)
    return Status::error("window scale " + std::to_string(def.scale) + " (expected an integer 1 to 4)");
  if (def.width <= 0 || def.height <= 0) return Status::error("window size: must be positive");
  // Human play and tests need no audio, and SDL must not grab a compositor
  // bypass or a screensaver inhibit on a virtual display.
  SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "1");
  // Without a display SDL would quietly pick an offscreen driver and "play"
  // in no window at all; say what is missing instead.
  auto unset = [](const char* v) { return !std::getenv(v) || !*std::getenv(v); };
  if (unset("DISPLAY") && unset("WAYLAND_DISPLAY") && unset("SDL_VIDEODRIVER"))
    return Status::error("SDL video: no display (DISPLAY is unset; expected a running X server, e.g. under Xvfb)");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
    return Status::error(std::string("SDL video: ") + SDL_GetError() +
                         " (expected a display: set DISPLAY, or run under Xvfb)");
  auto w = std::unique_ptr<Window>(new Window());
  w->def_ = def;
  SDL_Window* win = SDL_CreateWindow(def.title.c_str(), 0, 0, def.width * def.scale, def.height * def.scale,
                                     SDL_WINDOW_SHOWN);
  if (!win) return Status::error(std::string("SDL window: ") + SDL_GetError());
  w->window_ = win;
  return w;
}

Window::~Window() {
  if (window_) SDL_DestroyWindow(static_cast<SDL_Window*>(window_));
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

unsigned long Window::x11_window_id() const {
  SDL_SysWMinfo info;
  SDL_VERSION(&info.version);
  if (!SDL_GetWindowWMInfo(static_cast<SDL_Window*>(window_), &info) || info.subsystem != SDL_SYSWM_X11) return 0;
  return info.info.x11.window;
}

Status Window::show(const ImageView& rgb) {
  if (rgb.width != def_.width || rgb.height != def_.height)
    return Status::error("window show: frame " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                         " (expected " + std::to_string(def_.width) + "x" + std::to_string(def_.height) + ")");
  auto* win = static_cast<SDL_Window*>(window_);
  SDL_Surface* surf = SDL_GetWindowSurface(win);  // cached by SDL until a resize
  if (!surf) return Status::error(std::string("SDL window surface: ") + SDL_GetError());
  const SDL_PixelFormat* f = surf->format;
  const int s = def_.scale;
  if (f->BytesPerPixel != 4)
    return Status::error("SDL window surface: " + std::to_string(f->BytesPerPixel) + " bytes per pixel (expected 4)");
  if (SDL_MUSTLOCK(surf)) SDL_LockSurface(surf);
  // RGB -> the surface's 32-bit layout, each frame pixel written s x s times.
  for (int y = 0; y < rgb.height; ++y) {
    const uint8_t* src = rgb.row(y);
    auto* dst = reinterpret_cast<uint32_t*>(static_cast<uint8_t*>(surf->pixels) + static_cast<long>(y) * s * surf->pitch);
    for (int x = 0; x < rgb.width; ++x, src += 3) {
      uint32_t px = (static_cast<uint32_t>(src[0]) << f->Rshift) | (static_cast<uint32_t>(src[1]) << f->Gshift) |
                    (static_cast<uint32_t>(src[2]) << f->Bshift) | f->Amask;
      for (int k = 0; k < s; ++k) dst[x * s + k] = px;
    }
    for (int k = 1; k < s; ++k)
      std::memcpy(static_cast<uint8_t*>(surf->pixels) + (static_cast<long>(y) * s + k) * surf->pitch, dst,
                  static_cast<size_t>(rgb.width) * s * 4);
  }
  if (SDL_MUSTLOCK(surf)) SDL_UnlockSurface(surf);
  if (SDL_UpdateWindowSurface(win) != 0) return Status::error(std::string("SDL window update: ") + SDL_GetError());
  return Status::ok();
}

void Window::poll() {
  pressed_.fill(false);
  presses_ = 0;
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    if (e.type == SDL_QUIT) close_requested_ = true;
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) close_requested_ = true;
    if ((e.type == SDL_KEYDOWN || e.type == SDL_KEYUP)) {
      bool down = e.type == SDL_KEYDOWN;
      if (down && !e.key.repeat) ++presses_;
      int i = key_index(e.key.keysym.sym);
      if (i < 0) continue;
      if (down && !e.key.repeat) pressed_[i] = true;
      held_[i] = down;
    }
  }
}

}  // namespace star::tools
