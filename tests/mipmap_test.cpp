// Mipmapping against independent math: the LOD of a quad minified by a known factor is log2 of it,
// the level choice and blend weight follow, the LOD controls move it by what they say, and
// GL_GENERATE_MIPMAP's levels are the bilinear averages of the level above. Bit-exactness against
// Mesa is the corpus's job (conformance/scenes/mipmap).
#include <gtest/gtest.h>

#include <cmath>

#include <glff/context.h>

#include "context_impl.h"
#include "texture_sample.h"
#include "validate.h"

namespace glff {
namespace {

// A 64x64 RGBA texture with its whole chain, each level one grey value: 10 * level.
struct Mipmapped {
  Context gl;
  explicit Mipmapped(GLenum minFilter) {
    gl.setFramebuffer(8, 8, ColorStorage::Float);
    for (int l = 0, n = 64; n >= 1; ++l, n /= 2) {
      std::vector<GLubyte> texels(size_t(n) * n * 4, static_cast<GLubyte>(10 * l));
      gl.TexImage2D(GL_TEXTURE_2D, l, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    }
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    gl.Enable(GL_TEXTURE_2D);
  }
  TextureDraw draw() {
    DerivedState ds;
    validate(gl.impl(), ds);
    return ds.texture;
  }
};

// The quad of a screen-aligned square that shows `texelsPerPixel` texels of level 0 per pixel.
TexLod lodAt(const TextureDraw& td, float texelsPerPixel) {
  const float d = texelsPerPixel / 64.0f;
  const float tl[2] = {0.25f, 0.25f}, tr[2] = {0.25f + d, 0.25f}, bl[2] = {0.25f, 0.25f + d};
  return quadLod(td, tl, tr, bl);
}

TEST(Mipmap, TheLevelIsLog2OfTheMinification) {
  Mipmapped t(GL_NEAREST_MIPMAP_NEAREST);
  const TextureDraw td = t.draw();
  EXPECT_EQ(td.last, 6);
  for (int k = 0; k <= 6; ++k) {
    const TexLod q = lodAt(td, std::ldexp(1.0f, k) * 1.1f);  // 10% past the power of two
    EXPECT_EQ(q.level0, k) << k;
    EXPECT_TRUE(q.minified) << k;  // every one of them past 1 texel per pixel
  }
  EXPECT_FALSE(lodAt(td, 0.5f).minified);  // magnified: the base level
  EXPECT_EQ(lodAt(td, 0.5f).level0, 0);
  EXPECT_EQ(lodAt(td, 1000.0f).level0, 6);  // beyond the last level: the last one
}

TEST(Mipmap, LinearMipBlendsTheTwoLevelsAroundTheLod) {
  Mipmapped t(GL_LINEAR_MIPMAP_LINEAR);
  const TextureDraw td = t.draw();
  // 2^2.5 texels per pixel: lod 2.5 in exact math; llvmpipe's fast log2 is exact at powers of two
  // and linear between them, so within 0.09 of it.
  const TexLod q = lodAt(td, std::pow(2.0f, 2.5f));
  EXPECT_EQ(q.level0, 2);
  EXPECT_EQ(q.level1, 3);
  EXPECT_NEAR(q.f, 0.5f, 0.09f);
  float tex[4];
  texsample::sample(td, q, 0.3f, 0.3f, tex);
  // Level 2 is grey 20, level 3 grey 30: the blend lies between them by the weight.
  EXPECT_NEAR(tex[0] * 255.0f, 20.0f + 10.0f * q.f, 0.6f);
}

TEST(Mipmap, BiasAndLodClampsMoveTheLevel) {
  Mipmapped t(GL_NEAREST_MIPMAP_NEAREST);
  t.gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 2.0f);
  EXPECT_EQ(lodAt(t.draw(), 2.0f * 1.1f).level0, 3);  // lod 1 + 2
  t.gl.TexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.0f);  // the unit's adds to it
  EXPECT_EQ(lodAt(t.draw(), 2.0f * 1.1f).level0, 2);
  t.gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
  t.gl.TexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
  t.gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.0f);
  EXPECT_EQ(lodAt(t.draw(), 16.0f).level0, 1);
  t.gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 3.0f);
  t.gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.0f);  // min = max: the LOD is 3 everywhere
  EXPECT_EQ(lodAt(t.draw(), 0.25f).level0, 3);
  EXPECT_TRUE(lodAt(t.draw(), 0.25f).minified);
  t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000);
  t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000);
  t.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);  // rho from level 2's 16 texels
  const TexLod q = lodAt(t.draw(), 4.0f * 1.1f);  // 4.4 level-0 texels = 1.1 level-2 texels per pixel
  EXPECT_EQ(q.level0, 2);
  EXPECT_TRUE(q.minified);
}

TEST(Mipmap, TheLodBiasIsQuantisedTo1Over256AndClampedTo16) {
  EXPECT_EQ(mesa::quantizeLodBias(0.3f), std::round(0.3f * 256.0f) / 256.0f);
  EXPECT_EQ(mesa::quantizeLodBias(100.0f), 16.0f);
  EXPECT_EQ(mesa::quantizeLodBias(-100.0f), -16.0f);
  for (int e = -10; e <= 10; ++e) EXPECT_EQ(mesa::fastLog2(std::ldexp(1.0f, e)), static_cast<float>(e));
  // The fast path's level offset: (e + 1) >> 1 from the exponent e of rho^2 alone, so 2 <= rho^2 < 8
  // gives 1 (exact math would give 0 below 4).
  EXPECT_EQ(mesa::ilog2Sqrt(0.99f), 0);
  EXPECT_EQ(mesa::ilog2Sqrt(1.0f), 0);
  EXPECT_EQ(mesa::ilog2Sqrt(2.0f), 1);
  EXPECT_EQ(mesa::ilog2Sqrt(7.9f), 1);
  EXPECT_EQ(mesa::ilog2Sqrt(8.0f), 2);
}

TEST(Mipmap, GeneratedLevelsAreBilinearAveragesOfTheLevelAbove) {
  Context gl;
  gl.setFramebuffer(4, 4, ColorStorage::Float);
  gl.TexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  const GLubyte texels[2 * 2] = {0, 100, 200, 40};
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels);
  const TextureImage& one = gl.impl().textures.unit.bound2D->levels[1];
  ASSERT_EQ(one.width, 1);
  ASSERT_EQ(one.height, 1);
  // The centre of a 2x2 level: weights of one half each way; the 8-bit lerps round as they go.
  const double mean = (0 + 100 + 200 + 40) / 4.0;
  EXPECT_NEAR(one.rgba[0], mean, 1.0);
  EXPECT_EQ(one.rgba[3], 255);  // luminance keeps an alpha of 1
  GLint w = 0;
  gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 1);
}

}  // namespace
}  // namespace glff
