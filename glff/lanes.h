// Lanes: the vertex stage's arithmetic over W vertices at once. The kernels (lighting_kernel.h) and
// llvmpipe's approximations (mesa_rules.h) are written once over a lane type L and compiled for
//
//   lanes::Scalar   one vertex, any x86-64 (and the general path)  lighting.cpp, transform.cpp
//   lanes::Avx2     8 vertices, AVX2 + FMA                         vertex_avx2.cpp (raster_avx2.cpp: 8 pixels)
//   lanes::Avx512   16 vertices, AVX-512F                          vertex_avx512.cpp
//
// Every operation is the IEEE operation of the scalar code on each lane (no estimate, no
// reassociation), so each lane gives the bits the scalar kernel gives for that vertex: the per-ISA
// objects are a speed-up, never a different result (tests/lighting_test.cpp checks each ISA the
// host has against the scalar general path). A comparison gives L::M (bool, or a lane mask) and
// L::select chooses per lane where the scalar code branched.
//
// The vector types exist only in the translation units compiled for them (-mavx2 -mfma,
// -mavx512f): nothing in those objects may be shared with the rest of the library, which runs on
// any x86-64 (isa_objects_test checks that they define no symbol but their entry points).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__AVX2__) || defined(__AVX512F__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace glff::lanes {

struct Scalar {
  static constexpr int W = 1;
  using F = float;
  using I = int32_t;
  using U = uint32_t;
  using M = bool;
  [[gnu::always_inline]] static F load(const float* p) { return *p; }
  [[gnu::always_inline]] static void store(float* p, F v) { *p = v; }
  [[gnu::always_inline]] static F splat(float x) { return x; }
  [[gnu::always_inline]] static F select(M m, F a, F b) { return m ? a : b; }
  [[gnu::always_inline]] static F abs(F x) { return std::fabs(x); }
  [[gnu::always_inline]] static F sqrt(F x) { return std::sqrt(x); }
  // The truncation as cvttss2si does it, as the vector lanes' cvttps2dq: NaN and values out of
  // int's range give INT_MIN (a C cast of those would be undefined behaviour).
  [[gnu::always_inline]] static I truncate(F x) {
#if defined(__SSE2__)
    return _mm_cvtt_ss2si(_mm_set_ss(x));
#else
    return x >= -2147483648.0f && x < 2147483648.0f ? static_cast<I>(x) : INT32_MIN;
#endif
  }
  // floor for |x| < 2^31, NaN giving any value (the callers clamp first and select NaN away):
  // the truncation, one less where it rounded up. Exact, and no libm call (floorf is one without
  // SSE4.1).
  [[gnu::always_inline]] static F floorClamped(F x) {
    const F t = static_cast<F>(truncate(x));
    return t > x ? t - 1.0f : t;
  }
  [[gnu::always_inline]] static U bits(F x) {
    U u;
    std::memcpy(&u, &x, sizeof u);
    return u;
  }
  [[gnu::always_inline]] static F fromBits(U u) {
    F x;
    std::memcpy(&x, &u, sizeof x);
    return x;
  }
  [[gnu::always_inline]] static I asSigned(U u) { return static_cast<I>(u); }
  [[gnu::always_inline]] static U asUnsigned(I i) { return static_cast<U>(i); }
  [[gnu::always_inline]] static F toFloat(I i) { return static_cast<F>(i); }
  [[gnu::always_inline]] static U selectU(M m, U a, U b) { return m ? a : b; }
  [[gnu::always_inline]] static M notMask(M m) { return !m; }
  [[gnu::always_inline]] static U maskBits(M m, uint32_t bit) { return m ? bit : 0u; }
  [[gnu::always_inline]] static void storeU(uint32_t* p, U v) { *p = v; }
  template <bool Fma>
  [[gnu::always_inline]] static F fmuladd(F a, F b, F c) {
    if constexpr (Fma) return __builtin_fmaf(a, b, c);
    else return a * b + c;
  }
};

// The vector forms use GCC's vector extensions: +, -, *, /, comparisons (lane masks of 0 or -1),
// ?: on a mask, shifts and casts between same-size vectors are lane-wise; only sqrt, floor and the
// fused multiply-add need the instruction set's intrinsics.
template <int Width, class Fv, class Iv, class Uv>
struct VectorLanes {
  static constexpr int W = Width;
  using F = Fv;
  using I = Iv;
  using U = Uv;
  using M = Iv;
  [[gnu::always_inline]] static F load(const float* p) {
    F v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  [[gnu::always_inline]] static void store(float* p, F v) { std::memcpy(p, &v, sizeof v); }
  [[gnu::always_inline]] static F splat(float x) {
    F v;
    for (int i = 0; i < W; ++i) v[i] = x;  // a broadcast; not 0 + x, which would lose -0
    return v;
  }
  [[gnu::always_inline]] static F select(M m, F a, F b) { return m ? a : b; }
  [[gnu::always_inline]] static F abs(F x) { return (F)((U)x & 0x7fffffffu); }
  [[gnu::always_inline]] static U bits(F x) { return (U)x; }
  [[gnu::always_inline]] static F fromBits(U u) { return (F)u; }
  [[gnu::always_inline]] static I asSigned(U u) { return (I)u; }
  [[gnu::always_inline]] static U asUnsigned(I i) { return (U)i; }
  [[gnu::always_inline]] static F toFloat(I i) { return __builtin_convertvector(i, F); }
  [[gnu::always_inline]] static I truncate(F x) { return __builtin_convertvector(x, I); }  // cvttps2dq
  [[gnu::always_inline]] static U selectU(M m, U a, U b) { return m ? a : b; }
  [[gnu::always_inline]] static M notMask(M m) { return ~m; }
  [[gnu::always_inline]] static U maskBits(M m, uint32_t bit) { return (U)m & bit; }
  [[gnu::always_inline]] static void storeU(uint32_t* p, U v) { std::memcpy(p, &v, sizeof v); }
};

#if defined(__AVX2__) && defined(__FMA__)
typedef float F8 __attribute__((vector_size(32)));
typedef int32_t I8 __attribute__((vector_size(32)));
typedef uint32_t U8 __attribute__((vector_size(32)));

struct Avx2 : VectorLanes<8, F8, I8, U8> {
  [[gnu::always_inline]] static F sqrt(F x) { return _mm256_sqrt_ps(x); }
  [[gnu::always_inline]] static F floorClamped(F x) { return _mm256_floor_ps(x); }
  // cvtps2dq: round to nearest even in the default MXCSR, INT_MIN out of range (mesa::iroundEven).
  [[gnu::always_inline]] static I roundEven(F x) { return (I)_mm256_cvtps_epi32(x); }
  // Loads and stores of the lanes in m only: the others are neither read nor written (vpmaskmovd),
  // so a run's last group touches no pixel outside the run.
  [[gnu::always_inline]] static U maskLoad(const uint32_t* p, M m) {
    return (U)_mm256_maskload_epi32(reinterpret_cast<const int*>(p), (__m256i)m);
  }
  [[gnu::always_inline]] static void maskStore(uint32_t* p, M m, U v) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), (__m256i)m, (__m256i)v);
  }
  [[gnu::always_inline]] static bool any(M m) { return _mm256_movemask_ps((__m256)m) != 0; }
  template <bool Fma>
  [[gnu::always_inline]] static F fmuladd(F a, F b, F c) {
    if constexpr (Fma) return _mm256_fmadd_ps(a, b, c);
    else return a * b + c;
  }
};
#endif

#if defined(__AVX512F__)
typedef float F16 __attribute__((vector_size(64)));
typedef int32_t I16 __attribute__((vector_size(64)));
typedef uint32_t U16 __attribute__((vector_size(64)));

struct Avx512 : VectorLanes<16, F16, I16, U16> {
  [[gnu::always_inline]] static F sqrt(F x) { return _mm512_sqrt_ps(x); }
  [[gnu::always_inline]] static F floorClamped(F x) { return _mm512_floor_ps(x); }
  [[gnu::always_inline]] static I roundEven(F x) { return (I)_mm512_cvtps_epi32(x); }
  template <bool Fma>
  [[gnu::always_inline]] static F fmuladd(F a, F b, F c) {
    if constexpr (Fma) return _mm512_fmadd_ps(a, b, c);
    else return a * b + c;
  }
};
#endif

}  // namespace glff::lanes
