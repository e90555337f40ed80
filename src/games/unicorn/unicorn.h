// `unicorn`: our Robot-Unicorn-Attack-like game (see the fact sheet
// shared/specs/unicorn-rua-facts.md): curved floating platforms, Z jumps
// (held: higher, then a float), one air jump, X dashes that break stars,
// fairies in a row for bonus points, three wishes whose scores add up.
#pragma once
#include "games/game.h"
#include "games/unicorn/world.h"

namespace star::unicorn {

class Unicorn final : public Game {
 public:
  Unicorn();
  std::string_view name() const override { return "unicorn"; }
  int frame_width() const override { return kFrameW; }
  int frame_height() const override { return kFrameH; }
  void reset(uint64_t seed) override;
  void step(KeySet keys) override;
  void render(ImageView out) const override;
  double score() const override;       // all wishes so far, the current one included
  bool over() const override { return world_.over; }  // after the third wish's death
  std::string cause() const override;  // the last death's cause: "fall", "wall", "star"
  int64_t ticks() const override { return world_.tick; }
  std::vector<uint8_t> save() const override;
  Status restore(const std::vector<uint8_t>& bytes) override;
  void truth(GroundTruth& out) const override;

  const World& world() const { return world_; }
  World& mutable_world() { return world_; }  // tests set up scenes directly

 private:
  World world_;
};

// The simulation, free functions over World (sim.cpp, generation.cpp).
void reset_world(World& w, uint64_t seed);
void step_world(World& w, KeySet keys);
// Points from time alone in a wish of t seconds: the fact sheet's measured
// fit 1.776 t^2 + 66 t (its constant 107 is left out so that a wish starts at 0).
double time_points(double t);
// Score of the wish being played (time points plus bonus), or of the last one once it ended.
double wish_score(const World& w);
// Starts the level of wish w.wish (platforms, unicorn, camera); exposed for tests.
void start_wish(World& w);
// Generates platforms (and their stars and fairies) until the level reaches x_needed.
void generate_until(World& w, double x_needed);
// The renderer (render.cpp): draws w into a 512x512 RGB view.
void render_world(const World& w, ImageView out);

}  // namespace star::unicorn
