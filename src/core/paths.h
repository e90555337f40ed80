// Where the shipped data (programs, models) lives: $STAR_RT_DATA if set, else
// the source tree's data/ folder compiled in at build time.
#pragma once
#include <string>

namespace star {
std::string default_data_dir();
}  // namespace star
