// What a runner needs from an agent: one decision per observed frame.
// Pixels in, keys out: the agent gets a Frame and nothing else of the game.
#pragma once
#include <array>
#include <string>

#include "core/image.h"
#include "core/json.h"
#include "core/keys.h"

namespace star {

// A key going down or up `delay_s` seconds after the decision takes effect.
// press(jump, 90 ms) is {Jump, down, 0} and {Jump, up, 0.090}.
struct KeyEvent {
  Key key = Key::Jump;
  bool down = true;
  double delay_s = 0;
};

struct AgentDecision {
  static constexpr int kMaxEvents = 8;
  std::array<KeyEvent, kMaxEvents> events{};
  int n_events = 0;
  void add(Key k, bool down, double delay_s = 0) {
    if (n_events < kMaxEvents) events[n_events++] = KeyEvent{k, down, delay_s};
  }
  // Down `delay_s` after the decision, up `hold_s` after that.
  void press(Key k, double hold_s, double delay_s = 0) {
    add(k, true, delay_s);
    add(k, false, delay_s + hold_s);
  }
};

class FrameAgent {
 public:
  virtual ~FrameAgent() = default;
  virtual std::string name() const = 0;
  virtual void reset() = 0;  // a new game starts
  virtual AgentDecision step(const Frame& frame) = 0;
  // Per-stage timings of the last step, milliseconds (for reports).
  virtual Json last_timings() const { return Json::object(); }
};

}  // namespace star
