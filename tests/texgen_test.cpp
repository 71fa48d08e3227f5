// Texture-coordinate generation (glTexGen) against independent math in double precision: the
// GL 1.5 formulas of section 2.11.4 for each mode, planes taken through the modelview at the call,
// the eye-space switch texgen makes for lighting, and the API's errors and queries. Bit-exactness
// against Mesa is the corpus's job (conformance/scenes/texgen).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include <glff/context.h>

#include "context_impl.h"
#include "pipeline.h"
#include "validate.h"

namespace glff {
namespace {

using D3 = std::array<double, 3>;
double dot3(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(const D3& a) {
  const double l = std::sqrt(dot3(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

// A context with texturing on (a complete 1x1 texture), so texgen takes effect.
struct Textured {
  Context gl;
  Textured() {
    gl.setFramebuffer(8, 8, ColorStorage::Float);
    const GLubyte texel[4] = {255, 255, 255, 255};
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.Enable(GL_TEXTURE_2D);
  }
  void modes(GLenum s, GLenum t) {
    gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, s);
    gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, t);
    gl.Enable(GL_TEXTURE_GEN_S);
    gl.Enable(GL_TEXTURE_GEN_T);
  }
  // The texture coordinates the vertex stage gives each (position, normal), current coordinate
  // (0.25, 0.5, 0, 1).
  std::vector<std::array<float, 4>> generate(const std::vector<std::array<float, 6>>& verts) {
    ContextImpl& c = gl.impl();
    DerivedState ds;
    validate(c, ds);
    VertexBatch b;
    for (const auto& v : verts) {
      b.x.push_back(v[0]), b.y.push_back(v[1]), b.z.push_back(v[2]), b.w.push_back(1.0f);
      b.nx.push_back(v[3]), b.ny.push_back(v[4]), b.nz.push_back(v[5]);
    }
    VertexOutputs out;
    out.resize(verts.size(), false, false, true);
    const float current[4] = {0.25f, 0.5f, 0.0f, 1.0f};
    textureCoordinates(ds, b, false, current, out);
    std::vector<std::array<float, 4>> tc(verts.size());
    for (size_t i = 0; i < verts.size(); ++i)
      for (int k = 0; k < 4; ++k) tc[i][k] = out.tex[k][i];
    return tc;
  }
};

// Random vertices in front of the eye with random normals.
std::vector<std::array<float, 6>> randomVertices(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<std::array<float, 6>> v(n);
  for (auto& x : v) x = {u(rng), u(rng), u(rng) - 3.0f, u(rng), u(rng), u(rng)};
  return v;
}

TEST(TexGen, SphereMapIsTheSpecFormulaOfTheEyeReflection) {
  Textured t;
  t.gl.Enable(GL_NORMALIZE);
  t.modes(GL_SPHERE_MAP, GL_SPHERE_MAP);
  const auto verts = randomVertices(500, 1);
  const auto tc = t.generate(verts);
  for (size_t i = 0; i < verts.size(); ++i) {
    const D3 u = unit({verts[i][0], verts[i][1], verts[i][2]});
    const D3 n = unit({verts[i][3], verts[i][4], verts[i][5]});
    const double nu = dot3(n, u);
    const D3 r = {u[0] - 2 * nu * n[0], u[1] - 2 * nu * n[1], u[2] - 2 * nu * n[2]};
    const double m = 2 * std::sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
    if (m < 1e-2) continue;  // r near (0, 0, -1): the map's singular point
    EXPECT_NEAR(tc[i][0], r[0] / m + 0.5, 2e-5) << i;
    EXPECT_NEAR(tc[i][1], r[1] / m + 0.5, 2e-5) << i;
    EXPECT_EQ(tc[i][2], 0.0f);  // r and q keep the current coordinate
    EXPECT_EQ(tc[i][3], 1.0f);
  }
}

TEST(TexGen, ReflectionAndNormalMapsInEyeSpace) {
  // Under a rotation the eye normal is the rotated one; reflection uses it with the eye direction.
  for (GLenum mode : {GL_REFLECTION_MAP, GL_NORMAL_MAP}) {
    Textured t;
    t.gl.Rotatef(90, 0, 0, 1);  // (x, y, z) -> (-y, x, z)
    t.modes(mode, mode);
    t.gl.TexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
    t.gl.Enable(GL_TEXTURE_GEN_R);
    const auto verts = randomVertices(300, 2);
    const auto tc = t.generate(verts);
    for (size_t i = 0; i < verts.size(); ++i) {
      const auto& v = verts[i];
      const D3 e = {-v[1], v[0], v[2]};
      const D3 n = {-v[4], v[3], v[5]};  // not normalised: GL_NORMALIZE is off
      D3 want = n;
      if (mode == GL_REFLECTION_MAP) {
        const D3 u = unit(e);
        const double nu = dot3(n, u);
        want = {u[0] - 2 * nu * n[0], u[1] - 2 * nu * n[1], u[2] - 2 * nu * n[2]};
      }
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(tc[i][k], want[k], 2e-5) << mode << " " << i << " " << k;
    }
  }
}

TEST(TexGen, ObjectLinearIgnoresTheModelviewEyeLinearTakesThePlaneAtTheCall) {
  Textured t;
  const GLfloat plane[4] = {0.5f, -0.25f, 2.0f, 0.125f};
  t.gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  t.gl.TexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  // The eye plane given under a translation by (1, 2, 3): in eye coordinates it is p M^-1, so at
  // the eye point of object point v under that same modelview it gives p . v.
  t.gl.Translatef(1, 2, 3);
  t.gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  t.gl.TexGenfv(GL_T, GL_EYE_PLANE, plane);
  t.gl.Enable(GL_TEXTURE_GEN_S);
  t.gl.Enable(GL_TEXTURE_GEN_T);
  GLfloat eyePlane[4];
  t.gl.GetTexGenfv(GL_T, GL_EYE_PLANE, eyePlane);
  // p M^-1 with M^-1 a translation by (-1, -2, -3): the w term takes -p.xyz . (1, 2, 3).
  EXPECT_FLOAT_EQ(eyePlane[3], 0.125f - (0.5f * 1 - 0.25f * 2 + 2.0f * 3));
  const auto verts = randomVertices(200, 3);
  const auto tc = t.generate(verts);
  for (size_t i = 0; i < verts.size(); ++i) {
    const auto& v = verts[i];
    const double want = plane[0] * v[0] + plane[1] * v[1] + plane[2] * v[2] + plane[3];
    EXPECT_NEAR(tc[i][0], want, 1e-5) << i;
    EXPECT_NEAR(tc[i][1], want, 1e-5) << i;
  }
  // Changing the modelview afterwards moves the eye points, not the stored eye plane.
  t.gl.LoadIdentity();
  const auto moved = t.generate(verts);
  for (size_t i = 0; i < verts.size(); ++i) {
    const auto& v = verts[i];
    const double want = eyePlane[0] * v[0] + eyePlane[1] * v[1] + eyePlane[2] * v[2] + eyePlane[3];
    EXPECT_NEAR(moved[i][1], want, 1e-5) << i;
    EXPECT_EQ(moved[i][0], tc[i][0]) << i;  // object linear: the modelview plays no part
  }
}

TEST(TexGen, EyeModesMoveLightingToEyeSpaceOnlyWithTexturingOn) {
  Textured t;
  t.gl.Enable(GL_LIGHTING);
  t.gl.Enable(GL_LIGHT0);  // directional, under the identity: lighting may run in object space
  DerivedState ds;
  validate(t.gl.impl(), ds);
  EXPECT_FALSE(ds.key.eyeSpace);
  t.modes(GL_OBJECT_LINEAR, GL_OBJECT_LINEAR);
  validate(t.gl.impl(), ds);
  EXPECT_FALSE(ds.key.eyeSpace);
  t.modes(GL_SPHERE_MAP, GL_OBJECT_LINEAR);
  validate(t.gl.impl(), ds);
  EXPECT_TRUE(ds.key.eyeSpace);
  t.gl.Disable(GL_TEXTURE_2D);  // the unit off: its texgen counts for nothing
  validate(t.gl.impl(), ds);
  EXPECT_FALSE(ds.key.eyeSpace);
  EXPECT_FALSE(ds.texGenOn);
}

TEST(TexGen, ErrorsAndQueriesAsMesa) {
  Context gl;
  gl.setFramebuffer(4, 4, ColorStorage::Float);
  GLint mode = 0;
  gl.GetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &mode);
  EXPECT_EQ(mode, GL_EYE_LINEAR);
  GLfloat p[4] = {9, 9, 9, 9};
  gl.GetTexGenfv(GL_T, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[0], 0.0f);
  EXPECT_EQ(p[1], 1.0f);
  EXPECT_EQ(p[3], 0.0f);
  // The sphere map only for s and t, the reflection and normal maps not for q.
  gl.TexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_EQ(gl.GetError(), GLenum(GL_INVALID_ENUM));
  gl.TexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  EXPECT_EQ(gl.GetError(), GLenum(GL_INVALID_ENUM));
  gl.TexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
  gl.TexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  EXPECT_EQ(gl.GetError(), GLenum(GL_INVALID_ENUM));
  gl.TexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_OBJECT_LINEAR);
  EXPECT_EQ(gl.GetError(), GLenum(GL_INVALID_ENUM));
  gl.GetTexGeniv(GL_S, GL_TEXTURE_ENV_MODE, &mode);  // a bad query writes nothing
  EXPECT_EQ(gl.GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(mode, GL_EYE_LINEAR);
  // A scalar form sets a plane to (param, 0, 0, 0), as Mesa does.
  gl.TexGenf(GL_T, GL_OBJECT_PLANE, 2.5f);
  gl.GetTexGenfv(GL_T, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[0], 2.5f);
  EXPECT_EQ(p[1], 0.0f);
  EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
  EXPECT_FALSE(gl.IsEnabled(GL_TEXTURE_GEN_S));
  gl.Enable(GL_TEXTURE_GEN_S);
  EXPECT_TRUE(gl.IsEnabled(GL_TEXTURE_GEN_S));
  gl.Begin(GL_POINTS);
  gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.End();
  EXPECT_EQ(gl.GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(TexGen, ListsSetTheEyePlaneUnderTheModelviewAtExecution) {
  Context gl;
  gl.setFramebuffer(4, 4, ColorStorage::Float);
  const GLfloat plane[4] = {1, 0, 0, 0};
  gl.NewList(1, GL_COMPILE);
  gl.TexGenfv(GL_S, GL_EYE_PLANE, plane);
  gl.EndList();
  GLfloat p[4];
  gl.GetTexGenfv(GL_S, GL_EYE_PLANE, p);
  EXPECT_EQ(p[0], 1.0f);  // compiling ran nothing
  gl.Translatef(2, 0, 0);
  gl.CallList(1);
  gl.GetTexGenfv(GL_S, GL_EYE_PLANE, p);
  EXPECT_EQ(p[0], 1.0f);
  EXPECT_EQ(p[3], -2.0f);  // (1, 0, 0, 0) times the inverse translation
}

}  // namespace
}  // namespace glff
