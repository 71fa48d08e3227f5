// Every numeric choice glff makes "to match Mesa" lives here, each beside the Mesa 22.3 function
// (llvmpipe driver) it mirrors. The stages call these helpers instead of writing the arithmetic
// themselves, so that order of operations, rounding and fusing are decided in one file.
//
// Build flags matter: -ffp-contract=off (CMakeLists.txt) keeps a*b+c as two roundings wherever
// Mesa rounds twice; fused operations are spelled out with fmuladd() below.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "lanes.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace glff::mesa {

// --- Floating-point environment ------------------------------------------------------------------

// gallivm emits llvm.fmuladd for the viewport transform, attribute interpolation and the pow
// polynomials; LLVM fuses it where the CPU has FMA (lp_bld_misc.cpp passes +fma from util_cpu_caps).
// glff decides once per process, like llvmpipe does.
bool hostHasFma();

inline float fmuladd(float a, float b, float c) {
  return hostHasFma() ? std::fma(a, b, c) : a * b + c;
}

// The same with the decision made at compile time, for hot loops that are compiled twice (once
// with target("fma"), where __builtin_fmaf is one instruction) and dispatched once per primitive.
// These and the approximations below are always inlined: an out-of-line copy is compiled without
// the caller's target and calls libm's fmaf.
template <bool Fma>
[[gnu::always_inline]] inline float fmuladdT(float a, float b, float c) {
  if constexpr (Fma) return __builtin_fmaf(a, b, c);
  else return a * b + c;
}

// Round to nearest even, as cvtps2dq in the default MXCSR; out-of-range and NaN give INT_MIN,
// the x86 "integer indefinite" (llvmpipe snaps with it: calc_fixed_position, lp_setup_tri.c).
inline int32_t iroundEven(float x) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(x));
#else
  if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(std::nearbyint(x));
#endif
}

// util_iround (u_math.h) on x86-64: ties away from zero after a float add, then the C cast, which
// compiles to cvttss2si: out of range and NaN give INT_MIN there (glPointSize(NaN) relies on it).
// Lines and points snap with it.
inline int32_t iroundAway(float x) {
  const float t = x >= 0.0f ? x + 0.5f : x - 0.5f;
#if defined(__SSE2__)
  return _mm_cvtt_ss2si(_mm_set_ss(t));
#else
  if (!(t >= -2147483648.0f && t < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(t);
#endif
}

// Mesa's CLAMP (util/macros.h): x > lo ? (x > hi ? hi : x) : lo, so NaN gives lo, where std::clamp
// would keep the NaN. glDepthRange, glClearDepth, glAlphaFunc, the clamped clear colour and
// st's point size and line width clamp with it.
template <class T>
inline T clampLikeMesa(T x, T lo, T hi) {
  return x > lo ? (x > hi ? hi : x) : lo;
}

// --- Vertex program arithmetic (ffvertex_prog.c through prog_to_nir and gallivm) ------------------

// Mesa IR MAD becomes fadd(fmul()) and llvmpipe lowers ffma: two roundings (prog_to_nir.c).
template <class A, class B, class C>
[[gnu::always_inline]] inline auto mad(A a, B b, C c) { return a * b + c; }

// nir_lower_alu_to_scalar sums dot products from the last component (lower_reduction).
template <class A, class B>
[[gnu::always_inline]] inline auto dp3(const A* a, const B* b) { return (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]; }
inline float dp3(float ax, float ay, float az, float bx, float by, float bz) {
  return (az * bz + ay * by) + ax * bx;
}

// DP4, summed from the last component in the same way.
inline float dp4(const float* a, const float* b) { return ((a[3] * b[3] + a[2] * b[2]) + a[1] * b[1]) + a[0] * b[0]; }

// RSQ: 1/sqrt(|x|) with a correctly rounded sqrt and an IEEE divide (lp_build_rsqrt; the
// rsqrtps+Newton path is disabled in 22.3).
inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }
template <class L>
[[gnu::always_inline]] inline typename L::F rsqT(typename L::F x) { return 1.0f / L::sqrt(L::abs(x)); }

// lp_build_pow: pow(x, y) = x == 0 ? 0 : exp2(log2(x) * y), with llvmpipe's polynomial log2 and
// exp2 (lp_build_log2_approx, lp_build_exp2). pow(0, 0) is 0, not 1. The T forms take the FMA
// decision as a template argument (see fmuladdT); the plain ones dispatch on the host.
float pow(float x, float y);

namespace detail {

// lp_build_polynomial splits even and odd coefficients and evaluates both in x^2 with lp_build_mad
// (llvm.fmuladd), then combines them with one more mad.
template <bool Fma, class L, int N>
[[gnu::always_inline]] inline typename L::F polynomial(typename L::F x, const float (&c)[N]) {
  using F = typename L::F;
  const F x2 = x * x;
  F even = L::splat(c[N % 2 == 0 ? N - 2 : N - 1]);
  for (int i = (N % 2 == 0 ? N - 4 : N - 3); i >= 0; i -= 2) even = L::template fmuladd<Fma>(x2, even, L::splat(c[i]));
  F odd = L::splat(c[N % 2 == 0 ? N - 1 : N - 2]);
  for (int i = (N % 2 == 0 ? N - 3 : N - 4); i >= 1; i -= 2) odd = L::template fmuladd<Fma>(x2, odd, L::splat(c[i]));
  return L::template fmuladd<Fma>(odd, x, even);
}

// Minimax coefficients of llvmpipe's approximations (lp_bld_arit.c), rounded to float as gallivm does.
inline constexpr float kLog2Poly[5] = {2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
                                       0.403343858251329912514f, 0.406718052498846252698f};
inline constexpr float kExp2Poly[6] = {1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
                                       0.0558263180532956664775f, 0.00898934009049466391101f,
                                       0.00187757667519147912699f};

}  // namespace detail

// The approximations over lanes (lanes.h): L = lanes::Scalar is one float, the vector forms apply
// the same operations lane by lane, as llvmpipe does over its 8 lanes.
template <bool Fma, class L = lanes::Scalar>
[[gnu::always_inline]] inline typename L::F log2ApproxT(typename L::F x) {
  // lp_build_log2_approx: x = 2^e * m, m in [1,2); log2 = y*P(y^2) + e with y = (m-1)/(m+1).
  using F = typename L::F;
  const typename L::U bits = L::bits(x);
  const F e = L::toFloat(L::asSigned((bits >> 23) & 0xffu) - 127);
  const F m = L::fromBits((bits & 0x007fffffu) | 0x3f800000u);
  const F y = (m - 1.0f) / (m + 1.0f);
  const F z = y * y;
  return L::template fmuladd<Fma>(y, detail::polynomial<Fma, L>(z, detail::kLog2Poly), e);
}

template <bool Fma, class L = lanes::Scalar>
[[gnu::always_inline]] inline typename L::F exp2ApproxT(typename L::F x) {
  // lp_build_exp2: clamp to [-126.99999, 128] (2^128 is +inf: an overflowing pow stays infinite),
  // split into integer and fractional parts, 2^ip from exponent bits. The clamp keeps a NaN
  // (GALLIVM_NAN_RETURN_NAN_FIRST_NONNAN) and the polynomial of a NaN fraction is NaN: a NaN spot
  // exponent makes the colour NaN, which the vertex clamp turns into 1. (A NaN shininess never
  // gets here: LIT clamps it to 128 first, lighting.cpp litSpecular.) Here the NaN is x itself.
  using F = typename L::F;
  const auto isNan = x != x;
  F c = L::select(x > 128.0f, L::splat(128.0f), x);
  c = L::select(c < -126.99999f, L::splat(-126.99999f), c);
  const F ip = L::floorClamped(c);
  const F f = c - ip;
  const F twoIp = L::fromBits(L::asUnsigned(L::truncate(ip) + 127) << 23);
  return L::select(isNan, x, twoIp * detail::polynomial<Fma, L>(f, detail::kExp2Poly));
}

template <bool Fma, class L = lanes::Scalar>
[[gnu::always_inline]] inline typename L::F powT(typename L::F x, typename L::F y) {
  // The vertex shader runs with denormals treated as zero (draw_vbo sets DAZ), so a denormal base
  // takes the x == 0 branch too.
  const auto zero = L::abs(x) < 1.17549435e-38f;
  return L::select(zero, L::splat(0.0f), exp2ApproxT<Fma, L>(log2ApproxT<Fma, L>(x) * y));
}

// --- Fog (ffvertex_prog.c build_fog; ff_fragment_shader.cpp emit_fog_instructions as glsl_to_nir
// and llvmpipe's NIR options leave it; prog_statevars.c STATE_FOG_PARAMS_OPTIMIZED) -------------

// The eye-space z the fog program reads when lighting has not computed the eye position already
// (get_eye_position_z): DP4 of the object position with the modelview's third row, which
// nir_lower_alu_width sums from the last component. `m` is column-major.
inline float eyeZRow(const float* m, float x, float y, float z, float w) {
  return ((w * m[14] + z * m[10]) + y * m[6]) + x * m[2];
}

// GL_EYE_RADIAL_NV: RCP(RSQ(DP3(eye, eye))), two IEEE divides around a correctly rounded sqrt.
inline float eyeRadialDistance(float x, float y, float z) { return 1.0f / rsq(dp3(x, y, z, x, y, z)); }

enum class FogMode : uint8_t { Linear, Exp, Exp2 };

// The four constants the fragment program reads, computed in C: linear fog as one multiply-add,
// exp and exp2 as 2^-(...) with the density premultiplied by 1/ln 2 or 1/sqrt(ln 2) in double.
// start == end gives scale 1, so the factor is clamp(c - end) and never NaN.
struct FogConstants {
  float scale, bias, expDensity, exp2Density;
};
inline FogConstants fogConstants(float start, float end, float density) {
  FogConstants k;
  k.scale = end == start ? 1.0f : -1.0f / (end - start);
  k.bias = end * -k.scale;
  k.expDensity = static_cast<float>(density * 1.4426950408889634074);    // M_LOG2E
  k.exp2Density = static_cast<float>(density * 1.201122408786449815);    // ONE_DIV_SQRT_LN2
  return k;
}

// The fog factor f of fragment fog coordinate c: multiplies and adds unfused (llvmpipe lowers
// ffma), exp2 is lp_build_exp2; then saturate as fmax(f, 0) and fmin(., 1), where NaN gives 0.
template <bool Fma>
[[gnu::always_inline]] inline float fogFactorT(FogMode mode, const FogConstants& k, float c) {
  float f;
  if (mode == FogMode::Linear) {
    f = c * k.scale + k.bias;
  } else if (mode == FogMode::Exp) {
    f = exp2ApproxT<Fma>(-(c * k.expDensity));
  } else {
    const float t = c * k.exp2Density;
    f = exp2ApproxT<Fma>(-(t * t));
  }
  return f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;
}

// C = f*C_r + (1 - f)*C_f in the program's order: fogColour * (1 + -f) + colour * f, three
// roundings. Alpha is not fogged.
inline float fogBlend(float fogColor, float color, float f) { return fogColor * (1.0f + -f) + color * f; }

// Mesa's C clamp to [0, 1] (CLAMP(x, 0.0f, 1.0f) and SATURATE in util/macros.h): NaN and -0 give +0.
inline float saturate(float x) { return x > 0.0f ? (x > 1.0f ? 1.0f : x) : 0.0f; }

// --- Polygon offset (lp_state_setup.c lp_do_offset_tri, draw_pipe_offset.c do_offset_tri) --------

// The units as both use them: units * mrd * 2 in double, mrd = 1 / (2^bits - 1) for a unorm depth
// buffer (util_get_depth_format_mrd; 24 bits without one), rounded to float.
inline float offsetUnits(float units, int depthBits) {
  const double mrd = 1.0 / static_cast<double>((1ull << (depthBits == 16 ? 16 : 24)) - 1);
  return static_cast<float>(units * mrd * 2);
}

// llvmpipe's setup, for triangles it draws itself: the window positions of setup's (reordered)
// vertices, d01 = v0 - v1 and d20 = v2 - v0, ooa the reciprocal area setup already has; the slopes
// are |cross(d20, d01).xy * ooa|, their maximum picked by an unordered compare (NaN picks dz/dx).
// The result is added to every fragment's interpolated z.
inline float setupDepthOffset(const float* v0, const float* v1, const float* v2, float ooa, float factor,
                              float units) {
  const float dx01 = v0[0] - v1[0], dy01 = v0[1] - v1[1], dz01 = v0[2] - v1[2];
  const float dx20 = v2[0] - v0[0], dy20 = v2[1] - v0[1], dz20 = v2[2] - v0[2];
  const float dzdx = std::fabs((dz20 * dy01 - dy20 * dz01) * ooa);
  const float dzdy = std::fabs((dx20 * dz01 - dz20 * dx01) * ooa);
  const float slope = !(dzdx <= dzdy) ? dzdx : dzdy;
  return units + slope * factor;
}

// The draw module's offset stage, for triangles of the draw pipeline (unfilled modes): e = v0 - v2,
// f = v1 - v2 in the triangle's own order, det from the cull stage; C float, MAX2. The caller adds
// the result to each vertex's z with saturate().
inline float drawDepthOffset(const float* v0, const float* v1, const float* v2, float det, float factor,
                             float units) {
  const float invDet = 1.0f / det;
  const float ex = v0[0] - v2[0], ey = v0[1] - v2[1], ez = v0[2] - v2[2];
  const float fx = v1[0] - v2[0], fy = v1[1] - v2[1], fz = v1[2] - v2[2];
  const float dzdx = std::fabs((ey * fz - ez * fy) * invDet);
  const float dzdy = std::fabs((ez * fx - ex * fz) * invDet);
  return units + (dzdx > dzdy ? dzdx : dzdy) * factor;
}

// A value the vertex program reads from a register component nothing wrote (lighting.cpp,
// FfvpTemps): NIR gives it an undefined value and LLVM picks what it likes, which is not
// predictable from outside LLVM. glff carries it as a NaN with its own payload (x86 keeps a NaN
// operand's payload through arithmetic) and treats it as the NaN it most often is at run time.
inline float undefinedValue() { return std::bit_cast<float>(0x7fc0deadu); }
inline bool isUndefined(float x) { return (std::bit_cast<uint32_t>(x) & 0x7fffffffu) == 0x7fc0deadu; }

// Vertex colour clamp in the draw module (do_clamp_vertex_color, draw_llvm.c). The SSE min/max
// pair it compiles to turns NaN into 1 (measured: colours from 1/0 attenuation and 0*inf).
inline float clamp01(float x) {
  if (x != x) return isUndefined(x) ? 1.0f : 1.0f;
  return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

// --- Integer to float conversions of glColor/glNormal/glLight*iv (GL 1.5 table 2.9) as Mesa's
// main/macros.h writes them, constants and all (INT_TO_FLOAT's divisor is a double). -------------
inline float byteToFloat(int8_t b) { return (2.0f * b + 1.0f) * (1.0f / 255.0f); }
inline float ubyteToFloat(uint8_t u) { return static_cast<float>(u) / 255.0f; }
inline float shortToFloat(int16_t s) { return (2.0f * s + 1.0f) * (1.0f / 65535.0f); }
inline float ushortToFloat(uint16_t s) { return static_cast<float>(s) * (1.0f / 65535.0f); }
inline float intToFloat(int32_t i) { return static_cast<float>((2.0f * i + 1.0f) * (1.0f / 4294967294.0)); }
inline float uintToFloat(uint32_t u) { return static_cast<float>(u * (1.0f / 4294967295.0)); }

// --- C-side constants (main/light.c, program/prog_statevars.c; Debian amd64 C has no FMA) --------

// NORMALIZE_3FV (main/macros.h): (x*x + y*y) + z*z, then 1.0f/sqrtf, skipped for zero length.
inline void normalize3fv(float* v) {
  float len = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    v[0] *= len;
    v[1] *= len;
    v[2] *= len;
  }
}

// --- Rasterization (llvmpipe) --------------------------------------------------------------------

constexpr int kSubpixelBits = 8;  // FIXED_ORDER (lp_rast.h)
constexpr int kFixedOne = 1 << kSubpixelBits;

// Triangle vertex snapping: ((xw - 0.5) * 256) rounded to even, gallium window coordinates
// (calc_fixed_position, lp_setup_tri.c; st sets half_pixel_center).
inline int32_t snapTriangle(float w) { return iroundEven((w - 0.5f) * 256.0f); }

// Float -> unorm8 colour output: min(x, 1), * 255, round to even, saturate (lp_build_conv).
inline uint8_t floatToUnorm8(float x) {
  if (!(x > 0.0f)) return 0;
  if (x >= 1.0f) return 255;
  return static_cast<uint8_t>(iroundEven(x * 255.0f));
}

// Z24: clamp to [0,1] then RNE(z * 16777215.0f) (lp_build_depth_clamp,
// lp_build_clamped_float_to_unsigned_norm).
inline uint32_t floatToZ24(float z) {
  if (!(z > 0.0f)) z = 0.0f;
  if (z > 1.0f) z = 1.0f;
  return static_cast<uint32_t>(iroundEven(z * 16777215.0f));
}
inline uint32_t floatToZ16(float z) {
  if (!(z > 0.0f)) z = 0.0f;
  if (z > 1.0f) z = 1.0f;
  return static_cast<uint32_t>(iroundEven(z * 65535.0f));
}

// glClear's depth value: util_pack_z (u_pack_color.h) in double, truncated, 1.0 exact.
inline uint32_t clearDepthZ24(double z) {
  if (z >= 1.0) return 0xffffff;
  if (!(z > 0.0)) return 0;
  return static_cast<uint32_t>(z * static_cast<double>(0xffffff));
}
inline uint32_t clearDepthZ16(double z) {
  if (z >= 1.0) return 0xffff;
  if (!(z > 0.0)) return 0;
  return static_cast<uint32_t>(z * static_cast<double>(0xffff));
}

// glClear's colour: float_to_ubyte (u_math.h), numerically RNE(f * 255) inside (0, 1).
inline uint8_t clearColorUnorm8(float f) { return floatToUnorm8(f); }


// --- Texture sampling: llvmpipe's 2D sampler (research/texturing/RULES.md, round2/NOTES.md and
// round3/NOTES.md have each rule's measurement). The index rules take `pot`, whether level 0's
// size on that axis is a power of two: llvmpipe picks the REPEAT formula of every level by it. ---

// lp_build_unsigned_norm_to_float: (float)x * (float)(1.0 / 255.0), not x / 255.
inline float texelToFloat(uint8_t x) { return static_cast<float>(x) * static_cast<float>(1.0 / 255.0); }

// lp_build_fract_safe: s - floor(s), kept below 1.
inline float fractSafe(float s) {
  const float f = s - lanes::Scalar::floorClamped(std::clamp(s, -2147483648.0f, 2147483520.0f));
  return f < 0x1.fffffep-1f ? f : 0x1.fffffep-1f;  // NaN gives the bound
}

inline bool powerOfTwo(int n) { return (n & (n - 1)) == 0; }

// The 8-bit sampler's nearest texel on one axis (lp_build_sample_wrap_nearest_int) for GL_REPEAT
// (`repeat`) or GL_CLAMP_TO_EDGE; the float sampler's GL_CLAMP picks the same texel.
inline int nearestTexel(float s, int n, bool repeat, bool pot) {
  if (repeat && !pot) return lanes::Scalar::truncate(fractSafe(s) * static_cast<float>(n));  // itrunc
  const float u = s * static_cast<float>(n);
  // lp_build_ifloor; cvttps2dq's INT_MIN where the float is out of int's range or NaN.
  const int i = lanes::Scalar::truncate(lanes::Scalar::floorClamped(std::clamp(u, -2147483648.0f, 2147483520.0f)));
  if (repeat) return i & (n - 1);
  return std::clamp(i, 0, n - 1);
}

// lp_build_round on a float (roundps, nearest even), without a libm call: NaN and magnitudes of
// 2^23 and more are integers already.
inline float roundEvenFloat(float x) {
  constexpr float kTwo23 = 8388608.0f;
  if (!(std::fabs(x) < kTwo23)) return x;
  return std::copysign((std::fabs(x) + kTwo23) - kTwo23, x);
}

// GL_MIRRORED_REPEAT's fold (lp_build_coord_mirror, posOnly): |2 (s/2 - round(s/2))| in [0, 1],
// then x86's max with 0, which turns NaN into 0.
inline float mirrorCoord(float s) {
  const float h = s * 0.5f;
  const float f = h - roundEvenFloat(h);
  const float m = std::fabs(f + f);
  return m > 0.0f ? m : 0.0f;
}

// The float sampler's nearest texel on one axis (lp_build_sample_wrap_nearest): GL_REPEAT,
// GL_CLAMP and GL_CLAMP_TO_EDGE as the 8-bit sampler's; GL_CLAMP_TO_BORDER floor(s * n) unclamped
// (outside [0, n) the border colour); GL_MIRRORED_REPEAT the fold times n, truncated, at most n - 1.
inline int nearestTexelFloat(float s, int n, GLenum wrap, bool pot) {
  const float fn = static_cast<float>(n);
  switch (wrap) {
    case GL_CLAMP_TO_BORDER:
      return lanes::Scalar::truncate(lanes::Scalar::floorClamped(std::clamp(s * fn, -2147483648.0f, 2147483520.0f)));
    case GL_MIRRORED_REPEAT: return std::min(lanes::Scalar::truncate(mirrorCoord(s) * fn), n - 1);
    default: return nearestTexel(s, n, wrap == GL_REPEAT, pot);
  }
}

// The 8-bit sampler's linear texels and weight on one axis (lp_build_sample_wrap_linear_int):
// i0, i1 and w in [0, 255], 8 fraction bits.
inline void linearTexels8(float s, int n, bool repeat, bool pot, int& i0, int& i1, int& w) {
  // cvtps2dq gives INT_MIN for NaN and out-of-range values; the - 128 wraps as the vector lanes do.
  const int32_t r = repeat && !pot ? iroundEven((fractSafe(s) * static_cast<float>(n)) * 256.0f)
                                             : iroundEven(s * static_cast<float>(n << 8));
  const int k = static_cast<int32_t>(static_cast<uint32_t>(r) - 128u);
  i0 = k >> 8;
  w = k & 255;
  if (repeat && pot) {
    i0 &= n - 1;
    i1 = (i0 + 1) & (n - 1);
  } else if (repeat) {
    if (i0 < 0) i0 = n - 1;
    i0 = std::min(i0, n - 1);
    i1 = i0 == n - 1 ? 0 : i0 + 1;
  } else if (i0 >= 0 && i0 < n - 1) {
    i1 = i0 + 1;
  } else {
    i0 = i1 = std::clamp(i0, 0, n - 1);
  }
}

// lp_build_lerp on 8-bit channels with 8-bit weights (pmulhrsw): a + ((w (b - a) + 128) >> 8).
inline int lerp8(int w, int a, int b) { return (a + ((w * (b - a) + 128) >> 8)) & 255; }

// The 8-bit bilinear filter of four RGBA texels: along s (a to b, c to d) by ws, then along t by wt
// (lp_build_bilinear's order), for the sampler and for GL_GENERATE_MIPMAP's blit alike.
inline void bilerp8(int ws, int wt, const uint8_t* a, const uint8_t* b, const uint8_t* c, const uint8_t* d,
                    uint8_t out[4]) {
  for (int k = 0; k < 4; ++k) {
    const int lower = lerp8(ws, a[k], b[k]), upper = lerp8(ws, c[k], d[k]);
    out[k] = static_cast<uint8_t>(lerp8(wt, lower, upper));
  }
}

// The float sampler's linear texels and weight on one axis (lp_build_sample_wrap_linear); a texel
// index outside [0, n) under GL_CLAMP or GL_CLAMP_TO_BORDER reads the border colour.
inline void linearTexelsFloat(float s, int n, GLenum wrap, bool pot, int& i0, int& i1, float& w) {
  const float fn = static_cast<float>(n);
  float u;
  // lp_build_clamp is max then min with x86 semantics (a NaN first operand gives the second).
  auto maxps = [](float a, float b) { return a > b ? a : b; };
  auto minps = [](float a, float b) { return a < b ? a : b; };
  switch (wrap) {
    case GL_CLAMP: u = minps(maxps(s * fn, 0.0f), fn) - 0.5f; break;
    case GL_REPEAT:
      u = pot ? s * fn - 0.5f
                        : (s - lanes::Scalar::floorClamped(std::clamp(s, -2147483648.0f, 2147483520.0f))) * fn - 0.5f;
      break;
    case GL_CLAMP_TO_BORDER: u = s * fn - 0.5f; break;  // no clamp: outside, the border colour
    case GL_MIRRORED_REPEAT: u = mirrorCoord(s) * fn - 0.5f; break;
    default: u = maxps(minps(s * fn, fn) - 0.5f, 0.0f); break;  // GL_CLAMP_TO_EDGE
  }
  const float f = lanes::Scalar::floorClamped(std::clamp(u, -2147483648.0f, 2147483520.0f));
  i0 = lanes::Scalar::truncate(f);
  w = u - f;
  if (wrap == GL_REPEAT) {
    if (pot) {
      i1 = (i0 + 1) & (n - 1);
      i0 &= n - 1;
    } else {
      if (u < 0.0f) i0 = n - 1;
      i1 = i0 + 1 >= n ? 0 : i0 + 1;
    }
  } else if (wrap == GL_CLAMP || wrap == GL_CLAMP_TO_BORDER) {
    i1 = i0 + 1;
  } else if (wrap == GL_MIRRORED_REPEAT) {
    i1 = std::min(i0 + 1, n - 1);
    i0 = std::max(i0, 0);
  } else {
    i1 = std::min(i0 + 1, n - 1);
  }
}

// util_quantize_lod_bias: a texture's or a unit's GL_TEXTURE_LOD_BIAS as st hands it on, clamped
// to [-16, 16] and rounded (half away from zero) to 1/256.
inline float quantizeLodBias(float b) {
  return std::round(clampLikeMesa(b, -16.0f, 16.0f) * 256.0f) / 256.0f;
}

// lp_build_fast_log2: the exponent field minus 128 plus the mantissa as a float in [1, 2), an
// approximation exact at powers of two (brilinear filtering is off by default).
inline float fastLog2(float x) {
  const uint32_t b = std::bit_cast<uint32_t>(x);
  const float m = std::bit_cast<float>((b & 0x007fffffu) | 0x3f800000u);
  return static_cast<float>(static_cast<int>((b >> 23) & 0xffu) - 128) + m;
}

// lp_build_ilog2_sqrt: log2(sqrt(x)) from the exponent e of x alone, (e + 1) >> 1 (so 2 <= x < 8
// gives 1): the level offset of the fast path (no bias, no LOD clamps, a nearest mip filter or none).
inline int ilog2Sqrt(float x) {
  return (static_cast<int>((std::bit_cast<uint32_t>(x) >> 23) & 0xffu) - 126) >> 1;
}

// The 8-bit sampler's weight between two mip levels (lp_build_sample_mipmap, AoS): fptosi of
// fpart * 256, fpart in [0, 1).
inline int mipWeight8(float f) { return std::max(0, lanes::Scalar::truncate(f * 256.0f)); }
}  // namespace glff::mesa

namespace glff::mesa {

// The MXCSR flush-to-zero and denormals-are-zero bits. draw_vbo sets both for the vertex stages and
// the clipper; llvmpipe's rasterizer and fragment shader run with them too; setup of triangles the
// draw pipeline buffered runs after draw_vbo has restored the caller's mode (mesa-reference B1).
class DenormalMode {
 public:
  static void set(bool flushToZero) {
#if defined(__SSE2__)
    // Loading MXCSR is slow on some CPUs and this runs twice per triangle: only when it changes.
    const unsigned csr = _mm_getcsr();
    const unsigned want = flushToZero ? (csr | 0x8040u) : (csr & ~0x8040u);
    if (want != csr) _mm_setcsr(want);
#else
    (void)flushToZero;
#endif
  }
  // Restores the caller's mode on scope exit.
  DenormalMode() {
#if defined(__SSE2__)
    saved_ = _mm_getcsr();
#endif
  }
  ~DenormalMode() {
#if defined(__SSE2__)
    _mm_setcsr(saved_);
#endif
  }
  DenormalMode(const DenormalMode&) = delete;
  DenormalMode& operator=(const DenormalMode&) = delete;

 private:
  unsigned saved_ = 0;
};

}  // namespace glff::mesa
