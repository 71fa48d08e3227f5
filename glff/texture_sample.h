// Texturing of one fragment on unit 0, as the fixed-function fragment program llvmpipe runs
// (ff_fragment_shader.cpp, lp_bld_sample_soa.c, lp_bld_sample_aos.c): the texel at (s/q, t/q) by
// the texture's filter and wraps, then the texture environment combines it with the interpolated
// primary colour. The numeric rules are in mesa_rules.h; research/texturing/RULES.md measured them.
#pragma once

#include <algorithm>

#include "mesa_rules.h"
#include "texture.h"

namespace glff {

namespace texsample {

inline const uint8_t* texel(const TextureImage& img, int i, int j) {
  static constexpr uint8_t kZero[4] = {0, 0, 0, 0};
  if (img.rgba.empty()) return kZero;  // specified without data
  // Indices come from the wrap rules inside [0, n); the clamp only keeps NaN and infinite
  // coordinates (INT_MIN indices) inside the image.
  i = std::clamp(i, 0, img.width - 1);
  j = std::clamp(j, 0, img.height - 1);
  return &img.rgba[(static_cast<size_t>(j) * static_cast<size_t>(img.width) + static_cast<size_t>(i)) * 4];
}

// The 8-bit sampler (lp_build_sample_aos): GL_REPEAT and GL_CLAMP_TO_EDGE on both axes.
inline void sample8(const TextureDraw& td, GLenum filter, float s, float t, float out[4]) {
  const TextureImage& img = *td.image;
  const bool rs = td.wrapS == GL_REPEAT, rt = td.wrapT == GL_REPEAT;
  if (filter == GL_NEAREST) {
    const uint8_t* p = texel(img, mesa::nearestTexel(s, img.width, rs), mesa::nearestTexel(t, img.height, rt));
    for (int c = 0; c < 4; ++c) out[c] = mesa::texelToFloat(p[c]);
    return;
  }
  int i0, i1, ws, j0, j1, wt;
  mesa::linearTexels8(s, img.width, rs, i0, i1, ws);
  mesa::linearTexels8(t, img.height, rt, j0, j1, wt);
  const uint8_t *a = texel(img, i0, j0), *b = texel(img, i1, j0), *cc = texel(img, i0, j1), *d = texel(img, i1, j1);
  for (int c = 0; c < 4; ++c) {
    const int lower = mesa::lerp8(ws, a[c], b[c]), upper = mesa::lerp8(ws, cc[c], d[c]);
    out[c] = mesa::texelToFloat(static_cast<uint8_t>(mesa::lerp8(wt, lower, upper)));
  }
}

// The float sampler (lp_build_sample_general), which GL_CLAMP on either axis selects.
inline void sampleFloat(const TextureDraw& td, GLenum filter, float s, float t, float out[4]) {
  const TextureImage& img = *td.image;
  if (filter == GL_NEAREST) {
    // GL_CLAMP's nearest texel is GL_CLAMP_TO_EDGE's (lp_build_sample_wrap_nearest).
    const int i = mesa::nearestTexel(s, img.width, td.wrapS == GL_REPEAT);
    const int j = mesa::nearestTexel(t, img.height, td.wrapT == GL_REPEAT);
    const uint8_t* p = texel(img, i, j);
    for (int c = 0; c < 4; ++c) out[c] = mesa::texelToFloat(p[c]);
    return;
  }
  int i0, i1, j0, j1;
  float ws, wt;
  mesa::linearTexelsFloat(s, img.width, td.wrapS, i0, i1, ws);
  mesa::linearTexelsFloat(t, img.height, td.wrapT, j0, j1, wt);
  // A texel outside the image under GL_CLAMP is the border colour (lp_build_sample_texel_soa).
  auto fetch = [&](int i, int j, float v[4]) {
    if (i < 0 || i >= img.width || j < 0 || j >= img.height) {
      std::copy(td.borderColor, td.borderColor + 4, v);
      return;
    }
    const uint8_t* p = texel(img, i, j);
    for (int c = 0; c < 4; ++c) v[c] = mesa::texelToFloat(p[c]);
  };
  float a[4], b[4], cc[4], d[4];
  fetch(i0, j0, a);
  fetch(i1, j0, b);
  fetch(i0, j1, cc);
  fetch(i1, j1, d);
  for (int c = 0; c < 4; ++c) {
    // llvm.fmuladd, which llvmpipe's x86 code fuses: s first, then t.
    const float lower = mesa::fmuladd(ws, b[c] - a[c], a[c]);
    const float upper = mesa::fmuladd(ws, d[c] - cc[c], cc[c]);
    out[c] = mesa::fmuladd(wt, upper - lower, lower);
  }
}

inline void sample(const TextureDraw& td, GLenum filter, float s, float t, float out[4]) {
  if (td.wrapS == GL_CLAMP || td.wrapT == GL_CLAMP) sampleFloat(td, filter, s, t, out);
  else sample8(td, filter, s, t, out);
}

// The texture environment (texenv.c calculate_derived_texenv, ff_fragment_shader.cpp emit_combine):
// plain float operations, no clamp. `col` is the primary colour, replaced by the result.
inline void environment(const TextureDraw& td, const float tex[4], float col[4]) {
  const GLenum base = td.image->baseFormat;
  const bool rgbFromTex = base == GL_RGBA || base == GL_RGB || base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA ||
                          base == GL_INTENSITY;
  const bool alphaFromTex = base == GL_RGBA || base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY;
  switch (td.envMode) {
    case GL_REPLACE:
      if (rgbFromTex)
        for (int c = 0; c < 3; ++c) col[c] = tex[c];
      if (alphaFromTex) col[3] = tex[3];
      return;
    case GL_DECAL:
      if (base == GL_RGB) {
        for (int c = 0; c < 3; ++c) col[c] = tex[c];
      } else if (base == GL_RGBA) {
        const float keep = 1.0f - tex[3];
        for (int c = 0; c < 3; ++c) col[c] = tex[c] * tex[3] + col[c] * keep;
      }
      return;
    case GL_BLEND:
      if (rgbFromTex)
        for (int c = 0; c < 3; ++c) col[c] = col[c] * (1.0f - tex[c]) + td.envColor[c] * tex[c];
      if (base == GL_INTENSITY) col[3] = col[3] * (1.0f - tex[3]) + td.envColor[3] * tex[3];
      else if (alphaFromTex) col[3] = col[3] * tex[3];
      return;
    case GL_ADD:  // the sum saturated (visible in float buffers only)
      if (rgbFromTex)
        for (int c = 0; c < 3; ++c) col[c] = mesa::saturate(col[c] + tex[c]);
      if (base == GL_INTENSITY) col[3] = mesa::saturate(col[3] + tex[3]);
      else if (alphaFromTex) col[3] = col[3] * tex[3];
      return;
    default:  // GL_MODULATE (and GL_COMBINE, which warns)
      if (rgbFromTex)
        for (int c = 0; c < 3; ++c) col[c] = tex[c] * col[c];
      if (alphaFromTex) col[3] = tex[3] * col[3];
      return;
  }
}

}  // namespace texsample

// Whether a 2x2 quad is minified (lp_build_lod_selector with llvmpipe's defaults: no rho
// approximation, no log2 on this path): from the divided coordinates of its top-left, top-right and
// bottom-left pixels, rho^2 = max((W dsdx)^2 + (H dtdx)^2, (W dsdy)^2 + (H dtdy)^2) > 1, strictly.
inline bool lodMinified(const TextureDraw& td, const float tl[2], const float tr[2], const float bl[2]) {
  const float w = static_cast<float>(td.image->width), h = static_cast<float>(td.image->height);
  const float sx = w * (tr[0] - tl[0]), tx = h * (tr[1] - tl[1]);
  const float sy = w * (bl[0] - tl[0]), ty = h * (bl[1] - tl[1]);
  const float rx = sx * sx + tx * tx, ry = sy * sy + ty * ty;
  return std::max(rx, ry) > 1.0f;
}

// Unit 0 on one fragment: `st` are the interpolated coordinates already divided by q (s * (1 / q):
// nir_lower_tex lower_txp); `col` the primary colour in, the textured colour out. `minified`
// chooses the minification filter where the two filters differ.
inline void textureFragment(const TextureDraw& td, const float st[2], bool minified, float col[4]) {
  float tex[4];
  texsample::sample(td, td.lodSelect && minified ? td.minFilter : td.filter, st[0], st[1], tex);
  texsample::environment(td, tex, col);
}

// The coordinates s and t divided by q, as the fragment program divides them.
inline void divideByQ(const float stq[3], float st[2]) {
  const float rq = 1.0f / stq[2];
  st[0] = stq[0] * rq;
  st[1] = stq[1] * rq;
}

}  // namespace glff
