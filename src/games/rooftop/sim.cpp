// PLACEHOLDER until the simulation lands (being written now).
#include "games/rooftop/rooftop.h"
namespace star::rooftop {
void reset_world(World& w, uint64_t seed) { w = World{}; w.seed = seed; }
void step_world(World& w, KeySet) { ++w.tick; }
}  // namespace star::rooftop
