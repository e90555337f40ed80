// Key presses and releases through XTest: the events reach whichever window
// has the keyboard focus, exactly as a person's typing would.
#pragma once
#include <array>
#include <memory>
#include <string>

#include "core/keys.h"
#include "core/status.h"
#include "screen/x11.h"

namespace star::screen {

// Which X keysym each game key is sent as (names as XStringToKeysym knows them).
struct KeyMap {
  std::string jump = "space";
  std::string down = "Down";
  std::string dash = "x";
};

class XTestKeyboard {
 public:
  static Result<std::unique_ptr<XTestKeyboard>> open(XDisplay& d);
  ~XTestKeyboard();  // releases whatever it still holds: no stuck keys
  XTestKeyboard(const XTestKeyboard&) = delete;
  XTestKeyboard& operator=(const XTestKeyboard&) = delete;

  // By keysym name: "x", "z", "space", "Down", "Return", "ctrl+l" (combos press in order).
  Status press(const std::string& key);
  Status release(const std::string& key);
  Status tap(const std::string& key, double hold_s = 0.03);
  // Types printable ASCII, holding Shift where the layout needs it (':' '/').
  Status type_text(const std::string& text);

  // Resolves a KeyMap once, so that apply() costs no lookups per frame.
  Status bind(const KeyMap& map);
  // Presses and releases so that exactly `keys` are held (only changes are sent).
  Status apply(KeySet keys);
  Status release_all();

 private:
  explicit XTestKeyboard(XDisplay& d) : d_(d) {}
  Result<unsigned> keycode(const std::string& name, bool* needs_shift) const;
  Status send(unsigned keycode, bool down);
  XDisplay& d_;
  std::array<bool, 256> held_{};
  std::array<unsigned, 3> bound_{};  // jump, down, dash keycodes (0: unbound)
  KeySet applied_;
};

// Raises the window, gives it the keyboard focus and moves the pointer over it
// (without a window manager the focus may follow the pointer).
Status focus_window(XDisplay& d, WindowId w);

}  // namespace star::screen
