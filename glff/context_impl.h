// What a glff::Context holds: the GL state, the framebuffer and the pending vertex batch.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <glff/context.h>

#include "client_arrays.h"
#include "attrib.h"
#include "display_list.h"
#include "framebuffer.h"
#include "state.h"

namespace glff {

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

// VBO_MAX_PRIM (vbo.h): how many primitives Mesa's immediate mode collects before it draws.
constexpr size_t kVboMaxPrims = 64;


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
  std::vector<AttribFrame> attribStack;  // glPushAttrib
  // The attribute groups changed since the last glPushAttrib (ctx->PopAttribState): glPopAttrib
  // restores only those, then takes back the mask the push saved (attrib.c).
  GLbitfield popAttribState = 0;
  void changed(GLbitfield groups) { popAttribState |= groups; }
  // A glMaterial outside glBegin/glEnd that Mesa's vbo module still holds as a current value: it
  // reaches the light state at the next FLUSH_CURRENT or draw, and so survives a glPopAttrib that
  // does not flush first (api_attrib.cpp).
  bool materialPending = false;
  ClientArrays arrays;  // vertex arrays, pixel store, client attribute stack (client_arrays.h)
  ListState lists;      // display lists and the one being compiled (display_list.h)

  GLenum matrixMode = GL_MODELVIEW;
  MatrixStack modelview, projection, texture;
  MatrixStack& currentStack();

  // --- Errors (GL 1.5 section 2.5: the first error sticks until glGetError reads it) ---
  GLenum error = GL_NO_ERROR;
  void setError(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }

  // --- Immediate mode ---
  bool insideBeginEnd = false;
  GLenum beginMode = 0;
  VertexBatch batch;
  // Set when a state call or a vertex format change ends Mesa's draw merging (vbo_merge_draws).
  bool mergeable = false;
  bool mergeWithPrevious = false;  // decided at glBegin, applied at glEnd
  // Attributes that vary per vertex in the pending batch (VertexAttribBit): for an array draw its
  // enabled arrays; for immediate mode Mesa's vertex format (vbo_exec_api.c), which an attribute
  // call joins inside or outside glBegin/glEnd and which starts again at a FLUSH_VERTICES with
  // stored vertices, or at a glBegin while it has no position. Mesa's programs read the others as
  // constants (ctx->VertexProgram._VaryingInputs).
  unsigned perVertexAttribs = 0;
  bool formatHasPosition = false;  // a glVertex since the format started again
  bool storedVertices = false;     // FLUSH_STORED_VERTICES in ctx->Driver.NeedFlush
  // The material values the format's vertices carry (exec->vtx.attrptr of the material attributes).
  float execMaterial[kMaterialAttribs][4] = {};
  // A material attribute joins the vertex format: the vertices already in the batch get the
  // value it had (vbo_exec_wrap_upgrade_vertex).
  void addMaterialToFormat(int attr);
  // vbo_exec_copy_to_current for the materials in the vertex format: their vertex values become the
  // light state again, over what colour material wrote there since (before the format is reset).
  void copyFormatMaterialsToState();

  // --- Framebuffer ---
  Framebuffer fb;
  ContextConfig config;
  bool viewportInitialised = false;
  std::function<void()> onFlush;

  // Draws what is pending. Every call that changes state which drawing reads calls it first, as
  // Mesa's FLUSH_VERTICES does; the vertex format then starts again.
  void flushVertices();
  // Draws what is pending and keeps the vertex format (vbo_exec_vtx_flush alone).
  void drawPending();
  // The current colour changed: with GL_COLOR_MATERIAL on, the tracked material follows it
  // (GL 1.5 section 2.14.3; Mesa _mesa_update_color_material).
  void updateColorMaterial();

  std::string to_string() const;
};

// Vertex input for the array paths (glDrawArrays, glDrawElements, glArrayElement):
// beginDraw flushes what is pending and opens a primitive that never merges with another;
// appendVertex adds one vertex with explicit attributes (glVertex uses the current ones);
// endDraw closes it. Array draws do not change the current colour, normal or material.
void beginDraw(ContextImpl& c, GLenum mode, bool indexed);
void appendVertex(ContextImpl& c, const float pos[4], const float normal[3], const float color[4],
                  const float secondary[3], float fogCoord, bool edgeFlag);
void endDraw(ContextImpl& c);

// An attribute call joins Mesa's vertex format (api_vertex.cpp): upgradeFormat is what a new one
// does to the pending vertices, noteAttrib both.
void upgradeFormat(ContextImpl& c);
void noteAttrib(ContextImpl& c, unsigned bit);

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

// A GL enum's name, for messages ("GL_LIGHT0"); hex when unknown.
std::string enumName(GLenum e);


}  // namespace glff
