// GL errors per the GL 1.5 specification and Mesa: the first error sticks, invalid enums and
// values leave the state unchanged, stack overflow and underflow, calls not allowed between
// glBegin and glEnd, and unimplemented entry points that say so.
#include <gtest/gtest.h>

#include <glff/context.h>

#include <cmath>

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
  EXPECT_EQ(gl.IsQuery(1), GL_FALSE);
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


// --- Fog (GL 1.5 section 3.10, Mesa main/fog.c) ---

GLfloat getf(Context& gl, GLenum pname) {
  GLfloat f[4] = {};
  gl.GetFloatv(pname, f);
  return f[0];
}
GLint geti(Context& gl, GLenum pname) {
  GLint i[4] = {};
  gl.GetIntegerv(pname, i);
  return i[0];
}

// The GL 1.5 initial fog state (table 6.12) and hint.
void expectFogDefaults(Context& gl) {
  EXPECT_FALSE(gl.IsEnabled(GL_FOG));
  EXPECT_EQ(geti(gl, GL_FOG_MODE), GL_EXP);
  EXPECT_EQ(getf(gl, GL_FOG_DENSITY), 1.0f);
  EXPECT_EQ(getf(gl, GL_FOG_START), 0.0f);
  EXPECT_EQ(getf(gl, GL_FOG_END), 1.0f);
  EXPECT_EQ(getf(gl, GL_FOG_INDEX), 0.0f);
  GLfloat c[4];
  gl.GetFloatv(GL_FOG_COLOR, c);
  for (float x : c) EXPECT_EQ(x, 0.0f);
  EXPECT_EQ(geti(gl, GL_FOG_HINT), GL_DONT_CARE);
}

TEST(Fog, DefaultsPerSpec) {
  Context gl;
  expectFogDefaults(gl);
  EXPECT_EQ(geti(gl, GL_FOG_COORDINATE_SOURCE), GL_FRAGMENT_DEPTH);
  EXPECT_EQ(geti(gl, GL_FOG_DISTANCE_MODE_NV), GL_EYE_PLANE_ABSOLUTE_NV);
  EXPECT_EQ(getf(gl, GL_CURRENT_FOG_COORDINATE), 0.0f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Fog, ErrorsLeaveTheStateUnchanged) {
  Context gl;
  gl.Fogf(GL_FOG_DENSITY, -0.5f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.Fogi(GL_FOG_MODE, GL_LINE);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Fogf(GL_FOG_MODE, 1e20f);  // (GLenum)(GLint)f: out of range, no enum
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FOG);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_LINEAR);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Fogf(GL_FOG_BIT, 1.0f);  // not a fog parameter
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  const GLint bad[4] = {1, 2, 3, 4};
  gl.Fogiv(GL_LIGHTING, bad);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Begin(GL_TRIANGLES);
  gl.Fogf(GL_FOG_START, 2.0f);
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  expectFogDefaults(gl);
  // Density 0 and NaN are not negative: both are stored (Mesa tests *params < 0).
  gl.Fogf(GL_FOG_DENSITY, 0.0f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  gl.Fogf(GL_FOG_DENSITY, NAN);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(std::isnan(getf(gl, GL_FOG_DENSITY)));
}

TEST(Fog, ParameterFormsAndQueries) {
  Context gl;
  GLfloat f[4];
  GLint i[4];
  gl.Fogf(GL_FOG_MODE, static_cast<GLfloat>(GL_LINEAR));
  gl.Fogi(GL_FOG_START, 3);
  gl.Fogf(GL_FOG_END, 7.5f);
  gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  gl.Fogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(geti(gl, GL_FOG_MODE), GL_LINEAR);
  EXPECT_EQ(getf(gl, GL_FOG_START), 3.0f);
  EXPECT_EQ(geti(gl, GL_FOG_END), 8);  // TYPE_FLOAT: rounded
  EXPECT_EQ(geti(gl, GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE);
  EXPECT_EQ(geti(gl, GL_FOG_DISTANCE_MODE_NV), GL_EYE_RADIAL_NV);
  // The colour: clamped to [0, 1] when set (OSMesa's buffers are all fixed-point to Mesa), integers
  // by INT_TO_FLOAT, read back as integers by FLOAT_TO_INT; glFogf passes (param, 0, 0, 0).
  const GLfloat wild[4] = {2.0f, -1.0f, 0.25f, NAN};
  gl.Fogfv(GL_FOG_COLOR, wild);
  gl.GetFloatv(GL_FOG_COLOR, f);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_EQ(f[1], 0.0f);
  EXPECT_EQ(f[2], 0.25f);
  EXPECT_EQ(f[3], 0.0f);
  const GLint ic[4] = {2147483647, 0, -2147483647 - 1, 1073741823};
  gl.Fogiv(GL_FOG_COLOR, ic);
  gl.GetFloatv(GL_FOG_COLOR, f);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_NEAR(f[1], 1.0 / 4294967294.0, 1e-12);
  EXPECT_EQ(f[2], 0.0f);
  EXPECT_NEAR(f[3], 0.5, 1e-7);
  gl.Fogf(GL_FOG_COLOR, 0.5f);
  gl.GetIntegerv(GL_FOG_COLOR, i);
  EXPECT_EQ(i[0], 1073741823);  // FLOAT_TO_INT(0.5)
  EXPECT_EQ(i[1], 0);
  EXPECT_EQ(i[3], 0);
  // glFogCoord sets the current fog coordinate, inside glBegin/glEnd too.
  gl.FogCoordf(-2.5f);
  EXPECT_EQ(getf(gl, GL_CURRENT_FOG_COORDINATE), -2.5f);
  gl.Begin(GL_POINTS);
  gl.FogCoordd(4.0);
  gl.End();
  EXPECT_EQ(getf(gl, GL_CURRENT_FOG_COORDINATE), 4.0f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Fog, HintsAreStored) {
  Context gl;
  gl.Hint(GL_FOG_HINT, GL_NICEST);
  gl.Hint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(geti(gl, GL_FOG_HINT), GL_NICEST);
  EXPECT_EQ(geti(gl, GL_PERSPECTIVE_CORRECTION_HINT), GL_FASTEST);
  gl.Hint(GL_FOG_HINT, GL_FOG);  // the mode is checked first
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Hint(GL_FOG, GL_NICEST);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(geti(gl, GL_FOG_HINT), GL_NICEST);
}

TEST(Fog, PushAndPopAttrib) {
  Context gl;
  gl.PushAttrib(GL_FOG_BIT | GL_HINT_BIT);
  gl.Enable(GL_FOG);
  gl.Fogi(GL_FOG_MODE, GL_EXP2);
  gl.Fogf(GL_FOG_DENSITY, 0.25f);
  gl.Fogf(GL_FOG_COLOR, 0.5f);
  gl.Fogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  gl.Hint(GL_FOG_HINT, GL_FASTEST);
  gl.Hint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
  gl.PopAttrib();
  expectFogDefaults(gl);
  // Mesa's pop leaves the coordinate source and the generate-mipmap hint alone (attrib.c).
  EXPECT_EQ(geti(gl, GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE);
  EXPECT_EQ(geti(gl, GL_GENERATE_MIPMAP_HINT), GL_NICEST);
  // GL_ENABLE_BIT covers GL_FOG too.
  gl.PushAttrib(GL_ENABLE_BIT);
  gl.Enable(GL_FOG);
  gl.PopAttrib();
  EXPECT_FALSE(gl.IsEnabled(GL_FOG));
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// --- Polygon offset (GL 1.5 section 3.5.5, Mesa main/polygon.c) ---

TEST(PolygonOffset, StateQueriesAndAttribGroups) {
  Context gl;
  GLboolean b[1];
  EXPECT_EQ(getf(gl, GL_POLYGON_OFFSET_FACTOR), 0.0f);
  EXPECT_EQ(getf(gl, GL_POLYGON_OFFSET_UNITS), 0.0f);
  for (GLenum cap : {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT}) {
    EXPECT_FALSE(gl.IsEnabled(cap));
    gl.Enable(cap);
    gl.GetBooleanv(cap, b);
    EXPECT_EQ(b[0], GL_TRUE);
  }
  gl.PolygonOffset(-1.5f, 1e30f);  // any float, no error
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(getf(gl, GL_POLYGON_OFFSET_FACTOR), -1.5f);
  EXPECT_EQ(getf(gl, GL_POLYGON_OFFSET_UNITS), 1e30f);
  gl.Begin(GL_TRIANGLES);
  gl.PolygonOffset(2.0f, 2.0f);
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(getf(gl, GL_POLYGON_OFFSET_FACTOR), -1.5f);
  gl.PushAttrib(GL_POLYGON_BIT);
  gl.PolygonOffset(4.0f, 5.0f);
  gl.Disable(GL_POLYGON_OFFSET_LINE);
  gl.PopAttrib();
  EXPECT_EQ(getf(gl, GL_POLYGON_OFFSET_FACTOR), -1.5f);
  EXPECT_TRUE(gl.IsEnabled(GL_POLYGON_OFFSET_LINE));
  gl.PushAttrib(GL_ENABLE_BIT);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.Disable(GL_POLYGON_OFFSET_POINT);
  gl.PopAttrib();
  EXPECT_TRUE(gl.IsEnabled(GL_POLYGON_OFFSET_FILL));
  EXPECT_TRUE(gl.IsEnabled(GL_POLYGON_OFFSET_POINT));
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}


// --- Polygon stipple (GL 1.5 section 3.5.2; Mesa main/polygon.c, main/pack.c) ---

TEST(PolygonStipple, PatternRoundTripsThroughThePixelStoreModes) {
  Context gl;
  GLubyte out[128];
  EXPECT_FALSE(gl.IsEnabled(GL_POLYGON_STIPPLE));
  gl.GetPolygonStipple(out);
  for (GLubyte b : out) EXPECT_EQ(b, 0xff);  // initially all ones
  GLubyte in[128];
  for (int i = 0; i < 128; ++i) in[i] = static_cast<GLubyte>(i * 29 + 3);
  gl.PolygonStipple(in);
  gl.GetPolygonStipple(out);
  for (int i = 0; i < 128; ++i) EXPECT_EQ(out[i], in[i]);
  // GL_UNPACK_LSB_FIRST reverses the bits of every byte; GL_PACK_LSB_FIRST reverses them back.
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, 1);
  gl.PolygonStipple(in);
  gl.PixelStorei(GL_PACK_LSB_FIRST, 1);
  gl.GetPolygonStipple(out);
  for (int i = 0; i < 128; ++i) EXPECT_EQ(out[i], in[i]);
  gl.PixelStorei(GL_PACK_LSB_FIRST, 0);
  gl.GetPolygonStipple(out);
  EXPECT_EQ(out[1], 0x04);  // in[1] = 0x20 read LSB first is 0x04
  // A skip of 4 pixels moves every row 4 bits along.
  gl.PixelStorei(GL_UNPACK_LSB_FIRST, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
  GLubyte shifted[160] = {};
  for (int row = 0; row < 32; ++row) shifted[row * 4] = 0x0f;  // row length 32: 4 bytes a row
  gl.PolygonStipple(shifted);
  gl.GetPolygonStipple(out);
  EXPECT_EQ(out[0], 0xf0);
  EXPECT_EQ(out[1], 0x00);
  gl.Begin(GL_POINTS);
  gl.PolygonStipple(in);
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.PushAttrib(GL_POLYGON_STIPPLE_BIT);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.PolygonStipple(in);
  gl.PopAttrib();
  gl.GetPolygonStipple(out);
  EXPECT_EQ(out[0], 0xf0);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}


// --- glPopAttrib restores only the groups changed since its push (Mesa's PopAttribState) ---

TEST(Attrib, PopRestoresOnlyGroupsChangedSinceThePush) {
  Context gl;
  // A change made inside a nested push/pop is forgotten by the outer pop (attrib.c takes back the
  // mask saved at the nested push).
  gl.PushAttrib(GL_TRANSFORM_BIT);
  gl.PushAttrib(GL_LIGHTING_BIT);
  gl.MatrixMode(GL_PROJECTION);
  gl.PopAttrib();
  gl.PopAttrib();
  EXPECT_EQ(geti(gl, GL_MATRIX_MODE), GL_PROJECTION);
  // Made before the nested push, it is restored.
  gl.MatrixMode(GL_MODELVIEW);
  gl.PushAttrib(GL_TRANSFORM_BIT);
  gl.MatrixMode(GL_TEXTURE);
  gl.PushAttrib(GL_LIGHTING_BIT);
  gl.PopAttrib();
  gl.PopAttrib();
  EXPECT_EQ(geti(gl, GL_MATRIX_MODE), GL_MODELVIEW);
  // Made after the nested pop, too.
  gl.PushAttrib(GL_ENABLE_BIT);
  gl.PushAttrib(GL_LINE_BIT);
  gl.PopAttrib();
  gl.Enable(GL_FOG);
  gl.PopAttrib();
  EXPECT_FALSE(gl.IsEnabled(GL_FOG));
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace glff
