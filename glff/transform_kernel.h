// The transform stage's loops written once over lanes (lanes.h), included by transform.cpp
// (lanes::Scalar: the general path and the tails) and by the per-ISA objects vertex_avx2.cpp and
// vertex_avx512.cpp. Everything here is in an anonymous namespace, each object keeps its own copy.
//
// The arithmetic follows the fixed-function vertex program Mesa generates (ffvertex_prog.c
// build_hpos, get_eye_position, get_transformed_normal) as llvmpipe runs it, and the draw module's
// viewport and clip test (draw_llvm.c generate_viewport/generate_clipmask).
#pragma once

#include "lanes.h"
#include "mesa_rules.h"
#include "pipeline.h"

namespace glff {
namespace {

// ((x*C0 + y*C1) + z*C2) + w*C3: one MUL and three unfused MADs over the matrix columns
// (emit_transpose_matrix_transform_vec4).
template <class F>
[[gnu::always_inline]] inline F rowTransform(const float* m, int row, F x, F y, F z, F w) {
  F r = x * m[row];
  r = mesa::mad(y, m[4 + row], r);
  r = mesa::mad(z, m[8 + row], r);
  return mesa::mad(w, m[12 + row], r);
}

// The normal lighting and texgen read (get_transformed_normal), in place. In eye space: the
// inverse-transpose of the modelview's upper 3x3, as three DP3 with columns of the CPU-computed
// inverse `inv`.
template <class L>
[[gnu::always_inline]] inline void transformNormal(const NormalRule& rule, const float* inv, typename L::F (&v)[3]) {
  using F = typename L::F;
  if (rule.raw) return;
  if (rule.eyeSpace) {
    const F t[3] = {v[0], v[1], v[2]};
    for (int r = 0; r < 3; ++r) v[r] = mesa::dp3(t, inv + 4 * r);
  }
  if (rule.normalize) {
    const F s = mesa::rsqT<L>(mesa::dp3(v, v));
    for (F& c : v) c *= s;
  } else if (rule.multiply) {
    // Multiplying by a scale of exactly 1.0 changes no bit, so it is left out.
    for (F& c : v) c *= rule.scale;
  }
}

// Clip position, and with lighting the eye position and normal, of vertices [begin, end).
template <class L>
[[gnu::always_inline]] inline void transformKernel(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out,
                                                   size_t begin, size_t end) {
  using F = typename L::F;
  const float* mvp = ds.mvp;
  const LightingKey& key = ds.key;
  const float* mv = ds.eyeFromObject->m;
  const float* inv = ds.eyeFromObject->inv;
  for (size_t i = begin; i < end; i += L::W) {
    const F x = L::load(&in.x[i]), y = L::load(&in.y[i]), z = L::load(&in.z[i]), w = L::load(&in.w[i]);
    for (int r = 0; r < 4; ++r) L::store(&out.clip[r][i], rowTransform(mvp, r, x, y, z, w));
    if (!key.enabled) continue;
    // Eye position: the same chain with the modelview; Mesa never divides by its w.
    if (key.needVertexPosition)
      for (int r = 0; r < 3; ++r) L::store(&out.pos[r][i], rowTransform(mv, r, x, y, z, w));
    F v[3] = {L::load(&in.nx[i]), L::load(&in.ny[i]), L::load(&in.nz[i])};
    transformNormal<L>(ds.normalRule, inv, v);
    for (int r = 0; r < 3; ++r) L::store(&out.nrm[r][i], v[r]);
  }
}

// Window coordinates and clip masks of vertices [begin, end).
template <class L, bool Fma>
[[gnu::always_inline]] inline void viewportKernel(const DerivedState& ds, VertexOutputs& out, size_t begin, size_t end) {
  using F = typename L::F;
  using U = typename L::U;
  for (size_t i = begin; i < end; i += L::W) {
    const F x = L::load(&out.clip[0][i]), y = L::load(&out.clip[1][i]), z = L::load(&out.clip[2][i]),
            w = L::load(&out.clip[3][i]);
    // Unordered compares: a NaN coordinate counts as outside every plane.
    U m = L::maskBits(L::notMask(x <= w), 1u << 0);
    m |= L::maskBits(L::notMask(x + w >= 0.0f), 1u << 1);
    m |= L::maskBits(L::notMask(y <= w), 1u << 2);
    m |= L::maskBits(L::notMask(y + w >= 0.0f), 1u << 3);
    m |= L::maskBits(L::notMask(z + w >= 0.0f), 1u << 4);
    m |= L::maskBits(L::notMask(z <= w), 1u << 5);
    L::storeU(&out.mask[i], m);
    // oow = 1/w (an IEEE divide), then fmuladd(x*oow, scale, translate).
    const F oow = 1.0f / w;
    L::store(&out.win[0][i], L::template fmuladd<Fma>(x * oow, L::splat(ds.vpScale[0]), L::splat(ds.vpTranslate[0])));
    L::store(&out.win[1][i], L::template fmuladd<Fma>(y * oow, L::splat(ds.vpScale[1]), L::splat(ds.vpTranslate[1])));
    L::store(&out.win[2][i], L::template fmuladd<Fma>(z * oow, L::splat(ds.vpScale[2]), L::splat(ds.vpTranslate[2])));
    L::store(&out.win[3][i], oow);
  }
}

template <class L>
void transformRange(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out, size_t begin, size_t end) {
  transformKernel<L>(ds, in, out, begin, end);
}

template <class L, bool Fma>
void viewportRange(const DerivedState& ds, VertexOutputs& out, size_t begin, size_t end) {
  viewportKernel<L, Fma>(ds, out, begin, end);
}

}  // namespace
}  // namespace glff
