// What a glff::Context holds: the GL state, the framebuffer and the pending vertex batch.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glff/context.h>

#include "client_arrays.h"
#include "attrib.h"
#include "display_list.h"
#include "framebuffer.h"
#include "state.h"
#include "texture.h"
#include "vbo_exec.h"

namespace glff {

struct VertexOutputs;  // pipeline.h

// Most GL calls are errors between glBegin and glEnd (GL 1.5 section 2.6.3).
#define GLFF_OUTSIDE_BEGIN_END(c)          \
  do {                                     \
    if ((c).insideBeginEnd) {              \
      (c).setError(GL_INVALID_OPERATION);  \
      return;                              \
    }                                      \
  } while (0)

inline StipplePattern filledStipple() {
  StipplePattern p;
  p.fill(0xffffffffu);
  return p;
}

class RasterThreads;

struct ContextImpl {
  Context* owner = nullptr;  // the Context whose state this is (display lists replay through it)

  // --- GL state ---
  Lighting lighting;
  Viewport viewport;
  Polygon polygon;
  DepthState depth;
  Scissor scissor;
  ColorOps colorOps;
  Fog fog;
  Hints hints;
  StipplePattern polygonStipple = filledStipple();
  Current current;
  Vec4 clearColor{0, 0, 0, 0};
  bool dither = true;  // stored for glIsEnabled; neither llvmpipe nor softpipe dithers
  float pointSize = 1.0f;
  float lineWidth = 1.0f;
  LineStipple lineStipple;
  // The state Mesa's draw module keeps across draws: the line-stipple stage's counter (pipeline.cpp).
  uint32_t drawStippleCounter = 0;
  // GL_MULTISAMPLE starts enabled (GL 1.5 table 6.14; glIsEnabled says so in Mesa).
  std::map<GLenum, bool> storedCaps{{GL_MULTISAMPLE, true}};  // valid capabilities glff records but does not act on yet
  bool storedCap(GLenum cap) const {
    const auto it = storedCaps.find(cap);
    return it != storedCaps.end() && it->second;
  }
  std::vector<AttribFrame> attribStack;  // glPushAttrib
  // The attribute groups changed since the last glPushAttrib (ctx->PopAttribState): glPopAttrib
  // restores only those, then takes back the mask the push saved (attrib.c).
  GLbitfield popAttribState = 0;
  void changed(GLbitfield groups) { popAttribState |= groups; }
  ClientArrays arrays;  // vertex arrays, pixel store, client attribute stack (client_arrays.h)
  TextureState textures;  // texture objects and unit 0 (texture.h)
  ListState lists;      // display lists and the one being compiled (display_list.h)

  GLenum matrixMode = GL_MODELVIEW;
  MatrixStack modelview, projection, texture;
  MatrixStack& currentStack();

  // --- Errors (GL 1.5 section 2.5: the first error sticks until glGetError reads it) ---
  GLenum error = GL_NO_ERROR;
  void setError(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }

  // --- Immediate mode (vbo_exec.h) ---
  bool insideBeginEnd = false;
  GLenum beginMode = 0;  // ctx->Driver.CurrentExecPrimitive while insideBeginEnd
  VboExec vbo;
  // The vertices of the draw being built or drawn: the immediate-mode buffer, or an array draw's
  // or a display-list node's vertices while they are drawn.
  VertexBatch batch;
  // Vertices that glVertex put in the immediate-mode buffer outside glBegin/glEnd, held aside
  // while an array draw or a list's node uses the batch (startOwnDraw).
  VertexBatch strays;
  // An indexed draw's table from element to batch vertex (api_arrays.cpp drawIndexed), kept for
  // its capacity.
  std::vector<uint32_t> elementSlots;
  // The raster threads (raster_threads.h), started at the first draw that uses them, and whether
  // a draw has left them work: a draw returns once its primitives are handed over, and the image
  // is complete after syncRaster(), which every reader and writer of the framebuffer and the next
  // draw call first (through flushVertices, or directly).
  std::shared_ptr<RasterThreads> rasterThreads;
  bool rasterPending = false;
  void syncRaster();
  // The vertex stage's outputs, two sets used in turn by threaded draws (pipeline.cpp drawBatch):
  // the raster work of a draw reads its set until it is done.
  std::shared_ptr<VertexOutputs> vertexOutputs[2];
  int outputsSet = 0;
  // What varies per vertex in the batch (VertexAttribBit): the immediate-mode format, an array
  // draw's enabled arrays, a node's stored attributes. Mesa's programs read the others as
  // constants (ctx->VertexProgram._VaryingInputs).
  unsigned perVertexAttribs = 0;

  // --- Framebuffer ---
  Framebuffer fb;
  ContextConfig config;
  bool viewportInitialised = false;
  std::function<void()> onFlush;
  // An observer of the vertex stage (the accuracy report, the teaching tool): called in every draw
  // after lighting and the colour clamp, with the draw's vertices and their results. Unset, it
  // costs one test per draw.
  std::function<void(const ContextImpl&, const VertexBatch&, const VertexOutputs&)> onVertices;

  // The flush macros (vbo_exec.h): every call that changes state which drawing reads flushes
  // first, as Mesa's FLUSH_VERTICES does; the queries of current values, as FLUSH_CURRENT; the
  // draws, as FLUSH_FOR_DRAW.
  void flushVertices() {
    glff::flushVertices(*this);
    if (rasterPending) syncRaster();
  }
  void flushCurrent() { glff::flushCurrent(*this); }
  void flushForDraw() { glff::flushForDraw(*this); }
  // The current colour moves the tracked material (_mesa_update_color_material).
  void updateColorMaterial() { glff::updateColorMaterial(*this, current.color.data()); }

  std::string to_string() const;
  ContextImpl() = default;
  ContextImpl(const ContextImpl&) = delete;
  ContextImpl& operator=(const ContextImpl&) = delete;
  ~ContextImpl();  // waits for the raster threads before the framebuffer goes
};

// An array draw or a list's node, after FLUSH_FOR_DRAW: Mesa draws them from their own buffers, so
// vertices glVertex left in the immediate-mode buffer outside glBegin/glEnd (which FLUSH_FOR_DRAW
// keeps unless a primitive is pending) stay there, unseen, for the buffer's next flush. They are
// set aside until drawNow, which then puts them back.
void startOwnDraw(ContextImpl& c);
// Draws `batch` as it stands (an array draw or a display-list node after startOwnDraw), `attribs`
// varying per vertex, and empties it.
void drawNow(ContextImpl& c, unsigned attribs);

// A setter's common shape: Mesa returns early when the value does not change, and flushes pending
// vertices (FLUSH_VERTICES) before it does, noting the attribute groups the state belongs to.
template <class T>
void setState(ContextImpl& c, GLbitfield groups, T& field, T value) {
  if (field == value) return;
  c.flushVertices();
  c.changed(groups);
  field = value;
}

inline bool oneOf(GLenum v, std::initializer_list<GLenum> allowed) {
  return std::find(allowed.begin(), allowed.end(), v) != allowed.end();
}

// glBindTexture after its checks, and GL_TEXTURE_BIT's push and pop (api_texture.cpp).
void bindTexture(ContextImpl& c, GLenum target, GLuint name);
TextureFrame pushTextureGroup(ContextImpl& c);
void popTextureGroup(ContextImpl& c, const TextureFrame& f);

// glEnable/glDisable after the begin/end check (_mesa_set_enable), also for glPopAttrib.
void setCapability(ContextImpl& c, GLenum cap, bool on);
// glColorMaterial with valid arguments (_mesa_ColorMaterial), also for glPopAttrib.
void setColorMaterial(ContextImpl& c, GLenum face, GLenum mode);

// A GL enum's name, for messages ("GL_LIGHT0"); hex when unknown.
std::string enumName(GLenum e);


}  // namespace glff
