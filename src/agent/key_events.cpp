#include "agent/key_events.h"

namespace star::agent {

namespace {
constexpr Key kKeys[] = {Key::Jump, Key::Dash, Key::Down};
}

int KeyEventConverter::bit(Key k) {
  switch (k) {
    case Key::Jump: return 0;
    case Key::Dash: return 1;
    case Key::Down: return 2;
  }
  return 0;
}

void KeyEventConverter::reset() {
  held_ = KeySet{};
  for (double& r : release_s_) r = 0;
}

void KeyEventConverter::convert(KeySet keys, bool pressed, Key press_key, double press_s, double now_s,
                                AgentDecision& out, double press_delay_s) {
  // Timed presses whose release the runner has already scheduled are over.
  for (Key k : kKeys) {
    double& r = release_s_[bit(k)];
    if (r > 0 && now_s >= r - 1e-9) {
      held_.set(k, false);
      r = 0;
    }
  }
  if (pressed) {
    // An earlier timed press still held cannot have its scheduled release
    // cancelled; release it now so that the new press starts from up.
    if (held_.has(press_key)) out.add(press_key, false, 0);
    out.press(press_key, press_s, press_delay_s);
    held_.set(press_key, true);
    release_s_[bit(press_key)] = now_s + press_delay_s + press_s;
  }
  for (Key k : kKeys) {
    if (release_s_[bit(k)] > 0) continue;  // the press times itself
    const bool want = keys.has(k);
    if (want != held_.has(k)) {
      out.add(k, want, 0);
      held_.set(k, want);
    }
  }
}

}  // namespace star::agent
