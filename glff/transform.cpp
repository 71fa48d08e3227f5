// Transform stage: object -> clip position, lighting-space position and normal, window
// coordinates and the clip mask. The arithmetic follows the fixed-function vertex program Mesa
// generates (ffvertex_prog.c build_hpos, get_eye_position, get_transformed_normal) as llvmpipe runs
// it, and the draw module's viewport and clip test (draw_llvm.c generate_viewport/generate_clipmask).
#include <cmath>

#include "mesa_rules.h"
#include "pipeline.h"

namespace glff {

void VertexOutputs::resize(size_t n, bool lit, bool fogged) {
  for (auto& v : clip) v.resize(n);
  for (auto& v : win) v.resize(n);
  mask.resize(n);
  if (lit) {
    for (auto& v : pos) v.resize(n);
    for (auto& v : nrm) v.resize(n);
  }
  for (auto& slot : color)
    for (auto& v : slot) v.resize(n);
  if (fogged) fog.resize(n);
  else fog.clear();  // keeps the capacity; empty says "no fog" to the assembler
}

namespace {

// ((x*C0 + y*C1) + z*C2) + w*C3: one MUL and three unfused MADs over the matrix columns
// (emit_transpose_matrix_transform_vec4).
inline float rowTransform(const float* m, int row, float x, float y, float z, float w) {
  float r = x * m[row];
  r = mesa::mad(y, m[4 + row], r);
  r = mesa::mad(z, m[8 + row], r);
  return mesa::mad(w, m[12 + row], r);
}

}  // namespace

void transformVertices(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  const size_t n = in.size();
  const float* mvp = ds.mvp;
  for (size_t i = 0; i < n; ++i) {
    const float x = in.x[i], y = in.y[i], z = in.z[i], w = in.w[i];
    for (int r = 0; r < 4; ++r) out.clip[r][i] = rowTransform(mvp, r, x, y, z, w);
  }
  const LightingKey& key = ds.key;
  if (!key.enabled) return;

  const float* mv = ds.eyeFromObject->m;
  if (key.needVertexPosition) {
    // Eye position: the same chain with the modelview; Mesa never divides by its w.
    for (size_t i = 0; i < n; ++i) {
      const float x = in.x[i], y = in.y[i], z = in.z[i], w = in.w[i];
      for (int r = 0; r < 3; ++r) out.pos[r][i] = rowTransform(mv, r, x, y, z, w);
    }
  }

  // Normals (get_transformed_normal). In eye space: the inverse-transpose of the modelview's upper
  // 3x3, as three DP3 with columns of the CPU-computed inverse.
  const float* inv = ds.eyeFromObject->inv;
  const bool raw = !key.eyeSpace && !key.normalize && key.rescale;
  const bool scale = !key.normalize && key.eyeSpace == key.rescale && ds.normalScale != 1.0f;
  for (size_t i = 0; i < n; ++i) {
    float v[3] = {in.nx[i], in.ny[i], in.nz[i]};
    if (!raw) {
      if (key.eyeSpace) {
        const float t[3] = {v[0], v[1], v[2]};
        for (int r = 0; r < 3; ++r) v[r] = mesa::dp3(t, inv + 4 * r);
      }
      if (key.normalize) {
        const float s = mesa::rsq(mesa::dp3(v, v));
        for (float& c : v) c *= s;
      } else if (scale) {
        // Multiplying by a scale of exactly 1.0 changes no bit, so it is left out.
        for (float& c : v) c *= ds.normalScale;
      }
    }
    for (int r = 0; r < 3; ++r) out.nrm[r][i] = v[r];
  }
}

// The fog coordinate per vertex (build_fog): the attribute's magnitude, or the eye-space distance
// by GL_FOG_DISTANCE_MODE_NV, |z_e| by default. z_e comes from the eye position when lighting has
// computed it (same chain as the clip position) and from a DP4 otherwise (mesa::eyeZRow).
void fogCoordinates(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  const size_t n = in.size();
  const float* mv = ds.eyeFromObject->m;
  for (size_t i = 0; i < n; ++i) {
    const float x = in.x[i], y = in.y[i], z = in.z[i], w = in.w[i];
    float f;
    switch (ds.fogSource) {
      case FogSource::Attribute:
        f = std::fabs(in.fog[i]);
        break;
      case FogSource::EyeRadial:
        f = mesa::eyeRadialDistance(rowTransform(mv, 0, x, y, z, w), rowTransform(mv, 1, x, y, z, w),
                                    rowTransform(mv, 2, x, y, z, w));
        break;
      default:
        f = ds.fogEyeFromLighting ? rowTransform(mv, 2, x, y, z, w) : mesa::eyeZRow(mv, x, y, z, w);
        if (ds.fogSource == FogSource::EyePlaneAbs) f = std::fabs(f);
        break;
    }
    out.fog[i] = f;
  }
}

namespace {

template <bool Fma>
[[gnu::always_inline]] inline void viewportAndClipMaskT(const DerivedState& ds, VertexOutputs& out, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const float x = out.clip[0][i], y = out.clip[1][i], z = out.clip[2][i], w = out.clip[3][i];
    // Unordered compares: a NaN coordinate counts as outside every plane.
    uint32_t m = 0;
    if (!(x <= w)) m |= 1u << 0;
    if (!(x + w >= 0.0f)) m |= 1u << 1;
    if (!(y <= w)) m |= 1u << 2;
    if (!(y + w >= 0.0f)) m |= 1u << 3;
    if (!(z + w >= 0.0f)) m |= 1u << 4;
    if (!(z <= w)) m |= 1u << 5;
    out.mask[i] = m;
    // oow = 1/w (an IEEE divide), then fmuladd(x*oow, scale, translate).
    const float oow = 1.0f / w;
    out.win[0][i] = mesa::fmuladdT<Fma>(x * oow, ds.vpScale[0], ds.vpTranslate[0]);
    out.win[1][i] = mesa::fmuladdT<Fma>(y * oow, ds.vpScale[1], ds.vpTranslate[1]);
    out.win[2][i] = mesa::fmuladdT<Fma>(z * oow, ds.vpScale[2], ds.vpTranslate[2]);
    out.win[3][i] = oow;
  }
}

#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("fma")]]
#endif
void viewportAndClipMaskFma(const DerivedState& ds, VertexOutputs& out, size_t n) {
  viewportAndClipMaskT<true>(ds, out, n);
}

}  // namespace

// Compiled twice, as the lighting kernels: the viewport's fused multiply-add is one instruction
// where llvmpipe fuses, never a libm call.
void viewportAndClipMask(const DerivedState& ds, VertexOutputs& out, size_t n) {
  if (mesa::hostHasFma()) viewportAndClipMaskFma(ds, out, n);
  else viewportAndClipMaskT<false>(ds, out, n);
}

}  // namespace glff
