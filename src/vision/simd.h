// 4-float vectors for the vision kernels, by GCC/Clang vector extensions: one
// SSE register on x86-64 (its baseline ISA, so no -march is needed), NEON on
// ARM, scalars elsewhere. The kernels give each lane its own output, so every
// output's sum runs in the scalar order.
//
// (An 8-lane AVX variant behind a run-time CPU check was tried and dropped:
// GCC 12 kept its accumulators in memory and built each broadcast from
// vinsertps chains, so it ran 1.8x slower than this SSE2 code.)
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace star::vision::simd {

typedef float v4 __attribute__((vector_size(16)));
typedef float v4u __attribute__((vector_size(16), aligned(4), may_alias));  // for unaligned loads/stores

inline v4 load(const float* p) { return *reinterpret_cast<const v4u*>(p); }
inline void store(float* p, v4 v) { *reinterpret_cast<v4u*>(p) = v; }
inline v4 splat(float x) { return v4{x, x, x, x}; }
inline v4 relu(v4 v) {
  const v4 zero = {0.f, 0.f, 0.f, 0.f};
  return v > zero ? v : zero;
}
inline int round_up(int v, int m) { return (v + m - 1) / m * m; }

// A table of `vectors` aligned 4-lane vectors in a float vector (3 floats of
// slack for the alignment): pre-broadcast weights, so that each is one aligned
// load folded into the multiply.
inline void make_table(std::vector<float>& v, std::size_t vectors) { v.assign(4 * vectors + 3, 0.f); }
inline const v4* aligned(const std::vector<float>& v) {
  return reinterpret_cast<const v4*>((reinterpret_cast<uintptr_t>(v.data()) + 15) & ~uintptr_t{15});
}
inline v4* aligned(std::vector<float>& v) {
  return reinterpret_cast<v4*>((reinterpret_cast<uintptr_t>(v.data()) + 15) & ~uintptr_t{15});
}

}  // namespace star::vision::simd
