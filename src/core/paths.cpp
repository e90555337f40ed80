#include "core/paths.h"

#include <cstdlib>

namespace star {
std::string default_data_dir() {
  if (const char* env = std::getenv("STAR_RT_DATA"); env && *env) return env;
  return STAR_DEFAULT_DATA_DIR;
}
}  // namespace star
