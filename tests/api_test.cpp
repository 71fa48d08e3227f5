// GL errors per the GL 1.5 specification and Mesa: the first error sticks, invalid enums and
// values leave the state unchanged, stack overflow and underflow, calls not allowed between
// glBegin and glEnd, and unimplemented entry points that say so.
#include <gtest/gtest.h>

#include <glff/context.h>

namespace glff {
namespace {

TEST(Api, FirstErrorSticksUntilRead) {
  Context gl;
  gl.Enable(0x1234);               // INVALID_ENUM
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 500);  // INVALID_VALUE, not recorded over the first
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Api, LightParameterRangesAndStateUnchanged) {
  Context gl;
  GLfloat v[4];
  gl.Lightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.Lightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  gl.Lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.GetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, v);
  EXPECT_EQ(v[0], 0.0f);
  gl.Lightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Materialf(GL_FRONT, GL_SHININESS, 128.5f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.GetMaterialfv(GL_FRONT, GL_SHININESS, v);
  EXPECT_EQ(v[0], 0.0f);
  gl.Materialf(GL_FRONT_AND_BACK + 1, GL_SHININESS, 1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(Api, LightDefaultsPerSpec) {
  Context gl;
  GLfloat v[4];
  gl.GetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
  EXPECT_EQ(v[0], 1.0f);
  gl.GetLightfv(GL_LIGHT1, GL_DIFFUSE, v);
  EXPECT_EQ(v[0], 0.0f);
  EXPECT_EQ(v[3], 1.0f);
  gl.GetLightfv(GL_LIGHT3, GL_POSITION, v);
  EXPECT_EQ(v[2], 1.0f);
  EXPECT_EQ(v[3], 0.0f);
  gl.GetMaterialfv(GL_BACK, GL_DIFFUSE, v);
  EXPECT_FLOAT_EQ(v[0], 0.8f);
}

TEST(Api, LightPositionIsTransformedByTheModelviewAtTheCall) {
  Context gl;
  gl.Translatef(1, 2, 3);
  const GLfloat p[] = {1, 0, 0, 1};
  gl.Lightfv(GL_LIGHT0, GL_POSITION, p);
  gl.LoadIdentity();
  GLfloat v[4];
  gl.GetLightfv(GL_LIGHT0, GL_POSITION, v);
  EXPECT_EQ(v[0], 2.0f);
  EXPECT_EQ(v[1], 2.0f);
  EXPECT_EQ(v[2], 3.0f);
}

TEST(Api, MatrixStackOverflowAndUnderflow) {
  Context gl;
  gl.PopMatrix();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  for (int i = 0; i < 31; ++i) gl.PushMatrix();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  gl.PushMatrix();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  gl.MatrixMode(GL_PROJECTION);
  for (int i = 0; i < 31; ++i) gl.PushMatrix();
  gl.PushMatrix();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  gl.MatrixMode(GL_COLOR);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(Api, CallsBetweenBeginAndEnd) {
  Context gl;
  gl.setFramebuffer(4, 4, ColorStorage::Unorm8);
  gl.Begin(GL_TRIANGLES);
  gl.Enable(GL_LIGHTING);  // not allowed
  gl.Normal3f(0, 0, 1);    // allowed
  const GLfloat c[] = {1, 0, 0, 1};
  gl.Materialfv(GL_FRONT, GL_AMBIENT, c);  // allowed
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_FALSE(gl.IsEnabled(GL_LIGHTING));
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.Begin(GL_POLYGON + 1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(Api, ViewportAndClearErrors) {
  Context gl;
  gl.Viewport(0, 0, -1, 4);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.Clear(0x00000001);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.DepthFunc(GL_ALWAYS + 1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.ShadeModel(GL_LINE);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(Api, UnimplementedEntryPointsRecordInvalidOperation) {
  Context gl;
  gl.Accum(GL_ACCUM, 0.5f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(gl.IsTexture(1), GL_FALSE);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(Api, EnableQueriesAndStringQueries) {
  Context gl;
  EXPECT_FALSE(gl.IsEnabled(GL_NORMALIZE));
  gl.Enable(GL_NORMALIZE);
  EXPECT_TRUE(gl.IsEnabled(GL_NORMALIZE));
  EXPECT_TRUE(gl.IsEnabled(GL_DITHER));
  EXPECT_NE(std::string(reinterpret_cast<const char*>(gl.GetString(GL_RENDERER))).find("glff"), std::string::npos);
  EXPECT_EQ(gl.GetString(GL_LIGHT0), nullptr);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

}  // namespace
}  // namespace glff
