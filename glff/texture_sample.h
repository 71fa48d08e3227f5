// Texturing of one fragment on unit 0, as the fixed-function fragment program llvmpipe runs
// (ff_fragment_shader.cpp, lp_bld_sample_soa.c, lp_bld_sample_aos.c): the texel at (s/q, t/q) by
// the texture's filter and wraps, then the texture environment combines it with the interpolated
// primary colour. The numeric rules are in mesa_rules.h; research/texturing/RULES.md measured them.
#pragma once

#include <algorithm>
#include <climits>

#include "mesa_rules.h"
#include "texture.h"

namespace glff {

namespace texsample {

inline const uint8_t* texel(const TextureDraw& td, const TextureImage& img, int i, int j) {
  static constexpr uint8_t kZero[4] = {0, 0, 0, 0};
  if (img.rgba.empty() || td.noLevels) return kZero;  // specified without data, or a view without levels
  // Indices come from the wrap rules inside [0, n); the clamp only keeps NaN and infinite
  // coordinates (INT_MIN indices) inside the image.
  i = std::clamp(i, 0, img.width - 1);
  j = std::clamp(j, 0, img.height - 1);
  return &img.rgba[(static_cast<size_t>(j) * static_cast<size_t>(img.width) + static_cast<size_t>(i)) * 4];
}

// The 8-bit sampler (lp_build_sample_aos) on one level: GL_REPEAT and GL_CLAMP_TO_EDGE on both axes.
inline void sample8(const TextureDraw& td, const TextureImage& img, GLenum filter, float s, float t, uint8_t out[4]) {
  const bool rs = td.wrapS == GL_REPEAT, rt = td.wrapT == GL_REPEAT;
  if (filter == GL_NEAREST) {
    const uint8_t* p = texel(td, img, mesa::nearestTexel(s, img.width, rs, td.potS), mesa::nearestTexel(t, img.height, rt, td.potT));
    std::copy(p, p + 4, out);
    return;
  }
  int i0, i1, ws, j0, j1, wt;
  mesa::linearTexels8(s, img.width, rs, td.potS, i0, i1, ws);
  mesa::linearTexels8(t, img.height, rt, td.potT, j0, j1, wt);
  mesa::bilerp8(ws, wt, texel(td, img, i0, j0), texel(td, img, i1, j0), texel(td, img, i0, j1), texel(td, img, i1, j1),
                out);
}

// The float sampler (lp_build_sample_general) on one level, which a wrap other than GL_REPEAT and
// GL_CLAMP_TO_EDGE on either axis selects (lp_is_simple_wrap_mode).
// `binary`: the linear filter with each weight made 0 or 1 (frac > 0.5), which the paired-quad rule
// gives a quad that wants the nearest filter when its partner wants the linear one.
inline void sampleFloat(const TextureDraw& td, const TextureImage& img, GLenum filter, bool binary, float s, float t,
                        float out[4]) {
  // A texel outside the image (GL_CLAMP's linear filter, GL_CLAMP_TO_BORDER) is the border colour
  // (lp_build_sample_texel_soa).
  auto fetch = [&](int i, int j, float v[4]) {
    if (i < 0 || i >= img.width || j < 0 || j >= img.height) {
      std::copy(td.borderColor, td.borderColor + 4, v);
      return;
    }
    const uint8_t* p = texel(td, img, i, j);
    for (int c = 0; c < 4; ++c) v[c] = mesa::texelToFloat(p[c]);
  };
  if (filter == GL_NEAREST && !binary) {
    // GL_CLAMP's nearest texel is GL_CLAMP_TO_EDGE's (lp_build_sample_wrap_nearest).
    fetch(mesa::nearestTexelFloat(s, img.width, td.wrapS, td.potS), mesa::nearestTexelFloat(t, img.height, td.wrapT, td.potT),
          out);
    return;
  }
  int i0, i1, j0, j1;
  float ws, wt;
  mesa::linearTexelsFloat(s, img.width, td.wrapS, td.potS, i0, i1, ws);
  mesa::linearTexelsFloat(t, img.height, td.wrapT, td.potT, j0, j1, wt);
  if (binary) {  // lp_build_sample_image_linear's "whack filter weights"
    ws = ws > 0.5f ? 1.0f : 0.0f;
    wt = wt > 0.5f ? 1.0f : 0.0f;
  }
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

// The two levels of a GL_*_MIPMAP_LINEAR sample blended in floats (SoA lp_build_sample_mipmap).
inline void blendLevels(float f, const float upper[4], float out[4]) {
  for (int c = 0; c < 4; ++c) out[c] = mesa::fmuladd(f, upper[c] - out[c], out[c]);
}

// One texel by the quad's level choice: the 8-bit sampler with its 8-bit blend of two levels, or
// the float sampler with the paired-quad rule where the two filters differ (round3/NOTES.md
// section 1, "min != mag").
inline void sample(const TextureDraw& td, const TexLod& q, float s, float t, float out[4]) {
  const TextureImage& img0 = *td.levels[q.level0];
  const bool sameFilter = td.minFilter == td.filter;
  if (td.aos) {
    const bool minify = sameFilter || q.minified;
    const GLenum filter = minify ? td.minFilter : td.filter;
    uint8_t c[4];
    sample8(td, img0, filter, s, t, c);
    if (minify && td.mipFilter == GL_LINEAR) {
      const int w = mesa::mipWeight8(q.f);
      if (w > 0) {
        uint8_t c1[4];
        sample8(td, *td.levels[q.level1], filter, s, t, c1);
        for (int k = 0; k < 4; ++k) c[k] = static_cast<uint8_t>(mesa::lerp8(w, c[k], c1[k]));
      }
    }
    for (int k = 0; k < 4; ++k) out[k] = mesa::texelToFloat(c[k]);
    return;
  }
  const TextureImage& img1 = *td.levels[q.level1];
  float upper[4];
  if (sameFilter) {
    sampleFloat(td, img0, td.minFilter, false, s, t, out);
    if (td.mipFilter == GL_LINEAR) {
      sampleFloat(td, img1, td.minFilter, false, s, t, upper);
      blendLevels(q.f, upper, out);
    }
    return;
  }
  // The quads of the pixel's 8-wide vector that want the linear filter decide for both: if one
  // does, all 8 pixels run the linear filter, the others with 0/1 weights (lp_build_sample_mipmap_both).
  const bool minLinear = td.minFilter == GL_LINEAR;
  const bool wantsLinear = minLinear ? q.minified : !q.minified;
  const bool vectorLinear = minLinear ? q.pairAny : !q.pairAll;
  if (vectorLinear) {
    sampleFloat(td, img0, GL_LINEAR, !wantsLinear, s, t, out);
    if (td.mipFilter == GL_LINEAR && q.pairAny) {
      sampleFloat(td, img1, GL_LINEAR, !wantsLinear, s, t, upper);
      blendLevels(q.f, upper, out);
    }
  } else {
    sampleFloat(td, img0, GL_NEAREST, false, s, t, out);
    if (!minLinear && td.mipFilter == GL_LINEAR) {
      sampleFloat(td, img1, GL_NEAREST, false, s, t, upper);
      blendLevels(q.f, upper, out);
    }
  }
}

// The texture environment (texenv.c calculate_derived_texenv, ff_fragment_shader.cpp emit_combine):
// plain float operations, no clamp. `col` is the primary colour, replaced by the result.
// GL_COMBINE and GL_COMBINE4_NV on unit 0, as ff_fragment_shader.cpp's emit_texenv builds them
// (emit_combine, emit_combine_source): each term a source (the texel, the environment colour, the
// primary colour, which is also the previous unit's result on unit 0, zero or one) through its
// operand; the function in the same operations, unfused; the sum saturated for the functions that
// need it (need_saturate) unless a scale follows, which then saturates.
inline float combineTerm(GLenum source, GLenum operand, const float tex[4], const float env[4], const float prev[4],
                         int c) {
  float v[4] = {0, 0, 0, 0};
  switch (source) {
    case GL_TEXTURE: case GL_TEXTURE0: std::copy(tex, tex + 4, v); break;
    case GL_CONSTANT: std::copy(env, env + 4, v); break;
    case GL_PRIMARY_COLOR: case GL_PREVIOUS: std::copy(prev, prev + 4, v); break;
    case GL_ONE: v[0] = v[1] = v[2] = v[3] = 1.0f; break;
    default: break;  // GL_ZERO, and other units' textures (not implemented: validate warns)
  }
  switch (operand) {
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - v[c];
    case GL_SRC_ALPHA: return v[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - v[3];
    default: return v[c];  // GL_SRC_COLOR
  }
}

inline bool combineSaturates(GLenum mode) { return mode != GL_REPLACE && mode != GL_MODULATE && mode != GL_INTERPOLATE; }

// How many terms a function reads (texstate.c _NumArgsRGB): GL_COMBINE4_NV's sums of products four.
inline int combineTerms(GLenum mode, bool combine4) {
  if (mode == GL_REPLACE) return 1;
  return combine4 && (mode == GL_ADD || mode == GL_ADD_SIGNED) ? 4 : 3;
}

// One channel of a combine function over its terms a[0..3]. `firstTakesConstant`: GL_ADD_SIGNED's
// -0.5 joins the first term, (a0 - 0.5) + a1, where a term is a uniform (see combine); otherwise
// a0 + (a1 - 0.5) (both read in llvmpipe's NIR, ST_DEBUG=nir).
inline float combineFunction(GLenum mode, bool combine4, const float a[4], bool firstTakesConstant) {
  switch (mode) {
    case GL_REPLACE: return a[0];
    case GL_MODULATE: return a[0] * a[1];
    case GL_ADD: return combine4 ? a[0] * a[1] + a[2] * a[3] : a[0] + a[1];
    case GL_ADD_SIGNED:
      if (combine4) return (a[0] * a[1] + a[2] * a[3]) + -0.5f;
      return firstTakesConstant ? (a[0] + -0.5f) + a[1] : a[0] + (a[1] + -0.5f);
    case GL_INTERPOLATE: return a[0] * a[2] + a[1] * (1.0f - a[2]);
    case GL_SUBTRACT: return a[0] - a[1];
    case GL_MODULATE_ADD_ATI: return a[0] * a[2] + a[1];
    case GL_MODULATE_SIGNED_ADD_ATI: return (a[0] * a[2] + a[1]) + -0.5f;
    default: return a[0] * a[2] - a[1];  // GL_MODULATE_SUBTRACT_ATI
  }
}

// Whether a term reaches the fragment program as a uniform: the environment colour, and the primary
// colour where the vertex program passes a constant current colour as state rather than as a
// varying (`colorUniform`, the rasterizer's constant colour).
inline bool uniformTerm(GLenum source, bool colorUniform) {
  return source == GL_CONSTANT || ((source == GL_PRIMARY_COLOR || source == GL_PREVIOUS) && colorUniform);
}

inline void combine(const TextureDraw& td, const float tex[4], float col[4], bool colorUniform) {
  const Combine& k = td.combine;
  const bool combine4 = td.envMode == GL_COMBINE4_NV;
  const float* env = td.envColor;
  float prev[4];
  std::copy(col, col + 4, prev);
  const bool dot3 = k.modeRGB == GL_DOT3_RGB || k.modeRGB == GL_DOT3_RGBA || k.modeRGB == GL_DOT3_RGB_EXT ||
                    k.modeRGB == GL_DOT3_RGBA_EXT;
  const bool dot3Alpha = k.modeRGB == GL_DOT3_RGBA || k.modeRGB == GL_DOT3_RGBA_EXT;
  // The EXT dot3 modes ignore GL_RGB_SCALE, and GL_DOT3_RGBA_EXT GL_ALPHA_SCALE too.
  const int shiftRGB = k.modeRGB == GL_DOT3_RGB_EXT || k.modeRGB == GL_DOT3_RGBA_EXT ? 0 : k.shiftRGB;
  const int shiftA = k.modeRGB == GL_DOT3_RGBA_EXT ? 0 : k.shiftA;
  float out[4];
  if (dot3) {
    // 4 ((a0 - 0.5) . (a1 - 0.5)) as (a * 2 + -1) . (b * 2 + -1) over x, y, z; NIR lowers the dot
    // product to x's product and two fused multiply-adds (measured: the unfused sums differ).
    float d[2][3];
    for (int t = 0; t < 2; ++t)
      for (int c = 0; c < 3; ++c) d[t][c] = combineTerm(k.sourceRGB[t], k.operandRGB[t], tex, env, prev, c) * 2.0f + -1.0f;
    float dot = mesa::fmuladd(d[0][2], d[1][2], mesa::fmuladd(d[0][1], d[1][1], d[0][0] * d[1][0]));
    if (shiftRGB == 0) dot = mesa::saturate(dot);
    out[0] = out[1] = out[2] = dot;
    if (dot3Alpha) out[3] = dot;
  } else {
    const int n = combineTerms(k.modeRGB, combine4);
    const bool uniform = uniformTerm(k.sourceRGB[0], colorUniform) || uniformTerm(k.sourceRGB[1], colorUniform);
    for (int c = 0; c < 3; ++c) {
      float a[4] = {};
      for (int t = 0; t < n; ++t) a[t] = combineTerm(k.sourceRGB[t], k.operandRGB[t], tex, env, prev, c);
      out[c] = combineFunction(k.modeRGB, combine4, a, uniform);
      if (shiftRGB == 0 && combineSaturates(k.modeRGB)) out[c] = mesa::saturate(out[c]);
    }
  }
  if (!dot3Alpha) {
    const int n = combineTerms(k.modeA, combine4);
    float a[4] = {};
    for (int t = 0; t < n; ++t) a[t] = combineTerm(k.sourceA[t], k.operandA[t], tex, env, prev, 3);
    out[3] = combineFunction(k.modeA, combine4, a,
                             uniformTerm(k.sourceA[0], colorUniform) || uniformTerm(k.sourceA[1], colorUniform));
    if (shiftA == 0 && combineSaturates(k.modeA)) out[3] = mesa::saturate(out[3]);
  }
  if (shiftRGB || shiftA) {
    const float sRGB = static_cast<float>(1 << shiftRGB), sA = static_cast<float>(1 << shiftA);
    for (int c = 0; c < 3; ++c) out[c] = mesa::saturate(out[c] * sRGB);
    out[3] = mesa::saturate(out[3] * sA);
  }
  std::copy(out, out + 4, col);
}

inline void environment(const TextureDraw& td, const float tex[4], float col[4], bool colorUniform) {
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
    case GL_COMBINE: case GL_COMBINE4_NV: combine(td, tex, col, colorUniform); return;
    default:  // GL_MODULATE
      if (rgbFromTex)
        for (int c = 0; c < 3; ++c) col[c] = tex[c] * col[c];
      if (alphaFromTex) col[3] = tex[3] * col[3];
      return;
  }
}

}  // namespace texsample

// The level choice of a 2x2 quad from the divided coordinates of its top-left, top-right and
// bottom-left pixels (lp_build_rho without the rho approximation, lp_build_lod_selector): rho^2 =
// max((W dsdx)^2 + (H dtdx)^2, (W dsdy)^2 + (H dtdy)^2) with the base level's size, then either the
// fast path (no bias or LOD clamps, mip filter nearest or none: ilog2 of sqrt(rho^2), minified when
// rho^2 > 1) or lod = fast_log2(rho^2) / 2, biased and clamped, minified when lod > 0.
inline TexLod quadLod(const TextureDraw& td, const float tl[2], const float tr[2], const float bl[2]) {
  const float w = static_cast<float>(td.image->width), h = static_cast<float>(td.image->height);
  const float sx = w * (tr[0] - tl[0]), sy = w * (bl[0] - tl[0]);
  // A 1D texture: (W dsdx)^2 and (W dsdy)^2 alone. The source suggests its rho is not squared
  // (lp_build_rho's no_rho_opt needs two dimensions) with floor(log2(rho)) on the fast path, but
  // OSMesa's nearest-mip levels follow the squared form's rounding (conformance/scenes/texture1d).
  float rho2;
  if (td.oneD) {
    rho2 = std::max(sx * sx, sy * sy);
  } else {
    const float tx = h * (tr[1] - tl[1]), ty = h * (bl[1] - tl[1]);
    rho2 = std::max(sx * sx + tx * tx, sy * sy + ty * ty);
  }
  TexLod q;
  q.level0 = q.level1 = td.first;
  float lod;
  if (td.minMaxLodEqual) {
    lod = td.minLod;  // no log2, no bias
  } else {
    if (td.lodBias == 0.0f && !td.applyMinLod && !td.applyMaxLod && td.mipFilter != GL_LINEAR) {
      q.minified = rho2 > 1.0f;
      if (td.mipFilter == GL_NEAREST)
        q.level0 = q.level1 = std::clamp(mesa::ilog2Sqrt(rho2) + td.first, td.first, td.last);
      return q;
    }
    lod = mesa::fastLog2(rho2) * 0.5f;
    if (td.lodBias != 0.0f) lod = lod + td.lodBias;
    if (td.applyMaxLod) lod = std::min(lod, td.maxLod);
    if (td.applyMinLod) lod = std::max(lod, td.minLod);
  }
  q.minified = lod > 0.0f;
  if (td.mipFilter == GL_LINEAR) {
    // lp_build_ifloor_fract, then lp_build_linear_mip_levels: one level, weight 0, at either end.
    const float fl = std::floor(lod);
    const int l0 = lanes::Scalar::truncate(fl) + td.first;
    if (l0 < td.first) return q;
    if (l0 >= td.last) {
      q.level0 = q.level1 = td.last;
      return q;
    }
    q.level0 = l0;
    q.level1 = l0 + 1;
    q.f = lod - fl;
  } else if (td.mipFilter == GL_NEAREST) {
    q.level0 = q.level1 = std::clamp(mesa::iroundEven(lod) + td.first, td.first, td.last);  // lp_build_iround
  }
  return q;
}

// The level choice of the last quad one primitive asked for: the pixels of a quad share it, and
// the rasterizers visit them one after another.
struct LodCache {
  int qx = INT_MIN, qy = INT_MIN;
  TexLod q;
};

// The level choice of pixel (x, y)'s quad (even coordinates, gallium rows), and for the float
// sampler with two filters whether the quads of its 8-wide vector are minified. `coords(px, py, st)`
// gives the divided coordinates at any pixel, helper pixels outside the primitive included, as
// llvmpipe's fragment shader computes them for the whole quad. `cache` belongs to one primitive.
template <class Coords>
inline TexLod pixelLod(const TextureDraw& td, int x, int y, Coords coords, LodCache& cache) {
  TexLod q;
  q.level0 = q.level1 = td.first;
  if (!td.lodSelect) return q;
  const int qx = x & ~1, qy = y & ~1;
  if (qx == cache.qx && qy == cache.qy) return cache.q;
  auto quad = [&](int qx, int qy) {
    float tl[2], tr[2], bl[2];
    coords(static_cast<float>(qx), static_cast<float>(qy), tl);
    coords(static_cast<float>(qx + 1), static_cast<float>(qy), tr);
    coords(static_cast<float>(qx), static_cast<float>(qy + 1), bl);
    return quadLod(td, tl, tr, bl);
  };
  q = quad(qx, qy);
  q.pairAny = q.pairAll = q.minified;
  if (!td.aos && td.minFilter != td.filter) {
    const TexLod other = quad(qx ^ 2, qy);  // the vector's other quad, at x & ~3 or x & ~3 + 2
    q.pairAny = q.minified || other.minified;
    q.pairAll = q.minified && other.minified;
  }
  cache.qx = qx, cache.qy = qy, cache.q = q;
  return q;
}

// Unit 0 on one fragment: `st` are the interpolated coordinates already divided by q (s * (1 / q):
// nir_lower_tex lower_txp); `col` the primary colour in, the textured colour out; `q` the quad's
// level choice.
inline void textureFragment(const TextureDraw& td, const float st[2], const TexLod& q, float col[4],
                            bool colorUniform) {
  float tex[4];
  texsample::sample(td, q, st[0], td.oneD ? 0.0f : st[1], tex);
  texsample::environment(td, tex, col, colorUniform);
}

// The coordinates s and t divided by q, as the fragment program divides them.
inline void divideByQ(const float stq[3], float st[2]) {
  const float rq = 1.0f / stq[2];
  st[0] = stq[0] * rq;
  st[1] = stq[1] * rq;
}

}  // namespace glff
