#pragma once
// Internal: the (re, im)-lane vectors of the per-mode kernels (stokes_modes.cpp,
// stokes_window_modes.cpp). A 4-lane vector holds two complex modes, a 2-lane one a single mode;
// per-mode real coefficients are stored twice (re, im lanes). GCC/Clang vector extensions.
#include <cstddef>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define CAPSFLOW_HAVE_AVX2_KERNELS 1
#endif

// Loops over the modes of local arrays that do not overlap (GCC ignores __restrict on locals).
#if defined(__GNUC__) && !defined(__clang__)
#define CAPSFLOW_IVDEP _Pragma("GCC ivdep")
#else
#define CAPSFLOW_IVDEP
#endif

// The helpers pass vectors by value; they are internal and inlined, so the ABI note GCC gives
// for 32-byte vectors without -mavx does not apply.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#define CAPSFLOW_INLINE inline __attribute__((always_inline))
#define CAPSFLOW_LAMBDA_INLINE __attribute__((always_inline))

namespace capsflow::fluid::lanes {

// (re, im) of two modes / of one mode; unaligned, may alias the double arrays
using v4 = double __attribute__((vector_size(32), aligned(8), may_alias));
using v2 = double __attribute__((vector_size(16), aligned(8), may_alias));
using v4i = long long __attribute__((vector_size(32)));
using v2i = long long __attribute__((vector_size(16)));

CAPSFLOW_INLINE v4 swap_ri(v4 x) {
#if defined(__clang__)
  return __builtin_shufflevector(x, x, 1, 0, 3, 2);
#else
  return __builtin_shuffle(x, v4i{1, 0, 3, 2});
#endif
}
CAPSFLOW_INLINE v2 swap_ri(v2 x) {
#if defined(__clang__)
  return __builtin_shufflevector(x, x, 1, 0);
#else
  return __builtin_shuffle(x, v2i{1, 0});
#endif
}
template <class V>
CAPSFLOW_INLINE V ld(const double* p) {
  return *reinterpret_cast<const V*>(p);
}
template <class V>
CAPSFLOW_INLINE void st(double* p, V x) {  // NOLINT
  *reinterpret_cast<V*>(p) = x;
}
template <class V>
CAPSFLOW_INLINE V pattern(double a, double b);  // (a, b, a, b)
template <>
CAPSFLOW_INLINE v4 pattern<v4>(double a, double b) {
  return v4{a, b, a, b};
}
template <>
CAPSFLOW_INLINE v2 pattern<v2>(double a, double b) {
  return v2{a, b};
}
// A 4-lane pattern as a V (its first two lanes for v2).
template <class V>
CAPSFLOW_INLINE V lo(v4 x) {
  if constexpr (sizeof(V) == sizeof(v4))
    return x;
  else
    return v2{x[0], x[1]};
}

}  // namespace capsflow::fluid::lanes
