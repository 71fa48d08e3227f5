// Bad input: null pointers, NaN and infinite arguments, sums that overflow, degenerate draws. Each
// test is a bug that the API fuzzer (tests/fuzz/fuzz_api.cpp) or the robustness audit found; the
// expected values are Mesa 22.3 llvmpipe's, checked against OSMesa. Under ./run sanitize the tests
// also show that nothing here reaches undefined behaviour.
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include <sys/mman.h>

#include <glff/context.h>

namespace glff {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

GLenum err(Context& gl) { return gl.GetError(); }

struct Fb {
  Context gl;
  explicit Fb(ColorStorage s = ColorStorage::Unorm8, int w = 8, int h = 8) { gl.setFramebuffer(w, h, s); }
  std::vector<uint8_t> rgba8() {
    std::vector<uint8_t> v(static_cast<size_t>(gl.width()) * gl.height() * 4);
    gl.readRGBA8(v.data(), true);
    return v;
  }
  std::vector<float> rgbaF() {
    std::vector<float> v(static_cast<size_t>(gl.width()) * gl.height() * 4);
    gl.readRGBAFloat(v.data(), true);
    return v;
  }
  int coveredPixels() {
    const auto v = rgba8();
    int n = 0;
    for (size_t i = 0; i < v.size(); i += 4) n += v[i] || v[i + 1] || v[i + 2] || v[i + 3];
    return n;
  }
  void triangle(float alpha = 1.0f, std::array<float, 3> normal = {0, 0, 1}) {
    gl.Begin(GL_TRIANGLES);
    gl.Color4f(1, 0.5f, 0.25f, alpha);
    gl.Normal3f(normal[0], normal[1], normal[2]);
    gl.Vertex2f(-1, -1);
    gl.Vertex2f(1, -1);
    gl.Vertex2f(0, 1);
    gl.End();
  }
};

// The far edge of the scissor box is x + width in int: Mesa wraps, glff overflowed (undefined) and,
// for y, cleared rows Mesa leaves alone.
TEST(Robustness, ScissorEdgeSumsWrapLikeMesa) {
  Fb f;
  f.gl.Enable(GL_SCISSOR_TEST);
  f.gl.ClearColor(1, 0, 0, 1);
  f.gl.Scissor(0, 2, 10, INT_MAX);  // y + height wraps negative: an empty box
  f.gl.Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(f.coveredPixels(), 0);
  f.gl.Scissor(3, 0, INT_MAX, 10);  // x + width wraps: empty too, for drawing as for glClear
  f.triangle();
  f.gl.Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(f.coveredPixels(), 0);
  f.gl.Scissor(-5, -3, 8, 7);  // partly outside: rows 0-3 and columns 0-2 in GL coordinates
  f.gl.Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(f.coveredPixels(), 3 * 4);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

// Mesa clamps the viewport origin to llvmpipe's viewport bounds [-32768, 32767]; glff kept any
// int, so window coordinates could leave the rasterizer's fixed-point range.
TEST(Robustness, ViewportOriginClampedToBounds) {
  Fb f;
  GLint v[4];
  f.gl.Viewport(100000, -100000, 10, 10);
  f.gl.GetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[0], 32767);
  EXPECT_EQ(v[1], -32768);
  f.gl.Viewport(INT_MAX, INT_MAX, INT_MAX, INT_MAX);
  f.gl.GetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[0], 32767);
  EXPECT_EQ(v[2], 16384);
  f.gl.PointSize(255);
  f.gl.LineWidth(255);
  f.triangle();
  f.gl.Begin(GL_LINES);
  f.gl.Vertex2f(-1, 0);
  f.gl.Vertex2f(1, 0.5f);
  f.gl.End();
  EXPECT_EQ(f.coveredPixels(), 0);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

// Mesa rejects only `size <= 0`: NaN is a valid point size and line width (both draw 1 pixel wide,
// through st's CLAMP); glff recorded GL_INVALID_VALUE.
TEST(Robustness, NaNPointSizeAndLineWidthAreAccepted) {
  Fb f;
  GLfloat v[4] = {};
  f.gl.PointSize(kNaN);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
  f.gl.GetFloatv(GL_POINT_SIZE, v);
  EXPECT_TRUE(std::isnan(v[0]));
  f.gl.Begin(GL_POINTS);
  f.gl.Vertex2f(0.1f, 0.1f);
  f.gl.End();
  EXPECT_EQ(f.coveredPixels(), 1);
  f.gl.LineWidth(kNaN);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
  f.gl.Clear(GL_COLOR_BUFFER_BIT);
  f.gl.Begin(GL_LINES);
  f.gl.Vertex2f(-1, 0.1f);
  f.gl.Vertex2f(1, 0.1f);
  f.gl.End();
  EXPECT_EQ(f.coveredPixels(), 8);  // one row
  f.gl.PointSize(-1);
  f.gl.LineWidth(0);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_VALUE));
}

// Mesa's CLAMP gives the low bound for NaN; std::clamp kept the NaN in the state (and in glGet).
TEST(Robustness, NaNClampsToTheLowBoundLikeMesa) {
  Fb f;
  GLfloat v[4] = {};
  f.gl.DepthRange(kNaN, 1);
  f.gl.GetFloatv(GL_DEPTH_RANGE, v);
  EXPECT_EQ(v[0], 0.0f);
  EXPECT_EQ(v[1], 1.0f);
  f.gl.ClearDepth(kNaN);
  f.gl.GetFloatv(GL_DEPTH_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 0.0f);
  f.gl.ClearColor(kNaN, 2, -1, 0.5f);
  f.gl.GetFloatv(GL_COLOR_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 0.0f);
  EXPECT_EQ(v[1], 1.0f);
  EXPECT_EQ(v[2], 0.0f);
  EXPECT_EQ(v[3], 0.5f);
}

// A NaN shininess, which Mesa accepts (it only rejects values outside [0, 128]), is clamped by LIT's
// fmax(fmin(w, 128), -128) with x86's min and max, which give the second operand for a NaN: the
// exponent is 128. Facing the light, (n.h)^128 = 1 and the colour saturates (glff's exp2 once
// turned NaN into 2^-127); at n.h = 0.8 the term is 0.8^128, nothing. glff once let the NaN through,
// which a zero specular product turned white as well (API differential test seed 30899).
TEST(Robustness, NaNShininessIsExponent128) {
  auto centreRed = [](const std::array<float, 3>& normal) {
    Fb f(ColorStorage::Float);
    const GLfloat white[4] = {1, 1, 1, 1};
    f.gl.Enable(GL_LIGHTING);
    f.gl.Enable(GL_LIGHT0);
    f.gl.Materialfv(GL_FRONT, GL_SPECULAR, white);
    f.gl.Materialf(GL_FRONT, GL_SHININESS, kNaN);
    EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
    f.triangle(1.0f, normal);
    return f.rgbaF()[(4 * 8 + 4) * 4];
  };
  // Facing light 0 (along +z, infinite viewer): n.h = 1, and 1^128 saturates the colour.
  EXPECT_EQ(centreRed({0, 0, 1}), 1.0f);
  // n.l = n.h = 0.8: GL 1.5 section 2.14.1 gives scene ambient 0.2 * 0.2 + diffuse 0.8 * 0.8 +
  // 0.8^128 (about 4e-13).
  EXPECT_NEAR(centreRed({0.6f, 0, 0.8f}), 0.2 * 0.2 + 0.8 * 0.8 + std::pow(0.8, 128.0), 1e-5);
}

// lp_build_alpha_test compares unorm8 bytes on RGBA8 buffers and the unclamped reference on float
// buffers; glff compared floats with a clamped reference.
TEST(Robustness, AlphaTestInTheBuffersPrecision) {
  {
    Fb f;
    f.gl.Enable(GL_ALPHA_TEST);
    f.gl.AlphaFunc(GL_GEQUAL, 0.501f);  // 128 >= 128 as bytes
    f.triangle(0.5f);
    EXPECT_GT(f.coveredPixels(), 0);
  }
  {
    Fb f;
    f.gl.Enable(GL_ALPHA_TEST);
    f.gl.AlphaFunc(GL_EQUAL, kNaN);  // a NaN reference clamps to 1: alpha 1 passes
    f.triangle(1.0f);
    EXPECT_GT(f.coveredPixels(), 0);
  }
  {
    Fb f(ColorStorage::Float);
    f.gl.Enable(GL_ALPHA_TEST);
    f.gl.AlphaFunc(GL_LESS, 2.0f);  // not clamped to 1 for a float buffer
    f.triangle(1.0f);
    EXPECT_GT(f.coveredPixels(), 0);
  }
}

// glBegin/glEnd around no vertex left a primitive with no vertices, which drawBatch handed to
// memcpy as null pointers (undefined behaviour, found by UBSan under the fuzzer).
TEST(Robustness, EmptyBeginEndDrawsNothing) {
  Fb f;
  f.gl.Begin(GL_TRIANGLES);
  f.gl.End();
  f.gl.Flush();
  EXPECT_EQ(f.coveredPixels(), 0);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

// glReadPixels of a rectangle outside the framebuffer writes nothing, so any pack state is legal
// there; glff computed the skip offsets first, overflowing int64 for skip rows times a row length
// near 2^31 (undefined behaviour, seen under ./run sanitize).
TEST(Robustness, ReadPixelsOutsideTheBufferIgnoresHugePackOffsets) {
  Fb f;
  f.gl.PixelStorei(GL_PACK_ROW_LENGTH, INT_MAX);
  f.gl.PixelStorei(GL_PACK_SKIP_ROWS, INT_MAX);
  uint8_t px[4] = {7, 7, 7, 7};
  f.gl.ReadPixels(100, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(px[0], 7);
}

// Unlit, with no per-vertex colour in the draw, Mesa's fragment program reads the current colour
// as a constant (saturated, NaN to 0) instead of interpolating it. glff interpolated: an ulp off
// in perspective, NaN for a point at w = 1e38 (oow flushed to 0), NaN kept as 1 by the vertex
// clamp. Found by the fuzzer's float-buffer invariant.
TEST(Robustness, UnlitConstantColourIsNotInterpolated) {
  {
    Fb f(ColorStorage::Float, 32, 32);
    f.gl.Color4f(0.3f, 0.61f, 0.97f, 1);
    f.gl.MatrixMode(GL_PROJECTION);
    f.gl.Frustum(-1, 1, -1, 1, 1, 100);
    f.gl.MatrixMode(GL_MODELVIEW);
    f.gl.Begin(GL_TRIANGLES);
    f.gl.Vertex3f(-1, -1, -1.1f);
    f.gl.Vertex3f(30, -1, -50);
    f.gl.Vertex3f(0, 1, -3);
    f.gl.End();
    const auto px = f.rgbaF();
    int covered = 0, exact = 0;
    for (size_t i = 0; i < px.size(); i += 4) {
      if (px[i + 3] == 0.0f) continue;
      ++covered;
      exact += px[i] == 0.3f && px[i + 1] == 0.61f && px[i + 2] == 0.97f;
    }
    EXPECT_GT(covered, 50);
    EXPECT_EQ(exact, covered);
  }
  {
    Fb f(ColorStorage::Float);
    f.gl.Begin(GL_POINTS);
    f.gl.Vertex4f(0, 0, 0, 1e38f);
    f.gl.End();
    for (float v : f.rgbaF()) EXPECT_TRUE(std::isfinite(v));
  }
  {
    Fb f(ColorStorage::Float);
    f.gl.Color4f(2, -1, kNaN, 0.5f);
    const size_t centre = (4 * 8 + 4) * 4;
    f.gl.Begin(GL_TRIANGLES);
    f.gl.Vertex2f(-1, -1);
    f.gl.Vertex2f(1, -1);
    f.gl.Vertex2f(0, 1);
    f.gl.End();
    const auto px = f.rgbaF();
    EXPECT_EQ(px[centre], 1.0f);
    EXPECT_EQ(px[centre + 1], 0.0f);
    EXPECT_EQ(px[centre + 2], 0.0f);  // the current colour's NaN saturates to 0
    EXPECT_EQ(px[centre + 3], 0.5f);
  }
}

// Null vectors: Mesa checks the enums before it reads the vector (and crashes on a valid call);
// glff ignores the valid call but records the GL_INVALID_ENUM of an invalid one, and a call not
// allowed between glBegin and glEnd is GL_INVALID_OPERATION before the pointer is looked at.
TEST(Robustness, NullVectorsKeepMesasEnumErrors) {
  Fb f;
  f.gl.Lightfv(GL_LIGHT0 + 9, GL_AMBIENT, nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_ENUM));
  f.gl.Lightiv(GL_LIGHT0, 0x1234, nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_ENUM));
  f.gl.LightModelfv(0x1234, nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_ENUM));
  f.gl.Materialfv(GL_FRONT, 0x1234, nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_ENUM));
  f.gl.GetLightfv(GL_LIGHT0, 0x1234, nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_ENUM));
  f.gl.GetMaterialfv(GL_FRONT, 0x1234, nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_ENUM));
  // Valid enums: nothing happens.
  f.gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, nullptr);
  f.gl.Materialiv(GL_FRONT, GL_SHININESS, nullptr);
  f.gl.GetLightfv(GL_LIGHT0, GL_DIFFUSE, nullptr);
  f.gl.LoadMatrixf(nullptr);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
  GLfloat d[4];
  f.gl.GetLightfv(GL_LIGHT0, GL_DIFFUSE, d);
  EXPECT_EQ(d[0], 1.0f);
  f.gl.Begin(GL_POINTS);
  f.gl.LoadMatrixf(nullptr);
  f.gl.End();
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_INVALID_OPERATION));
}

// Names are GLuint, and Mesa's get table reads GL_LIST_BASE and GL_LIST_INDEX as GLint: measured
// with OSMesa, glListBase(0x80000000) reads back INT_MIN from glGetIntegerv and -2147483648.0 from
// glGetFloatv; a list named 0xFFFFFFFF is -1 in both (glff's double held the unsigned value, which
// glGetIntegerv then cast out of range).
TEST(Robustness, ListNamesReadBackAsGLint) {
  Fb f;
  GLint i = 0;
  GLfloat x = 0;
  f.gl.ListBase(0x80000000u);
  f.gl.GetIntegerv(GL_LIST_BASE, &i);
  f.gl.GetFloatv(GL_LIST_BASE, &x);
  EXPECT_EQ(i, INT_MIN);
  EXPECT_EQ(x, -2147483648.0f);
  f.gl.NewList(0xFFFFFFFFu, GL_COMPILE);
  f.gl.GetIntegerv(GL_LIST_INDEX, &i);
  f.gl.GetFloatv(GL_LIST_INDEX, &x);
  f.gl.EndList();
  EXPECT_EQ(i, -1);
  EXPECT_EQ(x, -1.0f);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

// A buffer of 2^31 + 64 bytes that costs nothing until touched (zero pages).
struct HugeBuffer {
  static constexpr size_t kSize = (size_t(1) << 31) + 64;
  uint8_t* p = nullptr;
  HugeBuffer() {
    void* m = mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    p = m == MAP_FAILED ? nullptr : static_cast<uint8_t*>(m);
  }
  ~HugeBuffer() {
    if (p) munmap(p, kSize);
  }
};

// glPolygonStipple and glGetPolygonStipple with GL_*_SKIP_ROWS near INT_MAX: the row offset is
// GLintptr arithmetic in Mesa (_mesa_image_offset). glff added the skip and the row in int: signed
// overflow, and a glGetPolygonStipple that wrote 2 GiB before the buffer (the robustness audit).
TEST(Robustness, StippleSkipRowsNearIntMax) {
  HugeBuffer mem;
  ASSERT_NE(mem.p, nullptr);
  const int skip = INT_MAX - 10;
  const size_t at = size_t(skip);  // row length 8, alignment 1: one byte per row
  for (int r = 0; r < 32; ++r) mem.p[at + r] = static_cast<uint8_t>(r % 2 ? 0x55 : 0xAA);
  Fb f;
  f.gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 8);
  f.gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  f.gl.PixelStorei(GL_UNPACK_SKIP_ROWS, skip);
  f.gl.PolygonStipple(mem.p);
  f.gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  f.gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  GLubyte back[128] = {};
  f.gl.GetPolygonStipple(back);
  // A row of the pattern is 4 bytes read from where its row starts, one byte after the last
  // (the row length is 8 pixels): row r holds bytes r to r + 3, zero past the 32 written.
  for (int r = 0; r < 32; ++r)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(back[4 * r + k], r + k < 32 ? mem.p[at + r + k] : 0) << r << " " << k;
  f.gl.PixelStorei(GL_PACK_ROW_LENGTH, 8);
  f.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  f.gl.PixelStorei(GL_PACK_SKIP_ROWS, skip);
  std::memset(mem.p + at, 0, 32);
  f.gl.GetPolygonStipple(mem.p);
  EXPECT_EQ(mem.p[at], 0xAA);
  EXPECT_EQ(mem.p[at + 31], 0x55);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

// glReadPixels whose pack state puts the last row past 2^63 bytes (row length and skip rows near
// INT_MAX, 16-byte pixels): no memory holds such a buffer; Mesa's GLintptr offsets wrap and write
// elsewhere, glff computes them without overflow and writes nothing.
TEST(Robustness, ReadPixelsPackOffsetsBeyond64Bits) {
  Fb f(ColorStorage::Float);
  float px[8] = {7, 7, 7, 7, 7, 7, 7, 7};
  f.gl.PixelStorei(GL_PACK_ROW_LENGTH, INT_MAX);
  f.gl.PixelStorei(GL_PACK_SKIP_ROWS, INT_MAX);
  f.gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  f.gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
  f.gl.ReadPixels(0, INT_MIN + 2, 1, INT_MAX, GL_RGBA, GL_FLOAT, px);
  for (float v : px) EXPECT_EQ(v, 7.0f);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
  // Within 64 bits the same row length reads as usual.
  f.gl.PixelStorei(GL_PACK_ROW_LENGTH, 1);
  f.gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  EXPECT_EQ(px[0], 0.0f);
}

// A framebuffer no memory can hold: setFramebuffer throws and the old one stays, whole (the
// OSMesa drop-in turns this into MakeCurrent returning GL_FALSE; Mesa crashes at the first draw).
TEST(Robustness, FramebufferTooLargeKeepsTheOldOne) {
  Fb f(ColorStorage::Unorm8, 8, 4);
  f.gl.ClearColor(1, 0, 0, 1);
  f.gl.Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_THROW(f.gl.setFramebuffer(INT_MAX, INT_MAX, ColorStorage::Float), std::exception);
  EXPECT_EQ(f.gl.width(), 8);
  EXPECT_EQ(f.gl.height(), 4);
  EXPECT_EQ(f.gl.colorStorage(), ColorStorage::Unorm8);
  EXPECT_EQ(f.rgba8()[0], 255);
  f.gl.Begin(GL_TRIANGLES);
  f.gl.Vertex2f(-1, -1);
  f.gl.Vertex2f(1, -1);
  f.gl.Vertex2f(1, 1);
  f.gl.End();
  f.gl.Finish();
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

// A texture whose GL_TEXTURE_MAX_LEVEL is below its base level, with a non-mipmap filter and no
// image at the base level: Mesa's completeness test returns at MAX_LEVEL < BASE_LEVEL before it
// looks for the base image, counts the texture complete, and llvmpipe crashes at the draw
// (measured with OSMesa). glff leaves the unit off: the triangle has its own colour.
TEST(Robustness, NoBaseImageBelowMaxLevelDrawsUntextured) {
  Fb f;
  const GLubyte texels[4] = {9, 9, 9, 9};
  f.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  f.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  f.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
  f.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
  f.gl.Enable(GL_TEXTURE_2D);
  f.triangle();
  const auto px = f.rgba8();
  const size_t centre = (4 * 8 + 4) * 4;
  EXPECT_EQ(px[centre], 255);
  EXPECT_EQ(px[centre + 1], 128);
  EXPECT_EQ(px[centre + 2], 64);
  EXPECT_EQ(err(f.gl), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace glff
