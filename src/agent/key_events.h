// From the vTE's FrameDecision (keys to hold from now on, and whether a timed
// press started) to the runner's key events. A planned press becomes one
// press(key, press_s): down now and up press_s later, so the runner times the
// release to its tick whatever the agent's frame rate. Any other change of the
// held set becomes a down or an up event now. While a timed press is running,
// the vTE still reports its key as held; that is the press, not a new hold.
#pragma once
#include "agent/frame_agent.h"
#include "core/keys.h"

namespace star::agent {

class KeyEventConverter {
 public:
  void reset();
  // `keys`: the set the decision holds; `pressed`/`press_s`: a timed press of
  // `press_key` starts `press_delay_s` after now (frame time now_s, seconds).
  void convert(KeySet keys, bool pressed, Key press_key, double press_s, double now_s, AgentDecision& out,
               double press_delay_s = 0);
  KeySet held() const { return held_; }  // what the events sent so far leave held at now_s

 private:
  static int bit(Key k);
  KeySet held_;
  double release_s_[3] = {0, 0, 0};  // per key: a timed press ends itself then (0: none)
};

}  // namespace star::agent
