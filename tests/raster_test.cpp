// Rasterization against independent rules: the fill convention (a fan of random triangles around a
// point covers every pixel of the area exactly once; shared edges through pixel centres), and
// coverage of axis-aligned shapes whose edges pass through pixel centres.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <glff/context.h>

#include "framebuffer.h"
#include "raster.h"

namespace glff {
namespace {

constexpr int kSize = 64;

struct Canvas {
  Context gl;
  Canvas() {
    gl.setFramebuffer(kSize, kSize, ColorStorage::Unorm8);
    gl.MatrixMode(GL_PROJECTION);
    gl.Ortho(0, kSize, 0, kSize, -1, 1);
    gl.MatrixMode(GL_MODELVIEW);
  }
  // Which pixels (GL coordinates, row 0 at the bottom) a triangle covers.
  std::vector<int> cover(const float* a, const float* b, const float* c) {
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Color3f(1, 1, 1);
    gl.Begin(GL_TRIANGLES);
    gl.Vertex2fv(a);
    gl.Vertex2fv(b);
    gl.Vertex2fv(c);
    gl.End();
    std::vector<uint8_t> px(kSize * kSize * 4);
    gl.readRGBA8(px.data(), true);
    std::vector<int> out(kSize * kSize);
    for (int i = 0; i < kSize * kSize; ++i) out[i] = px[i * 4] ? 1 : 0;
    return out;
  }
};

TEST(Raster, RandomFanCoversEveryPixelExactlyOnce) {
  // A fan around a random centre whose outer vertices lie far outside the viewport on a rough
  // circle: the triangles tile the whole framebuffer. With a correct fill convention the coverage
  // counts are all exactly 1, whatever the vertex positions (subpixel, on centres, on edges).
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    Canvas cv;
    const float centre[2] = {16 + 32 * u(rng), 16 + 32 * u(rng)};
    const int n = 7 + static_cast<int>(rng() % 10);
    std::vector<std::array<float, 2>> ring;
    for (int i = 0; i < n; ++i) {
      const float a = (i + 0.8f * u(rng)) * 2.0f * static_cast<float>(M_PI) / n;
      const float r = 100 + 20 * u(rng);
      ring.push_back({centre[0] + r * std::cos(a), centre[1] + r * std::sin(a)});
    }
    // Snap some vertices onto pixel centres and pixel corners, the fill rule's hard cases.
    ring[0] = {std::round(ring[0][0]) + 0.5f, std::round(ring[0][1]) + 0.5f};
    ring[1] = {std::round(ring[1][0]), std::round(ring[1][1])};
    std::vector<int> count(kSize * kSize, 0);
    for (int i = 0; i < n; ++i) {
      const auto& p = ring[i];
      const auto& q = ring[(i + 1) % n];
      const auto c = cv.cover(centre, p.data(), q.data());
      for (int k = 0; k < kSize * kSize; ++k) count[k] += c[k];
    }
    for (int k = 0; k < kSize * kSize; ++k)
      ASSERT_EQ(count[k], 1) << "seed " << seed << " pixel (" << k % kSize << ", " << k / kSize << ")";
  }
}

TEST(Raster, FanInsideTheViewportHasNoGapsOrOverlaps) {
  // Unclipped: a fan of radius ~20 around the middle. Pixel centres well inside the ring polygon
  // are covered exactly once, those well outside never, and none twice.
  for (unsigned seed : {11u, 12u, 13u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    Canvas cv;
    const float centre[2] = {30 + 4 * u(rng), 30 + 4 * u(rng)};
    const int n = 5 + static_cast<int>(rng() % 12);
    std::vector<std::array<float, 2>> ring;
    for (int i = 0; i < n; ++i) {
      const float a = (i + 0.8f * u(rng)) * 2.0f * static_cast<float>(M_PI) / n;
      const float r = 18 + 8 * u(rng);
      ring.push_back({centre[0] + r * std::cos(a), centre[1] + r * std::sin(a)});
    }
    ring[0] = {std::round(ring[0][0]) + 0.5f, std::round(ring[0][1]) + 0.5f};
    std::vector<int> count(kSize * kSize, 0);
    for (int i = 0; i < n; ++i) {
      const auto c = cv.cover(centre, ring[i].data(), ring[(i + 1) % n].data());
      for (int k = 0; k < kSize * kSize; ++k) count[k] += c[k];
    }
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Signed distance into the nearest fan triangle (positive inside; the ring runs
        // counter-clockwise, so every triangle (centre, p, q) does too).
        double inside = -1e9;
        for (int i = 0; i < n; ++i) {
          const float* tri[3] = {centre, ring[i].data(), ring[(i + 1) % n].data()};
          double d = 1e9;
          for (int e = 0; e < 3; ++e) {
            const float* p = tri[e];
            const float* q = tri[(e + 1) % 3];
            const double ex = q[0] - p[0], ey = q[1] - p[1];
            d = std::min(d, (ex * (py - p[1]) - ey * (px - p[0])) / std::hypot(ex, ey));
          }
          inside = std::max(inside, d);
        }
        const int k = y * kSize + x;
        ASSERT_LE(count[k], 1) << "seed " << seed << " pixel (" << x << ", " << y << ") drawn twice";
        if (inside > 0.01) {
          ASSERT_EQ(count[k], 1) << "seed " << seed << " gap at (" << x << ", " << y << ")";
        }
        if (inside < -0.01) {
          ASSERT_EQ(count[k], 0) << "seed " << seed << " outside at (" << x << ", " << y << ")";
        }
      }
  }
}

TEST(Raster, EdgesThroughPixelCentresFollowTheBottomLeftRule) {
  // A square from (0.5,0.5) to (4.5,4.5): its edges pass through pixel centres. llvmpipe's
  // convention (in GL's y-up terms) gives pixels 0..3 in x and y: the left and bottom edges own
  // their centres, the right and top ones do not.
  Canvas cv;
  const float a[] = {0.5f, 0.5f}, b[] = {4.5f, 0.5f}, c[] = {4.5f, 4.5f}, d[] = {0.5f, 4.5f};
  auto t1 = cv.cover(a, b, c);
  auto t2 = cv.cover(a, c, d);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const int k = y * kSize + x;
      const int expected = (x <= 3 && y <= 3) ? 1 : 0;
      EXPECT_EQ(t1[k] + t2[k], expected) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(Raster, DegenerateAndNonFiniteTrianglesDrawNothing) {
  Canvas cv;
  const float a[] = {1, 1}, b[] = {30, 30}, c[] = {60, 60};  // collinear
  for (int v : cv.cover(a, b, c)) EXPECT_EQ(v, 0);
  const float n[] = {NAN, 5}, i[] = {INFINITY, 2};
  for (int v : cv.cover(a, n, c)) EXPECT_EQ(v, 0);
  for (int v : cv.cover(a, b, i)) EXPECT_EQ(v, 0);
}

TEST(Raster, DepthIs24BitRoundToNearest) {
  Context gl({24, 0});
  gl.setFramebuffer(4, 4, ColorStorage::Unorm8);
  gl.Enable(GL_DEPTH_TEST);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Begin(GL_QUADS);
  // Window z = 0.5*z_ndc + 0.5 = 0.25.
  gl.Vertex3f(-1, -1, -0.5f);
  gl.Vertex3f(1, -1, -0.5f);
  gl.Vertex3f(1, 1, -0.5f);
  gl.Vertex3f(-1, 1, -0.5f);
  gl.End();
  const uint32_t* z = gl.depthBuffer();
  ASSERT_NE(z, nullptr);
  EXPECT_EQ(z[5], static_cast<uint32_t>(std::nearbyint(0.25 * 16777215.0)));
}

// The specialised paths of rasterTriangle (the small-triangle shader for extents up to 64 pixels,
// the span shader for longer runs) against its general per-pixel loop, which rs.spanShadable =
// false selects: random triangles from sub-pixel to 150 pixels, perspective and flat colours, colour
// sum, depth functions and offset, cut by a scissor rectangle, drawn in one order into two buffers,
// must leave the same bytes in colour and depth. (Where the host has no AVX2 both are the loop.)
TEST(Raster, SpecialisedPathsGiveTheGeneralLoopsBits) {
  constexpr int W = 203, H = 157;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    Framebuffer fast, general;
    for (Framebuffer* fb : {&fast, &general}) {
      fb->allocate(W, H, ColorStorage::Unorm8, seed % 3 == 0 ? 16 : 24);
      const uint8_t clear[4] = {10, 20, 30, 40};
      const bool all[4] = {true, true, true, true};
      fb->fillColor8(0, 0, W, H, clear, all);
      fb->fillDepth(0, 0, W, H, fb->depthMax() / 2);
    }
    RasterState rs;
    rs.x0 = seed % 4 == 0 ? 13 : 0;
    rs.y0 = seed % 4 == 0 ? 7 : 0;
    rs.x1 = seed % 4 == 0 ? 151 : W;
    rs.y1 = seed % 4 == 0 ? 99 : H;
    rs.depthTest = seed % 5 != 0;
    const GLenum funcs[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS, GL_NOTEQUAL};
    rs.depthFunc = funcs[seed % 5];
    rs.depthWrite = seed % 7 != 0;
    rs.flat = seed % 6 == 0;
    rs.colorSum = seed % 2 == 0;
    rs.setupOffset = seed % 4 == 1;
    rs.offsetFactor = 1.5f;
    rs.offsetUnits = 2e-6f;
    const float scale = 4.0f + 150.0f * static_cast<float>(seed % 4) / 3.0f;  // triangle size
    for (int t = 0; t < 400; ++t) {
      ClipVertex v[3] = {};
      const float cx = -20 + (W + 40) * u(rng), cy = -20 + (H + 40) * u(rng);
      for (ClipVertex& p : v) {
        p.win[0] = cx + scale * (u(rng) - 0.5f);
        p.win[1] = cy + scale * (u(rng) - 0.5f);
        if (t % 2) {  // on the half-pixel grid: edges through pixel centres, the fill rule's cases
          p.win[0] = std::round(2 * p.win[0]) / 2;
          p.win[1] = std::round(2 * p.win[1]) / 2;
        }
        p.win[2] = u(rng);
        p.win[3] = 0.1f + 2 * u(rng);
        for (auto& slot : p.color)
          for (float& ch : slot) ch = u(rng);
      }
      for (Framebuffer* fb : {&fast, &general}) {
        rs.fb = fb;
        rs.spanShadable = fb == &fast;
        rasterTriangle(rs, v[0], v[1], v[2], v[2], true);
      }
    }
    size_t drawn = 0;
    for (size_t i = 0; i < fast.color8.size(); i += 4) drawn += fast.color8[i] != 10;
    EXPECT_GT(drawn, 20u) << "seed " << seed;
    ASSERT_EQ(0, std::memcmp(fast.color8.data(), general.color8.data(), fast.color8.size())) << "seed " << seed;
    ASSERT_EQ(0, std::memcmp(fast.depth.data(), general.depth.data(), fast.depth.size() * 4)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace glff
