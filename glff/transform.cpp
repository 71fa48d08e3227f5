// Transform stage: object -> clip position, lighting-space position and normal, window
// coordinates and the clip mask (the kernels: transform_kernel.h, per instruction set), and the fog
// coordinate.
#include <algorithm>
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

namespace {

// Texgen of one vertex (ffvertex_prog.c build_texture_transform), over the coordinates `tc` holds
// from the vertex. The eye position and normal are computed as lighting computes them (same
// chains, same bits); only what the enabled modes read is computed.
void texGenVertex(const DerivedState& ds, const VertexBatch& in, size_t i, float tc[4]) {
  const std::array<TexGenMode, 4>& mode = ds.texGen;
  const float obj[4] = {in.x[i], in.y[i], in.z[i], in.w[i]};
  float e[4] = {}, n[3] = {}, u[3] = {};
  if (ds.texGenEyePosition) {
    // get_eye_position: the whole vec4, w too (EYE_LINEAR's DP4 reads it).
    const float* mv = ds.eyeFromObject->m;
    for (int r = 0; r < 4; ++r) e[r] = rowTransform(mv, r, obj[0], obj[1], obj[2], obj[3]);
  }
  if (ds.texGenNormal) {
    n[0] = in.nx[i], n[1] = in.ny[i], n[2] = in.nz[i];
    transformNormal<lanes::Scalar>(ds.normalRule, ds.eyeFromObject->inv, n);
  }
  if (ds.texGenEyeDirection) {
    // get_eye_position_normalized (emit_normalize_vec3): eye * RSQ(DP3(eye, eye)).
    const float s = mesa::rsq(mesa::dp3(e, e));
    for (int c = 0; c < 3; ++c) u[c] = e[c] * s;
  }
  // build_reflect_texgen and build_sphere_texgen: r = u - 2 (n.u) n as -(2 n.u) * n + u.
  float refl[3] = {}, nu2 = 0;
  if (ds.texGenEyeDirection) {
    nu2 = mesa::dp3(n, u);
    nu2 = nu2 + nu2;
    for (int c = 0; c < 3; ++c) refl[c] = mesa::mad(-nu2, n[c], u[c]);
  }
  for (int j = 0; j < 4; ++j) {
    switch (mode[j]) {
      case TexGenMode::None: break;
      case TexGenMode::ObjectLinear: tc[j] = mesa::dp4(obj, ds.texGenPlane[j]); break;
      case TexGenMode::EyeLinear: tc[j] = mesa::dp4(e, ds.texGenPlane[j]); break;
      case TexGenMode::SphereMap: {
        // m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2); s, t = r/m + 1/2, with 1/m as RSQ(...) * 0.5.
        // The bits were found by feedback-mode readback of Mesa's vertex outputs (2000 x 7 points).
        // NIR's algebraic pass moves the constant inwards: rz + 1 is (-(2 n.u) nz + 1) + uz.
        const float p[3] = {refl[0], refl[1], mesa::mad(-nu2, n[2], 1.0f) + u[2]};
        const float invM = mesa::rsq(mesa::dp3(p, p)) * 0.5f;
        tc[j] = mesa::mad(refl[j], invM, 0.5f);
        break;
      }
      case TexGenMode::ReflectionMap: tc[j] = refl[j]; break;
      case TexGenMode::NormalMap: tc[j] = n[j]; break;
    }
  }
}

}  // namespace

void textureCoordinates(const DerivedState& ds, const VertexBatch& in, bool perVertex, const float current[4],
                        VertexOutputs& out) {
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    float tc[4] = {current[0], current[1], current[2], current[3]};
    if (perVertex) tc[0] = in.s0[i], tc[1] = in.t0[i], tc[2] = in.r0[i], tc[3] = in.q0[i];
    if (ds.texGenOn) texGenVertex(ds, in, i, tc);
    if (ds.texMatrix) {
      // emit_transpose_matrix_transform_vec4, as for the position (rowTransform).
      const float* m = ds.texMatrixM;
      const float v[4] = {rowTransform(m, 0, tc[0], tc[1], tc[2], tc[3]), rowTransform(m, 1, tc[0], tc[1], tc[2], tc[3]),
                          rowTransform(m, 2, tc[0], tc[1], tc[2], tc[3]), rowTransform(m, 3, tc[0], tc[1], tc[2], tc[3])};
      std::copy(v, v + 4, tc);
    }
    for (int c = 0; c < 4; ++c) out.tex[c][i] = tc[c];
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
