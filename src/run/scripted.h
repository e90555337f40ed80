// A jumper that ignores everything it is shown: it presses the jump key for
// `hold_s` every `period_s` seconds. For smoke tests and benchmarks.
#pragma once
#include "run/episode.h"

namespace star::run {

struct ScriptedOptions {
  double period_s = 1.0;
  double hold_s = 0.2;
  double phase_s = 0.5;   // first press at this game time
};

class ScriptedJumper final : public TruthPlayer {
 public:
  explicit ScriptedJumper(ScriptedOptions o = {}) : o_(o) {}
  std::string_view name() const override { return "scripted"; }
  KeySet act(const GroundTruth& truth, double game_time) override;
  // The same rhythm as a pure function of time (no truth needed).
  bool pressed_at(double game_time) const;

 private:
  ScriptedOptions o_;
};

}  // namespace star::run
