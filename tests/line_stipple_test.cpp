// Line stipple against GL 1.5 section 3.4.2 itself, without Mesa: the counter s starts at 0 for
// every separate line and for the first segment of a strip, goes up by one per fragment, and a
// fragment is drawn when bit floor(s / r) mod 16 of the pattern is set. For lines along a pixel
// row from centre to centre, llvmpipe's way (conformance/scenes/line-stipple) gives exactly these
// fragments, so the two can be checked against each other here.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <glff/context.h>

namespace glff {
namespace {

constexpr int kW = 40, kH = 3;

// The spec's rule for fragment s of a line.
bool specDraws(int s, int factor, GLushort pattern) {
  const int r = std::clamp(factor, 1, 256);
  return (pattern >> ((s / r) % 16)) & 1;
}

// Which pixels of row y are lit.
std::vector<bool> row(Context& gl, int y) {
  std::vector<GLubyte> px(kW * 4);
  gl.ReadPixels(0, y, kW, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  std::vector<bool> lit(kW);
  for (int x = 0; x < kW; ++x) lit[x] = px[4 * x] != 0;
  return lit;
}

void setUp(Context& gl) {
  gl.setFramebuffer(kW, kH, ColorStorage::Unorm8);
  gl.MatrixMode(GL_PROJECTION);
  gl.Ortho(0, kW, 0, kH, -1, 1);
  gl.Color3f(1, 1, 1);
}

class LineStippleRule : public ::testing::TestWithParam<std::pair<int, GLushort>> {};

TEST_P(LineStippleRule, StripCountsOnAndSeparateLinesRestart) {
  const auto [factor, pattern] = GetParam();
  Context gl;
  setUp(gl);
  gl.Enable(GL_LINE_STIPPLE);
  gl.LineStipple(factor, pattern);
  const float split = 17.5f;  // the break between the two pieces, at pixel 17's centre
  gl.Begin(GL_LINE_STRIP);    // row 0: one strip of two segments
  gl.Vertex2f(0.5f, 0.5f);
  gl.Vertex2f(split, 0.5f);
  gl.Vertex2f(kW + 0.5f, 0.5f);
  gl.End();
  gl.Begin(GL_LINES);  // row 2: the same two segments as separate lines
  gl.Vertex2f(0.5f, 2.5f);
  gl.Vertex2f(split, 2.5f);
  gl.Vertex2f(split, 2.5f);
  gl.Vertex2f(kW + 0.5f, 2.5f);
  gl.End();
  ASSERT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  const std::vector<bool> strip = row(gl, 0), lines = row(gl, 2);
  for (int x = 0; x < kW; ++x) {
    EXPECT_EQ(strip[x], specDraws(x, factor, pattern)) << "strip, pixel " << x;
    const int s = x < 17 ? x : x - 17;
    EXPECT_EQ(lines[x], specDraws(s, factor, pattern)) << "separate lines, pixel " << x;
  }
}

INSTANTIATE_TEST_SUITE_P(Patterns, LineStippleRule,
                         ::testing::Values(std::pair{1, GLushort{0x0f0f}}, std::pair{1, GLushort{0x5a3c}},
                                           std::pair{3, GLushort{0x00ff}}, std::pair{2, GLushort{0x8001}},
                                           std::pair{0, GLushort{0xaaaa}},      // factor clamped to 1
                                           std::pair{-4, GLushort{0x1248}},     // clamped to 1
                                           std::pair{300, GLushort{0x0001}},    // clamped to 256: all on
                                           std::pair{1, GLushort{0x0000}}));    // nothing drawn

TEST(LineStipple, AllOnesPatternAndDisabledDrawEveryFragment) {
  for (bool enabled : {true, false}) {
    Context gl;
    setUp(gl);
    if (enabled) gl.Enable(GL_LINE_STIPPLE);
    gl.LineStipple(1, enabled ? 0xffff : 0x0000);
    gl.Begin(GL_LINES);
    gl.Vertex2f(0.5f, 1.5f);
    gl.Vertex2f(kW + 0.5f, 1.5f);
    gl.End();
    for (bool lit : row(gl, 1)) EXPECT_TRUE(lit);
  }
}

TEST(LineStipple, StateQueriesAndClamping) {
  Context gl;
  GLint v[2] = {};
  gl.GetIntegerv(GL_LINE_STIPPLE_PATTERN, &v[0]);
  gl.GetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
  EXPECT_EQ(v[0], 0xffff);
  EXPECT_EQ(v[1], 1);
  EXPECT_FALSE(gl.IsEnabled(GL_LINE_STIPPLE));
  gl.LineStipple(1000, 0x1234);
  gl.GetIntegerv(GL_LINE_STIPPLE_PATTERN, &v[0]);
  gl.GetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
  EXPECT_EQ(v[0], 0x1234);
  EXPECT_EQ(v[1], 256);
  gl.PushAttrib(GL_LINE_BIT);
  gl.LineStipple(2, 0x00f0);
  gl.Enable(GL_LINE_STIPPLE);
  gl.PopAttrib();
  EXPECT_FALSE(gl.IsEnabled(GL_LINE_STIPPLE));
  gl.GetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
  EXPECT_EQ(v[1], 256);
  gl.Begin(GL_LINES);
  gl.LineStipple(3, 0x0003);
  gl.End();
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace glff
