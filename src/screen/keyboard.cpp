#include "screen/keyboard.h"

#include <chrono>
#include <thread>
#include <vector>

#include "screen/windows.h"
#include "screen/x11_includes.h"

namespace star::screen {

namespace {
std::vector<std::string> split_combo(const std::string& key) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= key.size()) {
    size_t plus = key.find('+', start);
    // A lone "+" (or a trailing one) is the plus key itself.
    if (plus == start) plus = key.find('+', start + 1);
    if (plus == std::string::npos) plus = key.size();
    parts.push_back(key.substr(start, plus - start));
    start = plus + 1;
  }
  return parts;
}
std::string alias(const std::string& k) {
  if (k == "ctrl" || k == "control") return "Control_L";
  if (k == "shift") return "Shift_L";
  if (k == "alt") return "Alt_L";
  if (k == "enter") return "Return";
  if (k == "esc") return "Escape";
  if (k == "up") return "Up";
  if (k == "down") return "Down";
  return k;
}
}  // namespace

Result<std::unique_ptr<XTestKeyboard>> XTestKeyboard::open(XDisplay& d) {
  if (auto s = d.check_alive(); !s) return s;
  int ev = 0, err = 0, major = 0, minor = 0;
  if (!XTestQueryExtension(static_cast<Display*>(d.raw()), &ev, &err, &major, &minor))
    return Status::error("X display '" + d.name() + "': no XTEST extension (expected one to send keys)");
  return std::unique_ptr<XTestKeyboard>(new XTestKeyboard(d));
}

XTestKeyboard::~XTestKeyboard() { release_all(); }

Result<unsigned> XTestKeyboard::keycode(const std::string& name, bool* needs_shift) const {
  auto* dpy = static_cast<Display*>(d_.raw());
  KeySym sym = XStringToKeysym(alias(name).c_str());
  if (sym == NoSymbol && name.size() == 1) sym = static_cast<unsigned char>(name[0]);  // Latin-1 keysyms equal the code
  if (sym == NoSymbol)
    return Status::error("key '" + name + "': unknown (expected an X keysym name such as x, z, space, Down, Return)");
  KeyCode kc = XKeysymToKeycode(dpy, sym);
  if (kc == 0) return Status::error("key '" + name + "': not on the display's keyboard map");
  if (needs_shift) *needs_shift = XkbKeycodeToKeysym(dpy, kc, 0, 0) != sym && XkbKeycodeToKeysym(dpy, kc, 0, 1) == sym;
  return static_cast<unsigned>(kc);
}

Status XTestKeyboard::send(unsigned kc, bool down) {
  if (auto s = d_.check_alive(); !s) return s;
  auto* dpy = static_cast<Display*>(d_.raw());
  XTestFakeKeyEvent(dpy, kc, down ? True : False, CurrentTime);
  XFlush(dpy);
  held_[kc & 0xff] = down;
  return d_.check_alive();
}

Status XTestKeyboard::press(const std::string& key) {
  for (const auto& part : split_combo(key)) {
    auto kc = keycode(part, nullptr);
    if (!kc) return kc.status();
    if (auto s = send(*kc, true); !s) return s;
  }
  return Status::ok();
}

Status XTestKeyboard::release(const std::string& key) {
  auto parts = split_combo(key);
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    auto kc = keycode(*it, nullptr);
    if (!kc) return kc.status();
    if (auto s = send(*kc, false); !s) return s;
  }
  return Status::ok();
}

Status XTestKeyboard::tap(const std::string& key, double hold_s) {
  if (auto s = press(key); !s) return s;
  std::this_thread::sleep_for(std::chrono::duration<double>(hold_s));
  return release(key);
}

Status XTestKeyboard::type_text(const std::string& text) {
  auto shift = keycode("Shift_L", nullptr);
  if (!shift) return shift.status();
  for (char c : text) {
    std::string name(1, c);
    if (c == ' ') name = "space";
    bool needs_shift = false;
    auto kc = keycode(name, &needs_shift);
    if (!kc) return kc.status();
    if (needs_shift) if (auto s = send(*shift, true); !s) return s;
    if (auto s = send(*kc, true); !s) return s;
    if (auto s = send(*kc, false); !s) return s;
    if (needs_shift) if (auto s = send(*shift, false); !s) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(8));  // let the client keep up
  }
  return Status::ok();
}

Status XTestKeyboard::bind(const KeyMap& map) {
  const std::string* names[3] = {&map.jump, &map.down, &map.dash};
  for (int i = 0; i < 3; ++i) {
    bound_[i] = 0;
    if (names[i]->empty()) continue;
    auto kc = keycode(*names[i], nullptr);
    if (!kc) return kc.status();
    bound_[i] = *kc;
  }
  return Status::ok();
}

Status XTestKeyboard::apply(KeySet keys) {
  const Key order[3] = {Key::Jump, Key::Down, Key::Dash};
  for (int i = 0; i < 3; ++i) {
    bool want = keys.has(order[i]);
    if (want == applied_.has(order[i])) continue;
    if (bound_[i] == 0)
      return Status::error("key set: no keysym bound for key " + std::to_string(i) + " (call bind() first)");
    if (auto s = send(bound_[i], want); !s) return s;
  }
  applied_ = keys;
  return Status::ok();
}

Status XTestKeyboard::release_all() {
  Status first;
  for (unsigned kc = 0; kc < held_.size(); ++kc) {
    if (!held_[kc]) continue;
    if (auto s = send(kc, false); !s && first) first = s;
    held_[kc] = false;
  }
  applied_ = KeySet{};
  return first;
}

Status focus_window(XDisplay& d, WindowId w) {
  auto info = window_info(d, w);
  if (!info) return info.status();
  if (!info->viewable) return Status::error("window " + window_hex(w) + ": not visible, cannot focus it");
  auto* dpy = static_cast<Display*>(d.raw());
  XRaiseWindow(dpy, static_cast<Window>(w));
  XTestFakeMotionEvent(dpy, DefaultScreen(dpy), info->x + info->width / 2, info->y + info->height / 2, CurrentTime);
  XSetInputFocus(dpy, static_cast<Window>(w), RevertToParent, CurrentTime);
  return d.sync("focus window " + window_hex(w));
}

}  // namespace star::screen
