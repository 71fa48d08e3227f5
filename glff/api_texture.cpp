// Texture objects, images, parameters and the environment of unit 0 (main/texobj.c, teximage.c,
// texparam.c, texenv.c as Mesa 22.3 runs them with llvmpipe). 2D textures of the GL 1.x 8-bit
// formats from GL_UNSIGNED_BYTE or GL_FLOAT client data; the other targets and types warn and
// record GL_INVALID_OPERATION.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "context_impl.h"
#include "display_list.h"
#include "mesa_rules.h"

namespace glff {

TextureState::TextureState()
    : default1D(std::make_shared<TextureObject>()),
      default2D(std::make_shared<TextureObject>()),
      default3D(std::make_shared<TextureObject>()),
      defaultCube(std::make_shared<TextureObject>()) {
  default1D->target = GL_TEXTURE_1D;
  default2D->target = GL_TEXTURE_2D;
  default3D->target = GL_TEXTURE_3D;
  defaultCube->target = GL_TEXTURE_CUBE_MAP;
  unit.bound1D = default1D;
  unit.bound2D = default2D;
  unit.bound3D = default3D;
  unit.boundCube = defaultCube;
}

namespace {

// The base format of a GL 1.x internal format (teximage.c _mesa_base_tex_format), 0 if invalid.
// `eightBits`: llvmpipe stores it with 8 bits per channel (st_format.c's choices for these).
GLenum baseFormatOf(GLint internal, bool& eightBits) {
  eightBits = true;
  switch (internal) {
    case 1: case GL_LUMINANCE: case GL_LUMINANCE8: return GL_LUMINANCE;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE8_ALPHA8: return GL_LUMINANCE_ALPHA;
    case 3: case GL_RGB: case GL_RGB8: return GL_RGB;
    case 4: case GL_RGBA: case GL_RGBA8: return GL_RGBA;
    case GL_ALPHA: case GL_ALPHA8: return GL_ALPHA;
    case GL_INTENSITY: case GL_INTENSITY8: return GL_INTENSITY;
  }
  eightBits = false;
  switch (internal) {
    case GL_LUMINANCE4: case GL_LUMINANCE12: case GL_LUMINANCE16: return GL_LUMINANCE;
    case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16: return GL_LUMINANCE_ALPHA;
    case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB10: case GL_RGB12: case GL_RGB16: return GL_RGB;
    case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGB10_A2: case GL_RGBA12: case GL_RGBA16: return GL_RGBA;
    case GL_ALPHA4: case GL_ALPHA12: case GL_ALPHA16: return GL_ALPHA;
    case GL_INTENSITY4: case GL_INTENSITY12: case GL_INTENSITY16: return GL_INTENSITY;
  }
  return 0;
}

// Components of a client pixel format, 0 for one glTexImage does not take.
int formatComponents(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
  }
  return 0;
}

bool validType(GLenum type) {
  return oneOf(type, {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
                      GL_HALF_FLOAT, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                      GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                      GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
                      GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV});
}

// The client types llvmpipe stores with 8 bits per channel (research/texturing/formats):
// GL_UNSIGNED_SHORT and most packed types choose other storage, which glff does not have yet.
int typeBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

// Whether the unpack state's offsets of a w x h image fit in 64 bits (skip rows times a row length
// near 2^31 need not): where they do not, no memory could hold what the state describes.
bool unpackAddressable(const PixelStore& ps, int w, int h, GLenum format, GLenum type) {
  const int64_t elem = int64_t(formatComponents(format)) * typeBytes(type);
  const int64_t rowPixels = ps.rowLength > 0 ? ps.rowLength : w;
  int64_t row = 0, skip = 0, last = 0;
  return !__builtin_mul_overflow(rowPixels, elem + ps.alignment, &row) &&
         !__builtin_mul_overflow(int64_t(ps.skipRows) + h, row, &skip) &&
         !__builtin_mul_overflow(int64_t(ps.skipPixels) + w, elem, &last) && !__builtin_add_overflow(skip, last, &last);
}

// An RGBA group as a texel of `base` stores it, the way the sampler sees it: R, G, B, A; R, G, B, 1;
// L = R copied to R, G and B; A alone; I = R in all four (GL 1.5 table 3.15).
void storeTexel(const uint8_t rgba[4], GLenum base, uint8_t t[4]) {
  switch (base) {
    case GL_RGBA: std::copy(rgba, rgba + 4, t); break;
    case GL_RGB: t[0] = rgba[0], t[1] = rgba[1], t[2] = rgba[2], t[3] = 255; break;
    case GL_LUMINANCE: t[0] = t[1] = t[2] = rgba[0], t[3] = 255; break;
    case GL_LUMINANCE_ALPHA: t[0] = t[1] = t[2] = rgba[0], t[3] = rgba[3]; break;
    case GL_ALPHA: t[0] = t[1] = t[2] = 0, t[3] = rgba[3]; break;
    default: t[0] = t[1] = t[2] = t[3] = rgba[0]; break;  // GL_INTENSITY
  }
}

// A client image converted to what the texture stores: `w` x `h` texels of `base` (RGBA bytes, the
// base format's expansion). Source groups become R, G, B, A with (0, 0, 0, 1) for what they lack and
// luminance copied to R, G and B (GL 1.5 section 3.6.4); floats become bytes as Mesa's
// _mesa_float_to_unorm does (clamp, then x * 255 rounded to even), and so do the integer types
// after _mesa_format_convert's conversion to float (_mesa_snorm_to_float: x * (1 / 127), the most
// negative value -1; _mesa_unorm_to_float: x * (1 / 4294967295)): 10 220 values of the four types
// measured against OSMesa (research/texturing/formats/types.c), none differs.
std::vector<uint8_t> unpackImage(const PixelStore& ps, int w, int h, GLenum format, GLenum type, const void* pixels,
                                 GLenum base) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 4);
  const int n = formatComponents(format);
  const int bytes = typeBytes(type);
  const int64_t rowPixels = ps.rowLength > 0 ? ps.rowLength : w;
  const int64_t elem = int64_t(n) * bytes;
  int64_t rowStride = rowPixels * elem;
  if (bytes < ps.alignment) rowStride = (rowStride + ps.alignment - 1) / ps.alignment * ps.alignment;
  const uint8_t* src = static_cast<const uint8_t*>(pixels) + int64_t(ps.skipRows) * rowStride + int64_t(ps.skipPixels) * elem;
  auto channel = [&](const uint8_t* p, int k) -> uint8_t {
    if (type == GL_UNSIGNED_BYTE) return p[k];
    if (type == GL_BYTE) {
      const int8_t v = static_cast<int8_t>(p[k]);
      return mesa::floatToUnorm8(v == -128 ? -1.0f : static_cast<float>(v) * (1.0f / 127.0f));
    }
    uint8_t b[4];
    std::memcpy(b, p + bytes * k, static_cast<size_t>(bytes));
    if (ps.swapBytes) std::reverse(b, b + bytes);
    if (type == GL_SHORT) {
      int16_t v;
      std::memcpy(&v, b, 2);
      return mesa::floatToUnorm8(v == -32768 ? -1.0f : static_cast<float>(v) * (1.0f / 32767.0f));
    }
    if (type == GL_INT) {
      int32_t v;
      std::memcpy(&v, b, 4);
      return mesa::floatToUnorm8(v == INT32_MIN ? -1.0f : static_cast<float>(v) * (1.0f / 2147483647.0f));
    }
    if (type == GL_UNSIGNED_INT) {
      uint32_t v;
      std::memcpy(&v, b, 4);
      return mesa::floatToUnorm8(static_cast<float>(v) * (1.0f / 4294967295.0f));
    }
    float f;
    std::memcpy(&f, b, 4);
    return mesa::floatToUnorm8(f);  // _mesa_float_to_unorm: the colour write's rule
  };
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = src + y * rowStride;
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = row + x * elem;
      uint8_t rgba[4] = {0, 0, 0, 255};
      switch (format) {
        case GL_RED: rgba[0] = channel(p, 0); break;
        case GL_GREEN: rgba[1] = channel(p, 0); break;
        case GL_BLUE: rgba[2] = channel(p, 0); break;
        case GL_ALPHA: rgba[3] = channel(p, 0); break;
        case GL_LUMINANCE: rgba[0] = rgba[1] = rgba[2] = channel(p, 0); break;
        case GL_LUMINANCE_ALPHA: rgba[0] = rgba[1] = rgba[2] = channel(p, 0), rgba[3] = channel(p, 1); break;
        case GL_RGB: for (int k = 0; k < 3; ++k) rgba[k] = channel(p, k); break;
        case GL_BGR: for (int k = 0; k < 3; ++k) rgba[2 - k] = channel(p, k); break;
        case GL_RGBA: for (int k = 0; k < 4; ++k) rgba[k] = channel(p, k); break;
        case GL_BGRA: rgba[2] = channel(p, 0), rgba[1] = channel(p, 1), rgba[0] = channel(p, 2), rgba[3] = channel(p, 3); break;
      }
      storeTexel(rgba, base, &out[(size_t(y) * w + x) * 4]);
    }
  }
  return out;
}

std::shared_ptr<TextureObject>* boundSlot(ContextImpl& c, GLenum target) {
  TextureUnit& u = c.textures.unit;
  switch (target) {
    case GL_TEXTURE_1D: return &u.bound1D;
    case GL_TEXTURE_2D: return &u.bound2D;
    case GL_TEXTURE_3D: return &u.bound3D;
    case GL_TEXTURE_CUBE_MAP: return &u.boundCube;
  }
  return nullptr;
}

// The texture a parameter call names, or null with GL_INVALID_ENUM.
TextureObject* parameterTarget(ContextImpl& c, GLenum target) {
  std::shared_ptr<TextureObject>* slot = boundSlot(c, target);
  if (!slot) {
    c.setError(GL_INVALID_ENUM);
    return nullptr;
  }
  return slot->get();
}

// The bound unit is unit 0: other units warn (they are not implemented) and record GL_INVALID_OPERATION.
bool unitZero(ContextImpl& c, const char* what) {
  if (c.textures.activeUnit == GL_TEXTURE0) return true;
  warnUnimplemented(what);
  c.setError(GL_INVALID_OPERATION);
  return false;
}

// glTexParameter*v after the target check (set_tex_parameteri / set_tex_parameterf).
void texParameter(ContextImpl& c, TextureObject& t, GLenum pname, const float* v) {
  // A float parameter of an enum or integer pname goes to GLint as x86 converts (cvttss2si: INT_MIN
  // out of range and for NaN), as Mesa's (GLint) cast does there.
  const GLint asInt = lanes::Scalar::truncate(v[0]);
  const GLenum e = static_cast<GLenum>(asInt);
  auto set = [&](GLenum& field, std::initializer_list<GLenum> allowed) {
    if (!oneOf(e, allowed)) return c.setError(GL_INVALID_ENUM);
    setState(c, GL_TEXTURE_BIT, field, e);
  };
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      return set(t.minFilter, {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                               GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR});
    case GL_TEXTURE_MAG_FILTER: return set(t.magFilter, {GL_NEAREST, GL_LINEAR});
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R:
      return set(pname == GL_TEXTURE_WRAP_S ? t.wrapS : pname == GL_TEXTURE_WRAP_T ? t.wrapT : t.wrapR,
                 {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT});
    case GL_TEXTURE_BORDER_COLOR:
      c.flushVertices();
      c.changed(GL_TEXTURE_BIT);
      // Every query and the sampler see it clamped to [0, 1] (float buffers too: measured).
      for (int k = 0; k < 4; ++k) t.borderColor[k] = mesa::saturate(v[k]);
      return;
    case GL_TEXTURE_PRIORITY: return setState(c, GL_TEXTURE_BIT, t.priority, std::clamp(v[0], 0.0f, 1.0f));
    case GL_TEXTURE_MIN_LOD: return setState(c, GL_TEXTURE_BIT, t.minLod, v[0]);
    case GL_TEXTURE_MAX_LOD: return setState(c, GL_TEXTURE_BIT, t.maxLod, v[0]);
    case GL_TEXTURE_LOD_BIAS: return setState(c, GL_TEXTURE_BIT, t.lodBias, v[0]);
    case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL: {
      const GLint level = asInt;
      if (level < 0) return c.setError(GL_INVALID_VALUE);
      return setState(c, GL_TEXTURE_BIT, pname == GL_TEXTURE_BASE_LEVEL ? t.baseLevel : t.maxLevel, level);
    }
    case GL_GENERATE_MIPMAP: return setState(c, GL_TEXTURE_BIT, t.generateMipmap, v[0] != 0.0f);
    case GL_TEXTURE_COMPARE_MODE: return set(t.compareMode, {GL_NONE, GL_COMPARE_R_TO_TEXTURE});
    case GL_TEXTURE_COMPARE_FUNC:
      return set(t.compareFunc, {GL_LEQUAL, GL_GEQUAL, GL_LESS, GL_GREATER, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER});
    case GL_DEPTH_TEXTURE_MODE: return set(t.depthMode, {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED});
  }
  c.setError(GL_INVALID_ENUM);
}

void getTexParameter(ContextImpl& c, GLenum target, GLenum pname, float* out) {
  const TextureObject* t = parameterTarget(c, target);
  if (!t) return;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out[0] = float(t->minFilter); return;
    case GL_TEXTURE_MAG_FILTER: out[0] = float(t->magFilter); return;
    case GL_TEXTURE_WRAP_S: out[0] = float(t->wrapS); return;
    case GL_TEXTURE_WRAP_T: out[0] = float(t->wrapT); return;
    case GL_TEXTURE_WRAP_R: out[0] = float(t->wrapR); return;
    case GL_TEXTURE_BORDER_COLOR: std::copy(t->borderColor, t->borderColor + 4, out); return;
    case GL_TEXTURE_PRIORITY: out[0] = t->priority; return;
    case GL_TEXTURE_RESIDENT: out[0] = 1; return;
    case GL_TEXTURE_MIN_LOD: out[0] = t->minLod; return;
    case GL_TEXTURE_MAX_LOD: out[0] = t->maxLod; return;
    case GL_TEXTURE_LOD_BIAS: out[0] = t->lodBias; return;
    case GL_TEXTURE_BASE_LEVEL: out[0] = float(t->baseLevel); return;
    case GL_TEXTURE_MAX_LEVEL: out[0] = float(t->maxLevel); return;
    case GL_GENERATE_MIPMAP: out[0] = t->generateMipmap ? 1.0f : 0.0f; return;
    case GL_TEXTURE_COMPARE_MODE: out[0] = float(t->compareMode); return;
    case GL_TEXTURE_COMPARE_FUNC: out[0] = float(t->compareFunc); return;
    case GL_DEPTH_TEXTURE_MODE: out[0] = float(t->depthMode); return;
  }
  c.setError(GL_INVALID_ENUM);
}

void texEnv(ContextImpl& c, GLenum target, GLenum pname, const float* v) {
  if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS)
    return setState(c, GL_TEXTURE_BIT, c.textures.unit.lodBias, v[0]);
  if (target != GL_TEXTURE_ENV) return c.setError(GL_INVALID_ENUM);
  TextureUnit& u = c.textures.unit;
  const GLenum e = static_cast<GLenum>(lanes::Scalar::truncate(v[0]));  // an enum as a float
  Combine& k = u.combine;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      if (!oneOf(e, {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE, GL_COMBINE4_NV}))
        return c.setError(GL_INVALID_ENUM);
      return setState(c, GL_TEXTURE_BIT, u.envMode, e);
    }
    case GL_TEXTURE_ENV_COLOR:
      c.flushVertices();
      c.changed(GL_TEXTURE_BIT);
      // Queries and the fragment program see it clamped, with float buffers too (measured).
      for (int i = 0; i < 4; ++i) u.envColor[i] = mesa::saturate(v[i]);
      return;
    // texenv.c set_combiner_mode, set_combiner_source, set_combiner_operand, set_combiner_scale.
    case GL_COMBINE_RGB: case GL_COMBINE_ALPHA: {
      const bool dot3 = oneOf(e, {GL_DOT3_RGB, GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT});
      if ((dot3 && pname != GL_COMBINE_RGB) ||
          (!dot3 && !oneOf(e, {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                               GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI})))
        return c.setError(GL_INVALID_ENUM);
      return setState(c, GL_TEXTURE_BIT, pname == GL_COMBINE_RGB ? k.modeRGB : k.modeA, e);
    }
    case GL_SOURCE0_RGB: case GL_SOURCE1_RGB: case GL_SOURCE2_RGB: case GL_SOURCE3_RGB_NV:
    case GL_SOURCE0_ALPHA: case GL_SOURCE1_ALPHA: case GL_SOURCE2_ALPHA: case GL_SOURCE3_ALPHA_NV: {
      if (!oneOf(e, {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_ZERO, GL_ONE}) &&
          !(e >= GL_TEXTURE0 && e < GL_TEXTURE0 + 8))
        return c.setError(GL_INVALID_ENUM);
      const bool alpha = pname >= GL_SOURCE0_ALPHA;
      const int term = static_cast<int>(pname - (alpha ? GL_SOURCE0_ALPHA : GL_SOURCE0_RGB));
      c.flushVertices();  // FLUSH_VERTICES even when the value does not change
      c.changed(GL_TEXTURE_BIT);
      (alpha ? k.sourceA : k.sourceRGB)[term] = e;
      return;
    }
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: case GL_OPERAND3_RGB_NV:
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: case GL_OPERAND3_ALPHA_NV: {
      const bool alpha = pname >= GL_OPERAND0_ALPHA;
      if (!oneOf(e, {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}) &&
          (alpha || !oneOf(e, {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR})))
        return c.setError(GL_INVALID_ENUM);
      const int term = static_cast<int>(pname - (alpha ? GL_OPERAND0_ALPHA : GL_OPERAND0_RGB));
      c.flushVertices();
      c.changed(GL_TEXTURE_BIT);
      (alpha ? k.operandA : k.operandRGB)[term] = e;
      return;
    }
    case GL_RGB_SCALE: case GL_ALPHA_SCALE: {
      const int shift = v[0] == 1.0f ? 0 : v[0] == 2.0f ? 1 : v[0] == 4.0f ? 2 : -1;
      if (shift < 0) return c.setError(GL_INVALID_VALUE);
      return setState(c, GL_TEXTURE_BIT, pname == GL_RGB_SCALE ? k.shiftRGB : k.shiftA, shift);
    }
  }
  c.setError(GL_INVALID_ENUM);
}

void getTexEnv(ContextImpl& c, GLenum target, GLenum pname, float* out) {
  if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
    out[0] = c.textures.unit.lodBias;
    return;
  }
  if (target != GL_TEXTURE_ENV) return c.setError(GL_INVALID_ENUM);
  const Combine& k = c.textures.unit.combine;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: out[0] = float(c.textures.unit.envMode); return;
    case GL_TEXTURE_ENV_COLOR: std::copy(c.textures.unit.envColor, c.textures.unit.envColor + 4, out); return;
    case GL_COMBINE_RGB: out[0] = float(k.modeRGB); return;
    case GL_COMBINE_ALPHA: out[0] = float(k.modeA); return;
    case GL_SOURCE0_RGB: case GL_SOURCE1_RGB: case GL_SOURCE2_RGB: case GL_SOURCE3_RGB_NV:
      out[0] = float(k.sourceRGB[pname - GL_SOURCE0_RGB]);
      return;
    case GL_SOURCE0_ALPHA: case GL_SOURCE1_ALPHA: case GL_SOURCE2_ALPHA: case GL_SOURCE3_ALPHA_NV:
      out[0] = float(k.sourceA[pname - GL_SOURCE0_ALPHA]);
      return;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: case GL_OPERAND3_RGB_NV:
      out[0] = float(k.operandRGB[pname - GL_OPERAND0_RGB]);
      return;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: case GL_OPERAND3_ALPHA_NV:
      out[0] = float(k.operandA[pname - GL_OPERAND0_ALPHA]);
      return;
    case GL_RGB_SCALE: out[0] = float(1 << k.shiftRGB); return;
    case GL_ALPHA_SCALE: out[0] = float(1 << k.shiftA); return;
  }
  c.setError(GL_INVALID_ENUM);
}

// A plane changes only when a value differs (TEST_EQ_4V), so an equal one flushes nothing.
void setPlane(ContextImpl& c, float* plane, const float* v) {
  if (std::equal(v, v + 4, plane)) return;
  c.flushVertices();
  c.changed(GL_TEXTURE_BIT);
  std::copy(v, v + 4, plane);
}

// glTexGen*v after the other forms made floats of their arguments (texgen.c texgenfv).
void texGen(ContextImpl& c, GLenum coord, GLenum pname, const float* v) {
  if (coord < GL_S || coord > GL_Q) return c.setError(GL_INVALID_ENUM);
  TexGen& g = c.textures.unit.gen[coord - GL_S];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum mode = static_cast<GLenum>(lanes::Scalar::truncate(v[0]));
      if (mode == g.mode) return;
      const bool valid = mode == GL_OBJECT_LINEAR || mode == GL_EYE_LINEAR ||
                         (mode == GL_SPHERE_MAP && (coord == GL_S || coord == GL_T)) ||
                         ((mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP) && coord != GL_Q);
      if (!valid) return c.setError(GL_INVALID_ENUM);
      return setState(c, GL_TEXTURE_BIT, g.mode, mode);
    }
    case GL_OBJECT_PLANE: return setPlane(c, g.objectPlane, v);
    case GL_EYE_PLANE: {
      // The plane through the inverse of the modelview at the call (_mesa_transform_vector).
      Matrix& mv = c.modelview.top();
      mv.analyse();
      float eye[4];
      transformVector(eye, v, mv.inv);
      return setPlane(c, g.eyePlane, eye);
    }
  }
  c.setError(GL_INVALID_ENUM);
}

// Whether the query was valid; Mesa writes nothing otherwise.
bool getTexGen(ContextImpl& c, GLenum coord, GLenum pname, float* out) {
  if (coord < GL_S || coord > GL_Q) return c.setError(GL_INVALID_ENUM), false;
  const TexGen& g = c.textures.unit.gen[coord - GL_S];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: out[0] = float(g.mode); return true;
    case GL_OBJECT_PLANE: std::copy(g.objectPlane, g.objectPlane + 4, out); return true;
    case GL_EYE_PLANE: std::copy(g.eyePlane, g.eyePlane + 4, out); return true;
  }
  c.setError(GL_INVALID_ENUM);
  return false;
}

int texGenCount(GLenum pname) { return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : 1; }

// FLOAT_TO_INT for the integer queries of colours: (GLint)(2147483647.0 * x), INT_MIN out of range (x86).
GLint floatToInt(float x) {
  const double d = 2147483647.0 * x;
  return d >= -2147483648.0 && d < 2147483648.0 ? static_cast<GLint>(d) : INT32_MIN;
}

int paramCount(GLenum pname) {
  return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
}

std::shared_ptr<TextureObject>& defaultObject(ContextImpl& c, GLenum target) {
  return target == GL_TEXTURE_1D ? c.textures.default1D
         : target == GL_TEXTURE_2D ? c.textures.default2D
         : target == GL_TEXTURE_3D ? c.textures.default3D
                                   : c.textures.defaultCube;
}

constexpr GLenum kTargets[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};

// GL_GENERATE_MIPMAP (teximage.c check_gen_mipmap, st_generate_mipmap): a new base-level image
// below GL_TEXTURE_MAX_LEVEL redefines the levels under it down to 1x1 (or the max level), each
// drawn from the one above by util_gen_mipmap's blit: the 8-bit bilinear sample, clamped to the
// edge, at the destination texel's centre s = (x + 0.5) / w (research/texturing/round3/NOTES.md
// section 5; not the 2x2 box average).
void generateMipmaps(TextureObject& t, int level) {
  if (!t.generateMipmap || level != t.baseLevel || level >= t.maxLevel) return;
  const TextureImage& base = t.levels[level];
  if (!base.defined()) return;
  const int log2Size = std::bit_width(static_cast<unsigned>(std::max(base.width, base.height))) - 1;
  const int last = std::min({level + log2Size, t.maxLevel, kMaxTextureLevels - 1});
  for (int l = level + 1; l <= last; ++l) {
    const TextureImage& src = t.levels[l - 1];
    TextureImage& dst = t.levels[l];
    dst.width = std::max(src.width / 2, 1);
    dst.height = std::max(src.height / 2, 1);
    dst.internalFormat = base.internalFormat;
    dst.baseFormat = base.baseFormat;
    dst.rgba.assign(size_t(dst.width) * size_t(dst.height) * 4, 0);
    if (src.rgba.empty()) continue;
    auto at = [&](int i, int j) { return &src.rgba[(size_t(j) * size_t(src.width) + size_t(i)) * 4]; };
    for (int y = 0; y < dst.height; ++y) {
      const float tc = (static_cast<float>(y) + 0.5f) / static_cast<float>(dst.height);
      int j0, j1, wt;
      mesa::linearTexels8(tc, src.height, false, false, j0, j1, wt);
      for (int x = 0; x < dst.width; ++x) {
        const float sc = (static_cast<float>(x) + 0.5f) / static_cast<float>(dst.width);
        int i0, i1, ws;
        mesa::linearTexels8(sc, src.width, false, false, i0, i1, ws);
        mesa::bilerp8(ws, wt, at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1),
                      &dst.rgba[(size_t(y) * size_t(dst.width) + size_t(x)) * 4]);
      }
    }
  }
}

// glTexImage1D's and glTexImage2D's checks (teximage.c texture_error_check), then the image; a 1D
// image is a row of height 1 (`dims` 1: its border pads the row only). `proxy`: only the checks.
void texImage(ContextImpl& c, int dims, GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height,
              GLint border, GLenum format, GLenum type, const void* pixels) {
  c.flushVertices();
  const GLenum plain = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
  const bool proxy = target == (dims == 1 ? GL_PROXY_TEXTURE_1D : GL_PROXY_TEXTURE_2D);
  if (dims == 1 && target != plain && !proxy) return c.setError(GL_INVALID_ENUM);
  if (target != plain && !proxy) {
    if (oneOf(target, {GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
                       GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
                       GL_PROXY_TEXTURE_CUBE_MAP})) {
      warnUnimplemented("cube map textures");
      return c.setError(GL_INVALID_OPERATION);
    }
    return c.setError(GL_INVALID_ENUM);
  }
  if (!unitZero(c, "textures on units other than 0")) return;
  // texture_error_check's order, then _mesa_legal_texture_dimensions (the size with its border).
  if (level < 0 || level >= kMaxTextureLevels) return c.setError(GL_INVALID_VALUE);
  if (border < 0 || border > 1 || width < 0 || height < 0) return c.setError(GL_INVALID_VALUE);
  if (!formatComponents(format) || !validType(type)) return c.setError(GL_INVALID_ENUM);
  bool eightBits = true;
  const GLenum base = baseFormatOf(internal, eightBits);
  if (!base) return c.setError(GL_INVALID_VALUE);
  const GLint rowBorder = dims == 1 ? 0 : border;
  const int w = width - 2 * border, h = height - 2 * rowBorder;
  const bool dimensionsOK = w >= 0 && h >= 0 && w <= (kMaxTextureSize >> level) && h <= (kMaxTextureSize >> level);
  if (proxy) {
    // A proxy level takes the fields the image would have, its border not stripped, or is
    // cleared (8-bit texels of at most 16384 x 16384 always fit llvmpipe's 1 GiB limit).
    ProxyImage& p = (dims == 1 ? c.textures.proxy1D : c.textures.proxy2D)[level];
    p = dimensionsOK ? ProxyImage{width, dims == 1 ? 1 : height, border, internal, base} : ProxyImage{};
    return;
  }
  if (!dimensionsOK) return c.setError(GL_INVALID_VALUE);
  if (!typeBytes(type)) {
    warnUnimplemented(("glTexImage from " + enumName(type) + " data").c_str());
    return c.setError(GL_INVALID_OPERATION);
  }
  if (!eightBits) warnUnimplemented("sized internal formats of other than 8 bits", "they are stored with 8 bits per channel");
  c.changed(GL_TEXTURE_BIT);
  TextureObject& obj = dims == 1 ? *c.textures.unit.bound1D : *c.textures.unit.bound2D;
  TextureImage& img = obj.levels[level];
  img.width = w;
  img.height = h;
  img.internalFormat = internal;
  img.baseFormat = base;
  img.rgba.clear();
  if (w == 0 || h == 0) return;
  if (pixels) {  // without data: undefined contents, sampled as zeros (TextureImage::rgba)
    // st strips the border (StripTextureBorder): the inner texels, as if skipped by the unpack state.
    PixelStore ps = c.arrays.unpack;
    if (border) {
      if (ps.rowLength == 0) ps.rowLength = width;
      ps.skipPixels += 1;
      ps.skipRows += rowBorder;
    }
    if (unpackAddressable(ps, w, h, format, type)) img.rgba = unpackImage(ps, w, h, format, type, pixels, base);
    else warnUnimplemented("texture unpack offsets beyond 64 bits", "nothing is read; the image is zeros");
  }
  generateMipmaps(obj, level);
}

// A texture image compiled into a list (save_TexImage1D/2D, save_TexSubImage1D/2D): unpacked at the
// call with the unpack state then, into RGBA bytes, and replayed with default unpacking from them
// as GL_RGBA; each base format takes from those groups what it would have taken from the original
// ones (unpackImage's expansion), and a float is converted once, as at the call. A call that is an
// error replays without pixels, for the same error at execution.
// Returns whether the call ends there (compiled only, or a compile-time error).
template <class Replay>
bool compileTextureImage(ContextImpl& c, GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels,
                         Replay replay) {
  if (!listRecording(c)) return false;
  if (listInsideBeginEnd(c)) {
    listCompileError(c, GL_INVALID_OPERATION);
    return true;
  }
  const bool simple = formatComponents(format) && typeBytes(type) && pixels &&
                      width > 0 && height > 0 && width <= kMaxTextureSize + 2 && height <= kMaxTextureSize + 2 &&
                      unpackAddressable(c.arrays.unpack, width, height, format, type);
  std::vector<uint8_t> rgba;
  if (simple) rgba = unpackImage(c.arrays.unpack, width, height, format, type, pixels, GL_RGBA);
  listRecord(c, [=, rgba = std::move(rgba)](Context& l) {
    ContextImpl& lc = l.impl();
    const PixelStore saved = lc.arrays.unpack;
    lc.arrays.unpack = PixelStore{};
    if (simple) replay(lc, GLenum(GL_RGBA), GLenum(GL_UNSIGNED_BYTE), static_cast<const void*>(rgba.data()));
    else replay(lc, format, type, static_cast<const void*>(nullptr));
    lc.arrays.unpack = saved;
  });
  return !listExecuteToo(c);
}

// glTexImage1D and glTexImage2D.
void texImageEntry(ContextImpl& c, int dims, GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height,
                   GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  if (compileTextureImage(c, width, height, format, type, pixels, [=](ContextImpl& lc, GLenum f, GLenum t, const void* p) {
        texImageEntry(lc, dims, target, level, internal, width, height, border, f, t, p);
      }))
    return;
  GLFF_OUTSIDE_BEGIN_END(c);
  texImage(c, dims, target, level, internal, width, height, border, format, type, pixels);
}

// glTexSubImage1D and glTexSubImage2D; a list keeps the pixels unpacked at the call.
void texSubImage(ContextImpl& c, int dims, GLenum target, GLint level, GLint x, GLint y, GLsizei width,
                 GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  if (compileTextureImage(c, width, height, format, type, pixels, [=](ContextImpl& lc, GLenum f, GLenum t, const void* p) {
        texSubImage(lc, dims, target, level, x, y, width, height, f, t, p);
      }))
    return;
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  if (target != (dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D)) return c.setError(GL_INVALID_ENUM);
  if (!unitZero(c, "textures on units other than 0")) return;
  if (level < 0 || level >= kMaxTextureLevels) return c.setError(GL_INVALID_VALUE);
  TextureObject& obj = dims == 1 ? *c.textures.unit.bound1D : *c.textures.unit.bound2D;
  TextureImage& img = obj.levels[level];
  if (!img.baseFormat) return c.setError(GL_INVALID_OPERATION);  // no image to update
  if (!formatComponents(format) || !validType(type)) return c.setError(GL_INVALID_ENUM);
  // The image has no border (st strips it at glTexImage, and Mesa's checks take border 0).
  if (width < 0 || height < 0 || x < 0 || y < 0 || int64_t(x) + width > img.width || int64_t(y) + height > img.height)
    return c.setError(GL_INVALID_VALUE);
  if (!typeBytes(type)) {
    warnUnimplemented(("glTexSubImage from " + enumName(type) + " data").c_str());
    return c.setError(GL_INVALID_OPERATION);
  }
  if (width == 0 || height == 0 || !pixels) return;
  if (!unpackAddressable(c.arrays.unpack, width, height, format, type)) {
    warnUnimplemented("texture unpack offsets beyond 64 bits", "nothing is read");
    return;
  }
  c.changed(GL_TEXTURE_BIT);
  if (img.rgba.empty()) img.rgba.assign(size_t(img.width) * size_t(img.height) * 4, 0);
  const std::vector<uint8_t> sub = unpackImage(c.arrays.unpack, width, height, format, type, pixels, img.baseFormat);
  for (int j = 0; j < height; ++j)
    std::copy_n(&sub[size_t(j) * width * 4], size_t(width) * 4, &img.rgba[(size_t(y + j) * img.width + x) * 4]);
  generateMipmaps(obj, level);
}


// --- Copies from the colour buffer (glCopyTexImage*, glCopyTexSubImage*) ---

// The colour buffer's pixel at window (wx, wy) as llvmpipe's blit writes it into an 8-bit texture
// (st_CopyTexSubImage's pipe->blit, nearest filter): a unorm8 buffer's bytes as they are, a float
// buffer's values through the colour write's conversion.
void readColorRGBA8(const Framebuffer& fb, int64_t wx, int64_t wy, uint8_t out[4]) {
  const size_t pix = size_t(fb.height - 1 - wy) * size_t(fb.width) + size_t(wx);  // row 0 is the top
  if (fb.storage == ColorStorage::Unorm8) {
    std::memcpy(out, &fb.color8[pix * 4], 4);
  } else {
    for (int k = 0; k < 4; ++k) out[k] = mesa::floatToUnorm8(fb.colorF[pix * 4 + k]);
  }
}

// The w x h pixels at window (x, y) into img's texels from (dx, dy), clipped to the framebuffer as
// _mesa_clip_copytexsubimage clips (a texel whose pixel is outside keeps what it held), in 64 bits
// where Mesa's int sums would overflow (x near INT_MAX: Mesa reads far outside the buffer).
void copyColorToTexels(ContextImpl& c, TextureImage& img, int64_t dx, int64_t dy, int64_t x, int64_t y, int64_t w,
                       int64_t h) {
  const Framebuffer& fb = c.fb;
  if (x < 0) dx -= x, w += x, x = 0;
  if (y < 0) dy -= y, h += y, y = 0;
  w = std::min<int64_t>(w, fb.width - x);
  h = std::min<int64_t>(h, fb.height - y);
  if (w <= 0 || h <= 0) return;
  if (img.rgba.empty()) img.rgba.assign(size_t(img.width) * size_t(img.height) * 4, 0);
  for (int64_t j = 0; j < h; ++j)
    for (int64_t i = 0; i < w; ++i) {
      uint8_t px[4];
      readColorRGBA8(fb, x + i, y + j, px);
      storeTexel(px, img.baseFormat, &img.rgba[(size_t(dy + j) * size_t(img.width) + size_t(dx + i)) * 4]);
    }
}

// The target check of both copies (legal_texsubimage_target, no proxies): cube-map faces are not
// implemented yet.
bool copyTarget(ContextImpl& c, int dims, GLenum target) {
  if (target == (dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D)) return unitZero(c, "textures on units other than 0");
  if (dims == 2 && target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
    warnUnimplemented("cube map textures");
    c.setError(GL_INVALID_OPERATION);
    return false;
  }
  c.setError(GL_INVALID_ENUM);
  return false;
}

bool depthFormat(GLint internal) {
  return oneOf(static_cast<GLenum>(internal),
               {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32});
}

// glCopyTexImage1D/2D (teximage.c copyteximage and copytexture_error_check, in their order): a new
// image from the colour buffer; a border is stripped from the rectangle as from a client image.
// Texels whose pixel lies outside the framebuffer are zeros in a new image, and keep their texels
// where Mesa reuses the storage (can_avoid_reallocation: the same internal format and size).
void copyTexImage(ContextImpl& c, int dims, GLenum target, GLint level, GLint internal, GLint x, GLint y,
                  GLsizei width, GLsizei height, GLint border) {
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  if (!copyTarget(c, dims, target)) return;
  if (level < 0 || level >= kMaxTextureLevels) return c.setError(GL_INVALID_VALUE);
  if (border < 0 || border > 1) return c.setError(GL_INVALID_VALUE);
  if (internal >= 1 && internal <= 4) return c.setError(GL_INVALID_ENUM);
  if (depthFormat(internal)) {
    warnUnimplemented("depth textures (glCopyTexImage of GL_DEPTH_COMPONENT)");
    return c.setError(GL_INVALID_OPERATION);
  }
  bool eightBits = true;
  const GLenum base = baseFormatOf(internal, eightBits);
  if (!base) return c.setError(GL_INVALID_ENUM);
  // _mesa_legal_texture_dimensions: the size with its border, at most the level's maximum.
  const int64_t maxSize = 2 * border + (kMaxTextureSize >> level);
  const bool rows = dims == 2;
  if (width < 2 * border || width > maxSize || (rows && (height < 2 * border || height > maxSize)))
    return c.setError(GL_INVALID_VALUE);
  if (!eightBits) warnUnimplemented("sized internal formats of other than 8 bits", "they are stored with 8 bits per channel");
  const int w = width - 2 * border, h = rows ? height - 2 * border : 1;
  c.changed(GL_TEXTURE_BIT);
  TextureObject& obj = dims == 1 ? *c.textures.unit.bound1D : *c.textures.unit.bound2D;
  TextureImage& img = obj.levels[level];
  const bool reuse = border == 0 && img.internalFormat == internal && img.baseFormat && img.width == w && img.height == h;
  if (!reuse) {
    img.width = w;
    img.height = h;
    img.internalFormat = internal;
    img.baseFormat = base;
    img.rgba.clear();
  }
  if (w == 0 || h == 0) return;
  if (img.rgba.empty()) img.rgba.assign(size_t(w) * size_t(h) * 4, 0);
  copyColorToTexels(c, img, 0, 0, int64_t(x) + border, int64_t(y) + (rows ? border : 0), w, h);
  generateMipmaps(obj, level);
}

// glCopyTexSubImage1D/2D (copy_texture_sub_image_err, copytexsubimage_error_check).
void copyTexSubImage(ContextImpl& c, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                     GLint y, GLsizei width, GLsizei height) {
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushVertices();
  if (!copyTarget(c, dims, target)) return;
  if (level < 0 || level >= kMaxTextureLevels) return c.setError(GL_INVALID_VALUE);
  TextureObject& obj = dims == 1 ? *c.textures.unit.bound1D : *c.textures.unit.bound2D;
  TextureImage& img = obj.levels[level];
  if (!img.baseFormat) return c.setError(GL_INVALID_OPERATION);  // no image to update
  if (width < 0 || height < 0 || xoffset < 0 || yoffset < 0 || int64_t(xoffset) + width > img.width ||
      int64_t(yoffset) + height > img.height)
    return c.setError(GL_INVALID_VALUE);
  if (width == 0 || height == 0) return;
  c.changed(GL_TEXTURE_BIT);
  copyColorToTexels(c, img, xoffset, yoffset, x, y, width, height);
  generateMipmaps(obj, level);
}

}  // namespace

// --- Texture objects ---

void Context::exec_GenTextures(GLsizei n, GLuint* names) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (n < 0) return c.setError(GL_INVALID_VALUE);
  if (!names) return;
  // _mesa_HashFindFreeKeyBlock: the first free names after the highest in use.
  GLuint next = c.textures.objects.empty() ? 1 : c.textures.objects.rbegin()->first + 1;
  for (GLsizei i = 0; i < n; ++i) {
    auto t = std::make_shared<TextureObject>();
    t->name = next;
    c.textures.objects[next] = t;
    names[i] = next++;
  }
}

void Context::exec_DeleteTextures(GLsizei n, const GLuint* names) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (n < 0) return c.setError(GL_INVALID_VALUE);
  if (!names) return;
  c.flushVertices();
  for (GLsizei i = 0; i < n; ++i) {
    const auto it = c.textures.objects.find(names[i]);
    if (names[i] == 0 || it == c.textures.objects.end()) continue;
    // A bound texture goes back to the default object of its target.
    TextureUnit& u = c.textures.unit;
    if (u.bound1D == it->second) u.bound1D = c.textures.default1D;
    if (u.bound2D == it->second) u.bound2D = c.textures.default2D;
    if (u.bound3D == it->second) u.bound3D = c.textures.default3D;
    if (u.boundCube == it->second) u.boundCube = c.textures.defaultCube;
    c.textures.objects.erase(it);
  }
}

void Context::exec_BindTexture(GLenum target, GLuint name) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!boundSlot(c, target)) return c.setError(GL_INVALID_ENUM);
  if (!unitZero(c, "textures on units other than 0")) return;
  bindTexture(c, target, name);
}

GLboolean Context::exec_IsTexture(GLuint name) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  const auto it = c.textures.objects.find(name);
  return name != 0 && it != c.textures.objects.end() && it->second->target != 0 ? GL_TRUE : GL_FALSE;
}

void Context::exec_PrioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (n < 0) return c.setError(GL_INVALID_VALUE);
  if (!names || !priorities) return;
  c.flushVertices();
  for (GLsizei i = 0; i < n; ++i) {
    const auto it = c.textures.objects.find(names[i]);
    if (names[i] != 0 && it != c.textures.objects.end()) it->second->priority = std::clamp(priorities[i], 0.0f, 1.0f);
  }
}

GLboolean Context::exec_AreTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd || n < 0) {
    c.setError(c.insideBeginEnd ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (!names) return GL_FALSE;
  for (GLsizei i = 0; i < n; ++i) {
    const auto it = c.textures.objects.find(names[i]);
    if (names[i] == 0 || it == c.textures.objects.end()) {
      c.setError(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  }
  (void)residences;  // all resident: Mesa leaves the array untouched and returns GL_TRUE
  return GL_TRUE;
}

void Context::exec_ActiveTexture(GLenum unit) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + 8) return c.setError(GL_INVALID_ENUM);
  setState(c, GL_TEXTURE_BIT, c.textures.activeUnit, unit);
}

void Context::exec_ClientActiveTexture(GLenum unit) {
  ContextImpl& c = *impl_;
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + 8) return c.setError(GL_INVALID_ENUM);
  if (unit != GL_TEXTURE0) warnUnimplemented("texture coordinate arrays of units other than 0 (glClientActiveTexture)",
                                           "their arrays are not read");
  c.textures.clientActiveUnit = unit;
}

// --- Images ---

void Context::exec_TexImage2D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLint border,
                              GLenum format, GLenum type, const GLvoid* pixels) {
  texImageEntry(*impl_, 2, target, level, internal, width, height, border, format, type, pixels);
}
void Context::exec_TexImage1D(GLenum target, GLint level, GLint internal, GLsizei width, GLint border, GLenum format,
                              GLenum type, const GLvoid* pixels) {
  texImageEntry(*impl_, 1, target, level, internal, width, 1, border, format, type, pixels);
}

// --- Copies from the colour buffer ---

void Context::exec_CopyTexImage1D(GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei width,
                                  GLint border) {
  copyTexImage(*impl_, 1, target, level, static_cast<GLint>(internal), x, y, width, 1, border);
}
void Context::exec_CopyTexImage2D(GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei width,
                                  GLsizei height, GLint border) {
  copyTexImage(*impl_, 2, target, level, static_cast<GLint>(internal), x, y, width, height, border);
}
void Context::exec_CopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
  copyTexSubImage(*impl_, 1, target, level, xoffset, 0, x, y, width, 1);
}
void Context::exec_CopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                     GLsizei width, GLsizei height) {
  copyTexSubImage(*impl_, 2, target, level, xoffset, yoffset, x, y, width, height);
}

void Context::exec_TexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height,
                                 GLenum format, GLenum type, const GLvoid* pixels) {
  texSubImage(*impl_, 2, target, level, x, y, width, height, format, type, pixels);
}
void Context::exec_TexSubImage1D(GLenum target, GLint level, GLint x, GLsizei width, GLenum format, GLenum type,
                                 const GLvoid* pixels) {
  texSubImage(*impl_, 1, target, level, x, 0, width, 1, format, type, pixels);
}

// --- Parameters and environment ---

void Context::exec_TexParameterf(GLenum target, GLenum pname, GLfloat param) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (paramCount(pname) != 1) return c.setError(GL_INVALID_ENUM);
  if (TextureObject* t = parameterTarget(c, target)) texParameter(c, *t, pname, &param);
}
void Context::exec_TexParameteri(GLenum target, GLenum pname, GLint param) {
  const float v = static_cast<float>(param);
  TexParameterf(target, pname, v);
}
void Context::exec_TexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  ContextImpl& c = *impl_;
  if (!params) return;
  float v[4] = {params[0], 0, 0, 0};
  if (paramCount(pname) == 4) std::copy(params, params + 4, v);
  if (!listCompileState(c, [=](Context& x) { x.TexParameterfv(target, pname, v); })) return;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (TextureObject* t = parameterTarget(c, target)) texParameter(c, *t, pname, v);
}
void Context::exec_TexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  float v[4] = {static_cast<float>(params[0]), 0, 0, 0};
  // An integer border colour maps the GLint range to [-1, 1] (INT_TO_FLOAT).
  if (pname == GL_TEXTURE_BORDER_COLOR)
    for (int k = 0; k < 4; ++k) v[k] = mesa::intToFloat(params[k]);
  TexParameterfv(target, pname, v);
}
void Context::exec_GetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  getTexParameter(c, target, pname, v);
  if (params) std::copy(v, v + paramCount(pname), params);
}
void Context::exec_GetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  getTexParameter(c, target, pname, v);
  if (!params) return;
  for (int k = 0; k < paramCount(pname); ++k)
    params[k] = pname == GL_TEXTURE_BORDER_COLOR ? floatToInt(mesa::saturate(v[k]))  // clamped (texparam.c)
                : pname == GL_TEXTURE_PRIORITY    ? floatToInt(v[k])
                                                  : lanes::Scalar::truncate(v[k]);  // (GLint) casts in texparam.c
}

// glGetTexImage (texgetimage.c: _mesa_GetTexImage's checks, get_tex_rgba_uncompressed): each texel
// read out as RGBA by its base format, R, G, B, A; R, G, B, 1; L, 0, 0, 1; L, 0, 0, A; 0, 0, 0, A;
// I, 0, 0, 1 (measured against OSMesa), then packed as glReadPixels packs (luminance is R alone
// here, not a sum), bytes as stored or floats as x * (1 / 255).
void Context::exec_GetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (target == GL_TEXTURE_3D || (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)) {
    warnUnimplemented("3D and cube-map textures");
    return c.setError(GL_INVALID_OPERATION);
  }
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return c.setError(GL_INVALID_ENUM);
  if (!unitZero(c, "textures on units other than 0")) return;
  if (level < 0 || level >= kMaxTextureLevels) return c.setError(GL_INVALID_VALUE);
  const bool depth = format == GL_DEPTH_COMPONENT || format == GL_DEPTH_STENCIL;
  if ((!formatComponents(format) && !depth) || !validType(type)) return c.setError(GL_INVALID_ENUM);
  const TextureImage& img = (*boundSlot(c, target))->levels[level];
  if (!img.defined()) return;  // width 0: nothing to read, no error
  if (depth) return c.setError(GL_INVALID_OPERATION);  // no depth textures: a colour image
  if (type != GL_UNSIGNED_BYTE && type != GL_FLOAT) {
    warnUnimplemented(("glGetTexImage into " + enumName(type) + " data").c_str());
    return c.setError(GL_INVALID_OPERATION);
  }
  if (!pixels) return;
  const PixelStore& ps = c.arrays.pack;
  const int n = formatComponents(format), bytes = type == GL_FLOAT ? 4 : 1;
  int64_t rowStride = 0, origin = 0;
  if (!packLayout(ps, img.width, n, bytes, img.height, img.width, rowStride, origin)) return;
  int sel[4] = {0, 1, 2, 3};  // the read-out RGBA components, in the order the format stores them
  switch (format) {
    case GL_RED: case GL_LUMINANCE: sel[0] = 0; break;
    case GL_GREEN: sel[0] = 1; break;
    case GL_BLUE: sel[0] = 2; break;
    case GL_ALPHA: sel[0] = 3; break;
    case GL_LUMINANCE_ALPHA: sel[1] = 3; break;
    case GL_BGR: case GL_BGRA: sel[0] = 2, sel[2] = 0; break;
  }
  const GLenum base = img.baseFormat;
  for (int y = 0; y < img.height; ++y) {
    uint8_t* out = static_cast<uint8_t*>(pixels) + origin + y * rowStride;
    for (int x = 0; x < img.width; ++x) {
      uint8_t t[4] = {0, 0, 0, 0};  // an image specified without data reads as zeros
      if (!img.rgba.empty()) std::memcpy(t, &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4], 4);
      uint8_t rgba[4] = {t[0], t[1], t[2], t[3]};
      if (base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY) rgba[1] = rgba[2] = 0;
      if (base == GL_LUMINANCE || base == GL_INTENSITY) rgba[3] = 255;
      for (int k = 0; k < n; ++k, out += bytes) {
        const uint8_t v = rgba[sel[k]];
        if (type == GL_UNSIGNED_BYTE) {
          *out = v;
          continue;
        }
        const float f = mesa::texelToFloat(v);
        uint8_t b[4];
        std::memcpy(b, &f, 4);
        if (ps.swapBytes) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
        std::memcpy(out, b, 4);
      }
    }
  }
}

void Context::exec_GetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  const bool proxy = target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
  if (!proxy && target != GL_TEXTURE_2D && target != GL_TEXTURE_1D && target != GL_TEXTURE_3D)
    return c.setError(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return c.setError(GL_INVALID_VALUE);
  // A level's fields: a real image's without its stripped border; a proxy's as glTexImage gave them.
  ProxyImage img;
  if (proxy) {
    img = (target == GL_PROXY_TEXTURE_1D ? c.textures.proxy1D : c.textures.proxy2D)[level];
  } else {
    const TextureImage& t = (*boundSlot(c, target))->levels[level];
    img = ProxyImage{t.width, t.height, 0, t.internalFormat, t.baseFormat};
  }
  const bool has = img.baseFormat != 0;
  auto bits = [&](bool present) { return has && present ? 8 : 0; };
  const GLenum b = img.baseFormat;
  GLint v = 0;
  switch (pname) {
    case GL_TEXTURE_WIDTH: v = has ? img.width : 0; break;
    case GL_TEXTURE_HEIGHT: v = has ? img.height : 0; break;
    case GL_TEXTURE_DEPTH: v = has ? 1 : 0; break;
    case GL_TEXTURE_BORDER: v = img.border; break;
    // An undefined level reads GL_RGBA (get_tex_level_parameter_image, GL 4.0's initial value).
    case GL_TEXTURE_INTERNAL_FORMAT: v = has ? img.internalFormat : GL_RGBA; break;
    case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE:
      v = bits(b == GL_RGB || b == GL_RGBA);
      break;
    case GL_TEXTURE_ALPHA_SIZE: v = bits(b == GL_RGBA || b == GL_ALPHA || b == GL_LUMINANCE_ALPHA); break;
    case GL_TEXTURE_LUMINANCE_SIZE: v = bits(b == GL_LUMINANCE || b == GL_LUMINANCE_ALPHA); break;
    case GL_TEXTURE_INTENSITY_SIZE: v = bits(b == GL_INTENSITY); break;
    case GL_TEXTURE_DEPTH_SIZE: v = 0; break;
    case GL_TEXTURE_COMPRESSED: v = 0; break;
    default: return c.setError(GL_INVALID_ENUM);
  }
  if (params) params[0] = v;
}
void Context::exec_GetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  GLint v = 0;
  GetTexLevelParameteriv(target, level, pname, &v);
  if (params) params[0] = static_cast<float>(v);
}

void Context::exec_TexEnvf(GLenum target, GLenum pname, GLfloat param) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (pname == GL_TEXTURE_ENV_COLOR) return c.setError(GL_INVALID_ENUM);
  texEnv(c, target, pname, &param);
}
void Context::exec_TexEnvi(GLenum target, GLenum pname, GLint param) { TexEnvf(target, pname, static_cast<float>(param)); }
void Context::exec_TexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  ContextImpl& c = *impl_;
  if (!params) return;
  float v[4] = {params[0], 0, 0, 0};
  if (paramCount(pname) == 4) std::copy(params, params + 4, v);
  if (!listCompileState(c, [=](Context& x) { x.TexEnvfv(target, pname, v); })) return;
  GLFF_OUTSIDE_BEGIN_END(c);
  texEnv(c, target, pname, v);
}
void Context::exec_TexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  float v[4] = {static_cast<float>(params[0]), 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR)
    for (int k = 0; k < 4; ++k) v[k] = mesa::intToFloat(params[k]);
  TexEnvfv(target, pname, v);
}
void Context::exec_GetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  getTexEnv(c, target, pname, v);
  if (params) std::copy(v, v + paramCount(pname), params);
}
void Context::exec_GetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  getTexEnv(c, target, pname, v);
  if (!params) return;
  for (int k = 0; k < paramCount(pname); ++k)
    params[k] = pname == GL_TEXTURE_ENV_COLOR ? floatToInt(v[k]) : lanes::Scalar::truncate(v[k]);
}

// glTexGen: the scalar forms give (param, 0, 0, 0) whatever the parameter (texgen.c), the vector
// forms four values for a plane. Lists keep the floats and replay glTexGenfv.
void Context::exec_TexGenf(GLenum coord, GLenum pname, GLfloat param) {
  const float v[4] = {param, 0, 0, 0};
  TexGenfv(coord, pname, v);
}
void Context::exec_TexGend(GLenum coord, GLenum pname, GLdouble param) { TexGenf(coord, pname, static_cast<float>(param)); }
void Context::exec_TexGeni(GLenum coord, GLenum pname, GLint param) { TexGenf(coord, pname, static_cast<float>(param)); }
void Context::exec_TexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  ContextImpl& c = *impl_;
  if (!params) return;
  float v[4] = {params[0], 0, 0, 0};
  if (texGenCount(pname) == 4) std::copy(params, params + 4, v);
  if (!listCompileState(c, [=](Context& x) { x.TexGenfv(coord, pname, v); })) return;
  GLFF_OUTSIDE_BEGIN_END(c);
  texGen(c, coord, pname, v);
}
void Context::exec_TexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  if (!params) return;
  float v[4] = {static_cast<float>(params[0]), 0, 0, 0};
  if (texGenCount(pname) == 4)
    for (int k = 0; k < 4; ++k) v[k] = static_cast<float>(params[k]);
  TexGenfv(coord, pname, v);
}
void Context::exec_TexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  if (!params) return;
  float v[4] = {static_cast<float>(params[0]), 0, 0, 0};
  if (texGenCount(pname) == 4)
    for (int k = 0; k < 4; ++k) v[k] = static_cast<float>(params[k]);
  TexGenfv(coord, pname, v);
}
void Context::exec_GetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  if (getTexGen(c, coord, pname, v) && params) std::copy(v, v + texGenCount(pname), params);
}
void Context::exec_GetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  if (getTexGen(c, coord, pname, v) && params) std::copy(v, v + texGenCount(pname), params);
}
void Context::exec_GetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  float v[4] = {};
  if (!getTexGen(c, coord, pname, v) || !params) return;
  // (GLint) casts of the floats; the mode is an enum.
  for (int k = 0; k < texGenCount(pname); ++k) params[k] = lanes::Scalar::truncate(v[k]);
}

// glBindTexture after its checks (texobj.c bind_texture): a new name makes an object.
void bindTexture(ContextImpl& c, GLenum target, GLuint name) {
  std::shared_ptr<TextureObject>* slot = boundSlot(c, target);
  std::shared_ptr<TextureObject> t;
  if (name == 0) {
    t = defaultObject(c, target);
  } else {
    std::shared_ptr<TextureObject>& named = c.textures.objects[name];
    if (!named) {
      named = std::make_shared<TextureObject>();
      named->name = name;
    }
    if (named->target && named->target != target) return c.setError(GL_INVALID_OPERATION);
    named->target = target;
    t = named;
  }
  if (*slot == t) return;
  c.flushVertices();
  c.changed(GL_TEXTURE_BIT);
  *slot = t;
}

TextureFrame pushTextureGroup(ContextImpl& c) {
  TextureFrame f;
  f.unit = c.textures.unit;
  f.activeUnit = c.textures.activeUnit;
  for (int k = 0; k < 4; ++k) {
    const TextureObject& bound = **boundSlot(c, kTargets[k]);
    f.names[k] = bound.name;
    if (bound.name != 0) f.bound[k].copyParameters(bound);
    f.defaults[k].copyParameters(*defaultObject(c, kTargets[k]));
  }
  return f;
}

// pop_texture_group: the unit's state copied back, each target rebound by name where another name
// is bound now (a deleted name comes back as a new object), the saved parameters copied into the
// bound named objects and into the default objects, then the active unit.
void popTextureGroup(ContextImpl& c, const TextureFrame& f) {
  c.flushVertices();
  TextureUnit& u = c.textures.unit;
  u.envMode = f.unit.envMode;
  std::copy(f.unit.envColor, f.unit.envColor + 4, u.envColor);
  u.combine = f.unit.combine;
  u.lodBias = f.unit.lodBias;
  u.gen = f.unit.gen;
  for (int k = 0; k < 4; ++k) {
    std::shared_ptr<TextureObject>& slot = *boundSlot(c, kTargets[k]);
    if (slot->name != f.names[k]) bindTexture(c, kTargets[k], f.names[k]);
    if (slot->name != 0) slot->copyParameters(f.bound[k]);
    defaultObject(c, kTargets[k])->copyParameters(f.defaults[k]);
  }
  c.textures.activeUnit = f.activeUnit;
}

}  // namespace glff
