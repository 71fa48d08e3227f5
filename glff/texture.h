// Texture objects and texture unit 0's state (GL 1.5 section 3.8), and what a draw reads of them.
// Images are stored as llvmpipe stores the GL 1.x 8-bit formats (st_format.c): one byte per
// channel, already expanded to the RGBA the sampler returns for the base format (L gives L, L, L, 1;
// A gives 0, 0, 0, A; ... research/texturing/RULES.md section 4). Sampling is in texture_sample.h.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace glff {

// llvmpipe's limits: 2D textures up to 16384 texels a side (LP_MAX_TEXTURE_2D_LEVELS = 15).
constexpr int kMaxTextureLevels = 15;
constexpr int kMaxTextureSize = 1 << (kMaxTextureLevels - 1);

struct TextureImage {
  int width = 0, height = 0;  // without the border (st strips borders: StripTextureBorder)
  int border = 0;             // what glTexImage was given, for glGetTexLevelParameter
  GLint internalFormat = 1;   // as given (GL 1.5 table 6.17's initial value is 1)
  GLenum baseFormat = 0;      // GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY
  // width x height texels, rows bottom up, RGBA as the sampler sees them; empty for an image
  // specified without data (its contents are undefined: glff samples zeros, and allocates nothing
  // until glTexSubImage2D writes into it).
  std::vector<uint8_t> rgba;
  bool defined() const { return width > 0 && height > 0; }
};

struct TextureObject {
  GLuint name = 0;
  GLenum target = 0;  // the target it was first bound to (0: never bound)
  std::array<TextureImage, kMaxTextureLevels> levels;
  GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR, magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
  float borderColor[4] = {0, 0, 0, 0};
  float priority = 1.0f;
  float minLod = -1000.0f, maxLod = 1000.0f, lodBias = 0.0f;
  GLint baseLevel = 0, maxLevel = 1000;
  bool generateMipmap = false;
  GLenum compareMode = GL_NONE, compareFunc = GL_LEQUAL, depthMode = GL_LUMINANCE;
};

// Texture-coordinate generation for one of s, t, r, q (texgen.c, GL 1.5 section 2.11.4).
struct TexGen {
  GLenum mode = GL_EYE_LINEAR;
  float objectPlane[4] = {0, 0, 0, 0};
  float eyePlane[4] = {0, 0, 0, 0};  // in eye coordinates: glTexGen takes it through the inverse modelview
};

// Texture unit 0: its bindings (the default objects are name 0), environment and texgen.
struct TextureUnit {
  std::shared_ptr<TextureObject> bound1D, bound2D, bound3D, boundCube;
  GLenum envMode = GL_MODULATE;
  float envColor[4] = {0, 0, 0, 0};  // clamped to [0, 1] when set
  float lodBias = 0.0f;  // GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS
  std::array<TexGen, 4> gen;  // s, t, r, q; the planes of s and t start as (1,0,0,0) and (0,1,0,0)
  TextureUnit() { gen[0].objectPlane[0] = gen[0].eyePlane[0] = gen[1].objectPlane[1] = gen[1].eyePlane[1] = 1.0f; }
};

struct TextureState {
  std::map<GLuint, std::shared_ptr<TextureObject>> objects;  // names from glGenTextures / glBindTexture
  std::shared_ptr<TextureObject> default1D, default2D, default3D, defaultCube;
  TextureUnit unit;
  GLenum activeUnit = GL_TEXTURE0, clientActiveUnit = GL_TEXTURE0;
  TextureState();
};

// What a draw reads of unit 0 (validate.cpp): the 2D texture when GL_TEXTURE_2D is the unit's
// highest enabled target and the texture can be sampled, with the filter and environment.
struct TextureDraw {
  bool enabled = false;        // the fragment program samples unit 0
  const TextureImage* image = nullptr;  // level 0 (the base level)
  GLenum filter = GL_NEAREST;  // the magnification filter, GL_NEAREST or GL_LINEAR
  // The minification filter differs (both without mipmaps): each 2x2 quad chooses (lodMinified).
  bool lodSelect = false;
  GLenum minFilter = GL_NEAREST;
  GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT;
  float borderColor[4] = {};   // clamped to [0, 1], swizzled by the base format as the sampler sees it
  GLenum envMode = GL_MODULATE;
  float envColor[4] = {};
};

}  // namespace glff
