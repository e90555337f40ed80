// Machine-readable output: every figure a command prints is also in --json.
#pragma once
#include <nlohmann/json.hpp>

namespace star {
using Json = nlohmann::json;
}  // namespace star
