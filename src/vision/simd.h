// 4-float vectors for the vision kernels, by GCC/Clang vector extensions: one
// SSE register on x86-64 (its baseline ISA, so no -march is needed), NEON on
// ARM, scalars elsewhere. The kernels give each lane its own output, so every
// output's sum runs in the scalar order.
//
// (An 8-lane AVX variant in vector extensions behind a run-time CPU check was
// tried and dropped: GCC 12 kept its accumulators in memory and built each
// broadcast from vinsertps chains, so it ran 1.8x slower than this SSE2 code.
// The 8-lane kernels that the vision code does use are written in AVX2
// intrinsics in functions compiled for that target alone, and run only where
// wide_kernels() says the CPU has them: each weight is one broadcast load
// from the 4-lane tables below. They multiply and add separately, never fused
// (FMA rounds once, not twice), so that each lane's sum is the SSE2 kernels'
// bit for bit: the agent plays the same game on every x86-64 CPU, and the
// seeded end-to-end tests hold wherever they run.)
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

// Whether this CPU runs the 8-lane AVX2 kernels (checked once).
inline bool wide_kernels() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
#else
  return false;
#endif
}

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
