// An SDL2 window that shows RGB frames (integer-scaled, pixel exact) and
// reports the keyboard: human play now, the visual debugger later. Key state
// is sampled by poll(); a key pressed and released between two polls still
// counts as pressed() for that poll, so short taps are never lost.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace star::tools {

struct WindowDef {
  std::string title = "star-rt";
  int width = 960, height = 320;  // of the frames shown
  int scale = 1;                  // window pixels per frame pixel (1 to 4)
};

class Window {
 public:
  enum class KeyName : uint8_t { X, Z, Space, Up, Down, Left, Right, Escape, Return, Count };

  static Result<std::unique_ptr<Window>> open(const WindowDef& def);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Shows an RGB frame of the def's size. Allocates nothing after the first call.
  Status show(const ImageView& rgb);
  // Processes pending window and key events.
  void poll();
  bool close_requested() const { return close_requested_; }
  bool held(KeyName k) const { return held_[static_cast<int>(k)]; }
  bool pressed(KeyName k) const { return pressed_[static_cast<int>(k)]; }  // went down during the last poll
  int presses() const { return presses_; }  // key-down events (any key) during the last poll
  unsigned long x11_window_id() const;       // 0 when not on X11

 private:
  Window() = default;
  WindowDef def_;
  void* window_ = nullptr;  // SDL_Window*
  bool close_requested_ = false;
  std::array<bool, static_cast<int>(KeyName::Count)> held_{}, pressed_{};
  int presses_ = 0;
};

}  // namespace star::tools
