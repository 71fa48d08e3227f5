// Texture objects and texture unit 0's state (GL 1.5 section 3.8), and what a draw reads of them.
// Images are stored as llvmpipe stores the GL 1.x 8-bit formats (st_format.c): one byte per
// channel, already expanded to the RGBA the sampler returns for the base format (L gives L, L, L, 1;
// A gives 0, 0, 0, A; ... research/texturing/RULES.md section 4). Sampling is in texture_sample.h.
#pragma once

#include <GL/gl.h>

#include <algorithm>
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
  // Without the border: st strips it at glTexImage (StripTextureBorder), and the image then has
  // border 0 for every later call and query.
  int width = 0, height = 0;
  GLint internalFormat = GL_RGBA;  // as given; an undefined level reads GL_RGBA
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
  // Mesa's _MaxLevel (texobj.c _mesa_test_texobj_completeness): set by the last completeness test
  // at a draw that got past its early returns, stale after a return at MAX_LEVEL < BASE_LEVEL, where
  // st's sampler view still ends at it (st_sampler_view.c last_level). Not a GL parameter.
  int mesaMaxLevel = 0;
  bool generateMipmap = false;
  GLenum compareMode = GL_NONE, compareFunc = GL_LEQUAL, depthMode = GL_LUMINANCE;
  // The parameters glPushAttrib(GL_TEXTURE_BIT) saves (attrib.c copy_texture_attribs: the object's
  // and its sampler's Attrib), everything but the name, target and images.
  void copyParameters(const TextureObject& f) {
    minFilter = f.minFilter, magFilter = f.magFilter;
    wrapS = f.wrapS, wrapT = f.wrapT, wrapR = f.wrapR;
    std::copy(f.borderColor, f.borderColor + 4, borderColor);
    priority = f.priority;
    minLod = f.minLod, maxLod = f.maxLod, lodBias = f.lodBias;
    baseLevel = f.baseLevel, maxLevel = f.maxLevel;
    generateMipmap = f.generateMipmap;
    compareMode = f.compareMode, compareFunc = f.compareFunc, depthMode = f.depthMode;
  }
};

// Texture-coordinate generation for one of s, t, r, q (texgen.c, GL 1.5 section 2.11.4).
struct TexGen {
  GLenum mode = GL_EYE_LINEAR;
  float objectPlane[4] = {0, 0, 0, 0};
  float eyePlane[4] = {0, 0, 0, 0};  // in eye coordinates: glTexGen takes it through the inverse modelview
};

// GL_COMBINE's state (ARB_texture_env_combine with the dot3, crossbar, ATI_texture_env_combine3 and
// NV_texture_env_combine4 extensions llvmpipe exposes; texstate.c default_combine_state): per term
// a source and an operand, for RGB and alpha, and the scales as shifts.
struct Combine {
  GLenum modeRGB = GL_MODULATE, modeA = GL_MODULATE;
  std::array<GLenum, 4> sourceRGB{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT};
  std::array<GLenum, 4> sourceA{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT};
  std::array<GLenum, 4> operandRGB{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA};
  std::array<GLenum, 4> operandA{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  int shiftRGB = 0, shiftA = 0;  // GL_RGB_SCALE and GL_ALPHA_SCALE are 1 << shift
};

// Texture unit 0: its bindings (the default objects are name 0), environment and texgen.
struct TextureUnit {
  std::shared_ptr<TextureObject> bound1D, bound2D, bound3D, boundCube;
  GLenum envMode = GL_MODULATE;
  Combine combine;
  float envColor[4] = {0, 0, 0, 0};  // clamped to [0, 1] when set
  float lodBias = 0.0f;  // GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS
  std::array<TexGen, 4> gen;  // s, t, r, q; the planes of s and t start as (1,0,0,0) and (0,1,0,0)
  TextureUnit() { gen[0].objectPlane[0] = gen[0].eyePlane[0] = gen[1].objectPlane[1] = gen[1].eyePlane[1] = 1.0f; }
};

// What glPushAttrib(GL_TEXTURE_BIT) keeps (attrib.c): the unit's fixed-function state (environment,
// LOD bias, texgen; the enables are in the frame's recorded capabilities), the names bound to each
// target and those objects' parameters, the default objects' parameters, the active unit.
struct TextureFrame {
  TextureUnit unit;  // its bindings are not restored from here: by name, below
  std::array<GLuint, 4> names{};                // 1D, 2D, 3D, cube map
  std::array<TextureObject, 4> bound, defaults;  // parameters only (copyParameters)
  GLenum activeUnit = GL_TEXTURE0;
};

// A proxy target's level (teximage.c, its proxy branch): the fields glTexImage would give the image,
// its border not stripped, and no texels; cleared where the image would not be accepted.
struct ProxyImage {
  int width = 0, height = 0, border = 0;
  GLint internalFormat = GL_RGBA;
  GLenum baseFormat = 0;
};

struct TextureState {
  std::map<GLuint, std::shared_ptr<TextureObject>> objects;  // names from glGenTextures / glBindTexture
  std::shared_ptr<TextureObject> default1D, default2D, default3D, defaultCube;
  TextureUnit unit;
  GLenum activeUnit = GL_TEXTURE0, clientActiveUnit = GL_TEXTURE0;
  std::array<ProxyImage, kMaxTextureLevels> proxy1D, proxy2D;
  TextureState();
};

// The level choice of one 2x2 quad (lp_build_lod_selector, lp_build_nearest_mip_level,
// lp_build_linear_mip_levels). Without mipmaps and with one filter: the base level, magnified.
struct TexLod {
  bool minified = false;  // the minification filter (and the mip filter) applies
  int level0 = 0, level1 = 0;  // the levels sampled, as level numbers
  float f = 0;                 // the weight of level1 (GL_*_MIPMAP_LINEAR)
  // The float sampler runs two horizontally adjacent quads as one 8-wide vector: whether one or
  // both of them are minified (the paired-quad rule, research/texturing/round2/NOTES.md section 5).
  bool pairAny = false, pairAll = false;
};

// What a draw reads of unit 0 (validate.cpp): the 2D texture when GL_TEXTURE_2D is the unit's
// highest enabled target and the texture can be sampled, with the filters and environment, as
// st_convert_sampler and llvmpipe's sampler key derive them (research/texturing/round3/NOTES.md).
struct TextureDraw {
  bool enabled = false;        // the fragment program samples unit 0
  bool oneD = false;           // a 1D texture, stored as one row: t is not read
  // A view without levels (MAX_LEVEL < BASE_LEVEL, a non-mipmap filter): sampled as the base
  // level with every texel (0, 0, 0, 0); GL_CLAMP's border colour still blends in.
  bool noLevels = false;
  const TextureImage* image = nullptr;  // the base level (the environment's base format, rho's size)
  std::array<const TextureImage*, kMaxTextureLevels> levels{};  // by level number, first to last
  int first = 0, last = 0;     // the view's levels: GL_TEXTURE_BASE_LEVEL to the last one sampled
  GLenum filter = GL_NEAREST;  // the magnification filter, GL_NEAREST or GL_LINEAR
  GLenum minFilter = GL_NEAREST;  // the minification filter's image part, GL_NEAREST or GL_LINEAR
  GLenum mipFilter = GL_NONE;     // its mip part: GL_NEAREST, GL_LINEAR or GL_NONE
  // Each 2x2 quad chooses a level and a filter (quadLod): mipmaps, or two filters.
  bool lodSelect = false;
  // The sampler key's LOD state (lp_sampler_static_sampler_state): the quantised biases' sum,
  // GL_TEXTURE_MIN_LOD (at least 0) and GL_TEXTURE_MAX_LOD, and which of them apply.
  float lodBias = 0, minLod = 0, maxLod = 1000;
  bool minMaxLodEqual = false, applyMinLod = false, applyMaxLod = false;
  bool aos = true;             // the 8-bit sampler (GL_REPEAT or GL_CLAMP_TO_EDGE on both axes)
  bool potS = true, potT = true;  // level 0's sizes are powers of two (the REPEAT formula of every level)
  GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT;
  float borderColor[4] = {};   // clamped to [0, 1], swizzled by the base format as the sampler sees it
  GLenum envMode = GL_MODULATE;
  float envColor[4] = {};
  Combine combine;  // with GL_COMBINE or GL_COMBINE4_NV
};

}  // namespace glff
