#include "exact_lighting.h"

#include <cmath>

namespace glff::conformance {

namespace {

using D3 = std::array<double, 3>;

D3 sub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
D3 add(const D3& a, const D3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(const D3& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? D3{a[0] / l, a[1] / l, a[2] / l} : D3{0, 0, 0};
}
double clamp01(double x) { return x < 0 ? 0 : (x > 1 ? 1 : x); }

// The inverse of the modelview's upper-left 3x3, in double (GL 1.5 section 2.11.3).
std::array<double, 9> inverse3(const float* m) {
  // a(r, c) = m[c*4 + r], column-major.
  auto a = [m](int r, int c) { return static_cast<double>(m[c * 4 + r]); };
  const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  const double c01 = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
  const double c02 = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  const double det = a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02;
  const double k = 1.0 / det;
  // inv(r, c) stored row-major.
  return {c00 * k,
          (a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2)) * k,
          (a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1)) * k,
          c01 * k,
          (a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)) * k,
          (a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2)) * k,
          c02 * k,
          (a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1)) * k,
          (a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)) * k};
}

}  // namespace

ExactColors exactLighting(const ContextImpl& state, const ExactVertex& v) {
  ExactColors out;
  const Lighting& L = state.lighting;
  if (!L.enabled) {
    for (int c = 0; c < 4; ++c) out.front[c] = out.back[c] = clamp01(v.color[c]);
    return out;
  }
  const float* m = state.modelview.top().m;
  // Eye position, divided by its w (the spec's homogeneous points).
  double e[4];
  for (int r = 0; r < 4; ++r) {
    e[r] = 0;
    for (int c = 0; c < 4; ++c) e[r] += static_cast<double>(m[c * 4 + r]) * v.position[c];
  }
  const D3 V = {e[0] / e[3], e[1] / e[3], e[2] / e[3]};
  // Normal: n' = n M^-1 (the inverse transpose acting on the column normal), then rescale or
  // normalise.
  const auto inv = inverse3(m);
  D3 n;
  for (int i = 0; i < 3; ++i) n[i] = inv[0 * 3 + i] * v.normal[0] + inv[1 * 3 + i] * v.normal[1] + inv[2 * 3 + i] * v.normal[2];
  if (L.normalize) {
    n = unit(n);
  } else if (L.rescaleNormal) {
    const double f = 1.0 / std::sqrt(inv[6] * inv[6] + inv[7] * inv[7] + inv[8] * inv[8]);
    for (double& c : n) c *= f;
  }
  const auto tracked = L.trackedMask();
  for (int face = 0; face < 2; ++face) {
    const Material& mat = v.material ? (*v.material)[face] : L.material[face];
    const unsigned t = v.colorTracks ? tracked[face] : 0u;
    auto attr = [&](unsigned bit, const Vec4& value, int c) {
      return (t & bit) ? v.color[c] : static_cast<double>(value[c]);
    };
    const D3 N = face ? D3{-n[0], -n[1], -n[2]} : n;
    double primary[3], secondary[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c)
      primary[c] = attr(kMatEmission, mat.emission, c) + attr(kMatAmbient, mat.ambient, c) * L.model.ambient[c];
    for (const LightSource& l : L.lights) {
      if (!l.enabled) continue;
      const D3 P = {l.eyePosition[0], l.eyePosition[1], l.eyePosition[2]};
      D3 VP;
      double att = 1;
      if (l.eyePosition[3] != 0) {
        const D3 Pn = {P[0] / l.eyePosition[3], P[1] / l.eyePosition[3], P[2] / l.eyePosition[3]};
        const D3 d = sub(Pn, V);
        const double dist = std::sqrt(dot(d, d));
        VP = unit(d);
        att = 1.0 / (l.constantAttenuation + l.linearAttenuation * dist + l.quadraticAttenuation * dist * dist);
      } else {
        VP = unit(P);
      }
      double spot = 1;
      if (l.spotCutoff != 180.0f) {
        const D3 s = unit({l.spotDirection[0], l.spotDirection[1], l.spotDirection[2]});
        const double c = -dot(VP, s);
        spot = c >= std::cos(l.spotCutoff * M_PI / 180.0) ? std::pow(std::max(c, 0.0), l.spotExponent) : 0.0;
      }
      const double nl = dot(N, VP);
      const D3 eye = L.model.localViewer ? unit({-V[0], -V[1], -V[2]}) : D3{0, 0, 1};
      const D3 h = unit(add(VP, eye));
      const double f = nl > 0 ? 1 : 0;
      const double spec = f * std::pow(std::max(dot(N, h), 0.0), static_cast<double>(mat.shininess));
      for (int c = 0; c < 3; ++c) {
        const double a = attr(kMatAmbient, mat.ambient, c) * l.ambient[c];
        const double d = std::max(nl, 0.0) * attr(kMatDiffuse, mat.diffuse, c) * l.diffuse[c];
        const double s = spec * attr(kMatSpecular, mat.specular, c) * l.specular[c];
        primary[c] += att * spot * (a + d);
        (L.model.colorControl == GL_SEPARATE_SPECULAR_COLOR ? secondary[c] : primary[c]) += att * spot * s;
      }
    }
    auto& p = face ? out.back : out.front;
    auto& s = face ? out.backSecondary : out.frontSecondary;
    for (int c = 0; c < 3; ++c) {
      p[c] = clamp01(primary[c]);
      s[c] = clamp01(secondary[c]);
    }
    p[3] = clamp01(attr(kMatDiffuse, mat.diffuse, 3));
  }
  return out;
}

ExactVertex exactVertexOf(const ContextImpl& state, const VertexBatch& b, size_t v) {
  ExactVertex e;
  e.position = {b.x[v], b.y[v], b.z[v], b.w[v]};
  e.normal = {b.nx[v], b.ny[v], b.nz[v]};
  e.color = {b.r[v], b.g[v], b.b[v], b.a[v]};
  e.colorTracks = (state.perVertexAttribs & kAttribColor) != 0;
  if (state.perVertexAttribs & kAttribMaterials) {
    std::array<Material, 2> m = state.lighting.material;
    for (int i = 0; i < kMaterialAttribs; ++i) {
      if (!(state.perVertexAttribs & (kAttribMaterial0 << i))) continue;
      const float value[4] = {b.mat[i][0][v], b.mat[i][1][v], b.mat[i][2][v], b.mat[i][3][v]};
      m[i % 2].setProperty(i / 2, value);  // attribute i is property i / 2 of face i % 2
    }
    e.material = m;
  }
  return e;
}

}  // namespace glff::conformance
