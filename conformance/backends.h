// The two backends a conformance run renders with: Mesa's OSMesa through the real gl* functions
// (llvmpipe by default; GALLIUM_DRIVER=softpipe for the other driver) and glff through
// glff::Context, in one process. Both expose the GL calls as methods without the gl prefix, so a
// scene written once as a template (or replayed from a scene file) drives either.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glff/context.h>

#include "scene.h"

namespace glff::conformance {

// Mesa's own entry points, as methods. GL_GLEXT_PROTOTYPES (set by CMake) declares GL 1.4/1.5.
struct MesaGL {
#define GLFF_ENTRY(ret, name, params, args) \
  ret name params { return ::gl##name args; }
#include <glff/gl_entry_points.def>
#undef GLFF_ENTRY
};

struct RenderSettings {
  int width = 128;
  int height = 128;
  int depthBits = 24;
  bool floatBuffer = false;
  glff::Precision precision = glff::Precision::Default;  // glff only (GLFF_PRECISION when Default)
};

// What a render produced: RGBA rows bottom-up (OSMesa's layout), as bytes and, for float buffers,
// as floats; and how long it took.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;
  std::vector<float> rgbaF;  // only for float buffers
  double renderMs = 0;       // the scene's GL calls up to glFinish
  double totalMs = 0;        // including context creation and teardown
  std::vector<GLenum> errors;  // glGetError after the scene, until GL_NO_ERROR
};

// The framebuffer a scene file's header asks for.
RenderSettings settingsOf(const glff::scene::Header& h, glff::Precision precision = glff::Precision::Default);

// Every .scene file under `dir` (recursively), sorted.
std::vector<std::string> sceneFiles(const std::string& dir);

// Loads a scene file; on failure prints its diagnostics (file:line:column) to stderr.
bool loadSceneOrReport(const std::string& path, glff::scene::Scene& out);

// Renders `scene` with Mesa. `scene` receives the MesaGL backend.
Image renderMesa(const RenderSettings& s, const std::function<void(MesaGL&)>& scene);
// Renders `scene` with glff.
Image renderGlff(const RenderSettings& s, const std::function<void(glff::Context&)>& scene);

// Mesa's version and driver, for every report (glGetString inside a scratch context).
std::string mesaDescription();

}  // namespace glff::conformance
