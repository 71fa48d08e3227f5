// glff-explain: how the fixed pipeline lights one vertex, term by term, with the real numbers.
// Replays a scene file into glff to set up the state (lights, materials, light model, modelview at
// the end of the scene), then lights the vertex you give: every term of the GL 1.5 equation in
// double precision, the lecture's Phong reflection-vector specular beside OpenGL's half vector,
// and glff's float result (Mesa's arithmetic) with its 8-bit value.
//
//   glff-explain SCENE.scene --vertex X Y Z [--normal NX NY NZ] [--color R G B A] [--back]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "backends.h"
#include "exact_lighting.h"
#include "mesa_rules.h"
#include "pipeline.h"
#include "scene.h"
#include "scene_replay.h"

namespace {

using D3 = std::array<double, 3>;
D3 sub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(const D3& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? D3{a[0] / l, a[1] / l, a[2] / l} : D3{0, 0, 0};
}
std::string v3(const D3& a) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", a[0], a[1], a[2]);
  return b;
}
template <class V>
std::string rgb(const V& c) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", double(c[0]), double(c[1]), double(c[2]));
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: glff-explain SCENE.scene --vertex X Y Z [--normal NX NY NZ] [--color R G B A] [--back]\n");
    return 2;
  }
  glff::conformance::ExactVertex v;
  bool back = false, haveVertex = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto nums = [&](double* out, int n) {
      for (int k = 0; k < n; ++k) {
        if (i + 1 >= argc) return false;
        out[k] = std::atof(argv[++i]);
      }
      return true;
    };
    bool ok = true;
    if (a == "--vertex") ok = haveVertex = nums(v.position.data(), 3);
    else if (a == "--normal") ok = nums(v.normal.data(), 3);
    else if (a == "--color") ok = nums(v.color.data(), 4);
    else if (a == "--back") back = true;
    else ok = false;
    if (!ok) {
      std::fprintf(stderr, "glff-explain: bad argument %s\n", a.c_str());
      return 2;
    }
  }
  if (!haveVertex) {
    std::fprintf(stderr, "glff-explain: --vertex X Y Z is required\n");
    return 2;
  }
  glff::scene::Scene scene;
  std::vector<glff::scene::Diagnostic> diags;
  if (!glff::scene::loadScene(argv[1], scene, diags)) {
    for (const auto& d : diags) std::fprintf(stderr, "%s\n", d.to_string().c_str());
    return 2;
  }
  glff::Context gl;
  gl.setFramebuffer(scene.header.width, scene.header.height, glff::ColorStorage::Float);
  glff::scene::replay(scene, gl);
  gl.Finish();
  glff::ContextImpl& c = gl.impl();
  const glff::Lighting& L = c.lighting;
  if (!L.enabled) {
    std::printf("GL_LIGHTING is disabled at the end of the scene: the vertex keeps its colour %s.\n",
                rgb(v.color).c_str());
    return 0;
  }
  glff::DerivedState ds;
  glff::validate(c, ds);
  const int face = back ? 1 : 0;
  const glff::Material& m = L.material[face];
  std::printf("State: %s\n", ds.key.to_string().c_str());
  std::printf("Mesa lights in %s space here%s.\n\n", ds.key.eyeSpace ? "eye" : "object",
              ds.key.eyeSpace ? "" : " (rigid modelview, directional lights, infinite viewer: same result, other bits)");

  // Geometry in eye space.
  const float* mv = c.modelview.top().m;
  double e[4] = {0, 0, 0, 0};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) e[r] += double(mv[k * 4 + r]) * v.position[k];
  const D3 V = {e[0] / e[3], e[1] / e[3], e[2] / e[3]};
  std::printf("Vertex: object %s -> eye V = %s (modelview)\n", v3({v.position[0], v.position[1], v.position[2]}).c_str(),
              v3(V).c_str());
  glff::conformance::ExactVertex probe = v;
  // The eye normal as the exact evaluator computes it: through the inverse transpose.
  const auto& inv = c.modelview.top().inv;
  D3 n = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) n[i] += double(inv[i * 4 + j]) * v.normal[j];
  std::printf("Normal: object %s -> eye %s, length %.6g%s\n", v3({v.normal[0], v.normal[1], v.normal[2]}).c_str(),
              v3(n).c_str(), std::sqrt(dot(n, n)),
              L.normalize ? " -> GL_NORMALIZE makes it unit" : (L.rescaleNormal ? " (GL_RESCALE_NORMAL scales it)" : ""));
  if (L.normalize) {
    n = unit(n);
  } else if (L.rescaleNormal) {
    const double f = 1.0 / std::sqrt(double(inv[2]) * inv[2] + double(inv[6]) * inv[6] + double(inv[10]) * inv[10]);
    for (double& x : n) x *= f;
  }
  if (back) n = {-n[0], -n[1], -n[2]};
  std::printf("\nThe GL 1.5 equation (section 2.14.1), %s face:\n", back ? "back" : "front");
  double sum[3];
  for (int k = 0; k < 3; ++k) sum[k] = m.emission[k] + m.ambient[k] * L.model.ambient[k];
  std::printf("  emission e_cm                       = %s\n", rgb(m.emission).c_str());
  std::printf("  a_cm * a_cs (global ambient %s) = %s\n", rgb(L.model.ambient).c_str(),
              rgb(std::array<double, 3>{m.ambient[0] * L.model.ambient[0], m.ambient[1] * L.model.ambient[1],
                                        m.ambient[2] * L.model.ambient[2]})
                  .c_str());
  for (int i = 0; i < glff::kMaxLights; ++i) {
    const glff::LightSource& l = L.lights[i];
    if (!l.enabled) continue;
    const bool positional = l.eyePosition[3] != 0;
    const D3 P = {l.eyePosition[0] / (positional ? l.eyePosition[3] : 1), l.eyePosition[1] / (positional ? l.eyePosition[3] : 1),
                  l.eyePosition[2] / (positional ? l.eyePosition[3] : 1)};
    const D3 VP = positional ? unit(sub(P, V)) : unit(P);
    std::printf("  light %d (%s%s):\n", i, positional ? "positional" : "directional", l.spotCutoff != 180 ? ", spot" : "");
    std::printf("    VP (unit, vertex to light) = %s\n", v3(VP).c_str());
    const double nl = dot(n, VP);
    std::printf("    n.VP = %.6g  -> Lambert factor max(n.VP, 0) = %.6g\n", nl, std::max(nl, 0.0));
    double att = 1;
    if (positional) {
      const double d = std::sqrt(dot(sub(P, V), sub(P, V)));
      att = 1.0 / (l.constantAttenuation + l.linearAttenuation * d + l.quadraticAttenuation * d * d);
      std::printf("    attenuation 1/(%g + %g*%.6g + %g*%.6g^2) = %.6g\n", l.constantAttenuation, l.linearAttenuation, d,
                  l.quadraticAttenuation, d, att);
    }
    double spot = 1;
    if (l.spotCutoff != 180) {
      const D3 s = unit({l.spotDirection[0], l.spotDirection[1], l.spotDirection[2]});
      const double cs = -dot(VP, s);
      const double cc = std::cos(l.spotCutoff * M_PI / 180.0);
      spot = cs >= cc ? std::pow(std::max(cs, 0.0), l.spotExponent) : 0.0;
      std::printf("    spot: -VP.s = %.6g vs cos(cutoff %g) = %.6g -> %s, factor %.6g\n", cs, l.spotCutoff, cc,
                  cs >= cc ? "inside" : "outside", spot);
    }
    const D3 eye = L.model.localViewer ? unit({-V[0], -V[1], -V[2]}) : D3{0, 0, 1};
    const D3 h = unit({VP[0] + eye[0], VP[1] + eye[1], VP[2] + eye[2]});
    const double nh = std::max(dot(n, h), 0.0);
    const double f = nl > 0 ? 1 : 0;
    const double specF = f * std::pow(nh, m.shininess);
    std::printf("    half vector h = normalize(VP + %s) = %s, n.h = %.6g, (n.h)^%g = %.6g\n",
                L.model.localViewer ? "eye" : "(0,0,1)", v3(h).c_str(), nh, m.shininess, specF);
    const D3 r = {2 * nl * n[0] - VP[0], 2 * nl * n[1] - VP[1], 2 * nl * n[2] - VP[2]};
    std::printf("    (the lecture's Phong term (v.r)^%g with r = 2(n.l)n - l = %s would be %.6g; GL uses h)\n", m.shininess,
                v3(r).c_str(), f * std::pow(std::max(dot(eye, r), 0.0), m.shininess));
    for (int k = 0; k < 3; ++k) {
      const double a = m.ambient[k] * l.ambient[k], d = std::max(nl, 0.0) * m.diffuse[k] * l.diffuse[k],
                   sp = specF * m.specular[k] * l.specular[k];
      sum[k] += att * spot * (a + d + (L.model.colorControl == GL_SEPARATE_SPECULAR_COLOR ? 0 : sp));
    }
    std::printf("    ambient a_cm*a_cl = %s, diffuse = %s, specular = %s, times %.6g\n",
                rgb(std::array<double, 3>{m.ambient[0] * l.ambient[0], m.ambient[1] * l.ambient[1], m.ambient[2] * l.ambient[2]})
                    .c_str(),
                rgb(std::array<double, 3>{std::max(nl, 0.0) * m.diffuse[0] * l.diffuse[0],
                                          std::max(nl, 0.0) * m.diffuse[1] * l.diffuse[1],
                                          std::max(nl, 0.0) * m.diffuse[2] * l.diffuse[2]})
                    .c_str(),
                rgb(std::array<double, 3>{specF * m.specular[0] * l.specular[0], specF * m.specular[1] * l.specular[1],
                                          specF * m.specular[2] * l.specular[2]})
                    .c_str(),
                att * spot);
  }
  std::printf("  sum = %s\n", rgb(sum).c_str());
  const auto exact = glff::conformance::exactLighting(c, probe);
  const auto& ex = back ? exact.back : exact.front;
  std::printf("  clamped to [0,1] (alpha = diffuse alpha %.6g): %s\n", ex[3], rgb(ex).c_str());

  // glff's float pipeline on the same vertex: Mesa's order of operations, pow and rounding.
  glff::VertexBatch batch;
  batch.x = {float(v.position[0])};
  batch.y = {float(v.position[1])};
  batch.z = {float(v.position[2])};
  batch.w = {float(v.position[3])};
  batch.nx = {float(v.normal[0])};
  batch.ny = {float(v.normal[1])};
  batch.nz = {float(v.normal[2])};
  batch.r = {float(v.color[0])};
  batch.g = {float(v.color[1])};
  batch.b = {float(v.color[2])};
  batch.a = {float(v.color[3])};
  glff::VertexOutputs out;
  out.resize(1, true, false);
  glff::transformVertices(ds, batch, out);
  glff::lightVertices(ds, batch, out);
  glff::clampColors(ds, out, 1);
  const int slot = back ? glff::kBackPrimary : glff::kFrontPrimary;
  float g[4];
  // The back slot is an output only with two-sided lighting (the arrays are not zeroed).
  const bool written = !back || ds.key.twoSide;
  for (int k = 0; k < 4; ++k) g[k] = written ? out.color[slot][k][0] : 0.0f;
  std::printf("\nglff (float, Mesa llvmpipe's arithmetic): %s, alpha %.9g\n", rgb(g).c_str(), g[3]);
  std::printf("  8-bit: (%d, %d, %d, %d); difference from the exact value: %.3g\n", glff::mesa::floatToUnorm8(g[0]),
              glff::mesa::floatToUnorm8(g[1]), glff::mesa::floatToUnorm8(g[2]), glff::mesa::floatToUnorm8(g[3]),
              std::max({std::fabs(g[0] - ex[0]), std::fabs(g[1] - ex[1]), std::fabs(g[2] - ex[2])}));
  return 0;
}
