// glff::Context: the OpenGL 1.x fixed-function pipeline as a C++ object.
//
// Every GL 1.0-1.5 entry point is a method of the same name without the `gl` prefix
// (ctx.Lightfv(GL_LIGHT0, GL_POSITION, p) is glLightfv). The class exports no gl* symbol, so a
// process can hold glff contexts and Mesa's real gl* functions side by side (the conformance
// harness does). The drop-in library (glff-osmesa) forwards each gl* call to the current Context.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace glff {

// How the colour buffer stores a pixel. 8-bit formats quantise exactly as llvmpipe's unorm8 output;
// Float keeps the unclamped fragment colour, as a GL_FLOAT OSMesa buffer does.
enum class ColorStorage { Unorm8, Float };

// The arithmetic of the vertex stage (transform and lighting).
//   Mesa:    llvmpipe's own, bit for bit (the default).
//   Precise: the GL 1.5 lighting equation in double (eye space, correctly rounded sqrt and pow,
//            no reciprocal-square-root estimates), rounded to float once at the end: within 1e-6 of
//            an exact evaluation. Mesa's quirks (its shininess-0 specular, its strict spot test)
//            are not reproduced.
//   Fast:    cheaper approximations (a lower-degree pow, an estimated reciprocal square root with
//            one Newton step, no back-face lighting where culling hides every back face), within
//            1/255 of Mesa on every scene of the corpus.
//   Default: GLFF_PRECISION from the environment (mesa, precise, fast), else Mesa.
enum class Precision { Default, Mesa, Precise, Fast };

struct ContextConfig {
  int depthBits = 24;   // 0, 16 or 24 (OSMesa never gives 32-bit float depth)
  int stencilBits = 0;  // recorded only; there is no stencil test yet
  Precision precision = Precision::Default;
};

// The name of a precision mode ("mesa", "precise", "fast"), and the mode a name gives (false for
// an unknown name).
const char* precisionName(Precision p);
bool parsePrecision(const char* name, Precision& out);

struct ContextImpl;

class Context {
 public:
  explicit Context(const ContextConfig& config = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Allocates the framebuffer (colour and depth), initially zero like llvmpipe's resources.
  // Sets the viewport and scissor to the whole buffer the first time, as MakeCurrent does.
  // A size no memory can hold throws std::bad_alloc or std::length_error and keeps the old one.
  void setFramebuffer(int width, int height, ColorStorage storage);
  int width() const;
  int height() const;
  ColorStorage colorStorage() const;

  // The colour buffer, row 0 = top (the rasterizer's orientation). Unorm8: 4 bytes RGBA per pixel;
  // Float: 4 floats RGBA per pixel. Pending vertices are drawn first.
  const void* colorBuffer();
  // Z in the low 24 bits (OSMesaGetDepthBuffer's layout); nullptr without a depth buffer.
  const uint32_t* depthBuffer();
  int depthBits() const;

  // Copies the image into `dst` (RGBA8), rows bottom-up when yUp (OSMesa's default layout).
  void readRGBA8(uint8_t* dst, bool yUp);
  void readRGBAFloat(float* dst, bool yUp);

  // Called after every glFlush/glFinish; OSMesa uses it to write the user's buffer.
  void setFlushCallback(std::function<void()> onFlush);

  // A text dump of the state that lighting reads (for logs, tools and test failures).
  std::string to_string() const;

  ContextImpl& impl() { return *impl_; }
  // The precision mode this context runs (never Default).
  Precision precision() const;

#define GLFF_ENTRY(ret, name, params, args) ret name params;
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY

 private:
  // The calls themselves, run now. Each public method above is a thin dispatcher
  // (glff/api_dispatch.cpp): while glNewList is compiling a display list it records the call
  // instead of, or as well as, running it (glff/display_list.cpp).
#define GLFF_ENTRY(ret, name, params, args) ret exec_##name params;
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
  friend struct ListCompiler;

  std::unique_ptr<ContextImpl> impl_;
};

// The library's version, reported by glGetString(GL_RENDERER).
const char* version();

// Prints "glff: warning: <name> is not implemented; <consequence>" once per name per process; the
// consequence is what glff does instead (by default the GL error the entry point records).
void warnUnimplemented(const char* name, const char* consequence = "it records GL_INVALID_OPERATION");
// Prints "glff: warning: <message>" once per message per process.
void warnOnce(const std::string& message);

}  // namespace glff
