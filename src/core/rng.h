// Seeded random numbers that are the same on every platform (no std::
// distributions, whose output is implementation-defined). SplitMix64 core.
#pragma once
#include <cstdint>

namespace star {

struct Rng {
  uint64_t state = 0x9E3779B97F4A7C15ull;
  Rng() = default;
  explicit Rng(uint64_t seed) : state(seed ^ 0x9E3779B97F4A7C15ull) {}
  uint64_t next_u64() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int range(int lo, int hi_inclusive) {
    return lo + static_cast<int>(next_u64() % static_cast<uint64_t>(hi_inclusive - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  double normal();  // standard normal, Box-Muller
};

}  // namespace star
