// The oracle: a `rooftop` player that reads only the ground truth (roof
// edges, ceilings, crates, the bomb, the runner's box, the camera) and the
// runner physics of games/rooftop/physics.h. It is the upper baseline for
// the pixel agent and the player for data collection.
//
// How it decides, each tick the runner stands on a roof with the key up:
// it rolls the physics forward with no jump; if that runs into a death or a
// crate within the horizon, it looks for a jump (delay, hold) that lands
// safely AND leaves a safe way on from where it lands. It waits while such a
// jump still exists `margin` ticks later, so it jumps close to the last safe
// moment, and then picks the shortest good hold that has a good neighbour
// (robust to small speed errors) and leaves a runway after landing.
#pragma once
#include <vector>

#include "games/rooftop/physics.h"
#include "run/episode.h"

namespace star::run {

struct OracleOptions {
  int horizon_ticks = 150;   // how far ahead the no-jump rollout looks (2.5 s)
  int margin_ticks = 2;      // jump when waiting this long would leave no safe jump
};

class RooftopOracle final : public TruthPlayer {
 public:
  explicit RooftopOracle(OracleOptions o = {}) : o_(o) {}
  std::string_view name() const override { return "oracle"; }
  void reset() override;
  KeySet act(const GroundTruth& truth, double game_time) override;

  // The model of the scene built from a truth frame (world px). Public for tests.
  struct Hazard { double x0, y0, x1, y1; bool deadly; };
  struct Model {
    std::vector<rooftop::physics::Block> blocks;
    std::vector<Hazard> hazards;
    // Collapse roofs of the previous frame (left x, top y): their sinking speed.
    static constexpr int kMaxCollapse = 4;
    double collapse_x[kMaxCollapse] = {}, collapse_y[kMaxCollapse] = {};
    int n_collapse = 0;
  };
  enum class Event { None, Death, Crate };
  struct Rollout { Event event = Event::None; int tick = 0; bool landed = false; rooftop::physics::Body end; };

  static void build_model(const GroundTruth& truth, Model& out);
  // Runs `delay` ticks with the key up, then `hold` ticks down, then up. With
  // stop_on_landing it ends at the first landing after the jump.
  static Rollout rollout(const Model& m, rooftop::physics::Body b, int delay, int hold, int horizon,
                         bool stop_on_landing);

 private:
  // A jump that lands without dying (clean: and without crates) from where a
  // safe way on exists; *runway: ticks from landing to the next event.
  bool good_jump(const rooftop::physics::Body& b, int delay, int hold, bool clean, int* runway) const;
  bool continuation_ok(const rooftop::physics::Body& landed, int* runway) const;
  int choose_hold(int* runway) const;
  int max_hold_ticks(double vx) const;

  OracleOptions o_;
  Model model_;
  bool have_prev_ = false;
  double prev_x_ = 0, prev_y_ = 0, prev_t_ = 0;
  double vx_ = rooftop::physics::kStartVx;
  bool key_was_down_ = false;
  int hold_left_ = 0;        // ticks the current press still lasts
  std::vector<int> good_;    // scratch: good holds (no allocation after the first frames)
  std::vector<int> runway_;  // scratch: their runways
};

}  // namespace star::run
