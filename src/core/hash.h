// FNV-1a 64-bit: golden hashes of frames and states in determinism tests.
#pragma once
#include <cstdint>
#include <cstddef>
#include <string>

namespace star {

inline uint64_t fnv1a(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) { h ^= p[i]; h *= 1099511628211ull; }
  return h;
}

std::string hex64(uint64_t v);

}  // namespace star
