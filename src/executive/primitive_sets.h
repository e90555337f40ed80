// Which primitives a program may use: the common ones (gaze, priming, keys,
// expectations, the VH stages) plus its game's. A new game adds one
// register_<game>_primitives() and one line in primitive_sets.cpp.
#pragma once
#include <string>
#include <vector>

#include "core/keys.h"
#include "executive/registry.h"

namespace star::executive {

void register_common_primitives(PrimitiveRegistry& reg);
void register_rooftop_primitives(PrimitiveRegistry& reg);
void register_dino_primitives(PrimitiveRegistry& reg);

// Common + the game's primitives; an unknown game is an error naming the known ones.
Result<PrimitiveRegistry> make_registry(const std::string& game);
std::vector<std::string> primitive_games();

// Shared by the primitive sets: hold `key` from now for `seconds` (capped at 0.35 s).
void press_key_for(ExecutionContext& c, Key key, double seconds);
// The same, going down `delay_s` after the frame's time (a press timed between frames).
void press_key_after(ExecutionContext& c, Key key, double delay_s, double seconds);
Key key_from_name(const std::string& s);

}  // namespace star::executive
