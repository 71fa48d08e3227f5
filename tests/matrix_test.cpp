// Tests of glff::Matrix against independent (double precision) math and
// against the Mesa 22.3 behaviours read from the source.  Bit-exact
// agreement with Mesa itself is checked by osmesa_check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "matrix.h"

using namespace glff;

namespace {

// Double-precision reference product of column-major 4x4 matrices.
void refMul(double out[16], const float a[16], const float b[16]) {
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) {
      double s = 0;
      for (int k = 0; k < 4; k++) s += double(a[k * 4 + r]) * b[c * 4 + k];
      out[c * 4 + r] = s;
    }
}

// max |m * inv - I|, in double.
double inverseError(const Matrix& mat) {
  double p[16];
  refMul(p, mat.m, mat.inv);
  double err = 0;
  for (int i = 0; i < 16; i++)
    err = std::max(err, std::fabs(p[i] - ((i % 5 == 0) ? 1.0 : 0.0)));
  return err;
}

void apply(const Matrix& mat, const double v[4], double out[4]) {
  for (int r = 0; r < 4; r++) {
    out[r] = 0;
    for (int c = 0; c < 4; c++) out[r] += double(mat.m[c * 4 + r]) * v[c];
  }
}

bool sameBits(const float* a, const float* b, int n) {
  return std::memcmp(a, b, sizeof(float) * n) == 0;
}

const float kI[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

}  // namespace

TEST(Rotate, NinetyAboutZMapsXToY) {
  Matrix m;
  m.rotate(90.0f, 0, 0, 1);
  const double x[4] = {1, 0, 0, 1};
  double y[4];
  apply(m, x, y);
  EXPECT_NEAR(y[0], 0.0, 1e-7);
  EXPECT_NEAR(y[1], 1.0, 1e-7);
  EXPECT_NEAR(y[2], 0.0, 1e-7);
  // Axis-aligned fast path: only the 2x2 block changes.
  EXPECT_EQ(m.m[10], 1.0f);
  EXPECT_EQ(m.m[2], 0.0f);
  EXPECT_EQ(m.m[1], -m.m[4]);
  EXPECT_EQ(m.flags, MAT_FLAG_ROTATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE);
}

TEST(Rotate, AxisLengthIgnoredOnFastPathAndSignFlipsAngle) {
  Matrix a, b, c;
  a.rotate(37.0f, 0, -5.0f, 0);
  b.rotate(-37.0f, 0, 1.0f, 0);
  EXPECT_TRUE(sameBits(a.m, b.m, 16));
  c.rotate(37.0f, -1.0f, 0, 0);
  Matrix d;
  d.rotate(-37.0f, 1.0f, 0, 0);
  EXPECT_TRUE(sameBits(c.m, d.m, 16));
}

TEST(Rotate, ArbitraryAxisMatchesRodrigues) {
  const double ax[3] = {1, 2, -2};  // |ax| = 3
  const double deg = 73.0;
  Matrix m;
  m.rotate(float(deg), float(ax[0]), float(ax[1]), float(ax[2]));
  const double th = deg * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  const double u[3] = {ax[0] / 3, ax[1] / 3, ax[2] / 3};
  for (int r = 0; r < 3; r++)
    for (int k = 0; k < 3; k++) {
      double ref = (r == k ? c : 0) + (1 - c) * u[r] * u[k];
      const int e = 3 - r - k;  // the third index when r != k
      if (r != k) {
        const double sign = ((r + 1) % 3 == k) ? -1.0 : 1.0;
        ref += sign * s * u[e];
      }
      EXPECT_NEAR(m.m[k * 4 + r], ref, 2e-7) << r << "," << k;
    }
  // The axis itself is fixed.
  const double v[4] = {u[0], u[1], u[2], 1};
  double out[4];
  apply(m, v, out);
  for (int i = 0; i < 3; i++) EXPECT_NEAR(out[i], u[i], 1e-6);
}

TEST(Rotate, TinyAxisIsSilentNoOp) {
  Matrix m;
  m.translate(1, 2, 3);
  const uint32_t f = m.flags;
  float before[16];
  std::memcpy(before, m.m, sizeof before);
  m.rotate(45.0f, 1e-5f, 1e-5f, 0.0f);
  EXPECT_EQ(m.flags, f);
  EXPECT_TRUE(sameBits(before, m.m, 16));
}

TEST(Api, RotateZeroAngleSkipped) {
  Matrix m;
  EXPECT_EQ(apiRotatef(m, 0.0f, 0, 0, 1), 0u);
  EXPECT_EQ(apiRotatef(m, -0.0f, 0, 0, 1), 0u);
  EXPECT_EQ(m.flags, 0u);
  EXPECT_EQ(apiRotated(m, 1e-50, 0, 0, 1), 0u);  // narrows to 0.0f
  EXPECT_EQ(m.flags, 0u);
}

TEST(Scale, UniformVersusGeneralFlag) {
  Matrix a;
  a.scale(2, 2, 2);
  EXPECT_EQ(a.flags & (MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE),
            MAT_FLAG_UNIFORM_SCALE);
  Matrix b;
  b.scale(1.0f, 1.0f, std::nextafter(1.0f, 2.0f));  // differs by 1.19e-7
  EXPECT_EQ(b.flags & (MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE),
            MAT_FLAG_GENERAL_SCALE);
  // The 1e-8 test is absolute: tiny but very different factors are "uniform".
  Matrix c;
  c.scale(1e-9f, 2e-9f, 5e-9f);
  EXPECT_EQ(c.flags & (MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE),
            MAT_FLAG_UNIFORM_SCALE);
  EXPECT_FALSE(a.isLengthPreserving());
}

TEST(Translate, SummationAndFlags) {
  Matrix m;
  m.scale(2, 3, 4);
  m.translate(1, 1, 1);
  EXPECT_EQ(m.m[12], 2.0f);
  EXPECT_EQ(m.m[13], 3.0f);
  EXPECT_EQ(m.m[14], 4.0f);
  EXPECT_EQ(m.m[15], 1.0f);
  EXPECT_TRUE(m.flags & MAT_FLAG_TRANSLATION);
}

TEST(SetIdentity, GeometryFlagsAreSticky) {
  Matrix m;
  m.scale(2, 3, 4);
  m.rotate(30, 1, 1, 0);
  m.analyse();
  const uint32_t geom = m.flags & MAT_FLAGS_GEOMETRY;
  ASSERT_NE(geom, 0u);
  m.setIdentity();
  EXPECT_EQ(m.flags, geom);  // only dirty bits cleared
  EXPECT_EQ(m.type, MatrixType::Identity);
  EXPECT_TRUE(sameBits(m.inv, kI, 16));

  // The stale flags steer the next analysis: a pure translation is typed
  // MATRIX_3D (not 2D_NO_ROT) and inverted through the 3D path.
  m.translate(1, 2, 3);
  m.analyse();
  EXPECT_EQ(m.type, MatrixType::ThreeD);
  EXPECT_LT(inverseError(m), 1e-6);

  // After a load, GENERAL sticks through glLoadIdentity, and a translation is
  // then inverted by the general Gauss-Jordan code.
  Matrix g;
  float r[16];
  for (int i = 0; i < 16; i++) r[i] = float(i % 7) - 2.5f;
  g.loadf(r);
  g.analyse();
  EXPECT_TRUE(g.flags & MAT_FLAG_GENERAL);
  g.setIdentity();
  g.translate(1, 2, 3);
  g.analyse();
  EXPECT_EQ(g.type, MatrixType::General);
  EXPECT_LT(inverseError(g), 1e-6);
  // Loading an identity via glLoadMatrixf is what clears the history.
  g.setIdentity();
  g.translate(1, 0, 0);
  apiLoadMatrixf(g, kI);
  g.analyse();
  EXPECT_EQ(g.flags, 0u);
  EXPECT_EQ(g.type, MatrixType::Identity);
}

TEST(SetIdentity, SingularIsStickyToo) {
  Matrix m;
  m.scale(0, 1, 1);
  m.analyse();
  EXPECT_TRUE(m.flags & MAT_FLAG_SINGULAR);
  EXPECT_TRUE(sameBits(m.inv, kI, 16));  // failed inverse -> identity
  m.setIdentity();
  EXPECT_TRUE(m.flags & MAT_FLAG_SINGULAR);
  // SINGULAR is a geometry flag outside MAT_FLAGS_3D, so products use the
  // full 4x4 path and the type falls through to GENERAL.
  m.rotate(10, 0, 0, 1);
  EXPECT_FALSE(m.is3D());
  m.analyse();
  EXPECT_EQ(m.type, MatrixType::General);
  EXPECT_FALSE(m.flags & MAT_FLAG_SINGULAR);
}

class InverseTest : public ::testing::Test {
 protected:
  std::mt19937 rng{7};
  float u(float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
  }
};

TEST_F(InverseTest, GeneralLoadedMatrices) {
  for (int t = 0; t < 200; t++) {
    float r[16];
    for (float& v : r) v = u(-2, 2);
    for (int i = 0; i < 4; i++) r[i * 5] += 4.0f;  // keep well conditioned
    Matrix m;
    m.loadf(r);
    m.analyse();
    ASSERT_EQ(m.type, MatrixType::General);
    EXPECT_LT(inverseError(m), 1e-5) << m.to_string();
  }
}

TEST_F(InverseTest, PerspectiveUsesGeneralInverse) {
  Matrix m;
  m.frustum(-1, 1, -0.75f, 0.75f, 1, 100);
  m.analyse();
  EXPECT_EQ(m.type, MatrixType::Perspective);
  EXPECT_LT(inverseError(m), 1e-5);
  float r[16];
  invertGeneral4x4(r, m.m);
  EXPECT_TRUE(sameBits(r, m.inv, 16));
  // From scratch, a perspective shape gets the GENERAL flag (never
  // PERSPECTIVE), plus TRANSLATION because m[14] != 0.
  Matrix s;
  s.loadf(m.m);
  s.analyse();
  EXPECT_EQ(s.type, MatrixType::Perspective);
  EXPECT_EQ(s.flags, MAT_FLAG_GENERAL | MAT_FLAG_TRANSLATION);
}

TEST_F(InverseTest, RigidAndUniformScale3D) {
  for (int t = 0; t < 100; t++) {
    Matrix m;
    m.rotate(u(-180, 180), u(-1, 1), u(-1, 1), u(0.1f, 1));
    m.translate(u(-5, 5), u(-5, 5), u(-5, 5));
    if (t % 2) {
      const float k = u(0.5f, 3);
      m.scale(k, k, k);
    }
    m.analyse();
    EXPECT_EQ(m.type, MatrixType::ThreeD);
    EXPECT_LT(inverseError(m), 2e-5) << m.to_string();
  }
  // Rotation only: inverse is the exact transpose.
  Matrix r;
  r.rotate(33, 1, 2, 3);
  r.analyse();
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) EXPECT_EQ(r.inv[j * 4 + i], r.m[i * 4 + j]);
}

TEST_F(InverseTest, GeneralScaleAndShear3D) {
  Matrix m;
  m.rotate(20, 0, 1, 0);
  m.scale(1, 3, 0.25f);
  m.rotate(50, 1, 0, 1);
  m.translate(1, -2, 3);
  m.analyse();
  EXPECT_EQ(m.type, MatrixType::ThreeD);
  EXPECT_LT(inverseError(m), 1e-5);
  EXPECT_TRUE(m.isGeneralScale());
}

TEST_F(InverseTest, NoRotAnd2DAndOrtho) {
  Matrix a;
  a.scale(2, 4, 8);
  a.translate(1, 1, 1);
  a.analyse();
  EXPECT_EQ(a.type, MatrixType::NoRot3D);
  EXPECT_LT(inverseError(a), 1e-7);
  Matrix b;
  b.scale(2, 4, 1);
  b.translate(3, 5, 0);
  b.analyse();
  EXPECT_EQ(b.type, MatrixType::NoRot2D);
  EXPECT_LT(inverseError(b), 1e-7);
  Matrix c;
  c.ortho(-3, 5, -2, 2, -1, 10);
  c.analyse();
  EXPECT_EQ(c.type, MatrixType::NoRot3D);
  EXPECT_LT(inverseError(c), 1e-6);
  Matrix d;
  d.rotate(30, 0, 0, 1);
  d.translate(1, 2, 0);
  d.analyse();
  EXPECT_EQ(d.type, MatrixType::TwoD);
  EXPECT_LT(inverseError(d), 1e-6);
}

TEST(Inverse, SingularGeneralGivesIdentity) {
  float r[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 1, 5, 1, 2, 0};
  Matrix m;
  m.loadf(r);
  m.analyse();
  EXPECT_TRUE(m.flags & MAT_FLAG_SINGULAR);
  EXPECT_TRUE(sameBits(m.inv, kI, 16));
}

TEST(Analyse, FromScratchClassification) {
  Matrix m;
  float rot[16];
  {
    Matrix r;
    r.rotate(40, 1, 1, 1);
    std::memcpy(rot, r.m, sizeof rot);
  }
  m.loadf(rot);
  m.analyse();
  EXPECT_EQ(m.type, MatrixType::ThreeD);
  EXPECT_EQ(m.flags, MAT_FLAG_ROTATION);
  EXPECT_TRUE(m.isLengthPreserving());
  EXPECT_FLOAT_EQ(modelViewInvScale(m, true), 1.0f);
}

TEST(Light, ModelViewInvScale) {
  Matrix m;
  m.scale(2, 2, 2);
  m.analyse();
  EXPECT_FALSE(m.isLengthPreserving());
  // inv row 2 = (0, 0, 0.5): f = 0.25.
  EXPECT_EQ(modelViewInvScale(m, true), 2.0f);
  EXPECT_EQ(modelViewInvScale(m, false), 0.5f);
  EXPECT_EQ(modelViewInvScaleEyespace(m), 2.0f);
  Matrix r;
  r.rotate(10, 0, 1, 0);
  r.translate(1, 2, 3);
  r.analyse();
  EXPECT_TRUE(r.isLengthPreserving());
  EXPECT_EQ(modelViewInvScale(r, false), 1.0f);
}

TEST(Api, LoadSameMatrixKeepsFlags) {
  Matrix m;
  m.rotate(30, 0, 0, 1);
  m.analyse();
  const uint32_t f = m.flags;
  float copy[16];
  std::memcpy(copy, m.m, sizeof copy);
  EXPECT_EQ(apiLoadMatrixf(m, copy), 0u);
  EXPECT_EQ(m.flags, f);  // no GENERAL, no dirty bits
  copy[0] = -copy[0];
  apiLoadMatrixf(m, copy);
  EXPECT_EQ(m.flags, MAT_FLAG_GENERAL | MAT_DIRTY);
}

TEST(Api, MultIdentitySkippedOnlyIfBitExact) {
  Matrix m;
  EXPECT_EQ(apiMultMatrixf(m, kI), 0u);
  EXPECT_EQ(m.flags, 0u);
  float negz[16];
  std::memcpy(negz, kI, sizeof negz);
  negz[4] = -0.0f;
  apiMultMatrixf(m, negz);
  EXPECT_EQ(m.flags, MAT_FLAG_GENERAL | MAT_DIRTY);
  double di[16];
  for (int i = 0; i < 16; i++) di[i] = kI[i];
  Matrix n;
  apiMultMatrixd(n, di);
  EXPECT_EQ(n.flags, 0u);
}

TEST(Api, FrustumValidation) {
  Matrix m;
  EXPECT_EQ(apiFrustum(m, -1, 1, -1, 1, 0, 10), kInvalidValue);
  EXPECT_EQ(apiFrustum(m, -1, 1, -1, 1, 1e-50, 10), kInvalidValue);
  EXPECT_EQ(apiFrustum(m, -1, 1, -1, 1, 1, -10), kInvalidValue);
  EXPECT_EQ(apiFrustum(m, -1, 1, -1, 1, 2, 2), kInvalidValue);
  EXPECT_EQ(apiFrustum(m, 1, 1 + 1e-12, -1, 1, 1, 2), kInvalidValue);
  EXPECT_EQ(apiFrustum(m, -1, 1, 3, 3, 1, 2), kInvalidValue);
  EXPECT_EQ(m.flags, 0u);
  EXPECT_TRUE(sameBits(m.m, kI, 16));
  EXPECT_EQ(apiFrustum(m, -2, 2, -1, 1, 1, 9), 0u);
  EXPECT_EQ(m.m[0], 0.5f);
  EXPECT_EQ(m.m[5], 1.0f);
  EXPECT_EQ(m.m[10], -10.0f / 8.0f);
  EXPECT_EQ(m.m[11], -1.0f);
  EXPECT_EQ(m.m[14], -18.0f / 8.0f);
  EXPECT_EQ(m.m[15], 0.0f);
  EXPECT_TRUE(m.flags & MAT_FLAG_PERSPECTIVE);
}

TEST(Api, OrthoValidation) {
  Matrix m;
  EXPECT_EQ(apiOrtho(m, 1, 1, 0, 1, 0, 1), kInvalidValue);
  EXPECT_EQ(apiOrtho(m, 0, 1, 2, 2, 0, 1), kInvalidValue);
  EXPECT_EQ(apiOrtho(m, 0, 1, 0, 1, 3, 3), kInvalidValue);
  EXPECT_EQ(apiOrtho(m, 1, 1 + 1e-12, 0, 1, 0, 1), kInvalidValue);
  EXPECT_EQ(apiOrtho(m, 0, 4, 0, 2, -1, 1), 0u);  // negative near is fine
  EXPECT_EQ(m.m[0], 0.5f);
  EXPECT_EQ(m.m[5], 1.0f);
  EXPECT_EQ(m.m[10], -1.0f);
  EXPECT_EQ(m.m[12], -1.0f);
  EXPECT_EQ(m.m[13], -1.0f);
  EXPECT_FALSE(std::signbit(m.m[14]));  // -0 from ortho, +0 after 3x4 add
  EXPECT_EQ(m.flags & MAT_FLAGS_GEOMETRY,
            MAT_FLAG_GENERAL_SCALE | MAT_FLAG_TRANSLATION);
}

TEST(Multiply, FlagsAndProductForm) {
  Matrix a, b;
  a.rotate(30, 1, 0, 0);
  b.translate(1, 2, 3);
  Matrix p = multiply(a, b);
  EXPECT_EQ(p.flags, a.flags | b.flags);  // dirty bits already present
  EXPECT_EQ(p.m[3], 0.0f);
  EXPECT_EQ(p.m[15], 1.0f);
  double ref[16];
  refMul(ref, a.m, b.m);
  for (int i = 0; i < 16; i++) EXPECT_NEAR(p.m[i], ref[i], 1e-6);

  Matrix proj;
  proj.frustum(-1, 1, -1, 1, 1, 10);
  Matrix q = multiply(proj, a);
  EXPECT_FALSE(q.is3D());
  refMul(ref, proj.m, a.m);
  for (int i = 0; i < 16; i++) EXPECT_NEAR(q.m[i], ref[i], 1e-6);
}

TEST(Multiply, ThreeByFourDropsZeroTerms) {
  // With -0.0 sums the 3x4 product keeps -0.0 where the 4x4 product would
  // add +0.0 from the bottom row: the flags decide the bits.
  Matrix a;
  a.scale(-1, 1, 1);  // m[0] = -1
  Matrix b;
  b.translate(0, 0, 0);
  float z[16];
  std::memcpy(z, kI, sizeof z);
  z[0] = 0.0f;  // column 0 of b = (0, -0, -0, 0): every 3x3 term is -0
  z[1] = -0.0f;
  z[2] = -0.0f;
  b.loadf(z);
  b.flags = MAT_FLAG_GENERAL_SCALE;  // pretend 3D
  Matrix p = multiply(a, b);
  EXPECT_TRUE(std::signbit(p.m[0]));  // -1*0 + 0*-0 + 0*-0 = -0 in 3x4 form
  b.flags = MAT_FLAG_GENERAL;
  Matrix q = multiply(a, b);
  EXPECT_FALSE(std::signbit(q.m[0]));  // ... + 0*0 (bottom row) = +0
}

TEST(Vectors, TransformHelpers) {
  Matrix m;
  m.translate(1, 2, 3);
  m.scale(2, 2, 2);
  const float p[4] = {1, 1, 1, 1};
  float q[4];
  transformPoint(q, m.m, p);
  EXPECT_EQ(q[0], 3.0f);
  EXPECT_EQ(q[1], 4.0f);
  EXPECT_EQ(q[2], 5.0f);
  EXPECT_EQ(q[3], 1.0f);
  const float d[3] = {1, 0, 0};
  float o[3];
  transformDirection(o, d, m.m);
  EXPECT_EQ(o[0], 2.0f);
  EXPECT_EQ(o[1], 0.0f);
  Matrix r;
  r.rotate(90, 0, 0, 1);
  // Row-vector normal times m: (1,0,0) * R = first row of R = (c, -s, 0).
  transformNormal(o, d, r.m);
  EXPECT_NEAR(o[0], 0.0, 1e-7);
  EXPECT_NEAR(o[1], -1.0, 1e-7);
  float v[4] = {0, 0, 0, 1}, u4[4];
  transformVector(u4, v, m.m);  // row 3 of m
  EXPECT_EQ(u4[3], 1.0f);
  EXPECT_EQ(u4[0], 0.0f);
}

TEST(Misc, ToStringMentionsType) {
  Matrix m;
  m.frustum(-1, 1, -1, 1, 1, 10);
  m.analyse();
  const std::string s = m.to_string();
  EXPECT_NE(s.find("MATRIX_PERSPECTIVE"), std::string::npos);
  EXPECT_NE(s.find("Inverse"), std::string::npos);
}
