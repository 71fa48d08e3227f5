// The lighting stage against independent math (known n.l, attenuation, spot cutoff, normal
// transforms), and the specialised kernels against the general one, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include <glff/context.h>

#include "context_impl.h"
#include "pipeline.h"
#include "validate.h"

namespace glff {
namespace {

// A context with an orthographic unit view, lighting on, everything black but what a test sets.
struct Lit {
  Context gl;
  explicit Lit(ColorStorage storage = ColorStorage::Float) {
    gl.setFramebuffer(16, 16, storage);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.Ortho(-1, 1, -1, 1, -10, 10);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    const GLfloat black[] = {0, 0, 0, 1};
    gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    gl.ShadeModel(GL_FLAT);
  }
  // Draws a triangle covering the centre pixels whose provoking (last) vertex is `p` with normal
  // `n`; flat shading paints the whole triangle with that vertex's lit colour.
  std::array<float, 4> litColorAt(const float p[3], const float n[3]) {
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Begin(GL_TRIANGLES);
    gl.Normal3fv(n);
    gl.Vertex3f(-1, -1, p[2]);
    gl.Vertex3f(1, -1, p[2]);
    gl.Vertex3fv(p);
    gl.End();
    std::vector<float> px(16 * 16 * 4);
    gl.readRGBAFloat(px.data(), true);
    const size_t i = (4 * 16 + 8) * 4;  // a pixel inside the triangle
    return {px[i], px[i + 1], px[i + 2], px[i + 3]};
  }
};

TEST(Lighting, LambertMatchesCosineOfTheAngle) {
  for (double deg : {0.0, 10.0, 25.0, 45.0, 60.0, 75.0, 89.0}) {
    Lit t;
    const double th = deg * M_PI / 180.0;
    const GLfloat dir[] = {0.0f, static_cast<float>(std::sin(th)), static_cast<float>(std::cos(th)), 0.0f};
    t.gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
    const GLfloat white[] = {1, 1, 1, 1};
    t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
    const float p[3] = {0, 1, 0}, n[3] = {0, 0, 1};
    const auto c = t.litColorAt(p, n);
    // diffuse = (n.VP) d_cm d_cli with n.VP = cos(theta); nothing else contributes.
    EXPECT_NEAR(c[0], std::cos(th), 2e-7) << "theta " << deg;
    EXPECT_EQ(c[3], 1.0f);
  }
}

TEST(Lighting, LambertGivesKnown8BitValues) {
  // n.VP = 0.6 and 0.8 exactly representable directions: 0.6*255 = 153, 0.8*255 = 204.
  for (auto [y, z, expected] : {std::tuple{0.8f, 0.6f, 153}, std::tuple{0.6f, 0.8f, 204}}) {
    Lit t(ColorStorage::Unorm8);
    const GLfloat dir[] = {0, y, z, 0};
    t.gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
    const GLfloat white[] = {1, 1, 1, 1};
    t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
    std::vector<uint8_t> px(16 * 16 * 4);
    t.gl.Clear(GL_COLOR_BUFFER_BIT);
    t.gl.Begin(GL_TRIANGLES);
    t.gl.Normal3f(0, 0, 1);
    t.gl.Vertex3f(-1, -1, 0);
    t.gl.Vertex3f(1, -1, 0);
    t.gl.Vertex3f(0, 1, 0);
    t.gl.End();
    t.gl.readRGBA8(px.data(), true);
    EXPECT_EQ(px[(4 * 16 + 8) * 4], expected) << "n.l = " << z;
  }
}

TEST(Lighting, DistanceAttenuationAtKnownDistances) {
  for (float d : {0.5f, 1.0f, 2.0f, 3.0f}) {
    Lit t;
    const GLfloat pos[] = {0, 0, d, 1};  // straight above the provoking vertex at the origin
    t.gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
    t.gl.Lightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f);
    t.gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.25f);
    t.gl.Lightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.125f);
    const GLfloat white[] = {1, 1, 1, 1};
    t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
    const GLfloat quarter[] = {0.25f, 0.25f, 0.25f, 1};
    t.gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, quarter);
    const float p[3] = {0, 0, 0}, n[3] = {0, 0, 1};
    const auto c = t.litColorAt(p, n);
    const double expected = std::min(1.0, 0.25 / (0.5 + 0.25 * d + 0.125 * d * d));
    EXPECT_NEAR(c[0], expected, 1e-6) << "d = " << d;
  }
}

TEST(Lighting, SpotCutoffBoundary) {
  // A spot at (0,0,1) looking down -z with a 30 degree cutoff: a vertex at x = tan(angle) on the
  // plane z = 0 is lit iff its angle from the axis is below 30 degrees (the test is strict).
  for (auto [angle, lit] : {std::pair{29.5, true}, std::pair{30.5, false}, std::pair{10.0, true}, std::pair{45.0, false}}) {
    Lit t;
    const GLfloat pos[] = {0, 0, 1, 1};
    const GLfloat dir[] = {0, 0, -1};
    t.gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
    t.gl.Lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    t.gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    const GLfloat white[] = {1, 1, 1, 1};
    t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
    const float x = static_cast<float>(std::tan(angle * M_PI / 180.0));
    const float p[3] = {x, 0, 0};
    const float len = std::sqrt(x * x + 1.0f);
    const float n[3] = {-x / len, 0, 1 / len};  // faces the light, so n.VP = 1
    const auto c = t.litColorAt(p, n);
    if (lit) EXPECT_GT(c[0], 0.99f) << angle;
    else EXPECT_EQ(c[0], 0.0f) << angle;
  }
}

TEST(Lighting, SpotExponentFollowsCosinePower) {
  Lit t;
  const GLfloat pos[] = {0, 0, 1, 1};
  const GLfloat dir[] = {0, 0, -1};
  t.gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  t.gl.Lightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  t.gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
  t.gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
  const GLfloat white[] = {1, 1, 1, 1};
  t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
  const double angle = 20.0 * M_PI / 180.0;
  const float x = static_cast<float>(std::tan(angle));
  const float p[3] = {x, 0, 0};
  const float len = std::sqrt(x * x + 1.0f);
  const float n[3] = {-x / len, 0, 1 / len};
  const auto c = t.litColorAt(p, n);
  EXPECT_NEAR(c[0], std::pow(std::cos(angle), 8.0), 3e-5);  // llvmpipe's pow: ~16 bits at worst
}

TEST(Lighting, SpecularUsesTheHalfVector) {
  // Light along +y rotated 60 degrees from the normal, infinite viewer along +z: h bisects them,
  // n.h = cos(30 degrees); the Phong reflection vector would give (v.r) = cos(60 degrees) instead.
  Lit t;
  const double a = 60.0 * M_PI / 180.0;
  const GLfloat dir[] = {0, static_cast<float>(std::sin(a)), static_cast<float>(std::cos(a)), 0};
  t.gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  const GLfloat white[] = {1, 1, 1, 1};
  const GLfloat black[] = {0, 0, 0, 1};
  t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, black);
  t.gl.Materialfv(GL_FRONT, GL_SPECULAR, white);
  t.gl.Materialf(GL_FRONT, GL_SHININESS, 10.0f);
  const float p[3] = {0, 1, 0}, n[3] = {0, 0, 1};
  const auto c = t.litColorAt(p, n);
  EXPECT_NEAR(c[0], std::pow(std::cos(a / 2), 10.0), 3e-5);
  EXPECT_GT(std::fabs(c[0] - std::pow(std::cos(a), 10.0)), 0.1);
}

TEST(Lighting, NormalTransformUnderNonUniformScale) {
  // Object normal (0,1,1)/sqrt2 under glScalef(1,2,1): the inverse transpose gives (0, 1/2, 1),
  // which GL_NORMALIZE makes unit length; n.VP with the light along +z is 1/sqrt(1.25).
  Lit t;
  const GLfloat dir[] = {0, 0, 1, 0};
  t.gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  const GLfloat white[] = {1, 1, 1, 1};
  t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
  t.gl.Scalef(1, 2, 1);
  t.gl.Enable(GL_NORMALIZE);
  const float p[3] = {0, 0.5f, 0};
  const float s = 1.0f / std::sqrt(2.0f);
  const float n[3] = {0, s, s};
  const auto c = t.litColorAt(p, n);
  EXPECT_NEAR(c[0], 1.0 / std::sqrt(1.25), 1e-6);
  // Without GL_NORMALIZE the transformed normal keeps its length: 1/sqrt(2) * |(0, 1/2, 1)|.
  t.gl.Disable(GL_NORMALIZE);
  const auto raw = t.litColorAt(p, n);
  EXPECT_NEAR(raw[0], s * 1.0, 1e-6);
}

TEST(Lighting, RescaleNormalUndoesUniformScale) {
  Lit t;
  const GLfloat dir[] = {0, 0, 1, 0};
  t.gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  const GLfloat white[] = {1, 1, 1, 1};
  t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, white);
  t.gl.Scalef(0.5f, 0.5f, 0.5f);
  const float p[3] = {0, 2, 0}, n[3] = {0, 0, 1};
  EXPECT_NEAR(t.litColorAt(p, n)[0], 1.0, 1e-6);  // the eye normal has length 2, clamped to 1
  const GLfloat half[] = {0.5f, 0.5f, 0.5f, 1};
  t.gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, half);
  EXPECT_NEAR(t.litColorAt(p, n)[0], 1.0, 1e-6);  // 2 * 0.5
  t.gl.Enable(GL_RESCALE_NORMAL);
  EXPECT_NEAR(t.litColorAt(p, n)[0], 0.5, 1e-6);
}

TEST(Lighting, TwoSidedLightsTheBackWithTheNegatedNormal) {
  Lit t;
  t.gl.ShadeModel(GL_SMOOTH);
  t.gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat dir[] = {0, 0, 1, 0};
  t.gl.Lightfv(GL_LIGHT0, GL_POSITION, dir);
  const GLfloat red[] = {1, 0, 0, 1}, green[] = {0, 1, 0, 1};
  t.gl.Materialfv(GL_FRONT, GL_DIFFUSE, red);
  t.gl.Materialfv(GL_BACK, GL_DIFFUSE, green);
  // A clockwise (back-facing) triangle whose normal points away from the light: the back face
  // uses -n, which faces the light.
  t.gl.Clear(GL_COLOR_BUFFER_BIT);
  t.gl.Begin(GL_TRIANGLES);
  t.gl.Normal3f(0, 0, -1);
  t.gl.Vertex3f(-1, -1, 0);
  t.gl.Vertex3f(0, 1, 0);
  t.gl.Vertex3f(1, -1, 0);
  t.gl.End();
  std::vector<float> px(16 * 16 * 4);
  t.gl.readRGBAFloat(px.data(), true);
  const size_t i = (4 * 16 + 8) * 4;
  EXPECT_EQ(px[i], 0.0f);
  EXPECT_EQ(px[i + 1], 1.0f);
}

// --- Specialised kernels against the general one ---

void randomState(Context& gl, std::mt19937& rng, int combo) {
  std::uniform_real_distribution<float> u(-1, 1), pos(0, 1);
  auto v4 = [&](float w) { return std::array<GLfloat, 4>{pos(rng), pos(rng), pos(rng), w}; };
  gl.Enable(GL_LIGHTING);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, combo & 1);
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, (combo & 2) ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, (combo & 4) ? 1 : 0);
  const float shin = (combo & 8) ? 0.0f : 1.0f + 100.0f * pos(rng);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, shin);
  if (combo & 16) {
    gl.Enable(GL_COLOR_MATERIAL);
    gl.ColorMaterial(GL_FRONT_AND_BACK, std::array{GL_AMBIENT_AND_DIFFUSE, GL_SPECULAR, GL_EMISSION}[rng() % 3]);
  }
  for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION}) {
    auto f = v4(1), b = v4(1);
    gl.Materialfv(GL_FRONT, p, f.data());
    gl.Materialfv(GL_BACK, p, b.data());
  }
  gl.Rotatef(360 * pos(rng), u(rng), u(rng), u(rng));
  if (rng() % 2) gl.Scalef(1 + pos(rng), 1 + pos(rng), 1 + pos(rng));
  if (rng() % 2) gl.Enable(GL_NORMALIZE);
  const int lights = 1 + rng() % 8;
  for (int i = 0; i < lights; ++i) {
    const GLenum L = GL_LIGHT0 + i;
    gl.Enable(L);
    for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR}) gl.Lightfv(L, p, v4(1).data());
    const GLfloat position[] = {u(rng) * 3, u(rng) * 3, u(rng) * 3, (rng() % 2) ? 1.0f : 0.0f};
    gl.Lightfv(L, GL_POSITION, position);
    if (rng() % 2) {
      const GLfloat d[] = {u(rng), u(rng), u(rng)};
      gl.Lightfv(L, GL_SPOT_DIRECTION, d);
      gl.Lightf(L, GL_SPOT_CUTOFF, 90 * pos(rng));
      gl.Lightf(L, GL_SPOT_EXPONENT, 128 * pos(rng));
    }
    if (rng() % 2) {
      gl.Lightf(L, GL_CONSTANT_ATTENUATION, pos(rng) + 0.1f);
      gl.Lightf(L, GL_LINEAR_ATTENUATION, pos(rng));
      gl.Lightf(L, GL_QUADRATIC_ATTENUATION, pos(rng));
    }
  }
}

TEST(Lighting, SpecialisedKernelsMatchTheGeneralPathBitForBit) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(-2, 2);
  int compared = 0;
  std::set<int> keys;  // the kernels (staticKeyBits) the trials reached
  for (int combo = 0; combo < 32; ++combo) {
    for (int trial = 0; trial < 8; ++trial) {
      Context gl;
      gl.setFramebuffer(4, 4, ColorStorage::Float);
      randomState(gl, rng, combo);
      ContextImpl& c = gl.impl();
      // What varies per vertex in the draw this trial stands for: odd trials the colour and every
      // material (colour material then reads the vertex colour, and glMaterial values come per
      // vertex), even ones only the normal; so both halves of the kernels are compared.
      // A shininess of 0 per vertex would not select the shininess-0 kernels: with combo bit 8 the
      // shininess stays a state value.
      const unsigned shininessBits = (kAttribMaterial0 << 8) | (kAttribMaterial0 << 9);
      const unsigned materials = (combo & 8) ? kAttribMaterials & ~shininessBits : kAttribMaterials;
      c.perVertexAttribs = trial % 2 ? kAttribNormal | kAttribColor | materials : kAttribNormal;
      DerivedState ds;
      validate(c, ds);
      keys.insert(lightingKernelIndex(ds.key));
      VertexBatch b;
      for (int i = 0; i < 71; ++i) {
        for (auto* v : {&b.x, &b.y, &b.z, &b.nx, &b.ny, &b.nz, &b.r, &b.g, &b.b, &b.a}) v->push_back(u(rng));
        b.w.push_back(1.0f);
      }
      // The per-vertex materials of odd trials.
      for (int m = 0; m < kMaterialAttribs; ++m)
        if (c.perVertexAttribs & (kAttribMaterial0 << m))
          for (auto& ch : b.mat[m])
            for (int i = 0; i < 71; ++i) ch.push_back(m >= 8 ? 128 * std::fabs(u(rng)) / 2 : u(rng));
      VertexOutputs general;
      general.resize(b.size(), true, false);
      transformVertices(ds, b, general);
      lightVerticesGeneral(ds, b, general);
      // Every instruction set this CPU has, each with a tail of vertices the scalar kernel lights.
      for (VertexIsa isa : {VertexIsa::Scalar, VertexIsa::Avx2, VertexIsa::Avx512}) {
        if (!vertexIsaSupported(isa)) continue;
        VertexOutputs fast;
        fast.resize(b.size(), true, false);
        transformVertices(ds, b, fast);
        lightVerticesWith(isa, ds, b, fast);
        // The slots the key writes (the others are not outputs of this draw).
        for (int slot = 0; slot < 4; ++slot) {
          if ((slot & 1) && !ds.key.separateSpecular) continue;
          if (slot >= kBackPrimary && !ds.key.twoSide) continue;
          for (int ch = 0; ch < 4; ++ch)
            ASSERT_EQ(0, std::memcmp(fast.color[slot][ch].data(), general.color[slot][ch].data(), b.size() * sizeof(float)))
                << vertexIsaName(isa) << " combo " << combo << " slot " << slot << " channel " << ch << "\n"
                << ds.key.to_string();
        }
        ++compared;
      }
    }
  }
  int isas = 0;
  for (VertexIsa isa : {VertexIsa::Scalar, VertexIsa::Avx2, VertexIsa::Avx512}) isas += vertexIsaSupported(isa);
  EXPECT_EQ(compared, 256 * isas);
  EXPECT_EQ(keys.size(), 32u) << "not every specialised kernel was compared";
}

}  // namespace
}  // namespace glff
