// The drop-in: Mesa's OSMesa API and every gl* entry point, each forwarding to the current
// glff::Context. Semantics follow Mesa 22.3's gallium OSMesa front end
// (src/gallium/frontends/osmesa/osmesa.c): formats and types it accepts, the depth/stencil format
// it picks, and that the user's buffer is written only at glFlush/glFinish (flush_front), bottom
// row first unless OSMESA_Y_UP is 0.
#include <GL/osmesa.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <vector>

#include <glff/context.h>

#include "mesa_rules.h"

struct osmesa_context {
  std::unique_ptr<glff::Context> gl;
  GLenum format = GL_RGBA;
  int depthBits = 0, stencilBits = 0;
  // The buffer bound by OSMesaMakeCurrent.
  void* buffer = nullptr;
  GLenum type = 0;
  int width = 0, height = 0;
  bool bound = false;
  int rowLength = 0;  // OSMESA_ROW_LENGTH; 0 means the width
  bool yUp = true;    // OSMESA_Y_UP
  // OSMesaGetDepthBuffer's copy, refreshed at every flush once requested.
  std::vector<uint32_t> zs;
  std::vector<uint16_t> zs16;
  bool zsRequested = false;
};

namespace {

thread_local OSMesaContext current = nullptr;

// osmesa_choose_format: which (format, type) pairs give a colour buffer.
bool formatSupported(GLenum format, GLenum type) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
      return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_FLOAT;
    case OSMESA_RGB_565:
      return type == GL_UNSIGNED_SHORT_5_6_5;
    default:
      return false;  // OSMESA_BGR and OSMESA_COLOR_INDEX have no gallium format
  }
}

int bytesPerPixel(GLenum format, GLenum type) {
  const int channels = format == OSMESA_RGB ? 3 : 4;
  switch (type) {
    case GL_UNSIGNED_BYTE: return channels;
    case GL_UNSIGNED_SHORT: return channels * 2;
    case GL_FLOAT: return channels * 4;
    default: return 2;  // 5_6_5
  }
}

uint16_t toUnorm(float c, float max) {
  if (!(c > 0.0f)) return 0;
  if (c >= 1.0f) return static_cast<uint16_t>(max);
  return static_cast<uint16_t>(glff::mesa::iroundEven(c * max));
}

// osmesa_st_framebuffer_flush_front + osmesa_read_buffer: the rendered image into the user's buffer.
void writeUserBuffer(OSMesaContext c) {
  if (!c->bound || !c->buffer) return;
  glff::Context& gl = *c->gl;
  const int w = c->width, h = c->height;
  const int bpp = bytesPerPixel(c->format, c->type);
  const size_t stride = static_cast<size_t>(bpp) * (c->rowLength ? c->rowLength : w);
  const void* src = gl.colorBuffer();
  const bool eightBit = c->type == GL_UNSIGNED_BYTE || c->type == GL_UNSIGNED_SHORT_5_6_5;
  for (int row = 0; row < h; ++row) {
    // Internal row 0 is the top; with Y_UP the user's row 0 is the bottom.
    const int dstRow = c->yUp ? h - 1 - row : row;
    uint8_t* dst = static_cast<uint8_t*>(c->buffer) + stride * dstRow;
    for (int x = 0; x < w; ++x) {
      const size_t i = (static_cast<size_t>(row) * w + x) * 4;
      if (eightBit) {
        const uint8_t* p = static_cast<const uint8_t*>(src) + i;
        uint8_t* d = dst + static_cast<size_t>(x) * bpp;
        switch (c->format) {
          case OSMESA_BGRA: d[0] = p[2]; d[1] = p[1]; d[2] = p[0]; d[3] = p[3]; break;
          case OSMESA_ARGB: d[0] = p[3]; d[1] = p[0]; d[2] = p[1]; d[3] = p[2]; break;
          case OSMESA_RGB: d[0] = p[0]; d[1] = p[1]; d[2] = p[2]; break;
          case OSMESA_RGB_565: {
            // llvmpipe packs B5G6R5 from the unorm8 values by truncation (measured: RNE to 5 bits
            // differs on 54 of 256 levels, r8 >> 3 on none).
            const uint16_t v = static_cast<uint16_t>(((p[0] >> 3) << 11) | ((p[1] >> 2) << 5) | (p[2] >> 3));
            std::memcpy(d, &v, 2);
            break;
          }
          default: std::memcpy(d, p, 4);
        }
        continue;
      }
      const float* p = static_cast<const float*>(src) + i;
      const int channels = c->format == OSMESA_RGB ? 3 : 4;
      if (c->type == GL_FLOAT) {
        std::memcpy(dst + static_cast<size_t>(x) * bpp, p, sizeof(float) * channels);
      } else {
        // R16G16B16(A16)_UNORM for every 4-channel format: Mesa has no BGRA/ARGB 16-bit format.
        uint16_t v[4];
        for (int ch = 0; ch < channels; ++ch) v[ch] = toUnorm(p[ch], 65535.0f);
        std::memcpy(dst + static_cast<size_t>(x) * bpp, v, sizeof(uint16_t) * channels);
      }
    }
  }
  if (c->zsRequested) {
    const uint32_t* z = gl.depthBuffer();
    if (z) {
      for (int row = 0; row < h; ++row) {
        const int dstRow = h - 1 - row;  // the depth copy is always flipped
        for (int x = 0; x < w; ++x) {
          const uint32_t v = z[static_cast<size_t>(row) * w + x];
          if (gl.depthBits() == 16) c->zs16[static_cast<size_t>(dstRow) * w + x] = static_cast<uint16_t>(v);
          else c->zs[static_cast<size_t>(dstRow) * w + x] = v;
        }
      }
    }
  }
}

template <class T>
T nothing() {
  if constexpr (!std::is_void_v<T>) return T{};
}

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
  GLenum format = GL_RGBA;
  int depthBits = 0, stencilBits = 0;
  glff::Precision precision = glff::Precision::Default;
  if (!attribList) return nullptr;
  for (int i = 0; attribList[i]; i += 2) {
    const int v = attribList[i + 1];
    switch (attribList[i]) {
      case OSMESA_FORMAT:
        if (v != OSMESA_COLOR_INDEX && v != OSMESA_RGBA && v != OSMESA_BGRA && v != OSMESA_ARGB && v != OSMESA_RGB &&
            v != OSMESA_BGR && v != OSMESA_RGB_565)
          return nullptr;
        format = static_cast<GLenum>(v);
        break;
      case OSMESA_DEPTH_BITS:
        if (v < 0) return nullptr;
        depthBits = v;
        break;
      case OSMESA_STENCIL_BITS:
        if (v < 0) return nullptr;
        stencilBits = v;
        break;
      case OSMESA_ACCUM_BITS:
        if (v < 0) return nullptr;
        break;
      case OSMESA_PROFILE:
        if (v != OSMESA_CORE_PROFILE && v != OSMESA_COMPAT_PROFILE) return nullptr;
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION:
        if (v < 1) return nullptr;
        break;
      case OSMESA_CONTEXT_MINOR_VERSION:
        if (v < 0) return nullptr;
        break;
      case OSMESA_GLFF_PRECISION:
        if (v == OSMESA_GLFF_PRECISION_MESA) precision = glff::Precision::Mesa;
        else if (v == OSMESA_GLFF_PRECISION_PRECISE) precision = glff::Precision::Precise;
        else if (v == OSMESA_GLFF_PRECISION_FAST) precision = glff::Precision::Fast;
        else return nullptr;
        break;
      default:
        std::fprintf(stderr, "Bad attribute in OSMesaCreateContextAttribs()\n");
        return nullptr;
    }
  }
  // The depth/stencil format OSMesa picks: Z24S8, S8 only, Z24X8 or Z16.
  glff::ContextConfig config;
  if (depthBits > 0 && stencilBits > 0) config.depthBits = 24;
  else if (stencilBits > 0) config.depthBits = 0;
  else if (depthBits >= 24) config.depthBits = 24;
  else if (depthBits >= 16) config.depthBits = 16;
  else config.depthBits = 0;
  config.stencilBits = stencilBits > 0 ? 8 : 0;
  config.precision = precision;
  auto* c = new osmesa_context;
  c->gl = std::make_unique<glff::Context>(config);
  c->format = format;
  c->depthBits = config.depthBits;
  c->stencilBits = config.stencilBits;
  c->gl->setFlushCallback([c] { writeUserBuffer(c); });
  return c;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                      GLint accumBits, OSMesaContext sharelist) {
  const int attribs[] = {OSMESA_FORMAT,       static_cast<int>(format), OSMESA_DEPTH_BITS, depthBits,
                         OSMESA_STENCIL_BITS, stencilBits,               OSMESA_ACCUM_BITS, accumBits,
                         0};
  return OSMesaCreateContextAttribs(attribs, sharelist);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c) {
  if (!c) return;
  if (current == c) current = nullptr;
  delete c;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void* buffer, GLenum type, GLsizei width,
                                             GLsizei height) {
  if (!c && !buffer) {
    current = nullptr;
    return GL_TRUE;
  }
  if (!c || !buffer || width < 1 || height < 1) return GL_FALSE;
  if (!formatSupported(c->format, type)) {
    std::fprintf(stderr, "OSMesaMakeCurrent(unsupported format/type)\n");
    return GL_FALSE;
  }
  const glff::ColorStorage storage = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT_5_6_5
                                          ? glff::ColorStorage::Unorm8
                                          : glff::ColorStorage::Float;
  // A buffer of another size or format gets a new (zeroed) internal framebuffer; the same one
  // keeps its contents. The user's buffer is not read (osmesa.c: "XXX").
  if (!c->bound || c->width != width || c->height != height || c->type != type ||
      c->gl->colorStorage() != storage) {
    // A buffer larger than memory: Mesa 22.3 returns GL_TRUE and crashes at the first draw
    // (100000 x 100000); glff refuses it and the context keeps what it had (docs/robustness.md).
    try {
      c->gl->setFramebuffer(width, height, storage);
    } catch (const std::exception&) {
      std::fprintf(stderr, "glff: OSMesaMakeCurrent(%d x %d): no memory for a framebuffer of that size\n", width, height);
      return GL_FALSE;
    }
    c->zs.clear();
    c->zs16.clear();
    c->zsRequested = false;
  }
  c->buffer = buffer;
  c->type = type;
  c->width = width;
  c->height = height;
  c->bound = true;
  current = c;
  return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return current; }

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  if (!current) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      // Mesa 22.3 takes a negative row length and then writes before the user's buffer; glff
      // refuses it and keeps the row length it had (docs/robustness.md).
      if (value < 0) {
        std::fprintf(stderr, "glff: OSMesaPixelStore(OSMESA_ROW_LENGTH, %d): a negative row length is refused\n", value);
        return;
      }
      current->rowLength = value;
      break;
    case OSMESA_Y_UP: current->yUp = value != 0; break;
    default: std::fprintf(stderr, "Invalid pname in OSMesaPixelStore()\n");
  }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  if (!value) return;
  OSMesaContext c = current;
  switch (pname) {
    case OSMESA_WIDTH: *value = c && c->bound ? c->width : 0; return;
    case OSMESA_HEIGHT: *value = c && c->bound ? c->height : 0; return;
    case OSMESA_FORMAT: if (c) *value = static_cast<GLint>(c->format); return;
    case OSMESA_TYPE: if (c) *value = static_cast<GLint>(c->type); return;
    case OSMESA_ROW_LENGTH: if (c) *value = c->rowLength; return;
    case OSMESA_Y_UP: if (c) *value = c->yUp; return;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: *value = 16384; return;  // llvmpipe's PIPE_CAP_MAX_TEXTURE_2D_SIZE
    default: std::fprintf(stderr, "Invalid pname in OSMesaGetIntegerv()\n");
  }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytesPerValue,
                                                void** buffer) {
  if (!c || !width || !height || !bytesPerValue || !buffer) return GL_FALSE;
  if (!c->bound || c->depthBits == 0) {
    *width = *height = *bytesPerValue = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  *width = c->width;
  *height = c->height;
  *bytesPerValue = c->depthBits == 16 ? 2 : 4;
  if (!c->zsRequested) {
    // The first request snapshots the depth buffer; later flushes refresh the copy.
    c->zsRequested = true;
    const size_t n = static_cast<size_t>(c->width) * c->height;
    if (c->depthBits == 16) c->zs16.assign(n, 0);
    else c->zs.assign(n, 0);
    const uint32_t* z = c->gl->depthBuffer();
    for (int row = 0; row < c->height && z; ++row)
      for (int x = 0; x < c->width; ++x) {
        const uint32_t v = z[static_cast<size_t>(row) * c->width + x];
        const size_t d = static_cast<size_t>(c->height - 1 - row) * c->width + x;
        if (c->depthBits == 16) c->zs16[d] = static_cast<uint16_t>(v);
        else c->zs[d] = v;
      }
  }
  *buffer = c->depthBits == 16 ? static_cast<void*>(c->zs16.data()) : static_cast<void*>(c->zs.data());
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format,
                                                void** buffer) {
  if (!c || !width || !height || !format || !buffer) return GL_FALSE;
  if (!c->bound) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  *width = c->width;
  *height = c->height;
  *format = static_cast<GLint>(c->format);
  *buffer = c->buffer;
  return GL_TRUE;
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean) { glff::warnUnimplemented("OSMesaColorClamp", "it is ignored"); }

GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext, const char*, unsigned) {
  glff::warnUnimplemented("OSMesaPostprocess", "it is ignored");
}

// Every gl* entry point forwards to the current context; with none current, it does nothing, as
// Mesa's no-op dispatch does.
#define GLFF_ENTRY(ret, name, params, args)           \
  GLAPI ret GLAPIENTRY gl##name params {               \
    if (!current) return nothing<ret>();               \
    return current->gl->name args;                     \
  }
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY

GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  struct Entry {
    const char* name;
    OSMESAproc fn;
  };
  static const Entry table[] = {
      {"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(&OSMesaCreateContext)},
      {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextExt)},
      {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextAttribs)},
      {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(&OSMesaDestroyContext)},
      {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent)},
      {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(&OSMesaGetCurrentContext)},
      {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(&OSMesaPixelStore)},
      {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(&OSMesaGetIntegerv)},
      {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetDepthBuffer)},
      {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetColorBuffer)},
      {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(&OSMesaGetProcAddress)},
      {"OSMesaColorClamp", reinterpret_cast<OSMESAproc>(&OSMesaColorClamp)},
      {"OSMesaPostprocess", reinterpret_cast<OSMESAproc>(&OSMesaPostprocess)},
#define GLFF_ENTRY(ret, name, params, args) {"gl" #name, reinterpret_cast<OSMESAproc>(&gl##name)},
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
  };
  if (!funcName) return nullptr;
  for (const Entry& e : table)
    if (std::strcmp(e.name, funcName) == 0) return e.fn;
  return nullptr;
}

}  // extern "C"
