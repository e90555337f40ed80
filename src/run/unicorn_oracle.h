// The oracle for `unicorn`: a player that reads only the ground truth
// (platform tops and undersides clipped to the frame, stars, fairies, the
// unicorn's box and state, the camera) and the movement rules of
// games/unicorn/physics.h. The upper baseline for the pixel agent and the
// player for data collection.
//
// How it decides, each tick: it keeps a shadow of the unicorn's hidden state
// (jumps used, hold, dash timers) by stepping the same rules with the keys it
// sent, then scores a fixed family of key plans (wait d ticks, then jump and
// hold h; a second air jump; a dash; keep holding while airborne) by rolling
// them forward on the visible platforms until the right edge of what the
// frame shows. Deaths rank last; then landing on visible ground; then, for a
// jump into the unknown (the far side of a gap not yet on the screen), the
// altitude kept and the jumps, float and dash left: so it holds the jump and
// floats until the next platform appears, as the paper's agent did. Among
// equally good plans it takes the one that acts latest.
#pragma once
#include <vector>

#include "games/unicorn/physics.h"
#include "run/episode.h"

namespace star::run {

class UnicornOracle final : public TruthPlayer {
 public:
  static constexpr int kMaxPlan = 160;  // ticks a plan spells out; after it, no keys
  struct Plan {
    uint8_t keys[kMaxPlan] = {};        // KeySet bits per tick
    int len = 0;
    int first_action = 0;               // tick of the first key down (for "act latest")
    int uses = 0;                       // jump presses and dashes it spends
  };
  struct Circle { double x, y, r; };
  struct Model {
    std::vector<unicorn::physics::Surface> surfaces;
    std::vector<Circle> stars, fairies;
    double known_x1 = 0;                // right edge of the frame, world px
    double ref_y = 0;                   // top at the right end of the rightmost visible platform
  };
  struct Outcome {
    bool died = false;
    int tick = 0;                       // ticks rolled
    double value = 0;
  };

  std::string_view name() const override { return "oracle"; }
  void reset() override;
  KeySet act(const GroundTruth& truth, double game_time) override;

  static void build_model(const GroundTruth& truth, Model& out);
  static Outcome rollout(const Model& m, unicorn::physics::Body b, const Plan& p, int horizon);

 private:
  void candidates(const unicorn::physics::Body& b);
  void add_plan(int jump_at, int hold, int jump2_at, int hold2, int dash_at, int hold_now);

  Model model_;
  unicorn::physics::Body shadow_;
  bool have_shadow_ = false;
  bool was_dead_ = false;
  KeySet last_keys_;
  Plan current_;
  bool have_plan_ = false;
  int since_replan_ = 0;
  std::vector<Plan> plans_;             // scratch (capacity kept between frames)
  std::vector<double> values_;          // scratch: each plan's value
};

}  // namespace star::run
