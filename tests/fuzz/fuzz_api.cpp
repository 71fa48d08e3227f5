// fuzz_api.cpp -- libFuzzer entry point for the GL call stream: the bytes decode into a sequence of
// calls on a glff::Context (every entry point of gl_entry_points.def is reachable), with enums
// biased toward valid ones, edge floats (NaN, +-Inf, 1e38, denormals, -0), absurd counts and sizes,
// null pointers, Begin/End misuse, stack overflows and tiny or empty framebuffers and viewports.
//
// The caller's undefined behaviour is kept out, so that what the sanitizers report is glff's:
// client arrays point only into a buffer this file owns and a draw that would read past it is not
// issued (a real GL would read out of bounds there too); every pointer glff writes through is an
// exact-size buffer between two guard zones. glff's own defences stay under test: null array
// pointers, null indices, negative strides, null vectors and null query results are passed freely.
//
// After the sequence: glGetError gives a valid error code (also after every GetError in between),
// glReadPixels and the other read-backs wrote only inside their buffers, depth values fit the depth
// buffer, and a float colour buffer holds no NaN or Inf unless the sequence itself asked for such
// values (Fuzzer::checkTaint). FUZZ_API_TRACE=1 prints the calls an input makes.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <tuple>
#include <vector>

#include <glff/context.h>


#include "../recorder.h"
#include "context_impl.h"  // white box: the array and pack state decide which draws and reads are safe

namespace {

using glff::Context;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_api: invariant broken: %s\n", what);
  std::abort();
}

// Every enum value glff knows, for "any enum" choices.
const std::vector<GLenum>& allEnums() {
  static const std::vector<GLenum> v = {
#define GLFF_ENUM(name, value) static_cast<GLenum>(value),
#include <glff/gl_enums.def>
#undef GLFF_ENUM
  };
  return v;
}

// The bytes as a stream of choices; past the end every read is 0.
class Input {
 public:
  Input(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  bool done() const { return i_ >= n_; }
  uint8_t byte() { return i_ < n_ ? p_[i_++] : 0; }
  uint32_t u32() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(byte()) << (8 * k);
    return v;
  }
  uint32_t below(uint32_t n) { return n ? (n <= 256 ? byte() % n : u32() % n) : 0; }
  template <class T, size_t N>
  T pick(const T (&a)[N]) { return a[below(N)]; }

  // When set, floats stay finite and moderate (the invariant on float buffers applies).
  bool strict = false;
  bool wild = false;  // a non-finite or extreme value was handed out anyway

  float f() {
    static const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 90.0f, 128.0f, 180.0f, 255.0f,
                                    256.0f, 16384.0f, 1e6f, -1e6f, 1e-6f, 1e-3f, 7.0f, -3.0f, 0.999f, 45.0f};
    static const float extreme[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                    -std::numeric_limits<float>::infinity(), 1e38f, -1e38f, 3.4028235e38f,
                                    1.17549435e-38f, 1e-45f, -1e-40f, 16777217.0f, 2147483648.0f, -2147483648.0f};
    const uint8_t b = byte();
    switch (b % 8) {
      case 0: case 1: return pick(special);
      case 2: case 3: return static_cast<float>(static_cast<int8_t>(byte())) / 32.0f;
      case 4: return static_cast<float>(static_cast<int8_t>(byte())) / 4.0f;
      case 5: return static_cast<float>(byte()) / 255.0f;
      case 6: {
        if (strict) return pick(special);
        wild = true;
        return pick(extreme);
      }
      default: {
        uint32_t bits = u32();
        float v;
        std::memcpy(&v, &bits, 4);
        if (strict && !(std::fabs(v) <= 1e6f && (v == 0.0f || std::fabs(v) >= 1e-6f))) return 0.25f;
        if (!(std::fabs(v) <= 1e6f && (v == 0.0f || std::fabs(v) >= 1e-6f))) wild = true;
        return v;
      }
    }
  }
  double d() {
    if (byte() % 8 != 7 || strict) return f();
    static const double extreme[] = {1e300, -1e300, 1e-50, 4.9e-324, 3.5e38, 2147483648.0, 1e-320};
    wild = true;
    return pick(extreme);
  }
  GLint i() {
    static const GLint special[] = {0, 1, -1, 2, 3, 4, 5, 7, 8, 16, 32, 255, 256, 1000, 16383, 16384, 16385, 32767,
                                    32768, -32768, -32769, 65535, 65536, 2147483647, -2147483647 - 1, 2147483646,
                                    GL_SEPARATE_SPECULAR_COLOR, GL_SINGLE_COLOR};
    switch (byte() % 4) {
      case 0: return pick(special);
      case 1: return static_cast<int32_t>(u32());
      default: return static_cast<GLint>(byte() % 40) - 4;
    }
  }
  // An integer that becomes a float coordinate or parameter (glVertex4i, glRectiv, glLightiv ...):
  // in strict mode folded into [-1e6, 1e6] like the floats, since a w of 2e9 puts NaN into a float
  // buffer in Mesa too (a line's perspective-correct colours, 0/0 near that vertex).
  GLint coordI() {
    const GLint v = i();
    if (strict && (v > 1000000 || v < -1000000)) return v % 1000000;
    return v;
  }
  // A small count for loops the fuzzer runs itself.
  int small(int n) { return static_cast<int>(below(static_cast<uint32_t>(n))); }

  // An enum: usually one of `likely`, sometimes any enum glff knows, an edge value or raw bits.
  template <size_t N>
  GLenum e(const GLenum (&likely)[N]) {
    const uint8_t b = byte();
    if (b < 200) return likely[b % N];
    return anyEnum();
  }
  GLenum anyEnum() {
    static const GLenum edge[] = {0, 1, 0xFFFFFFFFu, 0x80000000u, 0xFFFFu, 0x10000u, GL_LIGHT0 + 8, GL_POLYGON + 1};
    switch (byte() % 4) {
      case 0: case 1: return allEnums()[below(static_cast<uint32_t>(allEnums().size()))];
      case 2: return pick(edge);
      default: return u32();
    }
  }
  GLbitfield mask() {
    static const GLbitfield m[] = {GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                                   GL_ALL_ATTRIB_BITS, GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_CURRENT_BIT, GL_TRANSFORM_BIT,
                                   GL_VIEWPORT_BIT | GL_SCISSOR_BIT, GL_POLYGON_BIT | GL_POINT_BIT | GL_LINE_BIT, 0,
                                   GL_CLIENT_VERTEX_ARRAY_BIT, GL_CLIENT_PIXEL_STORE_BIT, GL_STENCIL_BUFFER_BIT | 0x10};
    return byte() < 224 ? pick(m) : u32();
  }

 private:
  const uint8_t* p_;
  size_t n_;
  size_t i_ = 0;
};

// The context's GL calls, recorded as well when tracing (FUZZ_API_TRACE=1 prints the calls an
// input makes, so that a failing input can be read and turned into a test).
struct Gl {
  Context& ctx;
  glff::scene::testing::Recorder* rec = nullptr;
  // A draw of lines, or of polygons while a polygon mode is GL_LINE, was asked for. Mesa's line
  // setup extrapolates 1/w half a pixel past the ends, and on a short line whose w changes by a large
  // factor (one pointing into the screen) that crosses 0: NaN colours, in llvmpipe as in glff
  // (docs/robustness.md, run 11). A float buffer may then hold NaN from finite input.
  bool linesDrawn = false;
  // A glVertex outside glBegin/glEnd (undefined in GL): Mesa's vbo keeps it in its buffer, where a
  // later primitive draws it with whatever w it had (run 12: NaN at the same pixel in Mesa).
  bool strayVertex = false;
  template <class... A>
  void noteDraw(std::string_view name, A... a) {
    const bool vertex = name.size() > 6 && name.substr(0, 6) == "Vertex" && name[6] >= '2' && name[6] <= '4';
    if (vertex && !ctx.impl().insideBeginEnd) strayVertex = true;
    if constexpr (sizeof...(A) > 0) noteMode(name, a...);
  }
  template <class M, class... A>
  void noteMode(std::string_view name, M mode, A...) {
    if constexpr (std::is_integral_v<M>) {
      if (name != "Begin" && name != "DrawArrays" && name != "DrawElements" && name != "DrawRangeElements" &&
          name != "MultiDrawArrays" && name != "MultiDrawElements")
        return;
      const glff::Polygon& p = ctx.impl().polygon;
      const bool polygon = mode >= GL_TRIANGLES && mode <= GL_POLYGON;
      linesDrawn |= (mode >= GL_LINES && mode <= GL_LINE_STRIP) ||
                    (polygon && (p.modeFront == GL_LINE || p.modeBack == GL_LINE));
    }
  }
#define GLFF_ENTRY(ret, name, params, args) \
  ret name params {                         \
    if (rec) rec->name args;                \
    noteDraw(#name GLFF_SPLICE args);       \
    return ctx.name args;                   \
  }
#define GLFF_SPLICE(...) __VA_OPT__(, ) __VA_ARGS__
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
#undef GLFF_SPLICE
};

// Generated arguments for any entry point, by parameter type. Pointers are always null here: the
// dedicated operations below pass sized buffers.
template <class T>
T arg(Input& in) {
  if constexpr (std::is_pointer_v<T>) {
    return nullptr;
  } else if constexpr (std::is_same_v<T, GLfloat>) {
    return in.f();
  } else if constexpr (std::is_same_v<T, GLdouble>) {
    return in.d();
  } else if constexpr (std::is_same_v<T, GLenum>) {  // also GLuint and GLbitfield
    return in.byte() % 3 ? in.anyEnum() : static_cast<GLenum>(in.i());
  } else if constexpr (std::is_same_v<T, GLboolean> || std::is_same_v<T, GLubyte>) {
    return static_cast<T>(in.byte() % 4 == 0 ? in.byte() : in.byte() % 2);
  } else if constexpr (std::is_integral_v<T>) {
    return static_cast<T>(in.i());
  } else {
    return T{};
  }
}

template <class R, class... A>
void callAny(Gl& ctx, R (Gl::*fn)(A...), Input& in) {
  std::tuple<A...> args{arg<A>(in)...};  // braces: left-to-right, so the same bytes give the same call
  std::apply([&](A... a) { (void)(ctx.*fn)(a...); }, args);
}

struct Entry {
  const char* name;
  void (*call)(Gl&, Input&);
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> v = {
#define GLFF_ENTRY(ret, name, params, args) {#name, [](Gl& c, Input& in) { callAny(c, &Gl::name, in); }},
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
  };
  return v;
}

// Entry points that read client memory set by earlier calls (arrays): only the dedicated
// operations issue them, with counts kept inside the fuzzer's buffers.
bool readsClientArrays(const char* name) {
  for (const char* n : {"DrawArrays", "DrawElements", "DrawRangeElements", "MultiDrawArrays", "MultiDrawElements",
                        "ArrayElement"})
    if (std::strcmp(n, name) == 0) return true;
  return false;
}

bool callsLists(const char* name) { return std::strcmp(name, "CallList") == 0 || std::strcmp(name, "CallLists") == 0; }

// A buffer glff may write `n` elements of T into, between two guard zones that must stay untouched.
template <class T>
class Guarded {
 public:
  explicit Guarded(size_t n) : n_(n), bytes_(kGuard * 2 + n * sizeof(T), kPattern) {}
  T* data() { return reinterpret_cast<T*>(bytes_.data() + kGuard); }
  void check(const char* what) const {
    for (size_t i = 0; i < kGuard; ++i)
      if (bytes_[i] != kPattern || bytes_[kGuard + n_ * sizeof(T) + i] != kPattern) fail(what);
  }

 private:
  static constexpr size_t kGuard = 64;
  static constexpr uint8_t kPattern = 0xA7;
  size_t n_;
  std::vector<uint8_t> bytes_;
};

bool validError(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: case GL_INVALID_ENUM: case GL_INVALID_VALUE: case GL_INVALID_OPERATION:
    case GL_STACK_OVERFLOW: case GL_STACK_UNDERFLOW: case GL_OUT_OF_MEMORY:
      return true;
    default:
      return false;
  }
}

constexpr size_t kArrayBytes = 768;  // the client memory every array points into

// gl.fn(...) with the arguments evaluated left to right: a braced list is sequenced, a call's
// arguments are not (GCC and clang order them differently), and an input must mean the same calls
// in every build so that what libFuzzer finds replays in the CTest build.
#define CALL(fn, ...) std::apply([&](auto... a) { return gl.fn(a...); }, std::tuple{__VA_ARGS__})

class Fuzzer {
 public:
  Fuzzer(Input& in, Context& ctx) : in_(in), ctx_(ctx), gl_{ctx}, arrayBuf_(kArrayBytes) {
    if (std::getenv("FUZZ_API_TRACE")) {
      gl_.rec = &rec_;
      for (const char* n : {"Lightfv", "Materialfv", "LightModelfv", "Vertex3fv", "Color4fv", "Normal3fv"}) rec_.peek[n] = 4;
      for (const char* n : {"Rectfv", "Rectiv", "Vertex2iv"}) rec_.peek[n] = 2;
      for (const char* n : {"LoadMatrixf", "LoadMatrixd", "MultMatrixf", "MultMatrixd", "LoadTransposeMatrixf",
                            "MultTransposeMatrixf", "MultTransposeMatrixd"})
        rec_.peek[n] = 16;
    }
    // Small floats to start with (the input rewrites parts of it, see fillArrays).
    for (size_t i = 0; i + 4 <= kArrayBytes; i += 4) {
      const float v = static_cast<float>(static_cast<int>((i / 4) * 7 % 17) - 8) / 8.0f;
      std::memcpy(&arrayBuf_[i], &v, 4);
    }
  }

  void run() {
    int ops = 0;
    for (; ops < 300 && !in_.done(); ++ops) {
      op();
      checkTaint();
    }
    if (gl_.rec) {
      for (const auto& c : rec_.calls) {
        const bool gl = std::isupper(static_cast<unsigned char>(c.name[0]));  // not setFramebuffer or a note
        std::fprintf(stderr, "  %s%s%s\n", gl ? "gl" : "", c.str().c_str(), c.name[0] == '/' ? "" : ";");
      }
      std::fprintf(stderr, "%d operations, float buffer check %s\n", ops, tainted_ ? "off" : "on");
    }
    if (ctx_.impl().insideBeginEnd) ctx_.End();
    ctx_.Finish();
    checkError();
    checkFramebuffer();
  }

 private:
  Input& in_;
  Context& ctx_;
  Gl gl_;
  glff::scene::testing::Recorder rec_;
  std::vector<uint8_t> arrayBuf_;
  bool tainted_ = false;  // the float colour buffer may legitimately hold NaN or Inf

  glff::ContextImpl& impl() { return ctx_.impl(); }

  // Values the sequence asked for that Mesa, too, carries into a float colour buffer: a non-finite
  // clear colour, blending (additive blends overflow), matrices or arrays whose products can
  // overflow or underflow w (the perspective divide then gives 0 * inf), lines (Gl::linesDrawn),
  // vertices outside glBegin/glEnd (Gl::strayVertex).
  void checkTaint() {
    if (tainted_ || !in_.strict || in_.wild) {
      tainted_ = true;
      return;
    }
    auto wildMatrix = [](const glff::MatrixStack& s) {
      for (const auto& m : s.stack)
        for (float v : m.m)
          if (!(std::fabs(v) < 1e12f)) return true;
      return false;
    };
    const glff::ContextImpl& c = impl();
    tainted_ |= gl_.linesDrawn || gl_.strayVertex;
    for (float v : c.clearColor) tainted_ |= !std::isfinite(v);
    for (const auto& f : c.attribStack) tainted_ |= f.colorOps.blend;
    tainted_ |= c.colorOps.blend || wildMatrix(c.modelview) || wildMatrix(c.projection);
    // Arrays hold small floats in strict mode, but read as doubles or halves, or as floats off the
    // 4-byte grid, their bytes are any value.
    auto wildArray = [&](const glff::ClientArray& a) {
      const auto offset = reinterpret_cast<uintptr_t>(a.pointer) - reinterpret_cast<uintptr_t>(arrayBuf_.data());
      return a.enabled && (a.type == GL_DOUBLE || a.type == GL_HALF_FLOAT ||
                           (a.type == GL_FLOAT && (offset % 4 != 0 || a.stride % 4 != 0)));
    };
    for (const auto& a : c.arrays.a) tainted_ |= wildArray(a);
    for (const auto& s : c.arrays.stack)
      for (const auto& a : s.a) tainted_ |= wildArray(a);
  }

  void checkError() {
    const GLenum e = ctx_.GetError();
    if (!validError(e)) fail("glGetError returned an invalid code");
  }

  void checkFramebuffer() {
    impl().syncRaster();  // the raster threads may still be drawing
    const glff::Framebuffer& fb = impl().fb;
    if (fb.hasDepth())
      for (uint32_t z : fb.depth)
        if (z > fb.depthMax()) fail("depth value beyond the depth buffer's range");
    if (fb.storage == glff::ColorStorage::Float && !tainted_)
      for (size_t i = 0; i < fb.colorF.size(); ++i)
        if (!std::isfinite(fb.colorF[i])) {
          std::fprintf(stderr, "pixel (%zu, %zu) of %dx%d, channel %zu: %g\n", i / 4 % fb.width, i / 4 / fb.width,
                       fb.width, fb.height, i % 4, fb.colorF[i]);
          fail("NaN or Inf in the float colour buffer");
        }
  }

  void fillArrays(size_t from, size_t n) {
    // Mostly small floats (so vertices land on screen), some raw bytes; on the 4-byte grid, which
    // the strict mode's float arrays read.
    from &= ~size_t(3);
    for (size_t i = from; i + 4 <= from + n && i + 4 <= kArrayBytes; i += 4) {
      if (in_.byte() % 4 == 0 && !in_.strict) {
        for (int k = 0; k < 4; ++k) arrayBuf_[i + k] = in_.byte();
      } else {
        const float v = static_cast<float>(static_cast<int8_t>(in_.byte())) / 64.0f;
        std::memcpy(&arrayBuf_[i], &v, 4);
      }
    }
  }

  // How many elements every array a draw reads can supply (-1: the draw reads no array at all;
  // 0 with `unsafe`: an array points outside the fuzzer's buffer, so the draw is not issued).
  struct Extent {
    int64_t count = -1;
    bool unsafe = false;
  };
  Extent extent() {
    Extent e;
    const auto& A = impl().arrays.a;
    const uint8_t* lo = arrayBuf_.data();
    const uint8_t* hi = lo + kArrayBytes;
    for (int k : {glff::kVertexArray, glff::kNormalArray, glff::kColorArray, glff::kSecondaryColorArray,
                  glff::kEdgeFlagArray, glff::kFogCoordArray, glff::kTexCoordArray}) {
      const glff::ClientArray& a = A[k];
      if (!a.enabled) continue;
      // glff reads nothing from any array when one of them is null or has a negative stride.
      if (!a.pointer || a.stride < 0) return Extent{-1, false};
    }
    for (int k : {glff::kVertexArray, glff::kNormalArray, glff::kColorArray, glff::kSecondaryColorArray,
                  glff::kEdgeFlagArray, glff::kFogCoordArray, glff::kTexCoordArray}) {
      const glff::ClientArray& a = A[k];
      if (!a.enabled) continue;
      const auto p = reinterpret_cast<uintptr_t>(a.pointer);
      if (p < reinterpret_cast<uintptr_t>(lo) || p > reinterpret_cast<uintptr_t>(hi)) return Extent{0, true};
      const int64_t room = static_cast<int64_t>(reinterpret_cast<uintptr_t>(hi) - p);
      const int64_t eb = k == glff::kEdgeFlagArray ? 1 : a.elementBytes();
      const int64_t stride = k == glff::kEdgeFlagArray ? (a.stride ? a.stride : 1) : a.effectiveStride();
      const int64_t n = room < eb ? 0 : (room - eb) / stride + 1;
      e.count = e.count < 0 ? n : std::min(e.count, n);
    }
    return e;
  }

  const void* arrayPointer() {
    if (in_.byte() % 8 == 0) return nullptr;
    const uint32_t at = in_.below(kArrayBytes);
    if (gl_.rec) rec_.calls.push_back({"// the next pointer: array buffer + ", {std::to_string(at)}});
    return arrayBuf_.data() + at;
  }

  template <class T, size_t N>
  const T* vec(T (&storage)[N]) {
    for (T& v : storage) {
      if constexpr (std::is_floating_point_v<T>) v = static_cast<T>(in_.f());
      else v = static_cast<T>(in_.coordI());
    }
    return in_.byte() % 8 == 0 ? nullptr : storage;
  }

  static constexpr GLenum kCaps[] = {GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT7, GL_COLOR_MATERIAL, GL_NORMALIZE,
                                     GL_RESCALE_NORMAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_SCISSOR_TEST, GL_BLEND,
                                     GL_ALPHA_TEST, GL_DITHER, GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY,
                                     GL_FOG, GL_TEXTURE_2D, GL_POINT_SMOOTH, GL_PRIMITIVE_RESTART_NV};
  static constexpr GLenum kArrays[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                       GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY};
  static constexpr GLenum kLights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT7};
  static constexpr GLenum kLightParams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                            GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                            GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
  static constexpr GLenum kModelParams[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
                                            GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL};
  static constexpr GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  static constexpr GLenum kMaterialParams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
                                               GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES};
  static constexpr GLenum kModes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                                      GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
  static constexpr GLenum kTypes[] = {GL_FLOAT, GL_SHORT, GL_INT, GL_DOUBLE, GL_BYTE, GL_UNSIGNED_BYTE,
                                      GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_HALF_FLOAT, GL_INT_2_10_10_10_REV,
                                      GL_UNSIGNED_INT_2_10_10_10_REV};
  static constexpr GLenum kIndexTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
  static constexpr GLenum kFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                                        GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX};
  static constexpr GLenum kPixelTypes[] = {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_BYTE,
                                           GL_UNSIGNED_INT_8_8_8_8};
  static constexpr GLenum kStore[] = {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                                      GL_PACK_SWAP_BYTES, GL_UNPACK_ALIGNMENT, GL_PACK_LSB_FIRST};
  static constexpr GLenum kQueries[] = {GL_MODELVIEW_MATRIX, GL_VIEWPORT, GL_DEPTH_RANGE, GL_CURRENT_COLOR,
                                        GL_CURRENT_NORMAL, GL_LIGHT_MODEL_AMBIENT, GL_POINT_SIZE, GL_LINE_WIDTH,
                                        GL_COLOR_CLEAR_VALUE, GL_SCISSOR_BOX, GL_DEPTH_CLEAR_VALUE, GL_POLYGON_MODE,
                                        GL_VERTEX_ARRAY_STRIDE, GL_PACK_ROW_LENGTH, GL_LIGHTING, GL_MAX_LIGHTS,
                                        GL_TRANSPOSE_PROJECTION_MATRIX, GL_MODELVIEW_STACK_DEPTH};
  static constexpr GLenum kFuncs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL,
                                      GL_ALWAYS};
  static constexpr GLenum kFactors[] = {GL_ZERO, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_COLOR,
                                        GL_CONSTANT_COLOR, GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_DST_ALPHA};
  static constexpr GLenum kEquations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
  static constexpr GLenum kInterleaved[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F,
                                            GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F,
                                            GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
  static constexpr GLenum kListTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_INT,
                                          GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};

  void op() {
    Gl& gl = gl_;
    switch (in_.byte() % 42) {
      case 0: case 1: {  // any entry point, pointers null
        const auto& E = entries();
        const Entry& e = E[in_.below(static_cast<uint32_t>(E.size()))];
        if (!readsClientArrays(e.name) && !(listCompiling() && callsLists(e.name))) e.call(gl, in_);
        break;
      }
      case 2: {
        const GLenum cap = in_.e(kCaps);
        in_.byte() % 2 ? gl.Enable(cap) : gl.Disable(cap);
        break;
      }
      case 3: {
        const GLenum cap = in_.e(kArrays);
        in_.byte() % 3 ? gl.EnableClientState(cap) : gl.DisableClientState(cap);
        break;
      }
      case 4: {
        const GLenum l = in_.e(kLights), p = in_.e(kLightParams);
        fourForms(&Gl::Lightfv, &Gl::Lightiv, &Gl::Lightf, &Gl::Lighti, l, p);
        break;
      }
      case 5:
        fourForms(&Gl::LightModelfv, &Gl::LightModeliv, &Gl::LightModelf, &Gl::LightModeli, in_.e(kModelParams));
        break;
      case 6: {
        const GLenum f = in_.e(kFaces), p = in_.e(kMaterialParams);
        fourForms(&Gl::Materialfv, &Gl::Materialiv, &Gl::Materialf, &Gl::Materiali, f, p);
        break;
      }
      case 7: {
        static constexpr GLenum shade[] = {GL_FLAT, GL_SMOOTH};
        static constexpr GLenum polyModes[] = {GL_POINT, GL_LINE, GL_FILL};
        static constexpr GLenum windings[] = {GL_CW, GL_CCW};
        static constexpr GLenum cmModes[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
        switch (in_.byte() % 5) {
          case 0: CALL(ColorMaterial, in_.e(kFaces), in_.e(cmModes)); break;
          case 1: gl.ShadeModel(in_.e(shade)); break;
          case 2: gl.CullFace(in_.e(kFaces)); break;
          case 3: gl.FrontFace(in_.e(windings)); break;
          default: CALL(PolygonMode, in_.e(kFaces), in_.e(polyModes)); break;
        }
        break;
      }
      case 8: {
        static constexpr GLenum modes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
        gl.MatrixMode(in_.e(modes));
        break;
      }
      case 9: {  // runs of pushes or pops, to reach the stack limits
        const bool push = in_.byte() % 2;
        for (int k = in_.small(40); k >= 0; --k) push ? gl.PushMatrix() : gl.PopMatrix();
        break;
      }
      case 10: {
        GLfloat m[16];
        GLdouble md[16];
        for (int k = 0; k < 16; ++k) m[k] = in_.byte() % 3 ? (k % 5 == 0 ? 1.0f : 0.0f) : in_.f();
        for (int k = 0; k < 16; ++k) md[k] = in_.byte() % 3 ? m[k] : in_.d();
        const bool null = in_.byte() % 8 == 0;
        const GLfloat* pf = null ? nullptr : m;
        const GLdouble* pd = null ? nullptr : md;
        switch (in_.byte() % 8) {
          case 0: gl.LoadMatrixf(pf); break;
          case 1: gl.LoadMatrixd(pd); break;
          case 2: gl.MultMatrixf(pf); break;
          case 3: gl.MultMatrixd(pd); break;
          case 4: gl.LoadTransposeMatrixf(pf); break;
          case 5: gl.MultTransposeMatrixd(pd); break;
          case 6: gl.LoadIdentity(); break;
          default: gl.MultTransposeMatrixf(pf); break;
        }
        break;
      }
      case 11: {
        const float a = in_.f(), x = in_.f(), y = in_.f(), z = in_.f();
        switch (in_.byte() % 6) {
          case 0: gl.Rotatef(a, x, y, z); break;
          case 1: gl.Rotated(a, x, y, z); break;
          case 2: gl.Scalef(x, y, z); break;
          case 3: gl.Scaled(x, y, in_.d()); break;
          case 4: gl.Translatef(x, y, z); break;
          default: gl.Translated(in_.d(), y, z); break;
        }
        break;
      }
      case 12: {
        const double l = in_.d(), r = in_.d(), b = in_.d(), t = in_.d(), n = in_.d(), f = in_.d();
        in_.byte() % 2 ? gl.Frustum(l, r, b, t, n, f) : gl.Ortho(l, r, b, t, n, f);
        break;
      }
      case 13: {
        const GLint x = in_.i(), y = in_.i(), w = in_.i(), h = in_.i();
        switch (in_.byte() % 3) {
          case 0: gl.Viewport(x, y, w, h); break;
          case 1: gl.Scissor(x, y, w, h); break;
          default: CALL(DepthRange, in_.d(), in_.d()); break;
        }
        break;
      }
      case 14: {
        switch (in_.byte() % 3) {
          case 0: CALL(ClearColor, in_.f(), in_.f(), in_.f(), in_.f()); break;
          case 1: gl.ClearDepth(in_.d()); break;
          default: gl.Clear(in_.mask()); break;
        }
        break;
      }
      case 15:
        in_.byte() % 2 ? gl.PointSize(in_.f()) : gl.LineWidth(in_.f());
        break;
      case 16: {
        switch (in_.byte() % 8) {
          case 0: gl.DepthFunc(in_.e(kFuncs)); break;
          case 1: gl.DepthMask(in_.byte() % 2); break;
          case 2: CALL(BlendFunc, in_.e(kFactors), in_.e(kFactors)); break;
          case 3: CALL(BlendFuncSeparate, in_.e(kFactors), in_.e(kFactors), in_.e(kFactors), in_.e(kFactors)); break;
          case 4: gl.BlendEquation(in_.e(kEquations)); break;
          case 5: CALL(BlendColor, in_.f(), in_.f(), in_.f(), in_.f()); break;
          case 6: CALL(AlphaFunc, in_.e(kFuncs), in_.f()); break;
          default: CALL(ColorMask, in_.byte() % 2, in_.byte() % 2, in_.byte() % 2, in_.byte() % 2); break;
        }
        break;
      }
      case 17: case 18:
        gl.Begin(in_.e(kModes));
        break;
      case 19:
        gl.End();
        break;
      case 20: case 21: case 22: vertexCall(); break;
      case 23: colorCall(); break;
      case 24: {
        GLfloat fv[3];
        GLbyte bv[3] = {static_cast<GLbyte>(in_.byte()), static_cast<GLbyte>(in_.byte()), static_cast<GLbyte>(in_.byte())};
        GLboolean flag = in_.byte() % 2;
        switch (in_.byte() % 6) {
          case 0: CALL(Normal3f, in_.f(), in_.f(), in_.f()); break;
          case 1: gl.Normal3fv(vec(fv)); break;
          case 2: gl.Normal3bv(in_.byte() % 8 ? bv : nullptr); break;
          case 3: CALL(SecondaryColor3f, in_.f(), in_.f(), in_.f()); break;
          case 4: gl.EdgeFlag(flag); break;
          default: gl.EdgeFlagv(in_.byte() % 4 ? &flag : nullptr); break;
        }
        break;
      }
      case 25: {
        GLfloat a[2], b[2];
        GLint ia[2], ib[2];
        switch (in_.byte() % 3) {
          case 0: CALL(Rectf, in_.f(), in_.f(), in_.f(), in_.f()); break;
          case 1: CALL(Rectfv, vec(a), vec(b)); break;
          default: CALL(Rectiv, vec(ia), vec(ib)); break;
        }
        break;
      }
      case 26: case 27: pointerCall(); break;
      case 28: CALL(InterleavedArrays, in_.e(kInterleaved), in_.byte() % 4 ? 0 : in_.i(), arrayPointer()); break;
      case 29: case 30: drawCall(); break;
      case 31: {
        switch (in_.byte() % 4) {
          case 0: gl.PushClientAttrib(in_.mask()); break;
          case 1: gl.PopClientAttrib(); break;
          case 2: CALL(PixelStorei, in_.e(kStore), in_.i()); break;
          default: CALL(PixelStoref, in_.e(kStore), in_.f()); break;
        }
        break;
      }
      case 32: queryCall(); break;
      case 33: {
        const GLenum e = gl.GetError();
        if (!validError(e)) fail("glGetError returned an invalid code");
        break;
      }
      case 34: readPixels(); break;
      case 35: {
        const bool push = in_.byte() % 2;
        const GLbitfield m = in_.mask();
        for (int k = in_.small(20); k >= 0; --k) push ? gl.PushAttrib(m) : gl.PopAttrib();
        break;
      }
      case 36: framebufferCall(); break;
      case 37: listCall(); break;
      case 38: {
        const size_t at = in_.below(kArrayBytes);
        fillArrays(at, 4 * (1 + in_.small(16)));
        break;
      }
      case 39: case 40: textureCall(); break;
      default: readBack(); break;
    }
  }

  // Textures: images whose data the unpack state reads from a buffer of exactly the size it needs
  // (ASan sees any read past it), sub-images, parameters, the environment, objects, coordinates.
  void textureCall() {
    Gl& gl = gl_;
    static constexpr GLenum kTargets[] = {GL_TEXTURE_2D, GL_TEXTURE_2D, GL_TEXTURE_1D, GL_PROXY_TEXTURE_2D,
                                          GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_3D};
    static constexpr GLenum kTexFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                             GL_ALPHA, GL_RED, GL_INTENSITY, GL_DEPTH_COMPONENT};
    static constexpr GLint kInternal[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA,
                                          1, 2, 3, 4, 5, 0, GL_RGBA4, GL_RGB8, GL_R3_G3_B2, GL_BGRA};
    static constexpr GLenum kTexTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT, GL_BYTE,
                                           GL_UNSIGNED_SHORT_5_6_5, GL_RGBA, GL_SHORT, GL_INT, GL_UNSIGNED_INT};
    static constexpr GLenum kParams[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
                                         GL_TEXTURE_WRAP_T, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY,
                                         GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_GENERATE_MIPMAP, GL_TEXTURE_WIDTH};
    static constexpr GLint kValues[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR,
                                        GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT,
                                        0, 1, -1};
    static constexpr GLenum kEnvModes[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE};
    static constexpr GLenum kGenModes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP,
                                           GL_NORMAL_MAP, GL_LINEAR};
    static constexpr GLenum kGenParams[] = {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE, GL_TEXTURE_ENV_MODE};
    switch (in_.byte() % 10) {
      case 0: case 1: {
        const bool sub = in_.byte() % 4 == 0;
        const GLenum target = in_.e(kTargets);
        const GLint level = in_.byte() % 8 ? in_.small(3) : in_.i();
        const GLsizei w = in_.byte() % 8 ? in_.small(10) : in_.i(), h = in_.byte() % 8 ? in_.small(10) : in_.i();
        const GLint border = in_.byte() % 4 ? 0 : in_.small(3) - 1;
        const GLenum format = in_.e(kTexFormats), type = in_.e(kTexTypes);
        const GLint internal = in_.byte() % 8 ? in_.pick(kInternal) : in_.i();
        const int n = format == GL_RGBA || format == GL_BGRA ? 4 : format == GL_RGB || format == GL_BGR ? 3
                      : format == GL_LUMINANCE_ALPHA ? 2 : 1;
        const int s = type == GL_UNSIGNED_BYTE || type == GL_BYTE                       ? 1
                      : type == GL_FLOAT || type == GL_INT || type == GL_UNSIGNED_INT ? 4
                                                                                        : 2;
        const glff::PixelStore& ps = impl().arrays.unpack;
        int64_t bytes = 0;
        if (w > 0 && h > 0 && std::max({int64_t(ps.rowLength), int64_t(ps.skipRows), int64_t(ps.skipPixels),
                                        int64_t(w), int64_t(h)}) > (1 << 16)) {
          bytes = int64_t(1) << 40;
        } else if (w > 0 && h > 0) {
          const int64_t l = ps.rowLength > 0 ? ps.rowLength : w;
          const int64_t a = ps.alignment;
          const int64_t row = s >= a ? n * l * s : (s * n * l + a - 1) / a * a;
          bytes = (int64_t(std::max(ps.skipRows, 0)) + h - 1) * row + (int64_t(std::max(ps.skipPixels, 0)) + w) * n * s;
        }
        const bool fits = bytes <= (1 << 16) && ps.skipRows >= 0 && ps.skipPixels >= 0;
        std::vector<uint8_t> data(fits ? static_cast<size_t>(bytes) : 0);
        uint32_t x = in_.u32();
        for (uint8_t& b : data) b = static_cast<uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
        const void* pixels = fits && in_.byte() % 8 ? data.data() : nullptr;
        // Arguments that read input go through locals (or CALL's braces): GCC evaluates function
        // arguments right to left, clang left to right, and both builds must replay the same calls.
        // GL_TEXTURE_1D takes the 1D calls, with the same buffer (its rows beyond the first unread).
        const bool oneD = target == GL_TEXTURE_1D;
        if (sub) {
          const GLint xoff = in_.small(6) - 1, yoff = in_.small(6) - 1;
          if (oneD) gl.TexSubImage1D(target, level, xoff, w, format, type, pixels);
          else gl.TexSubImage2D(target, level, xoff, yoff, w, h, format, type, pixels);
        } else if (oneD) {
          gl.TexImage1D(target, level, internal, w, border, format, type, pixels);
        } else {
          gl.TexImage2D(target, level, internal, w, h, border, format, type, pixels);
        }
        break;
      }
      case 2: {
        const GLenum target = in_.byte() % 8 ? GLenum(GL_TEXTURE_2D) : in_.e(kTargets);
        const GLenum pname = in_.e(kParams);
        GLfloat fv[4];
        GLint iv[4];
        switch (in_.byte() % 4) {
          case 0: CALL(TexParameteri, target, pname, in_.byte() % 4 ? in_.pick(kValues) : in_.i()); break;
          case 1: CALL(TexParameterf, target, pname, in_.f()); break;
          case 2: gl.TexParameterfv(target, pname, vec(fv)); break;
          default: gl.TexParameteriv(target, pname, vec(iv)); break;
        }
        break;
      }
      case 3: {
        GLfloat fv[4];
        if (in_.byte() % 2) CALL(TexEnvi, GLenum(GL_TEXTURE_ENV), GLenum(GL_TEXTURE_ENV_MODE), GLint(in_.e(kEnvModes)));
        else {
          const GLenum pname = in_.byte() % 4 ? GLenum(GL_TEXTURE_ENV_COLOR) : in_.anyEnum();
          gl.TexEnvfv(GL_TEXTURE_ENV, pname, vec(fv));
        }
        break;
      }
      case 4: {
        GLuint names[3] = {};
        switch (in_.byte() % 4) {
          case 0: gl.GenTextures(in_.small(4), names); break;
          case 1: CALL(BindTexture, in_.byte() % 4 ? GLenum(GL_TEXTURE_2D) : in_.e(kTargets), GLuint(in_.small(6))); break;
          case 2: {
            names[0] = in_.small(6);
            names[1] = in_.small(6);
            gl.DeleteTextures(in_.small(3), names);
            break;
          }
          default: (void)gl.IsTexture(in_.small(6)); break;
        }
        break;
      }
      case 5: {
        switch (in_.byte() % 4) {
          case 0: CALL(TexCoord2f, in_.f(), in_.f()); break;
          case 1: CALL(TexCoord4f, in_.f(), in_.f(), in_.f(), in_.f()); break;
          case 2: CALL(MultiTexCoord2f, GLenum(GL_TEXTURE0 + in_.small(3)), in_.f(), in_.f()); break;
          default: CALL(TexCoord1i, in_.coordI()); break;
        }
        break;
      }
      case 6: {
        GLint iv[4] = {};
        GLfloat fv[4] = {};
        gl.GetTexParameteriv(GL_TEXTURE_2D, in_.e(kParams), iv);
        const GLint level = in_.small(3);
        const GLenum pname = in_.byte() % 2 ? GLenum(GL_TEXTURE_WIDTH) : in_.anyEnum();
        static constexpr GLenum kLevelTargets[] = {GL_TEXTURE_2D, GL_PROXY_TEXTURE_2D, GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D};
        gl.GetTexLevelParameteriv(in_.e(kLevelTargets), level, pname, iv);
        gl.GetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
        break;
      }
      case 7: {
        // Texgen: modes, planes (through the modelview for the eye plane), enables, queries.
        const GLenum coord = GL_S + in_.small(5);
        GLfloat fv[4];
        GLint iv[4];
        GLdouble dv[4];
        switch (in_.byte() % 6) {
          case 0: CALL(TexGeni, coord, GLenum(GL_TEXTURE_GEN_MODE), GLint(in_.e(kGenModes))); break;
          case 1: {
            const GLenum pname = in_.e(kGenParams);
            gl.TexGenfv(coord, pname, vec(fv));
            break;
          }
          case 2: {
            for (GLdouble& d : dv) d = in_.f();
            gl.TexGendv(coord, in_.e(kGenParams), dv);
            break;
          }
          case 3: CALL(Enable, GLenum(GL_TEXTURE_GEN_S + in_.small(4))); break;
          case 4: gl.GetTexGenfv(coord, in_.e(kGenParams), fv); break;
          default: gl.GetTexGeniv(coord, in_.e(kGenParams), iv); break;
        }
        break;
      }
      case 8: textureReadCopy(); break;
      default: {
        switch (in_.byte() % 3) {
          case 0: gl.MatrixMode(GL_TEXTURE); break;
          case 1: CALL(ActiveTexture, GLenum(GL_TEXTURE0 + in_.small(3))); break;
          default: CALL(ClientActiveTexture, GLenum(GL_TEXTURE0 + in_.small(3))); break;
        }
        break;
      }
    }
  }

  // glLight, glLightModel or glMaterial in one of its four forms (fv, iv, f, i) after the enums `e`.
  template <class Fv, class Iv, class F, class I, class... E>
  void fourForms(Fv fv, Iv iv, F f, I i, E... e) {
    GLfloat fs[4];
    GLint is[4];
    switch (in_.byte() % 4) {
      case 0: (gl_.*fv)(e..., vec(fs)); break;
      case 1: (gl_.*iv)(e..., vec(is)); break;
      case 2: (gl_.*f)(e..., in_.f()); break;
      default: (gl_.*i)(e..., in_.i()); break;
    }
  }

  void vertexCall() {
    Gl& gl = gl_;
    GLfloat fv[4];
    GLdouble dv[4];
    GLint iv[4];
    GLshort sv[4] = {static_cast<GLshort>(in_.i()), static_cast<GLshort>(in_.i()), static_cast<GLshort>(in_.i()), 1};
    const bool null = in_.byte() % 8 == 0;
    switch (in_.byte() % 10) {
      case 0: CALL(Vertex2f, in_.f(), in_.f()); break;
      case 1: CALL(Vertex3f, in_.f(), in_.f(), in_.f()); break;
      case 2: CALL(Vertex4f, in_.f(), in_.f(), in_.f(), in_.f()); break;
      case 3: gl.Vertex3fv(vec(fv)); break;
      case 4: gl.Vertex4dv(vec(dv)); break;
      case 5: gl.Vertex2iv(vec(iv)); break;
      case 6: gl.Vertex3sv(null ? nullptr : sv); break;
      case 7: CALL(Vertex4i, in_.coordI(), in_.coordI(), in_.coordI(), in_.coordI()); break;
      case 8: CALL(Vertex3d, in_.d(), in_.d(), in_.d()); break;
      default: {  // a strip of on-screen vertices, so that something is drawn
        const int n = 1 + in_.small(8);
        for (int k = 0; k < n; ++k)
          CALL(Vertex2f, static_cast<float>(static_cast<int8_t>(in_.byte())) / 100.0f,
                      static_cast<float>(static_cast<int8_t>(in_.byte())) / 100.0f);
      }
    }
  }

  void colorCall() {
    Gl& gl = gl_;
    GLfloat fv[4];
    GLubyte ub[4] = {in_.byte(), in_.byte(), in_.byte(), in_.byte()};
    GLuint uv[4] = {in_.u32(), in_.u32(), in_.u32(), in_.u32()};
    switch (in_.byte() % 6) {
      case 0: CALL(Color3f, in_.f(), in_.f(), in_.f()); break;
      case 1: CALL(Color4f, in_.f(), in_.f(), in_.f(), in_.f()); break;
      case 2: gl.Color4fv(vec(fv)); break;
      case 3: gl.Color4ubv(in_.byte() % 8 ? ub : nullptr); break;
      case 4: gl.Color3uiv(in_.byte() % 8 ? uv : nullptr); break;
      default: CALL(Color4i, in_.i(), in_.i(), in_.i(), in_.i()); break;
    }
  }

  void pointerCall() {
    Gl& gl = gl_;
    static constexpr GLint sizes[] = {2, 3, 4, 1, 0, 5, GL_BGRA, -1};
    const GLint size = in_.byte() % 4 ? in_.pick(sizes) : in_.i();
    const GLenum type = in_.e(kTypes);
    static constexpr GLsizei strides[] = {0, 0, 4, 8, 12, 16, 20, 24, 32, -4, 2049, 3};
    const GLsizei stride = in_.byte() % 8 ? in_.pick(strides) : in_.i();
    const void* p = arrayPointer();
    switch (in_.byte() % 8) {
      case 0: case 1: gl.VertexPointer(size, type, stride, p); break;
      case 2: gl.NormalPointer(type, stride, p); break;
      case 3: gl.ColorPointer(size, type, stride, p); break;
      case 4: gl.SecondaryColorPointer(size, type, stride, p); break;
      case 5: gl.EdgeFlagPointer(stride, p); break;
      case 6: gl.TexCoordPointer(size, type, stride, p); break;
      default: gl.FogCoordPointer(type, stride, p); break;
    }
  }

  // glDrawArrays, glDrawElements, glDrawRangeElements, glArrayElement with counts that stay inside
  // the arrays (the caller's part of the contract); absurd counts where glff reads no array.
  void drawCall() {
    Gl& gl = gl_;
    const Extent ext = extent();
    if (ext.unsafe) return;
    const GLenum mode = in_.e(kModes);
    // Counts when no array is read: errors, the skip above 2^24 vertices, or a few hundred vertices.
    auto freeCount = [&]() -> GLsizei {
      static constexpr GLsizei absurd[] = {-1, -2147483647 - 1, 0, (1 << 24) + 1, 2147483647};
      return in_.byte() % 4 == 0 ? in_.pick(absurd) : in_.small(300);
    };
    switch (in_.byte() % 4) {
      case 0: case 1: {
        if (ext.count < 0) {
          CALL(DrawArrays, mode, in_.byte() % 4 ? in_.small(10) - 3 : in_.i(), freeCount());
        } else {
          const GLint at = static_cast<GLint>(in_.below(static_cast<uint32_t>(ext.count + 1)));
          const GLint first = at - in_.small(3);
          const int64_t room = ext.count - std::max(first, 0);
          gl.DrawArrays(mode, first, room > 0 ? static_cast<GLsizei>(in_.below(static_cast<uint32_t>(room + 1))) : 0);
        }
        break;
      }
      case 2: {
        const GLenum type = in_.byte() % 8 ? in_.pick(kIndexTypes) : in_.anyEnum();
        GLsizei count = ext.count < 0 ? freeCount() : static_cast<GLsizei>(in_.small(200));
        const bool null = in_.byte() % 8 == 0 || count > 4096 || count < 0;
        std::vector<uint32_t> idx(null ? 0 : static_cast<size_t>(count));
        const uint32_t limit = ext.count < 0 ? 0xFFFFFFFFu : static_cast<uint32_t>(ext.count);
        for (uint32_t& i : idx) i = limit ? in_.below(limit) : in_.u32();
        // Packed in the index type actually used (an invalid type is an error before any read).
        std::vector<uint8_t> packed(idx.size() * 4 + 1);
        for (size_t k = 0; k < idx.size(); ++k) {
          if (type == GL_UNSIGNED_BYTE) packed[k] = static_cast<uint8_t>(std::min<uint32_t>(idx[k], 255));
          else if (type == GL_UNSIGNED_SHORT) {
            const uint16_t v = static_cast<uint16_t>(std::min<uint32_t>(idx[k], 65535));
            std::memcpy(&packed[2 * k], &v, 2);
          } else {
            std::memcpy(&packed[4 * k], &idx[k], 4);
          }
        }
        if (ext.count == 0 && count > 0 && !null) count = 0;  // no element fits: only an empty draw is legal
        const void* indices = null ? nullptr : packed.data();
        if (in_.byte() % 2) gl.DrawElements(mode, count, type, indices);
        else CALL(DrawRangeElements, mode, in_.u32() % 8, in_.u32() % 300, count, type, indices);
        break;
      }
      default: {
        const bool wrap = in_.byte() % 2;
        if (wrap) gl.Begin(mode);
        for (int k = in_.small(6); k >= 0; --k) {
          if (ext.count < 0) gl.ArrayElement(in_.i());
          else if (ext.count > 0) gl.ArrayElement(static_cast<GLint>(in_.below(static_cast<uint32_t>(ext.count))));
        }
        if (wrap) gl.End();
      }
    }
  }

  void queryCall() {
    Gl& gl = gl_;
    const GLenum pname = in_.byte() % 2 ? in_.e(kQueries) : in_.anyEnum();
    const bool null = in_.byte() % 8 == 0;
    switch (in_.byte() % 10) {
      case 0: { Guarded<GLboolean> b(16); gl.GetBooleanv(pname, null ? nullptr : b.data()); b.check("glGetBooleanv"); break; }
      case 1: { Guarded<GLint> b(16); gl.GetIntegerv(pname, null ? nullptr : b.data()); b.check("glGetIntegerv"); break; }
      case 2: { Guarded<GLfloat> b(16); gl.GetFloatv(pname, null ? nullptr : b.data()); b.check("glGetFloatv"); break; }
      case 3: { Guarded<GLdouble> b(16); gl.GetDoublev(pname, null ? nullptr : b.data()); b.check("glGetDoublev"); break; }
      case 4: {
        Guarded<GLfloat> b(4);
        in_.byte() % 2 ? CALL(GetLightfv, in_.e(kLights), in_.e(kLightParams), null ? nullptr : b.data())
                       : CALL(GetMaterialfv, in_.e(kFaces), in_.e(kMaterialParams), null ? nullptr : b.data());
        b.check("glGetLightfv/glGetMaterialfv");
        break;
      }
      case 5: {
        Guarded<GLint> b(4);
        in_.byte() % 2 ? CALL(GetLightiv, in_.e(kLights), in_.e(kLightParams), null ? nullptr : b.data())
                       : CALL(GetMaterialiv, in_.e(kFaces), in_.e(kMaterialParams), null ? nullptr : b.data());
        b.check("glGetLightiv/glGetMaterialiv");
        break;
      }
      case 6: { Guarded<GLvoid*> b(1); gl.GetPointerv(pname, null ? nullptr : b.data()); b.check("glGetPointerv"); break; }
      case 7: {
        const GLubyte* s = gl.GetString(pname);
        if (s) (void)std::strlen(reinterpret_cast<const char*>(s));
        break;
      }
      case 8: (void)gl.IsEnabled(pname); break;
      default: { Guarded<GLdouble> b(4); gl.GetClipPlane(pname, null ? nullptr : b.data()); b.check("glGetClipPlane"); break; }
    }
  }

  // glReadPixels into a buffer of exactly the size the pack state asks for (GL 1.5 section 4.3.2).
  void readPixels() {
    Gl& gl = gl_;
    const GLint x = in_.byte() % 4 ? in_.small(40) - 8 : in_.i();
    const GLint y = in_.byte() % 4 ? in_.small(40) - 8 : in_.i();
    GLsizei w = in_.byte() % 4 ? in_.small(40) : in_.i();
    GLsizei h = in_.byte() % 4 ? in_.small(40) : in_.i();
    const GLenum format = in_.e(kFormats), type = in_.e(kPixelTypes);
    int n = 0;
    switch (format) {
      case GL_RGBA: case GL_BGRA: n = 4; break;
      case GL_RGB: case GL_BGR: n = 3; break;
      case GL_LUMINANCE_ALPHA: n = 2; break;
      case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT: n = 1; break;
      default: n = 0;
    }
    const int64_t bytes = packedBytes(n, type, w, h);
    if (bytes > (1 << 20)) {  // a request too large to allocate here: only the null form
      gl.ReadPixels(x, y, w, h, format, type, nullptr);
      return;
    }
    Guarded<uint8_t> buf(static_cast<size_t>(bytes));
    gl.ReadPixels(x, y, w, h, format, type, in_.byte() % 8 == 0 ? nullptr : buf.data());
    buf.check("glReadPixels wrote outside its buffer");
  }

  // The bytes a w x h image of n components of `type` takes under the pack state, independently
  // of glff's own arithmetic (GL 1.5 section 4.3.2); 2^40 for states no buffer here could hold.
  int64_t packedBytes(int n, GLenum type, GLsizei w, GLsizei h) {
    const int s = type == GL_UNSIGNED_BYTE || type == GL_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    const glff::PixelStore& ps = impl().arrays.pack;
    if (n <= 0 || w <= 0 || h <= 0) return 0;
    if (std::max({int64_t(ps.rowLength), int64_t(ps.skipRows), int64_t(ps.skipPixels), int64_t(w), int64_t(h)}) > (1 << 20))
      return int64_t(1) << 40;
    const int64_t l = ps.rowLength > 0 ? ps.rowLength : w;
    const int64_t a = ps.alignment;
    const int64_t row = s >= a ? n * l * s : (s * n * l + a - 1) / a * a;
    return (int64_t(ps.skipRows) + h - 1) * row + (int64_t(ps.skipPixels) + w) * n * s;
  }

  // glGetTexImage of the bound 1D or 2D texture's level into a buffer of exactly the size its
  // image takes under the pack state; glCopyTexImage and glCopyTexSubImage from the framebuffer.
  void textureReadCopy() {
    Gl& gl = gl_;
    static constexpr GLenum kGetFormats[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA,
                                             GL_RED, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX};
    static constexpr GLenum kGetTypes[] = {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT, GL_RGBA};
    static constexpr GLint kCopyInternal[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY,
                                              GL_LUMINANCE_ALPHA, 3, GL_DEPTH_COMPONENT, GL_RGB5_A1, 0};
    const bool oneD = in_.byte() % 4 == 0;
    const GLenum target = oneD ? GLenum(GL_TEXTURE_1D) : GLenum(GL_TEXTURE_2D);
    const GLint level = in_.byte() % 8 ? in_.small(3) : in_.i();
    switch (in_.byte() % 3) {
      case 0: {
        const GLenum format = in_.e(kGetFormats), type = in_.e(kGetTypes);
        const glff::TextureUnit& u = impl().textures.unit;
        const glff::TextureImage* img = level >= 0 && level < glff::kMaxTextureLevels
                                            ? &(oneD ? u.bound1D : u.bound2D)->levels[level] : nullptr;
        const int n = format == GL_RGBA || format == GL_BGRA ? 4 : format == GL_RGB ? 3 : format == GL_LUMINANCE_ALPHA ? 2 : 1;
        const int64_t bytes = img ? packedBytes(n, type, img->width, img->height) : 0;
        if (bytes > (1 << 20)) {
          gl.GetTexImage(target, level, format, type, nullptr);
          break;
        }
        Guarded<uint8_t> buf(static_cast<size_t>(bytes));
        gl.GetTexImage(in_.byte() % 8 ? target : in_.anyEnum(), level, format, type, in_.byte() % 8 == 0 ? nullptr : buf.data());
        buf.check("glGetTexImage wrote outside its buffer");
        break;
      }
      case 1: {
        const GLint internal = in_.pick(kCopyInternal);
        const GLint x = in_.byte() % 4 ? in_.small(80) - 16 : in_.i(), y = in_.byte() % 4 ? in_.small(80) - 16 : in_.i();
        const GLsizei w = in_.byte() % 8 ? in_.small(40) : in_.i(), h = in_.byte() % 8 ? in_.small(40) : in_.i();
        const GLint border = in_.byte() % 4 ? 0 : in_.small(3) - 1;
        if (oneD) CALL(CopyTexImage1D, target, level, GLenum(internal), x, y, w, border);
        else CALL(CopyTexImage2D, target, level, GLenum(internal), x, y, w, h, border);
        break;
      }
      default: {
        const GLint xo = in_.byte() % 4 ? in_.small(20) - 2 : in_.i(), yo = in_.byte() % 4 ? in_.small(20) - 2 : in_.i();
        const GLint x = in_.byte() % 4 ? in_.small(80) - 16 : in_.i(), y = in_.byte() % 4 ? in_.small(80) - 16 : in_.i();
        const GLsizei w = in_.byte() % 8 ? in_.small(40) : in_.i(), h = in_.byte() % 8 ? in_.small(40) : in_.i();
        if (oneD) CALL(CopyTexSubImage1D, target, level, xo, x, y, w);
        else CALL(CopyTexSubImage2D, target, level, xo, yo, x, y, w, h);
        break;
      }
    }
  }

  void framebufferCall() {
    static constexpr int sizes[] = {0, 1, 2, 3, 5, 8, 16, 17, 32, 33, 64};
    const int w = in_.pick(sizes), h = in_.pick(sizes);
    const bool isFloat = in_.byte() % 2;
    if (gl_.rec) rec_.calls.push_back({"setFramebuffer", {std::to_string(w), std::to_string(h), isFloat ? "Float" : "Unorm8"}});
    ctx_.setFramebuffer(w, h, isFloat ? glff::ColorStorage::Float : glff::ColorStorage::Unorm8);
  }

  // Lists that call lists, several times each, can take exponential time to run (in Mesa too):
  // no list calls are compiled into a list.
  bool listCompiling() { return ctx_.impl().lists.compiling(); }

  void listCall() {
    Gl& gl = gl_;
    static constexpr GLenum listModes[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE};
    switch (in_.byte() % 8) {
      case 0: (void)CALL(GenLists, in_.byte() % 4 ? in_.small(4) : in_.i()); break;
      case 1: CALL(NewList, in_.byte() % 4 ? 1 + in_.small(4) : static_cast<GLuint>(in_.i()), in_.e(listModes)); break;
      case 2: gl.EndList(); break;
      case 3:
        if (!listCompiling()) CALL(CallList, in_.byte() % 4 ? 1 + in_.small(4) : static_cast<GLuint>(in_.i()));
        break;
      case 4: {
        if (listCompiling()) break;
        const GLenum type = in_.e(kListTypes);
        const GLsizei n = in_.byte() % 4 ? in_.small(8) : in_.i();
        if (n > 0 && n <= 64 && in_.byte() % 4) {
          std::vector<uint8_t> names(static_cast<size_t>(n) * 4);
          for (uint8_t& b : names) b = in_.byte() % 3 == 0 ? in_.byte() : 0;
          gl.CallLists(n, type, names.data());
        } else {
          gl.CallLists(n, type, nullptr);
        }
        break;
      }
      case 5: CALL(DeleteLists, static_cast<GLuint>(in_.i()), in_.i()); break;
      case 6: gl.ListBase(static_cast<GLuint>(in_.i())); break;
      default: (void)gl.IsList(static_cast<GLuint>(in_.i())); break;
    }
  }

  // The glff read-backs, into exact-size buffers.
  void readBack() {
    Context& c = ctx_;
    const size_t n = static_cast<size_t>(c.width()) * static_cast<size_t>(c.height()) * 4;
    switch (in_.byte() % 6) {
      case 0: { Guarded<uint8_t> b(n); c.readRGBA8(b.data(), in_.byte() % 2); b.check("readRGBA8"); break; }
      case 1: { Guarded<float> b(n); c.readRGBAFloat(b.data(), in_.byte() % 2); b.check("readRGBAFloat"); break; }
      case 2: (void)c.colorBuffer(); (void)c.depthBuffer(); break;
      case 3: (void)c.to_string(); break;
      case 4: gl_.Flush(); break;
      default: gl_.Finish(); break;
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in(data, size);
  static constexpr int sizes[] = {0, 1, 2, 3, 4, 7, 8, 16, 31, 32, 33, 64};
  const int w = in.pick(sizes), h = in.pick(sizes);
  const uint8_t flags = in.byte();
  glff::ContextConfig config;
  config.depthBits = (flags >> 1) % 3 == 0 ? 0 : (flags >> 1) % 3 == 1 ? 16 : 24;
  config.stencilBits = (flags & 0x40) ? 8 : 0;
  in.strict = (flags & 0x80) != 0;
  Context ctx(config);
  ctx.setFramebuffer(w, h, (flags & 1) ? glff::ColorStorage::Float : glff::ColorStorage::Unorm8);
  if (std::getenv("FUZZ_API_TRACE"))
    std::fprintf(stderr, "%dx%d %s, depth %d, stencil %d, %s\n", w, h, (flags & 1) ? "float" : "unorm8",
                 config.depthBits, config.stencilBits, in.strict ? "strict" : "any values");
  Fuzzer(in, ctx).run();
  return 0;
}
