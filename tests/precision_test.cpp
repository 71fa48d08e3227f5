// The precision modes (glff::Precision, context.h) are chosen as documented: by ContextConfig, by
// the OSMESA_GLFF_PRECISION attribute, and by GLFF_PRECISION when neither says; and each mode is
// the arithmetic it names. The scene that tells them apart is a positional light exactly on the
// vertex: VP = 0/0, which Mesa's arithmetic turns into NaN and its colour clamp into white, while
// the GL equation in double (taking the zero vector's direction as zero) leaves the ambient term.
// The modes' accuracy promises are measured in stability_test (precise: 1e-6 of the exact
// equation) and precision_corpus_test (fast: 1/255 of mesa on every corpus scene).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <glff/context.h>
#include <gtest/gtest.h>

namespace {

using glff::Precision;

// Draws one lit point with light 0 on it.
template <class GL>
void lightOnVertex(GL& gl) {
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
  const GLfloat p[] = {0, 0, 0, 1};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1);  // distance 0 x rsq(0) = NaN in the attenuation
  gl.Begin(GL_POINTS);
  gl.Normal3f(0, 0, 1);
  gl.Vertex3f(0, 0, 0);
  gl.End();
  gl.Finish();
}

int renderWith(glff::ContextConfig config) {
  glff::Context ctx(config);
  ctx.setFramebuffer(1, 1, glff::ColorStorage::Unorm8);
  lightOnVertex(ctx);
  uint8_t px[4];
  ctx.readRGBA8(px, true);
  return px[0];
}

// Mesa's value: NaN clamped to 1. The equation's: emission 0 + ambient 0.2 x model ambient 0.2.
constexpr int kMesaRed = 255;
constexpr int kPreciseRed = 10;  // 0.04 * 255 = 10.2

TEST(Precision, ConfigSelectsTheArithmetic) {
  unsetenv("GLFF_PRECISION");
  glff::ContextConfig c;
  c.precision = Precision::Mesa;
  EXPECT_EQ(renderWith(c), kMesaRed);
  c.precision = Precision::Precise;
  EXPECT_EQ(renderWith(c), kPreciseRed);
  c.precision = Precision::Fast;  // fast keeps Mesa's NaN: it approximates only pow and rsq
  EXPECT_EQ(renderWith(c), kMesaRed);
}

TEST(Precision, DefaultIsMesaOrTheEnvironment) {
  unsetenv("GLFF_PRECISION");
  EXPECT_EQ(glff::Context().precision(), Precision::Mesa);
  setenv("GLFF_PRECISION", "precise", 1);
  EXPECT_EQ(glff::Context().precision(), Precision::Precise);
  EXPECT_EQ(renderWith({}), kPreciseRed);
  setenv("GLFF_PRECISION", "fast", 1);
  EXPECT_EQ(glff::Context().precision(), Precision::Fast);
  // An explicit choice wins over the environment.
  glff::ContextConfig c;
  c.precision = Precision::Mesa;
  EXPECT_EQ(glff::Context(c).precision(), Precision::Mesa);
  // An unknown name warns and keeps Mesa's arithmetic.
  setenv("GLFF_PRECISION", "exact", 1);
  EXPECT_EQ(glff::Context().precision(), Precision::Mesa);
  unsetenv("GLFF_PRECISION");
}

TEST(Precision, Names) {
  for (Precision p : {Precision::Mesa, Precision::Precise, Precision::Fast}) {
    Precision back = Precision::Default;
    ASSERT_TRUE(glff::parsePrecision(glff::precisionName(p), back));
    EXPECT_EQ(back, p);
  }
  Precision out = Precision::Fast;
  EXPECT_FALSE(glff::parsePrecision("Precise", out));
  EXPECT_FALSE(glff::parsePrecision(nullptr, out));
  EXPECT_EQ(out, Precision::Fast);
}

// The same through OSMesa's C API, as a legacy program would ask for it.
struct CGL {
  void Enable(GLenum c) { glEnable(c); }
  void Lightfv(GLenum l, GLenum p, const GLfloat* v) { glLightfv(l, p, v); }
  void Lightf(GLenum l, GLenum p, GLfloat v) { glLightf(l, p, v); }
  void Begin(GLenum m) { glBegin(m); }
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) { glNormal3f(x, y, z); }
  void Vertex3f(GLfloat x, GLfloat y, GLfloat z) { glVertex3f(x, y, z); }
  void End() { glEnd(); }
  void Finish() { glFinish(); }
};

int renderOSMesa(int precisionAttrib) {
  std::vector<int> attribs = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0};
  if (precisionAttrib) attribs.insert(attribs.end(), {OSMESA_GLFF_PRECISION, precisionAttrib});
  attribs.push_back(0);
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs.data(), nullptr);
  if (!ctx) return -1;
  uint8_t px[4] = {1, 2, 3, 4};
  OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 1, 1);
  CGL gl;
  lightOnVertex(gl);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return px[0];
}

TEST(Precision, OSMesaAttribute) {
  unsetenv("GLFF_PRECISION");
  EXPECT_EQ(renderOSMesa(0), kMesaRed);
  EXPECT_EQ(renderOSMesa(OSMESA_GLFF_PRECISION_MESA), kMesaRed);
  EXPECT_EQ(renderOSMesa(OSMESA_GLFF_PRECISION_PRECISE), kPreciseRed);
  EXPECT_EQ(renderOSMesa(OSMESA_GLFF_PRECISION_FAST), kMesaRed);
  EXPECT_EQ(renderOSMesa(7), -1);  // an unknown value: no context, as for any bad attribute
  setenv("GLFF_PRECISION", "precise", 1);
  EXPECT_EQ(renderOSMesa(0), kPreciseRed);
  EXPECT_EQ(renderOSMesa(OSMESA_GLFF_PRECISION_MESA), kMesaRed);
  unsetenv("GLFF_PRECISION");
}

}  // namespace
