// `rooftop`: our Canabalt-like game (Flash column of the fact sheet).
#pragma once
#include "games/game.h"
#include "games/rooftop/world.h"

namespace star::rooftop {

class Rooftop final : public Game {
 public:
  Rooftop();
  std::string_view name() const override { return "rooftop"; }
  int frame_width() const override { return kFrameW; }
  int frame_height() const override { return kFrameH; }
  void reset(uint64_t seed) override;
  void step(KeySet keys) override;
  void render(ImageView out) const override;
  double score() const override;
  bool over() const override { return world_.over; }
  std::string cause() const override;
  int64_t ticks() const override { return world_.tick; }
  std::vector<uint8_t> save() const override;
  Status restore(const std::vector<uint8_t>& bytes) override;
  void truth(GroundTruth& out) const override;

  const World& world() const { return world_; }
  World& mutable_world() { return world_; }  // tests set up scenes directly

 private:
  World world_;
};

// The simulation, free functions over World (sim.cpp, generation.cpp, effects.cpp).
void reset_world(World& w, uint64_t seed);
void step_world(World& w, KeySet keys);
// Regenerates building `slot` as the successor of the other slot, for runner
// speed vx (px/s), by the fact sheet's Flash rules. Exposed for tests.
void generate_building(World& w, int slot, double vx);
// The seed of the run that follows `seed` when the player retries.
uint64_t next_run_seed(uint64_t seed);
// The renderer (render.cpp): draws w into a 960x320 RGB view.
void render_world(const World& w, ImageView out);

}  // namespace star::rooftop
