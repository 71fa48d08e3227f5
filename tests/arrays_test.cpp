// Client arrays, glGet* and glReadPixels: state, errors, conversions and robustness, checked against
// the GL 1.5 specification and values worked out by hand (arrays_osmesa_check compares with Mesa).
#include <gtest/gtest.h>

#include <glff/context.h>

#include <climits>
#include <cstring>
#include <vector>

namespace glff {
namespace {

GLenum err(Context& gl) { return gl.GetError(); }

void ortho(Context& gl, int w, int h) {
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, w, 0, h, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
}

TEST(Arrays, DefaultsAndPointerState) {
  Context gl;
  GLint v = -1;
  gl.GetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
  EXPECT_EQ(v, 4);
  gl.GetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
  EXPECT_EQ(v, GL_FLOAT);
  gl.GetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v);
  EXPECT_EQ(v, 3);
  EXPECT_FALSE(gl.IsEnabled(GL_VERTEX_ARRAY));
  const short data[6] = {};
  gl.VertexPointer(2, GL_SHORT, 12, data);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  EXPECT_TRUE(gl.IsEnabled(GL_VERTEX_ARRAY));
  gl.GetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
  EXPECT_EQ(v, 12);
  void* p = nullptr;
  gl.GetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, data);
  gl.ColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, data);
  gl.GetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
  EXPECT_EQ(v, GL_BGRA);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
  gl.Disable(GL_VERTEX_ARRAY);  // glEnable/glDisable accept client arrays in a compatibility context
  EXPECT_FALSE(gl.IsEnabled(GL_VERTEX_ARRAY));
}

TEST(Arrays, PointerErrorsFollowMesa) {
  Context gl;
  float p[4];
  gl.VertexPointer(1, GL_FLOAT, 0, p);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.VertexPointer(3, GL_UNSIGNED_BYTE, 0, p);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.ColorPointer(2, GL_FLOAT, 0, p);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.ColorPointer(GL_BGRA, GL_FLOAT, 0, p);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_OPERATION));
  // A negative stride is GL_INVALID_VALUE, yet Mesa keeps the rest of the call.
  gl.NormalPointer(GL_SHORT, -6, p);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_VALUE));
  GLint t = 0;
  gl.GetIntegerv(GL_NORMAL_ARRAY_TYPE, &t);
  EXPECT_EQ(t, GL_SHORT);
  gl.EnableClientState(0x1234);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.Begin(GL_POINTS);
  gl.VertexPointer(3, GL_FLOAT, 0, p);
  gl.End();
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(Arrays, DrawErrors) {
  Context gl;
  gl.setFramebuffer(8, 8, ColorStorage::Unorm8);
  const GLubyte idx[1] = {0};
  gl.DrawArrays(0x100, 0, -1);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_VALUE));  // the count is checked first
  gl.DrawArrays(0x100, 0, 1);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.DrawArrays(GL_PATCHES, 0, 1);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.DrawArrays(GL_LINES_ADJACENCY, 0, 0);  // accepted by Mesa
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
  gl.DrawElements(GL_POINTS, 1, GL_BYTE, idx);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.DrawRangeElements(GL_POINTS, 2, 1, 1, GL_UNSIGNED_BYTE, idx);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.Begin(GL_POINTS);
  gl.DrawArrays(GL_POINTS, 0, 1);
  gl.End();
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(Arrays, DrawArraysUsesArrayColoursButKeepsTheCurrentColour) {
  Context gl;
  gl.setFramebuffer(8, 8, ColorStorage::Unorm8);
  ortho(gl, 8, 8);
  const float v[] = {0, 0, 8, 0, 8, 8, 0, 8};
  const GLubyte c[] = {10, 20, 30, 255, 10, 20, 30, 255, 10, 20, 30, 255, 10, 20, 30, 255};
  gl.Color4f(0.25f, 0.5f, 0.75f, 1);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.VertexPointer(2, GL_FLOAT, 0, v);
  gl.ColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  gl.DrawArrays(GL_QUADS, 0, 4);
  GLubyte px[4];
  gl.ReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 10);
  EXPECT_EQ(px[2], 30);
  GLfloat cur[4];
  gl.GetFloatv(GL_CURRENT_COLOR, cur);
  EXPECT_EQ(cur[0], 0.25f);
  // glArrayElement is glColor + glVertex: it does change the current colour.
  gl.ArrayElement(1);
  gl.GetFloatv(GL_CURRENT_COLOR, cur);
  EXPECT_EQ(cur[0], 10.0f / 255.0f);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Arrays, DrawElementsOfEveryIndexTypeDrawTheSame) {
  std::vector<uint8_t> images[3];
  for (int t = 0; t < 3; ++t) {
    Context gl;
    gl.setFramebuffer(16, 16, ColorStorage::Unorm8);
    ortho(gl, 16, 16);
    const float v[] = {1, 1, 15, 2, 14, 15, 2, 13};
    const GLubyte i8[] = {0, 1, 2, 0, 2, 3};
    const GLushort i16[] = {0, 1, 2, 0, 2, 3};
    const GLuint i32[] = {0, 1, 2, 0, 2, 3};
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(2, GL_FLOAT, 0, v);
    if (t == 0) gl.DrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, i8);
    if (t == 1) gl.DrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, i16);
    if (t == 2) gl.DrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_INT, i32);
    images[t].resize(16 * 16 * 4);
    gl.readRGBA8(images[t].data(), true);
    EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_EQ(images[0], images[2]);
  EXPECT_NE(images[0], std::vector<uint8_t>(16 * 16 * 4, 0));
}

TEST(Arrays, InterleavedArraysSetsTheArrays) {
  Context gl;
  float data[10 * 3] = {};
  gl.InterleavedArrays(GL_C4F_N3F_V3F, 0, data);
  EXPECT_TRUE(gl.IsEnabled(GL_COLOR_ARRAY));
  EXPECT_TRUE(gl.IsEnabled(GL_NORMAL_ARRAY));
  EXPECT_TRUE(gl.IsEnabled(GL_VERTEX_ARRAY));
  GLint s = 0;
  gl.GetIntegerv(GL_VERTEX_ARRAY_STRIDE, &s);
  EXPECT_EQ(s, 40);
  void* p = nullptr;
  gl.GetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<void*>(data + 7));
  gl.InterleavedArrays(GL_V2F, 0, data);
  EXPECT_FALSE(gl.IsEnabled(GL_COLOR_ARRAY));
  gl.InterleavedArrays(0x1234, 0, data);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(Arrays, NullPointersAndHugeCountsDoNotCrash) {
  Context gl;
  gl.setFramebuffer(8, 8, ColorStorage::Unorm8);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);  // null pointers: nothing is drawn
  gl.DrawArrays(GL_TRIANGLES, 0, INT_MAX);
  gl.DrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr);
  gl.ArrayElement(5);
  gl.Begin(GL_TRIANGLES);
  gl.ArrayElement(7);
  gl.End();
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Arrays, ClientAttribStack) {
  Context gl;
  gl.PopClientAttrib();
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
  gl.PushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 8);
  gl.PopClientAttrib();
  EXPECT_TRUE(gl.IsEnabled(GL_NORMAL_ARRAY));
  GLint a = 0;
  gl.GetIntegerv(GL_PACK_ALIGNMENT, &a);
  EXPECT_EQ(a, 2);
  for (int i = 0; i < 16; ++i) gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
  gl.PushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_STACK_OVERFLOW));
}

TEST(Get, ConversionRules) {
  Context gl;
  gl.setFramebuffer(4, 4, ColorStorage::Unorm8);
  gl.Color4f(1.0f, 0.5f, 0.0f, -1.0f);
  GLint iv[16];
  gl.GetIntegerv(GL_CURRENT_COLOR, iv);
  EXPECT_EQ(iv[0], INT_MAX);  // colours map [-1, 1] to the integer range
  EXPECT_EQ(iv[1], 1073741823);
  EXPECT_EQ(iv[2], 0);
  EXPECT_EQ(iv[3], -INT_MAX);
  GLboolean bv[16];
  gl.GetBooleanv(GL_CURRENT_COLOR, bv);
  EXPECT_EQ(bv[2], GL_FALSE);
  EXPECT_EQ(bv[3], GL_TRUE);
  gl.PointSize(2.5f);
  gl.GetIntegerv(GL_POINT_SIZE, iv);
  EXPECT_EQ(iv[0], 3);  // other floats round
  GLfloat fv[16];
  gl.GetFloatv(GL_MATRIX_MODE, fv);
  EXPECT_EQ(fv[0], static_cast<float>(GL_MODELVIEW));
  gl.Scalef(2, 1, 1);
  gl.GetIntegerv(GL_MODELVIEW_MATRIX, iv);
  EXPECT_EQ(iv[0], INT_MIN);  // Mesa converts matrices like colours; 2.0 overflows
  EXPECT_EQ(iv[5], INT_MAX);
  gl.GetFloatv(GL_TRANSPOSE_PROJECTION_MATRIX, fv);
  EXPECT_EQ(fv[15], 1.0f);
  gl.DepthRange(0.1, 0.7);
  GLdouble dv[2];
  gl.GetDoublev(GL_DEPTH_RANGE, dv);
  EXPECT_EQ(dv[0], static_cast<double>(0.1f));  // stored as float in Mesa
  gl.Enable(GL_LIGHT2);
  gl.GetBooleanv(GL_LIGHT2, bv);
  EXPECT_EQ(bv[0], GL_TRUE);
  gl.GetIntegerv(GL_DEPTH_BITS, iv);
  EXPECT_EQ(iv[0], 24);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_NO_ERROR));
  gl.GetIntegerv(GL_ACCUM_CLEAR_VALUE, iv);  // valid, not tracked: GL_INVALID_ENUM and a warning
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.GetIntegerv(0x1234, iv);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(Get, LightAndMaterialIntegers) {
  Context gl;
  GLint iv[4];
  gl.GetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
  EXPECT_EQ(iv[0], INT_MAX);
  gl.GetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, iv);
  EXPECT_EQ(iv[0], 180);
  gl.Materialf(GL_FRONT, GL_SHININESS, 12.5f);
  gl.GetMaterialiv(GL_FRONT, GL_SHININESS, iv);
  EXPECT_EQ(iv[0], 13);
  gl.GetMaterialiv(GL_FRONT_AND_BACK, GL_AMBIENT, iv);
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(ReadPixels, LayoutClippingAndConversions) {
  Context gl;
  gl.setFramebuffer(4, 3, ColorStorage::Unorm8);
  gl.ClearColor(1.0f, 0.0f, 0.2f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // RGB rows of 3 pixels are 9 bytes, padded to 12 with the default alignment 4.
  std::vector<uint8_t> out(64, 0xee);
  gl.ReadPixels(2, 1, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 255);
  EXPECT_EQ(out[2], 51);
  EXPECT_EQ(out[3], 255);   // x = 3
  EXPECT_EQ(out[6], 0xee);  // x = 4 is outside: not written
  EXPECT_EQ(out[9], 0xee);  // padding
  EXPECT_EQ(out[12], 255);  // second row
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::fill(out.begin(), out.end(), 0xee);
  gl.ReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[9], 255);  // no padding
  float f[4];
  gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, f);
  EXPECT_EQ(f[2], 51.0f * (1.0f / 255.0f));
  GLuint z;
  gl.ReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
  EXPECT_EQ(z, 0xffffffffu);
  float zf;
  gl.ReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &zf);
  EXPECT_EQ(zf, 1.0f);
  gl.ReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.ReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, out.data());
  EXPECT_EQ(err(gl), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(ReadPixels, FloatBufferToBytesRoundsToNearestEven) {
  Context gl;
  gl.setFramebuffer(1, 1, ColorStorage::Float);
  gl.ClearColor(0.001f, 0.5f, 0.25f, 2.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  GLubyte px[4];
  gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(px[1], 128);  // 127.5 rounds to even
  EXPECT_EQ(px[2], 64);
  EXPECT_EQ(px[3], 255);
}

}  // namespace
}  // namespace glff
