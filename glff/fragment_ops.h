// Per-fragment operations (GL 1.5 chapter 4): the depth test against the integer depth buffer,
// then the colour write. llvmpipe converts window z to the buffer's unorm format before comparing
// (lp_bld_depth.c), and colours to unorm8 with a clamp and round-to-even (lp_bld_conv.c); a float
// colour buffer receives the fragment colour unclamped (GL_FIXED_ONLY clamp rule).
#pragma once

#include <algorithm>

#include "mesa_rules.h"
#include "raster.h"

namespace glff {

// A depth or alpha test function applied to `a` against `ref`.
template <class T>
inline bool compareWith(GLenum func, T a, T ref) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return a < ref;
    case GL_EQUAL: return a == ref;
    case GL_LEQUAL: return a <= ref;
    case GL_GREATER: return a > ref;
    case GL_NOTEQUAL: return a != ref;
    case GL_GEQUAL: return a >= ref;
    default: return true;  // GL_ALWAYS
  }
}

inline bool depthPasses(GLenum func, uint32_t z, uint32_t stored) { return compareWith(func, z, stored); }

// The alpha test (lp_build_alpha_test). st passes the unclamped reference of glAlphaFunc. On
// RGBA8 buffers alpha and reference are clamped (NaN gives 1, the SSE min/max order) and converted
// to unorm8, and the bytes are compared; on float buffers the floats are compared as they are, with
// unordered compares (lp_build_cmp), so a NaN on either side passes every function but GL_NEVER.
inline bool alphaPasses(GLenum func, float a, float ref, bool unorm) {
  if (unorm) {
    return compareWith<int>(func, mesa::floatToUnorm8(mesa::clamp01(a)), mesa::floatToUnorm8(mesa::clamp01(ref)));
  }
  if (a != a || ref != ref) return func != GL_NEVER;
  return compareWith(func, a, ref);
}

// One blend factor as a byte, for channel c of src s (RGBA8 bytes) over dst d; `constant` is the
// blend colour as bytes. GL_SRC_ALPHA_SATURATE is min(as, 1 - ad) for RGB and 1 for alpha.
inline int blendFactor8(GLenum f, int c, const uint8_t* s, const uint8_t* d, const uint8_t* constant) {
  switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 255;
    case GL_SRC_COLOR: return s[c];
    case GL_ONE_MINUS_SRC_COLOR: return 255 - s[c];
    case GL_DST_COLOR: return d[c];
    case GL_ONE_MINUS_DST_COLOR: return 255 - d[c];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 255 - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 255 - d[3];
    case GL_CONSTANT_COLOR: return constant[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255 - constant[c];
    case GL_CONSTANT_ALPHA: return constant[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255 - constant[3];
    case GL_SRC_ALPHA_SATURATE: return c == 3 ? 255 : std::min<int>(s[3], 255 - d[3]);
    default: return 0;
  }
}

inline float blendFactorF(GLenum f, int c, const float* s, const float* d, const float* constant) {
  switch (f) {
    case GL_ZERO: return 0.0f;
    case GL_ONE: return 1.0f;
    case GL_SRC_COLOR: return s[c];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[c];
    case GL_DST_COLOR: return d[c];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - d[c];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    case GL_CONSTANT_COLOR: return constant[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - constant[c];
    case GL_CONSTANT_ALPHA: return constant[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0f - constant[3];
    case GL_SRC_ALPHA_SATURATE: return c == 3 ? 1.0f : std::min(s[3], 1.0f - d[3]);
    default: return 0.0f;
  }
}

// llvmpipe blends RGBA8 in 8-bit integers (lp_build_blend_aos, lp_build_mul_norm): a*b/255 as
// ((p + (p >> 8) + 128) >> 8) with p = a*b; GL_ONE and GL_ZERO take the operand or nothing.
inline int mul8(int a, int factor) {
  if (factor == 255) return a;
  if (factor == 0) return 0;
  int p = a * factor;
  p += p >> 8;
  p += 128;
  return p >> 8;
}

inline int combine8(GLenum eq, int s, int d) {
  switch (eq) {
    case GL_FUNC_SUBTRACT: return std::max(0, s - d);
    case GL_FUNC_REVERSE_SUBTRACT: return std::max(0, d - s);
    default: return std::min(255, s + d);
  }
}

inline void writeFragment(const RasterState& rs, const Fragment& f) {
  Framebuffer& fb = *rs.fb;
  const ColorOps& ops = rs.colorOps;
  const size_t index = static_cast<size_t>(f.y) * static_cast<size_t>(fb.width) + static_cast<size_t>(f.x);
  const bool unorm = fb.storage == ColorStorage::Unorm8;
  if (ops.alphaTest && !alphaPasses(ops.alphaFunc, f.color[3], ops.alphaRefUnclamped, unorm)) return;
  if (rs.depthTest) {
    const uint32_t z = fb.depthBits == 16 ? mesa::floatToZ16(f.z) : mesa::floatToZ24(f.z);
    if (!depthPasses(rs.depthFunc, z, fb.depth[index])) return;
    if (rs.depthWrite) fb.depth[index] = z;
  }
  if (unorm) {
    uint8_t* p = &fb.color8[index * 4];
    uint8_t s[4];
    for (int c = 0; c < 4; ++c) s[c] = mesa::floatToUnorm8(f.color[c]);
    uint8_t out[4] = {s[0], s[1], s[2], s[3]};
    if (ops.blend) {
      uint8_t k[4];
      for (int c = 0; c < 4; ++c) k[c] = mesa::floatToUnorm8(ops.blendColor[c]);
      for (int c = 0; c < 4; ++c) {
        const bool alpha = c == 3;
        const GLenum eq = alpha ? ops.equationAlpha : ops.equationRGB;
        if (eq == GL_MIN || eq == GL_MAX) {
          out[c] = eq == GL_MIN ? std::min(s[c], p[c]) : std::max(s[c], p[c]);
          continue;
        }
        const int sf = blendFactor8(alpha ? ops.srcAlpha : ops.srcRGB, c, s, p, k);
        const int df = blendFactor8(alpha ? ops.dstAlpha : ops.dstRGB, c, s, p, k);
        out[c] = static_cast<uint8_t>(combine8(eq, mul8(s[c], sf), mul8(p[c], df)));
      }
    }
    for (int c = 0; c < 4; ++c)
      if (ops.colorMask[c]) p[c] = out[c];
  } else {
    float* p = &fb.colorF[index * 4];
    float out[4] = {f.color[0], f.color[1], f.color[2], f.color[3]};
    if (ops.blend) {
      // Float buffers: s*sf + d*df with unfused multiplies, the add last.
      for (int c = 0; c < 4; ++c) {
        const bool alpha = c == 3;
        const GLenum eq = alpha ? ops.equationAlpha : ops.equationRGB;
        const float sv = f.color[c], dv = p[c];
        if (eq == GL_MIN || eq == GL_MAX) {
          out[c] = eq == GL_MIN ? std::min(sv, dv) : std::max(sv, dv);
          continue;
        }
        const float st = sv * blendFactorF(alpha ? ops.srcAlpha : ops.srcRGB, c, f.color, p, ops.blendColor.data());
        const float dt = dv * blendFactorF(alpha ? ops.dstAlpha : ops.dstRGB, c, f.color, p, ops.blendColor.data());
        out[c] = eq == GL_FUNC_SUBTRACT ? st - dt : eq == GL_FUNC_REVERSE_SUBTRACT ? dt - st : st + dt;
      }
    }
    for (int c = 0; c < 4; ++c)
      if (ops.colorMask[c]) p[c] = out[c];
  }
}

}  // namespace glff
