// glReadPixels (GL 1.5 section 4.3.2) for the colour formats GL_RGBA, GL_RGB, GL_BGRA, GL_BGR,
// GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA with GL_UNSIGNED_BYTE and
// GL_FLOAT, and GL_DEPTH_COMPONENT with GL_UNSIGNED_INT, GL_UNSIGNED_SHORT and GL_FLOAT. The pack
// state (alignment, row length, skip pixels/rows, swap bytes) applies; rows are written bottom-up
// (window coordinates); the part of the rectangle outside the framebuffer is not written
// (_mesa_clip_readpixels). The conversions are Mesa's, checked against OSMesa:
//   unorm8 -> float:  c * (1.0f / 255)
//   float -> ubyte:   round to nearest even of clamp(c) * 255
//   Z24 -> uint:      (z << 8) | (z >> 16);  Z24 -> float: (float)(z * (1.0 / 0xffffff))
//   Z16 -> uint:      (z << 16) | z;         Z16 -> float: z * (float)(1.0 / 0xffff)
//   Z -> ushort:      round half even of float(z) * 65535.0f; with swapped bytes Z -> uint goes
//                     through the float too: (uint)((double)float(z) * 4294967295.0)
#include <algorithm>
#include <cmath>
#include <cstring>

#include "client_arrays.h"
#include "context_impl.h"

namespace glff {

namespace {

int componentsOf(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

bool validFormat(GLenum f) {
  switch (f) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_DEPTH_STENCIL:
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_RGB: case GL_RGBA: case GL_BGR:
    case GL_BGRA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA: case GL_RG: case GL_ABGR_EXT:
      return true;
    default: return false;
  }
}

bool validType(GLenum t) {
  switch (t) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_INT:
    case GL_INT: case GL_FLOAT: case GL_HALF_FLOAT: case GL_BITMAP:
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_24_8: case GL_UNSIGNED_INT_10F_11F_11F_REV: case GL_UNSIGNED_INT_5_9_9_9_REV:
    case GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
      return true;
    default: return false;
  }
}

// Float to unorm8 as Mesa packs it (_mesa_float_to_unorm: clamp, then round half to even).
uint8_t floatToUbyte(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  return static_cast<uint8_t>(std::lrintf(v * 255.0f));
}

}  // namespace

void Context::exec_ReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                         GLvoid* pixels) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  c.flushVertices();
  if (width < 0 || height < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  const Framebuffer& fb = c.fb;
  const bool depthRead = format == GL_DEPTH_COMPONENT;
  // _mesa_get_read_renderbuffer_for_format: colour formats read the colour buffer, depth formats the
  // depth buffer, anything else (invalid enums included) the stencil buffer; none is an error.
  const bool colorLike = (componentsOf(format) > 0 && !depthRead) || format == GL_RG || format == GL_ABGR_EXT ||
                         format == GL_COLOR_INDEX || (format >= 1 && format <= 4) || format == GL_R3_G3_B2 ||
                         (format >= GL_ALPHA4 && format <= GL_RGBA16);
  const bool depthLike = depthRead || format == GL_DEPTH_STENCIL;
  if ((depthLike && !fb.hasDepth()) || (!colorLike && !depthLike && c.config.stencilBits == 0)) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (!validFormat(format) || !validType(type)) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  const bool colorFormat = !depthRead && format != GL_DEPTH_STENCIL && format != GL_STENCIL_INDEX &&
                           format != GL_COLOR_INDEX;
  const bool supported = depthRead ? (type == GL_UNSIGNED_INT || type == GL_UNSIGNED_SHORT || type == GL_FLOAT)
                                   : (colorFormat && componentsOf(format) > 0 &&
                                      (type == GL_UNSIGNED_BYTE || type == GL_FLOAT));
  if (!supported) {
    // Valid enums in a combination glff does not read (packed types, integer types, stencil...).
    warnUnimplemented(("glReadPixels(" + enumName(format) + ", " + enumName(type) + ")").c_str());
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (width == 0 || height == 0 || !pixels) return;

  const PixelStore& ps = c.arrays.pack;
  const int n = componentsOf(format);
  const int bytes = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  const int64_t elem = int64_t(n) * bytes;

  // The part of the rectangle inside the framebuffer.
  const int64_t x0 = std::max<int64_t>(x, 0), y0 = std::max<int64_t>(y, 0);
  const int64_t x1 = std::min<int64_t>(int64_t(x) + width, fb.width);
  const int64_t y1 = std::min<int64_t>(int64_t(y) + height, fb.height);
  if (x0 >= x1 || y0 >= y1) return;
  // Only now: with nothing to write, pack offsets too large for any buffer (skip rows times a
  // row length near 2^31) must not be computed at all.
  int64_t rowStride = 0, origin = 0;
  if (!packLayout(ps, width, n, bytes, y1 - y, x1 - x, rowStride, origin)) return;
  uint8_t* base = static_cast<uint8_t*>(pixels) + origin;

  auto store = [&](uint8_t* dst, const void* src) {
    if (ps.swapBytes && bytes > 1) {
      const uint8_t* s = static_cast<const uint8_t*>(src);
      for (int i = 0; i < bytes; ++i) dst[i] = s[bytes - 1 - i];
    } else {
      std::memcpy(dst, src, bytes);
    }
  };

  for (int64_t wy = y0; wy < y1; ++wy) {
    const int64_t fbRow = fb.height - 1 - wy;  // the framebuffer's row 0 is the top
    uint8_t* out = base + (wy - y) * rowStride + (x0 - x) * elem;
    for (int64_t wx = x0; wx < x1; ++wx, out += elem) {
      const size_t pix = static_cast<size_t>(fbRow) * fb.width + wx;
      if (depthRead) {
        const uint32_t z = fb.depth[pix];
        // u_format_zs.c: Z16 scales in float, Z24 in double.
        const float zf = fb.depthBits == 16 ? static_cast<float>(z * static_cast<float>(1.0 / 0xffff))
                                            : static_cast<float>(z * (1.0 / 0xffffff));
        if (type == GL_UNSIGNED_INT && !ps.swapBytes) {
          // read_uint_depth_pixels: the exact widening of the stored value.
          const uint32_t v = fb.depthBits == 16 ? (z << 16) | z : (z << 8) | (z >> 16);
          store(out, &v);
        } else if (type == GL_UNSIGNED_INT) {
          // The general path (swapped bytes): through the float, FLOAT_TO_UINT.
          const uint32_t v = static_cast<uint32_t>(static_cast<double>(zf) * 4294967295.0);
          store(out, &v);
        } else if (type == GL_FLOAT) {
          store(out, &zf);
        } else {
          const uint16_t v = static_cast<uint16_t>(std::lrintf(zf * 65535.0f));  // CLAMPED_FLOAT_TO_USHORT
          store(out, &v);
        }
        continue;
      }
      // RGBA of the pixel, as floats and as unorm8 (only the one the buffer stores is exact).
      float f[4];
      uint8_t b[4];
      if (fb.storage == ColorStorage::Unorm8) {
        std::memcpy(b, &fb.color8[pix * 4], 4);
        for (int i = 0; i < 4; ++i) f[i] = static_cast<float>(b[i]) * (1.0f / 255.0f);
      } else {
        std::memcpy(f, &fb.colorF[pix * 4], sizeof f);
        for (int i = 0; i < 4; ++i) b[i] = floatToUbyte(f[i]);
      }
      int sel[4] = {0, 1, 2, 3};
      bool lum = false;
      switch (format) {
        case GL_RED: sel[0] = 0; break;
        case GL_GREEN: sel[0] = 1; break;
        case GL_BLUE: sel[0] = 2; break;
        case GL_ALPHA: sel[0] = 3; break;
        case GL_BGR: case GL_BGRA: sel[0] = 2; sel[2] = 0; break;
        case GL_LUMINANCE: case GL_LUMINANCE_ALPHA: lum = true; sel[1] = 3; break;
        default: break;
      }
      for (int i = 0; i < n; ++i) {
        float fv = f[sel[i]];
        uint8_t bv = b[sel[i]];
        if (lum && i == 0) {
          // L = R + G + B, clamped (read_rgba_pixels / _mesa_pack_rgba_span_float).
          fv = std::min(f[0] + f[1] + f[2], 1.0f);
          bv = floatToUbyte(fv);
        }
        if (type == GL_UNSIGNED_BYTE) out[i] = bv;
        else store(out + i * 4, &fv);
      }
    }
  }
}

}  // namespace glff
