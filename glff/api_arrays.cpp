// Client vertex arrays (GL 1.5 section 2.8): the *Pointer calls, glEnableClientState,
// glArrayElement, glDrawArrays, glDrawElements, glDrawRangeElements, glInterleavedArrays,
// glGetPointerv, glPushClientAttrib/glPopClientAttrib and glPixelStore. Errors follow Mesa 22.3
// (main/varray.c, main/draw.c, main/enable.c, main/attrib.c, main/pixelstore.c).
//
// Two conversions of array data exist in Mesa and both are reproduced here:
//  * glArrayElement issues the glColor/glNormal/glVertex calls (main/api_arrayelt.c), so its
//    integers convert as those calls convert them (GL 1.5 table 2.9, (2c + 1) / (2^b - 1)) and it
//    changes the current values like those calls do;
//  * glDrawArrays/glDrawElements hand the arrays to llvmpipe's vertex fetch (draw_llvm.c,
//    lp_bld_format_soa.c): UNORM is c * (1 / (2^b - 1)) in float, SNORM max(c * (1 / (2^(b-1) - 1)), -1),
//    32-bit UNORM goes through the 23-bit mantissa trick of lp_build_unsigned_norm_to_float. These
//    draws do not change the current colour, normal or material (checked against OSMesa).
#include <cmath>
#include <cstring>

#include "client_arrays.h"
#include "context_impl.h"
#include "mesa_rules.h"

namespace glff {

namespace {

// The largest draw glff accepts: beyond it a draw is skipped with a warning (the vertex batch would
// need gigabytes). Mesa's own GL_MAX_ELEMENTS_VERTICES is 3000; this is far above any real program.
constexpr int64_t kMaxDrawVertices = int64_t(1) << 24;

// Mesa's MaxVertexAttribStride (GL_MAX_VERTEX_ATTRIB_STRIDE, a 4.4 rule it applies to GL 1.x calls).
constexpr GLsizei kMaxVertexAttribStride = 2048;

using mesa::byteToFloat;
using mesa::ubyteToFloat;
using mesa::shortToFloat;
using mesa::ushortToFloat;
using mesa::intToFloat;
using mesa::uintToFloat;

// --- llvmpipe vertex fetch conversions, used by the draw calls ---
inline float unormFetch(uint32_t v, int bits) {
  return static_cast<float>(v) * static_cast<float>(1.0 / static_cast<double>((1ull << bits) - 1));
}
inline float snormFetch(int32_t v, int bits) {
  const float f = static_cast<float>(v) * static_cast<float>(1.0 / static_cast<double>((1ll << (bits - 1)) - 1));
  return f > -1.0f ? f : -1.0f;  // lp_build_max(x, -1): NaN cannot occur
}
inline float unorm32Fetch(uint32_t v) {
  // lp_build_unsigned_norm_to_float for widths above the mantissa: the top 23 bits become the
  // mantissa of a float in [1, 2), minus 1, times 2^23 / (2^23 - 1).
  const uint32_t bits = 0x3f800000u | (v >> 9);
  float f;
  std::memcpy(&f, &bits, 4);
  return (f - 1.0f) * static_cast<float>(8388608.0 / 8388607.0);
}

float halfToFloat(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16;
  const uint32_t exp = (h >> 10) & 0x1f;
  uint32_t mant = h & 0x3ffu;
  uint32_t bits;
  if (exp == 0x1f) {
    bits = sign | 0x7f800000u | (mant << 13);
  } else if (exp != 0) {
    bits = sign | ((exp + 112) << 23) | (mant << 13);
  } else if (mant == 0) {
    bits = sign;
  } else {  // subnormal half: normalise
    int e = -1;
    do {
      ++e;
      mant <<= 1;
    } while ((mant & 0x400u) == 0);
    bits = sign | static_cast<uint32_t>(112 - e) << 23 | ((mant & 0x3ffu) << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

int typeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

bool packedType(GLenum type) { return type == GL_INT_2_10_10_10_REV || type == GL_UNSIGNED_INT_2_10_10_10_REV; }

// One element as llvmpipe's vertex fetch reads it: `n` components into out[0..n), in memory order.
void fetchComponents(const ClientArray& a, const uint8_t* p, bool normalized, float out[4]) {
  const int n = a.size;
  if (packedType(a.type)) {
    const uint32_t w = load<uint32_t>(p);
    const uint32_t f[4] = {w & 0x3ffu, (w >> 10) & 0x3ffu, (w >> 20) & 0x3ffu, w >> 30};
    for (int i = 0; i < 4; ++i) {
      const int bits = i == 3 ? 2 : 10;
      if (a.type == GL_UNSIGNED_INT_2_10_10_10_REV) {
        out[i] = normalized ? unormFetch(f[i], bits) : static_cast<float>(f[i]);
      } else {
        const int32_t s = static_cast<int32_t>(f[i] << (32 - bits)) >> (32 - bits);
        out[i] = normalized ? snormFetch(s, bits) : static_cast<float>(s);
      }
    }
    return;
  }
  const int sz = typeBytes(a.type);
  for (int i = 0; i < n; ++i, p += sz) {
    switch (a.type) {
      case GL_BYTE: out[i] = normalized ? snormFetch(static_cast<int8_t>(*p), 8) : static_cast<float>(static_cast<int8_t>(*p)); break;
      case GL_UNSIGNED_BYTE: out[i] = normalized ? unormFetch(*p, 8) : static_cast<float>(*p); break;
      case GL_SHORT: {
        const int16_t v = load<int16_t>(p);
        out[i] = normalized ? snormFetch(v, 16) : static_cast<float>(v);
        break;
      }
      case GL_UNSIGNED_SHORT: {
        const uint16_t v = load<uint16_t>(p);
        out[i] = normalized ? unormFetch(v, 16) : static_cast<float>(v);
        break;
      }
      case GL_INT: {
        const int32_t v = load<int32_t>(p);
        out[i] = normalized ? snormFetch(v, 32) : static_cast<float>(v);
        break;
      }
      case GL_UNSIGNED_INT: {
        const uint32_t v = load<uint32_t>(p);
        out[i] = normalized ? unorm32Fetch(v) : static_cast<float>(v);
        break;
      }
      case GL_FLOAT: out[i] = load<float>(p); break;
      case GL_DOUBLE: out[i] = static_cast<float>(load<double>(p)); break;
      case GL_HALF_FLOAT: out[i] = halfToFloat(load<uint16_t>(p)); break;
      default: out[i] = 0.0f;
    }
  }
}

// The element as the draw path sees it, with the GL defaults (0, 0, 0, 1) for missing components
// and GL_BGRA swizzled.
void fetchDraw(const ClientArray& a, int64_t i, bool normalized, float out[4]) {
  const uint8_t* p = static_cast<const uint8_t*>(a.pointer) + i * a.effectiveStride();
  float v[4] = {0, 0, 0, 1};
  fetchComponents(a, p, normalized, v);
  if (a.bgra) std::swap(v[0], v[2]);
  std::copy(v, v + 4, out);
}

// The element as glArrayElement converts it (api_arrayelt.c: the VertexAttrib*NV functions indexed
// by TYPE_IDX, so GL_HALF_FLOAT reads as GL_UNSIGNED_SHORT, and GL_BGRA is not swizzled). Returns
// false for the packed types, which Mesa would read as doubles.
bool fetchElement(const ClientArray& a, int64_t i, bool normalized, float out[4]) {
  if (packedType(a.type)) return false;
  const uint8_t* p = static_cast<const uint8_t*>(a.pointer) + i * a.effectiveStride();
  const int sz = a.type == GL_HALF_FLOAT ? 2 : typeBytes(a.type);
  for (int k = 0; k < a.size; ++k, p += sz) {
    switch (a.type) {
      case GL_BYTE: out[k] = normalized ? byteToFloat(static_cast<int8_t>(*p)) : static_cast<float>(static_cast<int8_t>(*p)); break;
      case GL_UNSIGNED_BYTE: out[k] = normalized ? ubyteToFloat(*p) : static_cast<float>(*p); break;
      case GL_SHORT: out[k] = normalized ? shortToFloat(load<int16_t>(p)) : static_cast<float>(load<int16_t>(p)); break;
      case GL_UNSIGNED_SHORT:
      case GL_HALF_FLOAT: out[k] = normalized ? ushortToFloat(load<uint16_t>(p)) : static_cast<float>(load<uint16_t>(p)); break;
      case GL_INT: out[k] = normalized ? intToFloat(load<int32_t>(p)) : static_cast<float>(load<int32_t>(p)); break;
      case GL_UNSIGNED_INT: out[k] = normalized ? uintToFloat(load<uint32_t>(p)) : static_cast<float>(load<uint32_t>(p)); break;
      case GL_FLOAT: out[k] = load<float>(p); break;
      case GL_DOUBLE: out[k] = static_cast<float>(load<double>(p)); break;
      default: return false;
    }
  }
  return true;
}

bool readable(const ClientArray& a) { return a.pointer != nullptr && a.stride >= 0; }

// What a draw reads, decided once per draw call.
struct DrawSource {
  const ClientArray* vertex = nullptr;
  const ClientArray* normal = nullptr;
  const ClientArray* color = nullptr;
  const ClientArray* secondary = nullptr;
  const ClientArray* edge = nullptr;
  const ClientArray* fog = nullptr;
  const ClientArray* tex = nullptr;  // unit 0
};

// False when the draw must not read anything: an enabled array glff cannot read safely (null
// pointer, negative stride), which warns. Without GL_VERTEX_ARRAY, Mesa 22.3 still draws: every
// vertex takes the current position attribute, (0, 0, 0, 1) (checked against OSMesa).
bool drawSource(ContextImpl& c, DrawSource& s) {
  auto& A = c.arrays.a;
  if (A[kVertexArray].enabled) s.vertex = &A[kVertexArray];
  if (A[kNormalArray].enabled) s.normal = &A[kNormalArray];
  if (A[kColorArray].enabled) s.color = &A[kColorArray];
  if (A[kSecondaryColorArray].enabled) s.secondary = &A[kSecondaryColorArray];
  if (A[kEdgeFlagArray].enabled) s.edge = &A[kEdgeFlagArray];
  if (A[kFogCoordArray].enabled) s.fog = &A[kFogCoordArray];
  if (A[kTexCoordArray].enabled) s.tex = &A[kTexCoordArray];
  for (const ClientArray* a : {s.vertex, s.normal, s.color, s.secondary, s.edge, s.fog, s.tex}) {
    if (a && !readable(*a)) {
      warnUnimplemented(a->pointer ? "array draws with a negative stride" : "array draws from a null client pointer",
                        "the draw draws nothing");
      return false;
    }
  }
  return true;
}

// An array draw goes to the pipeline as one primitive of its own, after FLUSH_FOR_DRAW has drawn and
// emptied the immediate-mode buffer; its enabled arrays are what varies per vertex.
void beginArrayDraw(ContextImpl& c, GLenum mode, bool indexed) {
  startOwnDraw(c);
  c.batch.prims.push_back(Primitive{mode, c.batch.size(), 0, indexed});
}

void endArrayDraw(ContextImpl& c, const DrawSource& s) {
  drawNow(c, (s.color ? kAttribColor : 0u) | (s.normal ? kAttribNormal : 0u) | (s.secondary ? kAttribSecondary : 0u) |
                 (s.edge ? kAttribEdge : 0u) | (s.fog ? kAttribFog : 0u) | (s.tex ? kAttribTex0 : 0u));
}

// `outside`: llvmpipe's vertex fetch returns zeros out of bounds (draw_llvm.c fetch_vector), which is
// what the vertices before element 0 of a glDrawArrays with a negative first vertex get.
void emitVertex(ContextImpl& c, const DrawSource& s, int64_t i, bool outside = false) {
  float pos[4] = {0, 0, 0, 1}, nrm[4] = {}, col[4] = {}, sec[4] = {}, fog[4] = {}, tex[4] = {};
  if (outside) {
    if (s.vertex) pos[3] = 0.0f;
  } else {
    if (s.tex) fetchDraw(*s.tex, i, false, tex);
    if (s.vertex) fetchDraw(*s.vertex, i, false, pos);
    if (s.normal) fetchDraw(*s.normal, i, true, nrm);
    if (s.color) fetchDraw(*s.color, i, true, col);
    if (s.secondary) fetchDraw(*s.secondary, i, true, sec);
    if (s.fog) fetchDraw(*s.fog, i, false, fog);
  }
  bool edge = c.current.edgeFlag;
  if (s.edge) edge = !outside && *(static_cast<const uint8_t*>(s.edge->pointer) + i * s.edge->effectiveStride()) != 0;
  const Current& cur = c.current;
  const float* n = s.normal ? nrm : cur.normal.data();
  const float* k = s.color ? col : cur.color.data();
  const float* k2 = s.secondary ? sec : cur.secondaryColor.data();
  VertexBatch& b = c.batch;
  b.x.push_back(pos[0]);
  b.y.push_back(pos[1]);
  b.z.push_back(pos[2]);
  b.w.push_back(pos[3]);
  b.nx.push_back(n[0]);
  b.ny.push_back(n[1]);
  b.nz.push_back(n[2]);
  b.r.push_back(k[0]);
  b.g.push_back(k[1]);
  b.b.push_back(k[2]);
  b.a.push_back(k[3]);
  b.sr.push_back(k2[0]);
  b.sg.push_back(k2[1]);
  b.sb.push_back(k2[2]);
  b.fog.push_back(s.fog ? fog[0] : cur.fogCoord);
  b.edge.push_back(edge ? 1 : 0);
  if (s.tex) {
    b.s0.push_back(tex[0]);
    b.t0.push_back(tex[1]);
    b.r0.push_back(tex[2]);
    b.q0.push_back(tex[3]);
  }
  b.prims.back().count++;
}

// Mesa's valid_prim_mode for a compatibility context without geometry or tessellation shaders:
// GL_POINTS..GL_POLYGON draw; the adjacency modes are accepted (glff does not draw them: they warn);
// GL_PATCHES is GL_INVALID_OPERATION; anything else GL_INVALID_ENUM. Returns the error, or 0.
GLenum drawModeError(GLenum mode, bool& drawable) {
  drawable = mode <= GL_POLYGON;
  if (mode <= GL_POLYGON) return GL_NO_ERROR;
  if (mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY) {
    warnUnimplemented("drawing adjacency primitives (GL_LINES_ADJACENCY ... GL_TRIANGLE_STRIP_ADJACENCY)",
                      "they draw nothing");
    return GL_NO_ERROR;
  }
  if (mode == GL_PATCHES) return GL_INVALID_OPERATION;
  return GL_INVALID_ENUM;
}

bool tooMany(int64_t n) {
  if (n <= kMaxDrawVertices) return false;
  warnUnimplemented("array draws of more than 16777216 vertices", "they are skipped");
  return true;
}

void warnPrimitiveRestart(ContextImpl& c) {
  if (c.arrays.primitiveRestart) warnUnimplemented("GL_PRIMITIVE_RESTART_NV", "it is ignored");
}

// Element k of an index array of `type` (GL_UNSIGNED_BYTE, _SHORT or _INT).
int64_t elementIndex(GLenum type, const GLvoid* indices, GLsizei k) {
  const uint8_t* ip = static_cast<const uint8_t*>(indices);
  switch (type) {
    case GL_UNSIGNED_BYTE: return ip[k];
    case GL_UNSIGNED_SHORT: return load<uint16_t>(ip + 2 * static_cast<size_t>(k));
    default: return load<uint32_t>(ip + 4 * static_cast<size_t>(k));
  }
}

// glDrawElements and glDrawRangeElements after validation.
void drawIndexed(ContextImpl& c, GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  if (count == 0) return;
  DrawSource s;
  if (!drawSource(c, s)) return;
  if (!indices) {
    warnUnimplemented("glDrawElements with null indices and no element buffer", "the draw draws nothing");
    return;
  }
  if (tooMany(count)) return;
  warnPrimitiveRestart(c);
  beginArrayDraw(c, mode, true);
  VertexBatch& b = c.batch;
  b.element.resize(b.size());
  b.element.reserve(b.size() + static_cast<size_t>(count));
  int64_t lo = INT64_MAX, hi = -1;
  for (GLsizei k = 0; k < count; ++k) {
    const int64_t e = elementIndex(type, indices, k);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
    b.element.push_back(static_cast<uint32_t>(e));
  }
  // Each distinct element once (VertexBatch::ref), unless its range is too sparse for a table.
  if (b.size() == 0 && hi - lo < 4 * static_cast<int64_t>(count) + 65536) {
    std::vector<uint32_t>& slotOf = c.elementSlots;
    slotOf.assign(static_cast<size_t>(hi - lo + 1), ~0u);
    b.reserve(static_cast<size_t>(std::min<int64_t>(count, hi - lo + 1)));
    b.ref.resize(static_cast<size_t>(count));
    for (GLsizei k = 0; k < count; ++k) {
      uint32_t& slot = slotOf[b.element[k] - lo];
      if (slot == ~0u) {
        slot = b.size();
        emitVertex(c, s, b.element[k]);
      }
      b.ref[k] = slot;
    }
    b.prims.back().count = static_cast<uint32_t>(count);
  } else {
    b.reserve(b.size() + static_cast<size_t>(count));
    for (GLsizei k = 0; k < count; ++k) emitVertex(c, s, b.element[b.element.size() - count + k]);
  }
  endArrayDraw(c, s);
}

GLenum indexTypeError(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT ? GL_NO_ERROR
                                                                                           : GL_INVALID_ENUM;
}

// validate_array_and_format (varray.c): the stride checks record GL_INVALID_VALUE but do not stop
// the call; a bad type is GL_INVALID_ENUM, a bad size GL_INVALID_VALUE, and both do.
enum TypeBits : unsigned {
  kB = 1, kUB = 2, kS = 4, kUS = 8, kI = 16, kUI = 32, kF = 64, kD = 128, kH = 256, kPacked = 512,
};
unsigned typeBit(GLenum t) {
  switch (t) {
    case GL_BYTE: return kB;
    case GL_UNSIGNED_BYTE: return kUB;
    case GL_SHORT: return kS;
    case GL_UNSIGNED_SHORT: return kUS;
    case GL_INT: return kI;
    case GL_UNSIGNED_INT: return kUI;
    case GL_FLOAT: return kF;
    case GL_DOUBLE: return kD;
    case GL_HALF_FLOAT: return kH;
    case GL_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_2_10_10_10_REV: return kPacked;
    default: return 0;
  }
}

void setPointer(ContextImpl& c, ArrayIndex which, unsigned legal, GLint sizeMin, GLint sizeMax,
                bool bgraAllowed, GLint size, GLenum type, GLsizei stride, const void* ptr) {
  if (stride < 0 || stride > kMaxVertexAttribStride) c.setError(GL_INVALID_VALUE);
  bool bgra = false;
  if (bgraAllowed && size == GL_BGRA) {
    bgra = true;
    size = 4;
  }
  const unsigned bit = typeBit(type);
  if (!(bit & legal)) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  if (bgra) {
    if (type != GL_UNSIGNED_BYTE && !packedType(type)) {
      c.setError(GL_INVALID_OPERATION);
      return;
    }
  } else if (size < sizeMin || size > sizeMax) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  if (packedType(type) && size != 4) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  ClientArray& a = c.arrays.a[which];
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = ptr;
  a.bgra = bgra;
}

const char* capName(GLenum cap) {
  switch (cap) {
    case GL_INDEX_ARRAY: return "GL_INDEX_ARRAY (colour-index mode)";
    default: return nullptr;
  }
}

// A draw compiled into a display list (save_DrawArrays, save_DrawElementsBaseVertex): after
// Mesa's compile-time checks, each element is emitted with glArrayElement's calls between a
// glBegin and a glEnd whose vertices leave the current attributes alone when replayed. (Under
// GL_COMPILE_AND_EXECUTE the node runs in immediate mode when complete, as Mesa's loopback does.)
template <class Element>
void compileDraw(Context& self, GLenum mode, GLsizei count, GLenum modeError, Element element) {
  ContextImpl& c = self.impl();
  bool drawable;
  if (GLenum e = drawModeError(mode, drawable)) return listCompileError(c, e);
  if (count < 0) return listCompileError(c, GL_INVALID_VALUE);
  if (modeError) return listCompileError(c, modeError);
  if (!drawable || tooMany(count)) return;  // the same limit as the immediate draw
  // Inside a glBegin/glEnd being compiled, Mesa 22.3's save_DrawArrays and save_DrawElements begin
  // a second primitive in the open one (no check there) and crash later; glff refuses the draw
  // with the error the immediate draw would get (docs/robustness.md).
  if (listInsideBeginEnd(c)) {
    warnOnce("glDrawArrays/glDrawElements compiled inside glBegin/glEnd: refused (Mesa 22.3 crashes)");
    return listCompileError(c, GL_INVALID_OPERATION);
  }
  // With no array that glArrayElement reads enabled, every element is an empty call: the loop
  // would add nothing to the list but time (2^24 calls).
  const auto& A = c.arrays.a;
  bool reads = false;
  for (int k : {kNormalArray, kColorArray, kSecondaryColorArray, kFogCoordArray, kEdgeFlagArray, kTexCoordArray, kVertexArray})
    reads |= A[k].enabled;
  listBegin(c, mode, /*noCurrentUpdate=*/true);
  if (reads)
    for (GLsizei k = 0; k < count; ++k) self.ArrayElement(element(k));
  listEnd(c);
}

}  // namespace

int ClientArray::elementBytes() const {
  if (packedType(type)) return 4;
  return size * typeBytes(type);
}

ClientArray* clientArrayForCap(ContextImpl& c, GLenum cap) {
  auto& A = c.arrays.a;
  switch (cap) {
    case GL_VERTEX_ARRAY: return &A[kVertexArray];
    case GL_NORMAL_ARRAY: return &A[kNormalArray];
    case GL_COLOR_ARRAY: return &A[kColorArray];
    case GL_SECONDARY_COLOR_ARRAY: return &A[kSecondaryColorArray];
    case GL_EDGE_FLAG_ARRAY: return &A[kEdgeFlagArray];
    case GL_TEXTURE_COORD_ARRAY: return &A[kTexCoordArray];
    case GL_INDEX_ARRAY: return &A[kIndexArray];
    case GL_FOG_COORD_ARRAY: return &A[kFogCoordArray];
    default: return nullptr;
  }
}

bool setClientState(ContextImpl& c, GLenum cap, bool on) {
  if (cap == GL_PRIMITIVE_RESTART_NV) {  // NV_primitive_restart, which llvmpipe exposes
    c.arrays.primitiveRestart = on;
    return true;
  }
  ClientArray* a = clientArrayForCap(c, cap);
  if (!a) return false;
  a->enabled = on;
  if (on) {
    if (const char* name = capName(cap)) {
      std::string what = std::string("glEnableClientState(") + name + ")";
      warnUnimplemented(what.c_str(), "the array is not read");
    }
  }
  return true;
}

// --- Enables ---

void Context::exec_EnableClientState(GLenum cap) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!setClientState(c, cap, true)) c.setError(GL_INVALID_ENUM);
}

void Context::exec_DisableClientState(GLenum cap) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  if (!setClientState(c, cap, false)) c.setError(GL_INVALID_ENUM);
}

// --- Pointers (legal types: _mesa_VertexPointer etc. for a desktop compatibility context) ---

void Context::exec_VertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kVertexArray, kS | kI | kF | kD | kH | kPacked, 2, 4, false, size, type, stride, ptr);
}

void Context::exec_NormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  // Packed types need size 4 and the normal's size is 3: Mesa says GL_INVALID_OPERATION.
  setPointer(c, kNormalArray, kB | kS | kI | kF | kD | kH | kPacked, 3, 3, false, 3, type, stride, ptr);
}

void Context::exec_ColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kColorArray, kB | kUB | kS | kUS | kI | kUI | kF | kD | kH | kPacked, 3, 4, true,
             size, type, stride, ptr);
}

void Context::exec_SecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kSecondaryColorArray,
             kB | kUB | kS | kUS | kI | kUI | kF | kD | kH | kPacked, 3, 4, true, size, type, stride, ptr);
}

void Context::exec_EdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kEdgeFlagArray, kUB, 1, 1, false, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

void Context::exec_TexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kTexCoordArray, kS | kI | kF | kD | kH | kPacked, 1, 4, false, size, type,
             stride, ptr);
}

void Context::exec_IndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kIndexArray, kUB | kS | kI | kF | kD, 1, 1, false, 1, type, stride, ptr);
}

void Context::exec_FogCoordPointer(GLenum type, GLsizei stride, const void* ptr) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  setPointer(c, kFogCoordArray, kF | kD | kH, 1, 1, false, 1, type, stride, ptr);
}

void Context::exec_GetPointerv(GLenum pname, GLvoid** params) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  const void* p = nullptr;
  auto& A = c.arrays.a;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: p = A[kVertexArray].pointer; break;
    case GL_NORMAL_ARRAY_POINTER: p = A[kNormalArray].pointer; break;
    case GL_COLOR_ARRAY_POINTER: p = A[kColorArray].pointer; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: p = A[kSecondaryColorArray].pointer; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: p = A[kEdgeFlagArray].pointer; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: p = A[kTexCoordArray].pointer; break;
    case GL_INDEX_ARRAY_POINTER: p = A[kIndexArray].pointer; break;
    case GL_FOG_COORD_ARRAY_POINTER: p = A[kFogCoordArray].pointer; break;
    case GL_FEEDBACK_BUFFER_POINTER:
    case GL_SELECTION_BUFFER_POINTER: p = nullptr; break;  // feedback and selection are not implemented
    default:
      c.setError(GL_INVALID_ENUM);
      return;
  }
  if (params) *params = const_cast<void*>(p);
}

// --- glInterleavedArrays (GL 1.5 table 2.5; _mesa_get_interleaved_layout) ---

void Context::exec_InterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  struct Layout {
    bool t, col, n;
    int tc, cc, vc;
    GLenum ctype;
    int toff, coff, noff, voff, defstride;
  };
  const int f = 4, cub = 4;
  Layout L{};
  switch (format) {
    case GL_V2F: L = {false, false, false, 0, 0, 2, 0, 0, 0, 0, 0, 2 * f}; break;
    case GL_V3F: L = {false, false, false, 0, 0, 3, 0, 0, 0, 0, 0, 3 * f}; break;
    case GL_C4UB_V2F: L = {false, true, false, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, 0, cub, cub + 2 * f}; break;
    case GL_C4UB_V3F: L = {false, true, false, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, 0, cub, cub + 3 * f}; break;
    case GL_C3F_V3F: L = {false, true, false, 0, 3, 3, GL_FLOAT, 0, 0, 0, 3 * f, 6 * f}; break;
    case GL_N3F_V3F: L = {false, false, true, 0, 0, 3, 0, 0, 0, 0, 3 * f, 6 * f}; break;
    case GL_C4F_N3F_V3F: L = {false, true, true, 0, 4, 3, GL_FLOAT, 0, 0, 4 * f, 7 * f, 10 * f}; break;
    case GL_T2F_V3F: L = {true, false, false, 2, 0, 3, 0, 0, 0, 0, 2 * f, 5 * f}; break;
    case GL_T4F_V4F: L = {true, false, false, 4, 0, 4, 0, 0, 0, 0, 4 * f, 8 * f}; break;
    case GL_T2F_C4UB_V3F: L = {true, true, false, 2, 4, 3, GL_UNSIGNED_BYTE, 0, 2 * f, 0, cub + 2 * f, cub + 5 * f}; break;
    case GL_T2F_C3F_V3F: L = {true, true, false, 2, 3, 3, GL_FLOAT, 0, 2 * f, 0, 5 * f, 8 * f}; break;
    case GL_T2F_N3F_V3F: L = {true, false, true, 2, 0, 3, 0, 0, 0, 2 * f, 5 * f, 8 * f}; break;
    case GL_T2F_C4F_N3F_V3F: L = {true, true, true, 2, 4, 3, GL_FLOAT, 0, 2 * f, 6 * f, 9 * f, 12 * f}; break;
    case GL_T4F_C4F_N3F_V4F: L = {true, true, true, 4, 4, 4, GL_FLOAT, 0, 4 * f, 8 * f, 11 * f, 15 * f}; break;
    default:
      if (stride < 0) c.setError(GL_INVALID_VALUE);
      else c.setError(GL_INVALID_ENUM);
      return;
  }
  if (stride < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  if (stride == 0) stride = L.defstride;
  const uint8_t* base = static_cast<const uint8_t*>(pointer);
  // Pointer arithmetic on a null base is what the GL does with an offset; keep it defined here.
  auto at = [&](int off) { return reinterpret_cast<const void*>(reinterpret_cast<uintptr_t>(base) + off); };
  DisableClientState(GL_EDGE_FLAG_ARRAY);
  DisableClientState(GL_INDEX_ARRAY);
  if (L.t) {
    EnableClientState(GL_TEXTURE_COORD_ARRAY);
    TexCoordPointer(L.tc, GL_FLOAT, stride, at(L.toff));
  } else {
    DisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  if (L.col) {
    EnableClientState(GL_COLOR_ARRAY);
    ColorPointer(L.cc, L.ctype, stride, at(L.coff));
  } else {
    DisableClientState(GL_COLOR_ARRAY);
  }
  if (L.n) {
    EnableClientState(GL_NORMAL_ARRAY);
    NormalPointer(GL_FLOAT, stride, at(L.noff));
  } else {
    DisableClientState(GL_NORMAL_ARRAY);
  }
  EnableClientState(GL_VERTEX_ARRAY);
  VertexPointer(L.vc, GL_FLOAT, stride, at(L.voff));
}

// --- glArrayElement: the immediate-mode calls for element i (_mesa_array_element) ---

void Context::exec_ArrayElement(GLint i) {
  ContextImpl& c = *impl_;
  auto& A = c.arrays.a;
  if (i < 0) return;  // Mesa would read before the arrays
  for (int k : {kNormalArray, kColorArray, kSecondaryColorArray, kFogCoordArray, kEdgeFlagArray, kTexCoordArray, kVertexArray}) {
    if (A[k].enabled && !readable(A[k])) {
      warnUnimplemented(A[k].pointer ? "glArrayElement with a negative stride" : "glArrayElement from a null client pointer",
                        "the call is ignored");
      return;
    }
  }
  float v[4];
  if (A[kNormalArray].enabled && fetchElement(A[kNormalArray], i, true, v)) Normal3f(v[0], v[1], v[2]);
  // Each with the array's size (the VertexAttrib{3,4}*vNV calls): the size joins the vertex format.
  if (A[kColorArray].enabled && fetchElement(A[kColorArray], i, true, v)) {
    if (A[kColorArray].size == 3) Color3f(v[0], v[1], v[2]);
    else Color4f(v[0], v[1], v[2], v[3]);
  }
  if (A[kSecondaryColorArray].enabled && fetchElement(A[kSecondaryColorArray], i, true, v))
    SecondaryColor3f(v[0], v[1], v[2]);
  if (A[kFogCoordArray].enabled && fetchElement(A[kFogCoordArray], i, false, v)) FogCoordf(v[0]);
  // The texture coordinates by the array's size (VertexAttrib{1,2,3,4}fvNV).
  if (A[kTexCoordArray].enabled && fetchElement(A[kTexCoordArray], i, false, v)) {
    switch (A[kTexCoordArray].size) {
      case 1: TexCoord1f(v[0]); break;
      case 2: TexCoord2f(v[0], v[1]); break;
      case 3: TexCoord3f(v[0], v[1], v[2]); break;
      default: TexCoord4f(v[0], v[1], v[2], v[3]);
    }
  }
  if (A[kEdgeFlagArray].enabled) {
    const uint8_t* p = static_cast<const uint8_t*>(A[kEdgeFlagArray].pointer) + i * A[kEdgeFlagArray].effectiveStride();
    EdgeFlag(*p ? GL_TRUE : GL_FALSE);
  }
  for (int k : {kNormalArray, kColorArray, kSecondaryColorArray, kTexCoordArray, kVertexArray})
    if (A[k].enabled && packedType(A[k].type)) warnUnimplemented("glArrayElement with packed 2_10_10_10 arrays", "the element is skipped");
  if (A[kVertexArray].enabled && fetchElement(A[kVertexArray], i, false, v)) {
    switch (A[kVertexArray].size) {
      case 2: Vertex2f(v[0], v[1]); break;
      case 3: Vertex3f(v[0], v[1], v[2]); break;
      default: Vertex4f(v[0], v[1], v[2], v[3]);
    }
  }
}

// --- Draws ---

void Context::exec_DrawArrays(GLenum mode, GLint first, GLsizei count) {
  ContextImpl& c = *impl_;
  // save_DrawArrays passes start + i to glArrayElement as a GLint: x86 wraps it past INT_MAX.
  if (listRecording(c))
    return compileDraw(*this, mode, count, 0, [first](GLsizei k) {
      return static_cast<GLint>(static_cast<uint32_t>(first) + static_cast<uint32_t>(k));
    });
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushForDraw();  // before validation
  if (count < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  bool drawable;
  if (GLenum e = drawModeError(mode, drawable)) {
    c.setError(e);
    return;
  }
  if (!drawable || count == 0) return;
  DrawSource s;
  if (!drawSource(c, s) || tooMany(count)) return;
  // A negative first vertex: the vertices before element 0 read 0 from every enabled array
  // (out-of-bounds fetches), the others read normally (checked against OSMesa).
  warnPrimitiveRestart(c);
  beginArrayDraw(c, mode, false);
  c.batch.reserve(c.batch.size() + static_cast<size_t>(count));
  for (int64_t i = first; i < int64_t(first) + count; ++i) emitVertex(c, s, i, i < 0);
  endArrayDraw(c, s);
}

void Context::exec_DrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  ContextImpl& c = *impl_;
  if (listRecording(c)) {
    // save_DrawElementsBaseVertex reports a bad index type as GL_INVALID_VALUE.
    if (!indices && count > 0) return warnUnimplemented("glDrawElements with null indices in a display list (ignored)");
    return compileDraw(*this, mode, count, indexTypeError(type) ? GL_INVALID_VALUE : 0,
                       [=](GLsizei k) { return static_cast<GLint>(elementIndex(type, indices, k)); });
  }
  GLFF_OUTSIDE_BEGIN_END(c);
  c.flushForDraw();
  if (count < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  bool drawable;
  GLenum e = drawModeError(mode, drawable);
  if (!e) e = indexTypeError(type);
  if (e) {
    c.setError(e);
    return;
  }
  if (drawable) drawIndexed(c, mode, count, type, indices);
}

void Context::exec_DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                const GLvoid* indices) {
  ContextImpl& c = *impl_;
  if (listRecording(c)) {
    // save_DrawRangeElements: mode, count, type (GL_INVALID_ENUM here), then the range.
    bool drawable;
    if (GLenum e = drawModeError(mode, drawable)) return listCompileError(c, e);
    if (count < 0) return listCompileError(c, GL_INVALID_VALUE);
    if (indexTypeError(type)) return listCompileError(c, GL_INVALID_ENUM);
    if (end < start) return listCompileError(c, GL_INVALID_VALUE);
    return DrawElements(mode, count, type, indices);
  }
  GLFF_OUTSIDE_BEGIN_END(c);
  if (end < start) {
    c.flushForDraw();
    c.setError(GL_INVALID_VALUE);
    return;
  }
  // Otherwise exactly glDrawElements: llvmpipe reads user arrays without bounds, so indices
  // outside [start, end] draw as they would there (undefined in GL; this is what Mesa does).
  DrawElements(mode, count, type, indices);
}

// --- Client attribute stack (main/attrib.c) ---

void Context::exec_PushClientAttrib(GLbitfield mask) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  ClientArrays& s = c.arrays;
  if (static_cast<int>(s.stack.size()) >= kClientAttribStackDepth) {
    c.setError(GL_STACK_OVERFLOW);
    return;
  }
  s.stack.push_back(ClientArrays::Saved{mask, s.a, s.primitiveRestart, s.pack, s.unpack});
}

void Context::exec_PopClientAttrib() {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  ClientArrays& s = c.arrays;
  if (s.stack.empty()) {
    c.setError(GL_STACK_UNDERFLOW);
    return;
  }
  const ClientArrays::Saved& top = s.stack.back();
  if (top.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    s.pack = top.pack;
    s.unpack = top.unpack;
  }
  if (top.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    s.a = top.a;
    s.primitiveRestart = top.primitiveRestart;
  }
  s.stack.pop_back();
}

// --- glPixelStore (main/pixelstore.c, desktop GL) ---

namespace {

void pixelStore(ContextImpl& c, GLenum pname, GLint param) {
  PixelStore* ps = nullptr;
  GLenum base = pname;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS: case GL_PACK_ALIGNMENT: case GL_PACK_SKIP_IMAGES: case GL_PACK_IMAGE_HEIGHT:
      ps = &c.arrays.pack;
      break;
    case GL_UNPACK_SWAP_BYTES: base = GL_PACK_SWAP_BYTES; ps = &c.arrays.unpack; break;
    case GL_UNPACK_LSB_FIRST: base = GL_PACK_LSB_FIRST; ps = &c.arrays.unpack; break;
    case GL_UNPACK_ROW_LENGTH: base = GL_PACK_ROW_LENGTH; ps = &c.arrays.unpack; break;
    case GL_UNPACK_SKIP_ROWS: base = GL_PACK_SKIP_ROWS; ps = &c.arrays.unpack; break;
    case GL_UNPACK_SKIP_PIXELS: base = GL_PACK_SKIP_PIXELS; ps = &c.arrays.unpack; break;
    case GL_UNPACK_ALIGNMENT: base = GL_PACK_ALIGNMENT; ps = &c.arrays.unpack; break;
    case GL_UNPACK_SKIP_IMAGES: base = GL_PACK_SKIP_IMAGES; ps = &c.arrays.unpack; break;
    case GL_UNPACK_IMAGE_HEIGHT: base = GL_PACK_IMAGE_HEIGHT; ps = &c.arrays.unpack; break;
    default:
      c.setError(GL_INVALID_ENUM);
      return;
  }
  switch (base) {
    case GL_PACK_SWAP_BYTES: ps->swapBytes = param != 0; return;
    case GL_PACK_LSB_FIRST: ps->lsbFirst = param != 0; return;
    case GL_PACK_ALIGNMENT:
      if (param != 1 && param != 2 && param != 4 && param != 8) {
        c.setError(GL_INVALID_VALUE);
        return;
      }
      ps->alignment = param;
      return;
    default:
      break;
  }
  if (param < 0) {
    c.setError(GL_INVALID_VALUE);
    return;
  }
  switch (base) {
    case GL_PACK_ROW_LENGTH: ps->rowLength = param; break;
    case GL_PACK_SKIP_ROWS: ps->skipRows = param; break;
    case GL_PACK_SKIP_PIXELS: ps->skipPixels = param; break;
    case GL_PACK_SKIP_IMAGES: ps->skipImages = param; break;
    case GL_PACK_IMAGE_HEIGHT: ps->imageHeight = param; break;
  }
}

}  // namespace

void Context::exec_PixelStorei(GLenum pname, GLint param) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  pixelStore(c, pname, param);
}

void Context::exec_PixelStoref(GLenum pname, GLfloat param) {
  ContextImpl& c = *impl_;
  GLFF_OUTSIDE_BEGIN_END(c);
  pixelStore(c, pname, static_cast<GLint>(std::lroundf(param)));  // _mesa_PixelStoref
}

}  // namespace glff
