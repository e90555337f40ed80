// PLACEHOLDER until the simulation lands.
#include "games/ground_truth.h"
#include "games/rooftop/rooftop.h"
namespace star::rooftop {
void Rooftop::truth(GroundTruth& out) const { out = GroundTruth{}; }
}  // namespace star::rooftop
