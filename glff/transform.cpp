// Transform stage: object -> clip position, lighting-space position and normal, window
// coordinates and the clip mask (the kernels: transform_kernel.h, per instruction set), and the fog
// coordinate.
#include <cmath>

#include "mesa_rules.h"
#include "pipeline.h"
#include "transform_kernel.h"

namespace glff {

void VertexOutputs::resize(size_t n, bool lit, bool fogged, bool textured) {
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
  for (auto& v : tex) {
    if (textured) v.resize(n);
    else v.clear();
  }
}

// Whole groups of lanes in the ISA's kernel, the rest in the scalar one: the same bits.
void transformVerticesWith(VertexIsa isa, const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  const size_t n = in.size();
  size_t done = 0;
  if (const VertexKernels* k = vertexKernels(isa)) {
    done = n - n % static_cast<size_t>(k->lanes);
    if (done) k->transform(ds, in, out, 0, done);
  }
  if (done < n) transformKernel<lanes::Scalar>(ds, in, out, done, n);
}

void transformVertices(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out) {
  transformVerticesWith(hostVertexIsa(), ds, in, out);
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

void textureCoordinates(const DerivedState& ds, const VertexBatch& in, bool perVertex, const float current[4],
                        VertexOutputs& out) {
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    float s = current[0], t = current[1], r = current[2], q = current[3];
    if (perVertex) s = in.s0[i], t = in.t0[i], r = in.r0[i], q = in.q0[i];
    if (ds.texMatrix) {
      // emit_transpose_matrix_transform_vec4, as for the position (rowTransform).
      const float* m = ds.texMatrixM;
      const float v[4] = {rowTransform(m, 0, s, t, r, q), rowTransform(m, 1, s, t, r, q), rowTransform(m, 2, s, t, r, q),
                          rowTransform(m, 3, s, t, r, q)};
      s = v[0], t = v[1], r = v[2], q = v[3];
    }
    out.tex[0][i] = s;
    out.tex[1][i] = t;
    out.tex[2][i] = r;
    out.tex[3][i] = q;
  }
}

namespace {

#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("fma")]]
#endif
void viewportScalarFma(const DerivedState& ds, VertexOutputs& out, size_t begin, size_t end) {
  viewportKernel<lanes::Scalar, true>(ds, out, begin, end);
}

}  // namespace

// The viewport's fused multiply-add is one instruction where llvmpipe fuses, never a libm call:
// the scalar kernel is compiled twice, as the lighting kernels are.
void viewportAndClipMaskWith(VertexIsa isa, const DerivedState& ds, VertexOutputs& out, size_t n) {
  size_t done = 0;
  if (const VertexKernels* k = vertexKernels(isa)) {
    done = n - n % static_cast<size_t>(k->lanes);
    if (done) k->viewport(ds, out, 0, done);
  }
  if (done == n) return;
  if (mesa::hostHasFma()) viewportScalarFma(ds, out, done, n);
  else viewportKernel<lanes::Scalar, false>(ds, out, done, n);
}

void viewportAndClipMask(const DerivedState& ds, VertexOutputs& out, size_t n) {
  viewportAndClipMaskWith(hostVertexIsa(), ds, out, n);
}

}  // namespace glff
