// A covered run of a triangle's row, shaded and written W pixels at a time (lanes.h), for the
// fragment state most programs draw with: an RGBA8 buffer, no alpha test, no blending, every colour
// channel written, no polygon stipple, no fog. Each lane computes what raster.cpp's per-pixel loop
// computes for its pixel, with the same operations in the same order, so the bits are the same;
// raster.cpp's loop is the general path and handles every other state (and every run with
// GLFF_ISA=scalar).
//
// Included by raster_avx2.cpp (8 pixels a step); everything here is in an anonymous namespace.
#pragma once

#include <cstdint>
#include <cstring>

#include "lanes.h"
#include "mesa_rules.h"
#include "raster.h"

namespace glff {

// One interpolated quantity: value(px, py) = fma(dady, py, fma(dadx, px, a0)) at pixel centres.
struct Plane {
  float a0, dadx, dady;
  template <bool Fma>
  [[gnu::always_inline]] float at(float px, float py) const {
    return mesa::fmuladdT<Fma>(dady, py, mesa::fmuladdT<Fma>(dadx, px, a0));
  }
};

// What a triangle's setup hands to the span shader.
struct SpanSetup {
  Plane z, w, color[7];
  float constColor[7];
  bool interpolated;  // colours from the planes (else constColor)
  bool perspective;   // 1/w needed
  bool colorSum;
  bool offset;
  float zOffset;
  bool depthTest, depthWrite;
  GLenum depthFunc;
  int depthBits;
  int width;  // framebuffer row length in pixels
  uint8_t* color8;
  uint32_t* depth;
};

// Shades pixels [x0, x1) of row y, L::W at a time; returns x1.
using SpanShader = int (*)(const SpanSetup&, int y, int x0, int x1);

// A triangle small enough for 32-bit edge functions: its pixel rectangle [x0,x1) x [y0,y1), and per
// edge the function's value at the sample of pixel (x0, y0), its decrease per pixel to the right
// and its increase per row down (raster.cpp's e[i].c, dcdx and dcdy times the fixed-point one).
struct SmallTriangle {
  int x0, x1, y0, y1;
  int32_t c[3], dcdx[3], dcdy[3];
};
using SmallTriangleShader = void (*)(const SpanSetup&, const SmallTriangle&);

// raster_avx2.cpp's, with or without fused multiply-adds; null where that object was not built.
SpanShader spanShaderAvx2(bool fma);
SmallTriangleShader smallTriangleShaderAvx2(bool fma);

namespace {

template <class L>
[[gnu::always_inline]] inline typename L::U unormBits(typename L::F x, float scale, uint32_t max) {
  // floatToUnorm8 / floatToZ24 / floatToZ16 per lane: NaN and x <= 0 give 0, x >= 1 the maximum,
  // else x * scale rounded to even.
  using U = typename L::U;
  const U r = L::asUnsigned(L::roundEven(x * scale));
  const U lo = U{}, hi = U{} + max;
  return L::selectU((x <= 0.0f) | (x != x), lo, L::selectU(x >= 1.0f, hi, r));
}

template <class L>
[[gnu::always_inline]] inline typename L::M depthCompare(GLenum func, typename L::U z, typename L::U stored) {
  using M = typename L::M;
  switch (func) {
    case GL_NEVER: return M{};
    case GL_LESS: return (M)(z < stored);
    case GL_EQUAL: return (M)(z == stored);
    case GL_LEQUAL: return (M)(z <= stored);
    case GL_GREATER: return (M)(z > stored);
    case GL_NOTEQUAL: return (M)(z != stored);
    case GL_GEQUAL: return (M)(z >= stored);
    default: return (M)(z == z);  // GL_ALWAYS
  }
}

// Shades the lanes `live` of the W pixels starting at (x, y): depth test and write, colour, store.
template <class L, bool Fma>
[[gnu::always_inline]] inline void shadeGroup(const SpanSetup& s, int y, int x, typename L::M live, uint32_t* colorRow,
                                              uint32_t* depthRow) {
  using F = typename L::F;
  using U = typename L::U;
  F lane;
  for (int i = 0; i < L::W; ++i) lane[i] = static_cast<float>(i);
  const F fy = L::splat(static_cast<float>(y));
  auto at = [&](const Plane& p, F fx) {
    return L::template fmuladd<Fma>(L::splat(p.dady), fy, L::template fmuladd<Fma>(L::splat(p.dadx), fx, L::splat(p.a0)));
  };
  const int channels = s.colorSum ? 7 : 4;
  const F fx = L::splat(static_cast<float>(x)) + lane;  // exact: small integers
  F z = at(s.z, fx);
  if (s.offset) z = z + s.zOffset;
  if (s.depthTest) {
    const U zi = s.depthBits == 16 ? unormBits<L>(z, 65535.0f, 0xffffu) : unormBits<L>(z, 16777215.0f, 0xffffffu);
    const U stored = L::maskLoad(depthRow + x, live);
    live &= depthCompare<L>(s.depthFunc, zi, stored);
    if (s.depthWrite) L::maskStore(depthRow + x, live, zi);
  }
  F col[7];
  if (s.interpolated) {
    const F rw = 1.0f / at(s.w, fx);
    for (int ch = 0; ch < channels; ++ch) col[ch] = at(s.color[ch], fx) * rw;
  } else {
    for (int ch = 0; ch < channels; ++ch) col[ch] = L::splat(s.constColor[ch]);
  }
  if (s.colorSum)
    for (int c = 0; c < 3; ++c) col[c] = col[c] + col[4 + c];
  U rgba = unormBits<L>(col[0], 255.0f, 255u);
  rgba |= unormBits<L>(col[1], 255.0f, 255u) << 8;
  rgba |= unormBits<L>(col[2], 255.0f, 255u) << 16;
  rgba |= unormBits<L>(col[3], 255.0f, 255u) << 24;
  L::maskStore(colorRow + x, live, rgba);
}

// The rows of the colour and depth buffers.
inline uint32_t* colorRowOf(const SpanSetup& s, int y) {
  return reinterpret_cast<uint32_t*>(s.color8) + static_cast<size_t>(y) * static_cast<size_t>(s.width);
}
inline uint32_t* depthRowOf(const SpanSetup& s, int y) {
  // No depth buffer: no row (offsetting a null pointer is undefined even when nothing reads it).
  return s.depth ? s.depth + static_cast<size_t>(y) * static_cast<size_t>(s.width) : nullptr;
}

template <class L, bool Fma>
int shadeSpan(const SpanSetup& s, int y, int x0, int x1) {
  typename L::I laneIndex;
  for (int i = 0; i < L::W; ++i) laneIndex[i] = i;
  uint32_t* const colorRow = colorRowOf(s, y);
  uint32_t* const depthRow = depthRowOf(s, y);
  // The lanes inside the run; the last group of a run has fewer.
  for (int x = x0; x < x1; x += L::W) shadeGroup<L, Fma>(s, y, x, laneIndex < (x1 - x), colorRow, depthRow);
  return x1;
}

// A whole small triangle: coverage by the three edge functions evaluated W pixels at a time in
// 32-bit lanes (exact for the bounds kSmallTriangleFixed allows, see raster.cpp), each group with a
// covered pixel shaded as shadeSpan shades it. The same pixels get the same values as the row runs
// of raster.cpp; only the grouping differs.
template <class L, bool Fma>
void shadeSmallTriangle(const SpanSetup& s, const SmallTriangle& t) {
  using I = typename L::I;
  I laneIndex;
  for (int i = 0; i < L::W; ++i) laneIndex[i] = i;
  I laneStep[3];
  for (int e = 0; e < 3; ++e) laneStep[e] = laneIndex * t.dcdx[e];
  int32_t row[3] = {t.c[0], t.c[1], t.c[2]};
  for (int y = t.y0; y < t.y1; ++y) {
    uint32_t* const colorRow = colorRowOf(s, y);
    uint32_t* const depthRow = depthRowOf(s, y);
    I r[3];
    for (int e = 0; e < 3; ++e) r[e] = (I{} + row[e]) - laneStep[e];
    for (int x = t.x0; x < t.x1; x += L::W) {
      const auto live = (laneIndex < (t.x1 - x)) & (r[0] > 0) & (r[1] > 0) & (r[2] > 0);
      if (L::any(live)) shadeGroup<L, Fma>(s, y, x, live, colorRow, depthRow);
      for (int e = 0; e < 3; ++e) r[e] -= t.dcdx[e] * L::W;
    }
    for (int e = 0; e < 3; ++e) row[e] += t.dcdy[e];
  }
}

}  // namespace
}  // namespace glff
