// Display lists without Mesa: what the GL 1.5 specification (section 5.4) says of names, modes,
// errors, deferred execution and nesting. The images are checked against llvmpipe by the scenes in
// conformance/scenes/lists and by the API differential test.
#include <gtest/gtest.h>

#include <cmath>

#include <glff/context.h>

namespace glff {
namespace {

constexpr GLenum kNoError = GL_NO_ERROR;

GLint getInt(Context& gl, GLenum pname) {
  GLint v = -1;
  gl.GetIntegerv(pname, &v);
  return v;
}

TEST(DisplayList, NamesAreReservedConsecutivelyAndDeleted) {
  Context gl;
  EXPECT_EQ(gl.GenLists(0), 0u);
  const GLuint a = gl.GenLists(3);
  EXPECT_EQ(a, 1u);
  EXPECT_TRUE(gl.IsList(a) && gl.IsList(a + 2));
  EXPECT_FALSE(gl.IsList(a + 3));
  EXPECT_FALSE(gl.IsList(0));
  EXPECT_EQ(gl.GenLists(2), 4u);  // above the largest name used, even after deleting
  gl.DeleteLists(a, 3);
  EXPECT_FALSE(gl.IsList(a + 1));
  EXPECT_EQ(gl.GenLists(1), 6u);
  EXPECT_EQ(gl.GenLists(-1), 0u);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.DeleteLists(1, -1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.DeleteLists(1, 0x7fffffff);  // a huge range is fine and quick
  EXPECT_FALSE(gl.IsList(6));
  EXPECT_EQ(gl.GetError(), kNoError);
}

TEST(DisplayList, AbsurdRangesCostNothing) {
  Context gl;
  const GLuint a = gl.GenLists(0x7fffffff);  // two billion reserved names
  EXPECT_EQ(a, 1u);
  EXPECT_TRUE(gl.IsList(0x7fffffff));
  EXPECT_FALSE(gl.IsList(0x80000000u));
  gl.DeleteLists(100, 0x7ffff000);
  EXPECT_TRUE(gl.IsList(99));
  EXPECT_FALSE(gl.IsList(100));
  EXPECT_TRUE(gl.IsList(0x7fffffff));
  // No room above the largest name: the first free block of that size, searched from 1.
  EXPECT_EQ(gl.GenLists(0x7fffffff), 0x80000000u);
  EXPECT_EQ(gl.GenLists(200), 100u);
  EXPECT_EQ(gl.GetError(), kNoError);
}

// Found by the libFuzzer run in CI: glDrawArrays compiled with two billion elements and no array
// enabled looped over every empty element (past libFuzzer's 20 s), and with a vertex array it
// would have built a list of that many vertices. Both now cost nothing; a hang here means the
// loop is back (CTest's timeout fails the test).
TEST(DisplayList, AbsurdDrawCountsCompileNothing) {
  Context gl;
  const GLuint list = gl.GenLists(1);
  gl.NewList(list, GL_COMPILE);
  gl.DrawArrays(GL_POINTS, 0, 0x7fffffff);  // no array enabled: every element is empty
  const float v[3] = {0, 0, 0};
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, 0, v);
  gl.DrawArrays(GL_POINTS, 0, (1 << 24) + 1);  // above the draw limit: skipped with a warning
  gl.EndList();
  EXPECT_EQ(gl.GetError(), kNoError);
  gl.CallList(list);
  EXPECT_EQ(gl.GetError(), kNoError);
}

TEST(DisplayList, NewListAndEndListErrors) {
  Context gl;
  gl.NewList(0, GL_COMPILE);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.NewList(1, GL_FRONT);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.EndList();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.NewList(1, GL_COMPILE);
  EXPECT_EQ(getInt(gl, GL_LIST_INDEX), 1);
  EXPECT_EQ(getInt(gl, GL_LIST_MODE), GL_COMPILE);
  gl.NewList(2, GL_COMPILE);  // no nesting
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.EndList();
  EXPECT_EQ(gl.GetError(), kNoError);
  EXPECT_EQ(getInt(gl, GL_LIST_INDEX), 0);
  EXPECT_TRUE(gl.IsList(1));
  EXPECT_FALSE(gl.IsList(2));
  gl.Begin(GL_TRIANGLES);
  gl.NewList(3, GL_COMPILE);
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_FALSE(gl.IsList(3));
  EXPECT_EQ(getInt(gl, GL_MAX_LIST_NESTING), 64);
}

TEST(DisplayList, CompileOnlyDefersStateAndErrorsToCallList) {
  Context gl;
  gl.NewList(1, GL_COMPILE);
  gl.Enable(GL_LIGHTING);
  gl.Enable(0x1234);  // its GL_INVALID_ENUM belongs to the list's execution
  gl.Color3f(0.25f, 0.5f, 0.75f);
  gl.MatrixMode(GL_PROJECTION);
  gl.EndList();
  EXPECT_EQ(gl.GetError(), kNoError);
  EXPECT_FALSE(gl.IsEnabled(GL_LIGHTING));
  GLfloat c[4];
  gl.GetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(getInt(gl, GL_MATRIX_MODE), GL_MODELVIEW);
  gl.CallList(1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_TRUE(gl.IsEnabled(GL_LIGHTING));
  gl.GetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[1], 0.5f);
  EXPECT_EQ(getInt(gl, GL_MATRIX_MODE), GL_PROJECTION);
}

TEST(DisplayList, CompileAndExecuteRunsNowAndLater) {
  Context gl;
  gl.NewList(5, GL_COMPILE_AND_EXECUTE);
  gl.Translatef(1, 0, 0);
  gl.EndList();
  gl.CallList(5);
  GLfloat m[16];
  gl.GetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 2.0f);
}

TEST(DisplayList, CommandsNotCompiledRunImmediately) {
  Context gl;
  gl.NewList(1, GL_COMPILE);
  EXPECT_EQ(gl.GenLists(1), 1u);  // not compiled; the name being compiled is stored at glEndList
  gl.EnableClientState(GL_VERTEX_ARRAY);
  EXPECT_TRUE(gl.IsEnabled(GL_VERTEX_ARRAY));
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 2);
  EXPECT_EQ(getInt(gl, GL_UNPACK_ALIGNMENT), 2);
  gl.EndList();
}

TEST(DisplayList, PointerArgumentsAreCopiedAtCompileTime) {
  Context gl;
  GLfloat amb[4] = {0.1f, 0.2f, 0.3f, 1.0f};
  GLfloat mat[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1};
  gl.NewList(1, GL_COMPILE);
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  gl.LoadMatrixf(mat);
  gl.EndList();
  amb[0] = 0.9f;
  mat[12] = 9;
  gl.CallList(1);
  GLfloat v[16];
  gl.GetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
  EXPECT_EQ(v[0], 0.1f);
  gl.GetFloatv(GL_MODELVIEW_MATRIX, v);
  EXPECT_EQ(v[12], 3.0f);
}

TEST(DisplayList, NestingStopsAtSixtyFourLevelsAndSelfCallsTerminate) {
  Context gl;
  gl.NewList(1, GL_COMPILE);
  gl.Translatef(1, 0, 0);
  gl.CallList(1);  // calls itself: 64 levels in all with the first (as Mesa 22.3 measured), then ignored
  gl.EndList();
  gl.CallList(1);
  GLfloat m[16];
  gl.GetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 64.0f);
  EXPECT_EQ(gl.GetError(), kNoError);
}

TEST(DisplayList, CallListsTypesAndBase) {
  Context gl;
  for (GLuint n = 1; n <= 3; ++n) {
    gl.NewList(n, GL_COMPILE);
    gl.Translatef(static_cast<float>(n), 0, 0);
    gl.EndList();
  }
  gl.ListBase(1);
  EXPECT_EQ(getInt(gl, GL_LIST_BASE), 1);
  const GLubyte two[] = {0, 1, 0, 0};  // GL_2_BYTES: names 1, 0 (+ base 1: lists 2 and 1)
  gl.CallLists(2, GL_2_BYTES, two);
  GLfloat m[16];
  gl.GetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 3.0f);
  const GLfloat f[] = {1.0f};
  gl.CallLists(1, GL_DOUBLE, f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  gl.CallLists(-1, GL_FLOAT, f);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.CallLists(1, GL_FLOAT, nullptr);  // nothing to do
  const GLfloat absurd[] = {-3.7e19f, 1e30f, NAN};
  gl.CallLists(3, GL_FLOAT, absurd);  // names outside int: (int) gives INT_MIN, no list there
  gl.CallList(0);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gl.PushAttrib(GL_LIST_BIT);
  gl.ListBase(7);
  gl.PopAttrib();
  EXPECT_EQ(getInt(gl, GL_LIST_BASE), 1);
}

TEST(DisplayList, StateCallInsideCompiledBeginEndIsAnErrorWhenCalled) {
  Context gl;
  gl.NewList(1, GL_COMPILE);
  gl.Begin(GL_TRIANGLES);
  gl.Enable(GL_LIGHTING);  // not allowed between glBegin and glEnd: recorded as the error
  gl.End();
  gl.EndList();
  EXPECT_EQ(gl.GetError(), kNoError);
  gl.CallList(1);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_FALSE(gl.IsEnabled(GL_LIGHTING));
}

TEST(DisplayList, CompileAndExecuteReportsCompileErrorsNow) {
  Context gl;
  const GLfloat p[4] = {0, 0, 1, 0};
  gl.NewList(1, GL_COMPILE_AND_EXECUTE);
  gl.Begin(GL_TRIANGLES);
  gl.Lightfv(GL_LIGHT0, GL_POSITION, p);  // save_Lightfv inside glBegin: _mesa_compile_error
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  gl.End();
  gl.EndList();
  EXPECT_EQ(gl.GetError(), kNoError);
}

}  // namespace
}  // namespace glff
