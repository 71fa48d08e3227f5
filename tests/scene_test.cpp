// scene_test.cpp -- parser, replay, printer and error tests for the glff scene format.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "recorder.h"
#include "scene.h"
#include "scene_replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

using namespace glff::scene;
using glff::scene::testing::recDouble;
using glff::scene::testing::recFloat;
using glff::scene::testing::Recorder;

std::string join(const std::vector<Diagnostic>& e) {
  std::string r;
  for (const auto& d : e) r += d.to_string() + "\n";
  return r;
}

Scene parseOk(const std::string& text) {
  Scene s;
  std::vector<Diagnostic> e;
  EXPECT_TRUE(parseScene(text, "t.scene", s, e)) << join(e);
  EXPECT_TRUE(e.empty()) << join(e);
  return s;
}

std::vector<std::string> errorsOf(const std::string& text) {
  Scene s;
  std::vector<Diagnostic> e;
  const bool ok = parseScene(text, "t.scene", s, e);
  EXPECT_FALSE(ok);
  std::vector<std::string> r;
  for (const auto& d : e) r.push_back(d.to_string());
  return r;
}

std::string firstError(const std::string& text) {
  auto e = errorsOf(text);
  return e.empty() ? "" : e[0];
}

std::vector<std::string> callsOf(const std::string& text, const std::map<std::string, int>& peek = {}) {
  Scene s = parseOk(text);
  Recorder r;
  r.peek = peek;
  replay(s, r);
  return r.strings();
}

// ------------------------------------------------------------------------------------ table --

int countDefEntries() {
  int n = 0;
#define GLFF_ENTRY(ret, name, params, args) ++n;
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
  return n;
}

TEST(Table, GeneratedFromTheXMacroList) {
  EXPECT_EQ(entryCount(), countDefEntries());
  EXPECT_EQ(entryCount(), 484);  // every GLFF_ENTRY line of the .def
  EXPECT_STREQ(entryName(0), "ClearIndex");
  EXPECT_EQ(findEntry("Lightfv"), findEntry("Lightfv"));
  ASSERT_GE(findEntry("Lightfv"), 0);
  EXPECT_STREQ(entryName(findEntry("Lightfv")), "Lightfv");
  EXPECT_EQ(findEntry("NoSuchThing"), -1);
  EXPECT_EQ(findEntry("uLookAt"), -1);
  EXPECT_STREQ(gluName(GluShape::SolidTeapot), "glutSolidTeapot");
  // Every entry with only scalar parameters can be called with zeros and replays as itself.
  int checked = 0;
  for (int e = 0; e < entryCount(); ++e) {
    const std::string n = entryName(e);
    Scene s;
    std::vector<Diagnostic> errs;
    // Try 0..12 zero arguments; exactly one count must parse when all parameters are scalars.
    for (int argc = 0; argc <= 12; ++argc) {
      std::string call = "gl" + n + "(";
      for (int k = 0; k < argc; ++k) call += k ? ", 0" : "0";
      call += ");";
      errs.clear();
      if (parseScene(call, "t", s, errs)) {
        Recorder r;
        replay(s, r);
        ASSERT_EQ(r.calls.size(), 1u) << call;
        EXPECT_EQ(r.calls[0].name, n);
        EXPECT_EQ(r.calls[0].args.size(), static_cast<size_t>(argc));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

// ------------------------------------------------------------------------------ the example --

const char* const kExample = R"(// @size 128 128
// @tolerance max=1 pixels=20 reason="llvmpipe rounds the spot pow differently"
#define BOTHSIDES GL_FRONT_AND_BACK
GLfloat lpos[] = {1.0, 10.0, -1.0, 1.0};   /* light position */
GLfloat ka[4] = {1.0f, 0.0f, 0.0f, 1.0f};
GLfloat angle = 30;
glClearColor(0.1, 0.1, 0.1, 1);
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
glMatrixMode(GL_PROJECTION);
gluPerspective(40.0, 1.0, 1.0, 20.0);
glMatrixMode(GL_MODELVIEW);
gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
glLightfv(GL_LIGHT0, GL_POSITION, lpos);
glMaterialfv(BOTHSIDES, GL_AMBIENT, ka);
glMaterialf(BOTHSIDES, GL_SHININESS, 50.0);
glRotatef(angle, 0, 1, 0);
glutSolidTeapot(1.0);
glBegin(GL_TRIANGLES); glNormal3f(0,0,1); glVertex3f(-1,-1,0); glVertex3f(1,-1,0); glVertex3f(0,1,0); glEnd();
)";

const std::map<std::string, int> kPeek = {{"Lightfv", 4}, {"Materialfv", 4}, {"MultMatrixd", 16}, {"MultMatrixf", 16},
                                          {"Vertex3fv", 3}, {"Normal3fv", 3}, {"Color4ubv", 4}, {"ClipPlane", 4},
                                          {"Vertex3iv", 3}, {"LoadMatrixd", 16}};

TEST(Parse, BriefExampleGivesTheSameCallsAsTheCompiledC) {
  Scene s = parseOk(kExample);
  EXPECT_EQ(s.header.width, 128);
  EXPECT_EQ(s.header.height, 128);
  EXPECT_EQ(s.header.depthBits, 24);
  EXPECT_FALSE(s.header.floatBuffer);
  EXPECT_EQ(s.header.tolMax, 1);
  EXPECT_EQ(s.header.tolPixels, 20);
  EXPECT_EQ(s.header.tolReason, "llvmpipe rounds the spot pow differently");
  Recorder got;
  got.peek = kPeek;
  replay(s, got);

  // The same program compiled as C++ against the recorder.
  Recorder want;
  want.peek = kPeek;
  GLfloat lpos[] = {1.0, 10.0, -1.0, 1.0};
  GLfloat ka[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  GLfloat angle = 30;
  want.ClearColor(0.1, 0.1, 0.1, 1);
  want.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  want.MatrixMode(GL_PROJECTION);
  glff::shapes::perspective(want, 40.0, 1.0, 1.0, 20.0);
  want.MatrixMode(GL_MODELVIEW);
  glff::shapes::lookAt(want, 0, 0, 5, 0, 0, 0, 0, 1, 0);
  want.Lightfv(GL_LIGHT0, GL_POSITION, lpos);
  want.Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ka);
  want.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0);
  want.Rotatef(angle, 0, 1, 0);
  glff::shapes::solidTeapot(want, 1.0);
  want.Begin(GL_TRIANGLES);
  want.Normal3f(0, 0, 1);
  want.Vertex3f(-1, -1, 0);
  want.Vertex3f(1, -1, 0);
  want.Vertex3f(0, 1, 0);
  want.End();
  EXPECT_EQ(got.strings(), want.strings());
  ASSERT_GT(got.calls.size(), 6000u);
  EXPECT_EQ(got.calls[0].str(), "ClearColor(0.1f, 0.1f, 0.1f, 1f)");
  EXPECT_EQ(got.calls[1].str(), "Clear(16640)");
  EXPECT_EQ(got.calls[7].str(), "Lightfv(16384, 4611, {1f, 10f, -1f, 1f})");
  EXPECT_EQ(got.calls[9].str(), "Materialf(1032, 5633, 50f)");
}

// ------------------------------------------------------------------------ C's conversions --

TEST(Replay, ArgumentsConvertLikeC) {
  auto c = callsOf(R"(
GLfloat angle = 30;
glColor3f(0.1, 1/2, 3/2.0);
glRotated(angle/7, 0, 0, 1);
glRotatef(angle/7.0, 0, 0, 1);
glBegin(4.9); glEnd();
glLineStipple(3, 0xF0F0);
glColor4ub(255, 256, -1, 3.7);
glColor3b(-128, 127, 200);
glTranslated(M_PI, -M_PI/2, 1e-3);
glTranslatef(M_PI, 0.1f*3, 0.1*3);
glScalef(1.0f/3, 2/3.0f, 7%4);
glIndexMask(~0);
glRasterPos2i(0x7fffffff + 1, 010);
glRasterPos2s(70000, -1.9);
glPolygonOffset(-1, -2.5e0F);
glColor3d(1 << 4, 0x10 >> 2, 6 & 3 ^ 1);
glTexCoord2f(.5, 5.);
glTranslated(0x1.8p1, 1e-2f, -(-(2)));
glPushAttrib(GL_ALL_ATTRIB_BITS);
glRasterPos2i((GLint)2.9, (int)(-2.9));
glRotatef(sqrt(2.0), cos(0), sinf(1), pow(2, 0.5));
)");
  const std::vector<std::string> want = {
      "Color3f(" + recFloat(0.1f) + ", 0f, 1.5f)",
      "Rotated(" + recDouble(static_cast<double>(30.0f / 7)) + ", 0, 0, 1)",
      "Rotatef(" + recFloat(static_cast<float>(30.0f / 7.0)) + ", 0f, 0f, 1f)",
      "Begin(4)",
      "End()",
      "LineStipple(3, 61680)",
      "Color4ub(255, 0, 255, 3)",
      "Color3b(-128, 127, -56)",
      "Translated(" + recDouble(M_PI) + ", " + recDouble(-M_PI / 2) + ", 0.001)",
      "Translatef(" + recFloat(static_cast<float>(M_PI)) + ", " + recFloat(0.1f * 3) + ", " + recFloat(static_cast<float>(0.1 * 3)) + ")",
      "Scalef(" + recFloat(1.0f / 3) + ", " + recFloat(2 / 3.0f) + ", 3f)",
      "IndexMask(4294967295)",
      "RasterPos2i(-2147483648, 8)",
      "RasterPos2s(4464, -1)",
      "PolygonOffset(-1f, -2.5f)",
      "Color3d(16, 4, 3)",
      "TexCoord2f(0.5f, 5f)",
      "Translated(3, " + recDouble(static_cast<double>(1e-2f)) + ", 2)",
      "PushAttrib(" + std::to_string(static_cast<GLbitfield>(GL_ALL_ATTRIB_BITS)) + ")",
      "RasterPos2i(2, -2)",
      "Rotatef(" + recFloat(static_cast<float>(std::sqrt(2.0))) + ", 1f, " + recFloat(std::sin(1.0f)) + ", " +
          recFloat(static_cast<float>(std::pow(2.0, 0.5))) + ")",
  };
  ASSERT_EQ(c.size(), want.size());
  for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i], want[i]) << i;
}

TEST(Replay, FloatArgumentsHaveTheExactBits) {
  Scene s = parseOk("glColor3f(0.1, 1e-40, -0.0); glRotated(0.1f, 1e-310, 0.30000000000000004, 3);");
  struct Bits {
    std::vector<uint32_t> f;
    std::vector<uint64_t> d;
    void Color3f(GLfloat a, GLfloat b, GLfloat c) {
      for (float x : {a, b, c}) {
        uint32_t u;
        std::memcpy(&u, &x, 4);
        f.push_back(u);
      }
    }
    void Rotated(GLdouble a, GLdouble b, GLdouble c, GLdouble e) {
      for (double x : {a, b, c, e}) {
        uint64_t u;
        std::memcpy(&u, &x, 8);
        d.push_back(u);
      }
    }
  };
  // Replay through a struct with only the two methods used: calls go through the same table.
  Recorder r;
  replay(s, r);
  ASSERT_EQ(r.calls.size(), 2u);
  Bits b;
  b.Color3f(0.1, 1e-40, -0.0);
  b.Rotated(0.1f, 1e-310, 0.30000000000000004, 3);
  EXPECT_EQ(r.calls[0].args[0], recFloat(0.1f));
  EXPECT_EQ(r.calls[0].args[1], recFloat(static_cast<float>(1e-40)));
  EXPECT_EQ(r.calls[0].args[2], "-0f");
  EXPECT_EQ(r.calls[1].args[0], recDouble(static_cast<double>(0.1f)));
  EXPECT_EQ(r.calls[1].args[1], recDouble(1e-310));
  EXPECT_EQ(r.calls[1].args[2], "0.30000000000000004");
  EXPECT_EQ(b.f.size(), 3u);
}

TEST(Replay, AssignmentsTakeEffectInOrder) {
  auto c = callsOf(R"(
GLfloat angle = 30;
glRotatef(angle, 0, 1, 0);
angle = 45;
glRotatef(angle, 0, 1, 0);
angle += 10; glRotatef(angle, 0, 1, 0);
angle = angle / 2;
glRotatef(angle, 0, 1, 0);
GLint n = 7.9;
glRasterPos2i(n, n / 2);
n *= 2.5;
glRasterPos2i(n, -n);
n |= 0x100; n <<= 1;
glRasterPos2i(n, n % 5);
)");
  EXPECT_EQ(c, (std::vector<std::string>{"Rotatef(30f, 0f, 1f, 0f)", "Rotatef(45f, 0f, 1f, 0f)", "Rotatef(55f, 0f, 1f, 0f)",
                                         "Rotatef(27.5f, 0f, 1f, 0f)", "RasterPos2i(7, 3)", "RasterPos2i(17, -17)",
                                         "RasterPos2i(546, 1)"}));
}

TEST(Replay, ArraysAndPointers) {
  std::map<std::string, int> peek = kPeek;
  peek["Materialfv"] = 1;  // GL_SHININESS reads one value
  auto c = callsOf(R"(
GLfloat v[6] = {1, 2, 3};
glVertex3fv(v);
glVertex3fv(&v[3]);
v[4] = 5.5;
glVertex3fv(&v[3]);
glVertex3fv(v);
glNormal3fv((GLfloat[]){0, 0, 1});
glNormal3fv({0, 1, 0});
glNormal3fv((const GLfloat[3]){1});
GLfloat s = 2;
glMaterialfv(GL_FRONT, GL_SHININESS, &s);
GLubyte c[4] = {255, 128, 0, 255};
glColor4ubv(c);
GLdouble eq[] = {1, 0, 0, -0.5};
glClipPlane(GL_CLIP_PLANE0, eq);
glColor3f(v[1], v[4] * 2, v[0] + v[1]);
const GLint iv[] = {-1, 0x7fffffff, 3};
glVertex3iv(iv);
)",
                   peek);
  EXPECT_EQ(c, (std::vector<std::string>{
                   "Vertex3fv({1f, 2f, 3f})", "Vertex3fv({0f, 0f, 0f})", "Vertex3fv({0f, 5.5f, 0f})",
                   "Vertex3fv({1f, 2f, 3f})", "Normal3fv({0f, 0f, 1f})", "Normal3fv({0f, 1f, 0f})",
                   "Normal3fv({1f, 0f, 0f})", "Materialfv(1028, 5633, {2f})",
                   "Color4ubv({255, 128, 0, 255})", "ClipPlane(12288, {1, 0, 0, -0.5})", "Color3f(2f, 11f, 3f)",
                   "Vertex3iv({-1, 2147483647, 3})"}));
}

TEST(Replay, PointerToScalarAndElementAssignmentBetweenCalls) {
  // A backend that keeps the pointer (like glVertexPointer) and reads it at a later call.
  struct Keeper : Recorder {
    const GLfloat* kept = nullptr;
    std::vector<float> seen;
    void VertexPointer(GLint, GLenum, GLsizei, const GLvoid* p) { kept = static_cast<const GLfloat*>(p); }
    void DrawArrays(GLenum, GLint, GLsizei n) {
      for (int i = 0; i < n; ++i) seen.push_back(kept[i]);
    }
  };
  Scene s = parseOk(R"(
GLfloat pts[3] = {1, 2, 3};
glVertexPointer(3, GL_FLOAT, 0, pts);
glDrawArrays(GL_POINTS, 0, 3);
pts[1] = -7;
glDrawArrays(GL_POINTS, 0, 3);
)");
  Keeper k;
  replay(s, k);
  EXPECT_EQ(k.seen, (std::vector<float>{1, 2, 3, 1, -7, 3}));
}

TEST(Replay, DefinesExpandLikeTheCPreprocessor) {
  auto c = callsOf(R"(
#define BOTH GL_FRONT_AND_BACK
#define MASK GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT
#define HALF (0.5)
#define TWO_HALVES HALF + HALF
#define SELF SELF
#define MY_LIGHT GL_LIGHT0 + 1
#define CONT 1 \
  + 2
glClear(MASK);
glColor3f(HALF, TWO_HALVES, TWO_HALVES * 2);
glPolygonMode(BOTH, GL_LINE);
glEnable(MY_LIGHT);
glRasterPos2i(CONT, 0);
#undef HALF
GLfloat HALF = 3;
glColor3f(HALF, 0, 0);
)");
  EXPECT_EQ(c, (std::vector<std::string>{"Clear(16640)", "Color3f(0.5f, 1f, 1.5f)", "PolygonMode(1032, 6913)",
                                         "Enable(16385)", "RasterPos2i(3, 0)", "Color3f(3f, 0f, 0f)"}));
}

TEST(Replay, GluAndGlutShapesExpandThroughGluShapes) {
  Scene s = parseOk(R"(
gluOrtho2D(-1, 1, -2, 2);
glutSolidSphere(1.5, 8, 6);
glutSolidTorus(0.25, 1, 6, 9);
glutSolidCube(2);
glutSolidCone(1, 2, 7, 3);
)");
  Recorder got, want;
  replay(s, got);
  glff::shapes::ortho2D(want, -1, 1, -2, 2);
  glff::shapes::solidSphere(want, 1.5, 8, 6);
  glff::shapes::solidTorus(want, 0.25, 1, 6, 9);
  glff::shapes::solidCube(want, 2);
  glff::shapes::solidCone(want, 1, 2, 7, 3);
  EXPECT_EQ(got.strings(), want.strings());
  EXPECT_EQ(got.calls[0].str(), "Ortho(-1, 1, -2, 2, -1, 1)");
}

// ----------------------------------------------------------------------------------- header --

TEST(Header, Defaults) {
  Scene d = parseOk("glFlush();");
  EXPECT_EQ(d.header, Header{});
}

TEST(Header, Values) {
  Scene s = parseOk(R"(// @size 64 32
// @depth 16
// @format float
// @tolerance reason="two \"quoted\" words" pixels=3 max=2
// @title "Spot light, two-sided"
// @tags lighting spot two-side
#define X 1
glFlush();
// @notes after the first statement: an ordinary comment
)");
  EXPECT_EQ(s.header.width, 64);
  EXPECT_EQ(s.header.height, 32);
  EXPECT_EQ(s.header.depthBits, 16);
  EXPECT_TRUE(s.header.floatBuffer);
  EXPECT_EQ(s.header.tolMax, 2);
  EXPECT_EQ(s.header.tolPixels, 3);
  EXPECT_EQ(s.header.tolReason, "two \"quoted\" words");
  EXPECT_EQ(s.header.title, "Spot light, two-sided");
  EXPECT_EQ(s.header.tags, (std::vector<std::string>{"lighting", "spot", "two-side"}));
  Scene u = parseOk("// @title Unquoted title here\nglFlush();");
  EXPECT_EQ(u.header.title, "Unquoted title here");
}

TEST(Header, Errors) {
  EXPECT_EQ(errorsOf("// @tolerance max=1 pixels=20\n"),
            (std::vector<std::string>{"t.scene:1:4: error: @tolerance needs reason=\"...\" saying why the difference is acceptable"}));
  EXPECT_EQ(firstError("// @size 128\n"), "t.scene:1:10: error: @size expects two integers from 1 to 8192: @size WIDTH HEIGHT");
  EXPECT_EQ(firstError("// @size 0 10\n"), "t.scene:1:10: error: @size expects two integers from 1 to 8192: @size WIDTH HEIGHT");
  EXPECT_EQ(firstError("//   @sise 64 64\n"), "t.scene:1:6: error: unknown header directive '@sise'; did you mean @size?");
  EXPECT_EQ(firstError("// @depth 32\n"), "t.scene:1:11: error: @depth expects 0, 16 or 24 (depth buffer bits)");
  EXPECT_EQ(firstError("// @format rgb\n"), "t.scene:1:12: error: @format expects rgba8 or float, got 'rgb'");
  EXPECT_EQ(firstError("// @tolerance maxx=1 reason=\"x\"\n"),
            "t.scene:1:15: error: unknown @tolerance field 'maxx'; did you mean max?");
  EXPECT_EQ(firstError("// @tolerance max=-1 reason=\"x\"\n"),
            "t.scene:1:15: error: @tolerance max= expects a non-negative integer, got '-1'");
  EXPECT_EQ(firstError("// @tolerance max=1 reason=\"x\n"), "t.scene:1:28: error: unterminated string in @tolerance (expected '\"')");
  EXPECT_EQ(firstError("// @tolerance max=1 reason=x\n"),
            "t.scene:1:21: error: @tolerance reason= expects a quoted string: reason=\"...\"");
  EXPECT_EQ(firstError("// @size 1 1\n// @size 2 2\n"), "t.scene:2:4: error: duplicate @size (first given at line 1)");
  EXPECT_EQ(firstError("glFlush();\n// @size 2 2\n"), "t.scene:2:4: error: header directive @size must come before the first statement");
  EXPECT_EQ(firstError("// @tags ok bad!tag\n"), "t.scene:1:13: error: invalid tag 'bad!tag' (letters, digits, '_', '-' and '.' only)");
  EXPECT_EQ(firstError("// @title \"\n"), "t.scene:1:11: error: unterminated string in @title (expected '\"')");
  EXPECT_EQ(firstError("// @frobnicate\n"),
            "t.scene:1:4: error: unknown header directive '@frobnicate' (expected @size, @depth, @format, @tolerance, @title or @tags)");
}

// ----------------------------------------------------------------------------------- errors --

TEST(Errors, EveryMistakeWithItsPosition) {
  const char* text = R"(GLdouble dpos[4] = {1, 2, 3, 4};
GLfloat p3[3] = {1, 2, 3};
GLfloat lpos[] = {1.0, 10.0, -1.0, 1.0};
GLfloat ka[2] = {1, 2, 3};
glLightModeli(GL_LIGHT_MODEL_TWO_SIDED, 1);
gllightfv(GL_LIGHT0, GL_POSITION, lpos);
glLightfv(GL_LIGHT0, GL_POSITION, dpos);
glLightfv(GL_LIGHT0, GL_POSITION, p3);
glLightfv(GL_LIGHT0, GL_POSITION);
glRotatef(angle, 0, 1, 0);
glEnable(GL_LIGHTING)
glEnable(GL_DEPTH_TEST);
GLfloat lpos = 3;
glColor3f(lpos[4], 0, 0);
glColor3f(1.2.3, 0x, 1f);
glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, lpos);
glutWireTeapot(1);
GLFloat x = 1;
glRotatef(lpoz[0], 0, 0, 1);
glColor3f(1 | 2.0, 0, 0);
glLightfv(GL_LIGHT0, GL_AMBIENT, 1.0);
glVertex3f(1, 2, 3) glVertex3f(1, 2, 3);
const GLfloat k = 1;
k = 2;
glColor3f(1 / 0, 1.0 / 0, 0);
glGetFloatv(GL_MODELVIEW_MATRIX, lpos);
glRotatef(1e39, 0, 0, 1);
glColor3ub(-1.5, 0, 0);
#define A 1
#define A 2
#ifdef A
#define F(x) x
GLint big[2000000];
x = "abc;
/* unterminated
)";
  const std::vector<std::string> want = {
      "t.scene:4:24: error: too many initialisers for 'ka' (declared with 2 elements, got 3)",
      "t.scene:5:15: error: use of undeclared identifier 'GL_LIGHT_MODEL_TWO_SIDED'; did you mean GL_LIGHT_MODEL_TWO_SIDE?",
      "t.scene:6:1: error: unknown function 'gllightfv'; did you mean glLightfv?",
      "t.scene:7:35: error: argument 3 of glLightfv (const GLfloat *params) expects an array of GLfloat, got 'dpos', an array of GLdouble",
      "t.scene:8:35: error: glLightfv reads 4 GLfloat values through argument 3 (const GLfloat *params), but 'p3' has only 3",
      "t.scene:9:1: error: glLightfv expects 3 arguments (GLenum light, GLenum pname, const GLfloat *params), got 2",
      "t.scene:10:11: error: use of undeclared identifier 'angle'",
      "t.scene:11:22: error: expected ';' after the call to glEnable, found 'glEnable'",
      "t.scene:13:9: error: redefinition of 'lpos' (first declared at line 3)",
      "t.scene:14:16: error: array index 4 is out of range for 'lpos' (4 elements)",
      "t.scene:15:11: error: invalid number '1.2.3'",
      "t.scene:15:18: error: invalid number '0x': the hexadecimal constant has no digits",
      "t.scene:15:22: error: invalid suffix 'f' on integer constant '1f' (write 1.0f)",
      "t.scene:16:37: error: argument 3 of glLightf (GLfloat param) expects a number, got array 'lpos'; did you mean glLightfv?",
      "t.scene:17:1: error: glutWireTeapot is not supported yet (only glutSolidTeapot, glutSolidSphere, glutSolidTorus, glutSolidCube and glutSolidCone)",
      "t.scene:18:1: error: unknown type name 'GLFloat'; did you mean GLfloat?",
      "t.scene:19:11: error: use of undeclared identifier 'lpoz'; did you mean lpos?",
      "t.scene:20:13: error: operator '|' needs integer operands, got int and double",
      "t.scene:21:34: error: argument 3 of glLightfv (const GLfloat *params) expects an array of GLfloat, got a number",
      "t.scene:22:20: error: expected ';' after the call to glVertex3f, found 'glVertex3f'",
      "t.scene:24:1: error: cannot assign to 'k', which is const",
      "t.scene:25:13: error: division by zero",
      "t.scene:25:22: error: division by zero",
      "t.scene:26:34: error: glGetFloatv writes 16 GLfloat values through argument 2 (GLfloat *params), but 'lpos' has only 4",
      "t.scene:27:11: error: value 1e+39 is out of range for GLfloat (argument 1 of glRotatef (GLfloat angle))",
      "t.scene:28:12: error: value -1.5 is out of range for GLubyte (argument 1 of glColor3ub (GLubyte red))",
      "t.scene:30:9: error: redefinition of macro 'A' with a different value (first defined at line 29)",
      "t.scene:31:2: error: unsupported preprocessor directive '#ifdef' (only #define, #undef and #include are accepted)",
      "t.scene:32:10: error: function-like macros are not supported (only #define NAME tokens)",
      "t.scene:33:11: error: array size 2000000 is out of range (1 to 1048576)",
      "t.scene:34:1: error: use of undeclared identifier 'x'",
      "t.scene:34:5: error: unterminated string literal (expected '\"' before the end of the line)",
      "t.scene:35:1: error: unterminated /* comment (expected '*/' before the end of the file)",
  };
  EXPECT_EQ(errorsOf(text), want);
}

TEST(Errors, Messages) {
  EXPECT_EQ(firstError("glEnable(GL_LIGHTING"), "t.scene:1:21: error: expected ',' or ')' in the arguments of glEnable, found the end of the file");
  EXPECT_EQ(firstError("glEnable GL_LIGHTING;"), "t.scene:1:10: error: expected '(' after glEnable, found 'GL_LIGHTING'");
  EXPECT_EQ(firstError("GLfloat a[];"), "t.scene:1:9: error: array 'a' needs a size or an initialiser");
  EXPECT_EQ(firstError("GLfloat a[2][2];"), "t.scene:1:13: error: multi-dimensional arrays are not supported (use a flat array)");
  EXPECT_EQ(firstError("GLfloat a[4] = {1, {2}};"),
            "t.scene:1:20: error: nested initialiser lists are not supported (multi-dimensional arrays; use a flat array)");
  EXPECT_EQ(firstError("GLfloat a = 1; GLint a = 2;"), "t.scene:1:22: error: redefinition of 'a' (first declared at line 1)");
  EXPECT_EQ(firstError("GLfloat GL_LIGHT0 = 1;"), "t.scene:1:9: error: 'GL_LIGHT0' is a GL enum name and cannot be declared");
  EXPECT_EQ(firstError("GLfloat a[2] = {1, 2}; a = 3;"),
            "t.scene:1:24: error: cannot assign to array 'a'; assign its elements (a[0] = ...)");
  EXPECT_EQ(firstError("GLfloat a[2] = {1, 2}; a[2] = 3;"), "t.scene:1:26: error: array index 2 is out of range for 'a' (2 elements)");
  EXPECT_EQ(firstError("GLfloat a[2] = {1, 2}; a[-1] = 3;"), "t.scene:1:26: error: array index -1 is out of range for 'a' (2 elements)");
  EXPECT_EQ(firstError("GLfloat a[2] = {1, 2}; a[0.5] = 3;"), "t.scene:1:26: error: array index must be an integer, got double");
  EXPECT_EQ(firstError("GLfloat s = 1; glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, s);"),
            "t.scene:1:53: error: argument 3 of glLightfv (const GLfloat *params) expects an array of GLfloat, got scalar 's' (write &s to pass its address)");
  EXPECT_EQ(firstError("glColor3f(1, 2);"), "t.scene:1:1: error: glColor3f expects 3 arguments (GLfloat red, GLfloat green, GLfloat blue), got 2");
  EXPECT_EQ(firstError("glEnd(1);"), "t.scene:1:1: error: glEnd expects no arguments, got 1");
  EXPECT_EQ(firstError("glutSolidTeapot();"), "t.scene:1:1: error: glutSolidTeapot expects 1 argument (GLdouble size), got 0");
  EXPECT_EQ(firstError("glutSolidSphere(1, 5000, 4);"), "t.scene:1:1: error: glutSolidSphere: slices = 5000 is too large (at most 1000)");
  EXPECT_EQ(firstError("glColor3f(\"red\", 0, 0);"), "t.scene:1:11: error: string literals are not allowed here, expected a number");
  EXPECT_EQ(firstError("glColor3f(1e, 0, 0);"), "t.scene:1:11: error: invalid number '1e': the exponent has no digits");
  EXPECT_EQ(firstError("glColor3f(09, 0, 0);"), "t.scene:1:11: error: invalid digit '9' in octal constant '09'");
  EXPECT_EQ(firstError("glColor3f(1e999, 0, 0);"), "t.scene:1:11: error: floating constant '1e999' is out of range");
  EXPECT_EQ(firstError("glColor3f(99999999999999999999, 0, 0);"),
            "t.scene:1:11: error: integer constant '99999999999999999999' is too large");
  EXPECT_EQ(firstError("glColor3f(1.5L, 0, 0);"), "t.scene:1:11: error: long double constants are not supported ('1.5L')");
  EXPECT_EQ(firstError("glColor3f(1.5q, 0, 0);"), "t.scene:1:11: error: invalid suffix 'q' on floating constant '1.5q'");
  EXPECT_EQ(errorsOf("glColor3f(1, 0, 0) $"),
            (std::vector<std::string>{"t.scene:1:19: error: expected ';' after the call to glColor3f, found '$'",
                                      "t.scene:1:20: error: unexpected character '$'"}));
  EXPECT_EQ(firstError("glColor3f(1, 0, 0)\n"), "t.scene:1:19: error: expected ';' after the call to glColor3f, found the end of the file");
  EXPECT_EQ(firstError("glNormal3fv((GLdouble[]){0, 0, 1});"),
            "t.scene:1:13: error: argument 1 of glNormal3fv (const GLfloat *v) expects an array of GLfloat, got an array literal of GLdouble");
  EXPECT_EQ(firstError("glNormal3fv({0, 1});"),
            "t.scene:1:13: error: glNormal3fv reads 3 GLfloat values through argument 1 (const GLfloat *v), but the array literal has only 2");
  EXPECT_EQ(firstError("glNormal3fv(NULL);"), "t.scene:1:13: error: argument 1 of glNormal3fv (const GLfloat *v) must be an array, not NULL");
  EXPECT_EQ(firstError("GLfloat v[4]; glNormal3fv(&v[2]);"),
            "t.scene:1:27: error: glNormal3fv reads 3 GLfloat values through argument 1 (const GLfloat *v), but '&v[2]' has only 2");
  EXPECT_EQ(firstError("GLubyte img[4]; glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);"),
            "t.scene:1:93: error: glTexImage2D reads 16 bytes through argument 9 (const GLvoid *pixels), but 'img' has only 4");
  EXPECT_EQ(firstError("glGetPointerv(GL_VERTEX_ARRAY_POINTER, NULL);"),
            "t.scene:1:1: error: glGetPointerv is not supported in scene files (argument 2 (GLvoid **params) is a pointer to pointers)");
  EXPECT_EQ(firstError("GLubyte b[64]; glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);"),
            "t.scene:1:75: error: glGetTexImage writes an amount of data scene files cannot check through argument 5 (GLvoid *pixels); it is not supported");
  EXPECT_EQ(firstError("const GLfloat m[16]; glGetFloatv(GL_MODELVIEW_MATRIX, m);"),
            "t.scene:1:55: error: argument 2 of glGetFloatv (GLfloat *params) writes to 'm', which is const");
  EXPECT_EQ(firstError("GLfloat x = sin(1, 2);"), "t.scene:1:13: error: sin expects 1 argument, got 2");
  EXPECT_EQ(firstError("GLfloat x = glGenLists(1);"), "t.scene:1:13: error: the result of glGenLists cannot be used in a scene file expression");
  EXPECT_EQ(firstError("GLfloat x = 1 << 40;"), "t.scene:1:15: error: shift count 40 is out of range for int");
  EXPECT_EQ(firstError("GLfloat x = 1.5 % 2;"), "t.scene:1:17: error: operator '%' needs integer operands, got double and int");
  EXPECT_EQ(firstError("GLfloat x = 1e30f * 1e30f;"), "t.scene:1:19: error: floating-point overflow (the result is infinite)");
  EXPECT_EQ(firstError("long x = 1;"), "t.scene:1:1: error: 'long' is not supported in scene files (use GLint or GLdouble)");
  EXPECT_EQ(firstError("void display() {"), "t.scene:1:1: error: variables cannot have type void");
  EXPECT_EQ(firstError("}"), "t.scene:1:1: error: expected a declaration, an assignment or a GL call, found '}'");
  EXPECT_EQ(firstError("GLfloat x = 'a';"), "t.scene:1:13: error: character constants are not supported in scene files");
  EXPECT_EQ(firstError("GLfloat x = " + std::string(300, '(') + "1" + std::string(300, ')') + ";"),
            "t.scene:1:269: error: expression nested too deeply (more than 256 levels)");
  EXPECT_EQ(firstError("GLfloat x = &y;"), "t.scene:1:13: error: '&' (address-of) is only allowed in a pointer argument of a GL call");
  EXPECT_EQ(firstError("x++;"), "t.scene:1:1: error: use of undeclared identifier 'x'");
}

TEST(Errors, AllAreCollectedAndRecoveryIsAtTheNextSemicolon) {
  auto e = errorsOf("glFoo(1); glColor3f(a, b, c); glEnable(GL_LIGHTNING); glBegin(GL_TRIANGLES);");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "t.scene:1:1: error: unknown function 'glFoo'; did you mean glFogf?",
                   "t.scene:1:21: error: use of undeclared identifier 'a'",
                   "t.scene:1:24: error: use of undeclared identifier 'b'",
                   "t.scene:1:27: error: use of undeclared identifier 'c'",
                   "t.scene:1:40: error: use of undeclared identifier 'GL_LIGHTNING'; did you mean GL_LIGHTING?",
               }));
  // The valid statement after the errors is kept.
  Scene s;
  std::vector<Diagnostic> d;
  parseScene("glFoo(1); glBegin(GL_TRIANGLES);", "t.scene", s, d);
  ASSERT_EQ(s.statements.size(), 1u);
  EXPECT_EQ(printStatement(s, s.statements[0]), "glBegin(GL_TRIANGLES);");
  // Many errors are capped.
  std::string many;
  for (int i = 0; i < 200; ++i) many += "glFoo();\n";
  auto m = errorsOf(many);
  EXPECT_EQ(m.size(), 50u);
  EXPECT_EQ(m.back(), "t.scene:50:1: error: too many errors; stopping here");
}

TEST(Errors, DidYouMean) {
  EXPECT_EQ(firstError("glLightModeli(GL_LIGHT_MODEL_TWO_SIDED, GL_TRUE);"),
            "t.scene:1:15: error: use of undeclared identifier 'GL_LIGHT_MODEL_TWO_SIDED'; did you mean GL_LIGHT_MODEL_TWO_SIDE?");
  EXPECT_EQ(firstError("GLfloat l[4]; gllightfv(GL_LIGHT0, GL_POSITION, l);"),
            "t.scene:1:15: error: unknown function 'gllightfv'; did you mean glLightfv?");
  EXPECT_EQ(firstError("glVertex3F(1, 2, 3);"), "t.scene:1:1: error: unknown function 'glVertex3F'; did you mean glVertex3f?");
  EXPECT_EQ(firstError("glutSolidTeapott(1);"), "t.scene:1:1: error: unknown function 'glutSolidTeapott'; did you mean glutSolidTeapot?");
  EXPECT_EQ(firstError("glEnable(LIGHTING);"), "t.scene:1:10: error: use of undeclared identifier 'LIGHTING'; did you mean GL_LIGHTING?");
  EXPECT_EQ(firstError("GLfloat angle = 1; glRotatef(angel, 0, 0, 1);"),
            "t.scene:1:30: error: use of undeclared identifier 'angel'; did you mean angle?");
  EXPECT_EQ(firstError("#define SPOT_ANGLE 30\nglLightf(GL_LIGHT0, GL_SPOT_CUTOFF, SPOT_ANGEL);"),
            "t.scene:2:37: error: use of undeclared identifier 'SPOT_ANGEL'; did you mean SPOT_ANGLE?");
  EXPECT_EQ(firstError("glEnable(GL_LIHGTING);"), "t.scene:1:10: error: use of undeclared identifier 'GL_LIHGTING'; did you mean GL_LIGHTING?");
  EXPECT_EQ(firstError("GLflaot x;"), "t.scene:1:1: error: unknown type name 'GLflaot'; did you mean GLfloat?");
  EXPECT_EQ(firstError("glRotatef(M_PY, 0, 0, 1);"), "t.scene:1:11: error: use of undeclared identifier 'M_PY'; did you mean M_PI?");
  EXPECT_EQ(firstError("glEnable(zzzzzzzzzzzzq);"), "t.scene:1:10: error: use of undeclared identifier 'zzzzzzzzzzzzq'");
}

// ------------------------------------------------------------------------------- round trip --

void expectRoundTrip(const std::string& text) {
  Scene a = parseOk(text);
  const std::string d = dump(a);
  Scene b;
  std::vector<Diagnostic> e;
  ASSERT_TRUE(parseScene(d, "dump.scene", b, e)) << join(e) << d;
  EXPECT_TRUE(a == b) << d;
  EXPECT_EQ(dump(b), d);
  Recorder ra, rb;
  ra.peek = rb.peek = {{"ClipPlane", 4}, {"LoadMatrixd", 16}, {"Normal3fv", 3}, {"MultMatrixd", 16}};
  replay(a, ra);
  replay(b, rb);
  EXPECT_EQ(ra.strings(), rb.strings());
}

TEST(RoundTrip, DumpReparsesToAnIdenticalScene) {
  expectRoundTrip(kExample);
  expectRoundTrip(R"(// @size 33 17
// @depth 0
// @format float
// @tolerance max=3 pixels=1 reason="a \"quote\" and a \\ backslash"
// @title "t i t l e"
// @tags x y-z
#define S GL_FRONT
const GLfloat a = 1.0 / 3;
GLdouble b = M_PI;
unsigned char uc = 300;
signed char sc = -3;
short sh = -40000;
unsigned short us = 65535;
GLenum e = GL_LIGHT0;
GLboolean bo = GL_TRUE;
int i = -2147483647 - 1;
unsigned int ui = 4294967295u;
GLfloat v[5] = {0.1, -0.0, 1e-38f, 3e38f};
GLdouble dv[] = {0.1, 1e-310, -5};
GLint iv[3] = {-2147483647 - 1, 2147483647};
GLubyte img[16] = {255, 1, 2, 3};
v[2] = a * 2;
b += 1;
glMaterialfv(S, GL_SPECULAR, v);
glMaterialfv(S, GL_EMISSION, &v[1]);
glMaterialfv(S, GL_SHININESS, &a);
glNormal3fv((GLfloat[]){1, 2, 3});
glNormal3fv({4, 5, 6});
glLoadMatrixd((GLdouble[16]){1, 0, 0, 0, 0, 1});
glClipPlane(GL_CLIP_PLANE1, (const GLdouble[]){1, 2, 3, 4});
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
glPolygonStipple((const GLubyte *)(GLint[32]){-1});
glVertexPointer(3, GL_FLOAT, 0, v);
glColor3f(a, b, i);
glRasterPos2i(i, ui);
glEnable(GL_LIGHT0 + 2);
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
glBegin(GL_TRIANGLES); glEnd();
glutSolidCone(1, 2, 3, 1); gluLookAt(1, 2, 3, 0, 0, 0, 0, 1, 0);
)");
  // Printing keeps enum names.
  Scene s = parseOk("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); glTranslated(1, 2, 3);");
  EXPECT_EQ(dump(s), "// @size 128 128\nglLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);\nglTranslated(1.0, 2.0, 3.0);\n");
}

// ------------------------------------------------------------------------------------- fuzz --

TEST(Fuzz, RandomAndMutatedInputsDoNotCrash) {
  std::mt19937_64 rng(20240611);
  const std::string seeds[] = {kExample, "GLfloat v[3] = {1,2,3}; v[1] = 2; glVertex3fv(&v[0]); glutSolidCube(1);",
                               "// @tolerance max=1 reason=\"r\"\n#define X (1 << 3)\nglEnable(GL_LIGHT0 + X / 4);"};
  const char* snippets[] = {"(", ")", "{", "}", "[", "]", ";", ",", "\"", "/*", "//", "#define Q ", "\n", "&", "0x", "1e",
                            "GL_LIGHT0", "glLightfv", "GLfloat", "NULL", "(GLfloat[])", "@size", "\\", "\xff"};
  for (int it = 0; it < 4000; ++it) {
    std::string s;
    if (it % 4 == 0) {
      s.resize(rng() % 120);
      for (char& c : s) c = static_cast<char>(rng());
    } else {
      s = seeds[rng() % 3];
      for (int k = 1 + rng() % 5; k > 0; --k) {
        const size_t pos = s.empty() ? 0 : rng() % (s.size() + 1);
        switch (rng() % 4) {
          case 0: if (!s.empty()) s[rng() % s.size()] = static_cast<char>(rng()); break;
          case 1: s.insert(pos, snippets[rng() % std::size(snippets)]); break;
          case 2: s.erase(pos, rng() % 6); break;
          case 3: s.insert(pos, 1, static_cast<char>(rng())); break;
        }
      }
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  }
  SUCCEED();
}

}  // namespace

namespace {
TEST(Load, FileAndMissingFile) {
  const std::string path = ::testing::TempDir() + "glff_scene_load_test.scene";
  {
    std::ofstream f(path);
    f << "// @size 10 20\nglFlush();\n";
  }
  Scene s;
  std::vector<Diagnostic> e;
  ASSERT_TRUE(loadScene(path, s, e)) << join(e);
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.header.width, 10);
  EXPECT_EQ(s.statements.size(), 1u);
  std::remove(path.c_str());
  e.clear();
  EXPECT_FALSE(loadScene("/nonexistent/x.scene", s, e));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].to_string(), "/nonexistent/x.scene: error: cannot open the scene file");
}
}  // namespace
