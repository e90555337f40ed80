#include "run/scripted.h"

#include <cmath>

namespace star::run {

bool ScriptedJumper::pressed_at(double t) const {
  if (t < o_.phase_s || o_.period_s <= 0) return false;
  double in_cycle = std::fmod(t - o_.phase_s, o_.period_s);
  return in_cycle < o_.hold_s;
}

KeySet ScriptedJumper::act(const GroundTruth&, double game_time) {
  KeySet k;
  k.set(Key::Jump, pressed_at(game_time));
  return k;
}

}  // namespace star::run
