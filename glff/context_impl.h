// What a glff::Context holds: the GL state, the framebuffer and the pending vertex batch.
#pragma once

#include <GL/gl.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <glff/context.h>

#include "client_arrays.h"
#include "attrib.h"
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

// Per-vertex attributes of the pending draw (ContextImpl::perVertexAttribs).
enum AttribBit : unsigned { kAttrColor = 1, kAttrNormal = 2, kAttrSecondary = 4, kAttrEdge = 8 };

struct ContextImpl {
  // --- GL state ---
  Lighting lighting;
  Viewport viewport;
  Polygon polygon;
  DepthState depth;
  Scissor scissor;
  ColorOps colorOps;
  Current current;
  Vec4 clearColor{0, 0, 0, 0};
  bool dither = true;  // stored for glIsEnabled; neither llvmpipe nor softpipe dithers
  float pointSize = 1.0f;
  float lineWidth = 1.0f;
  // GL_MULTISAMPLE starts enabled (GL 1.5 table 6.14; glIsEnabled says so in Mesa).
  std::map<GLenum, bool> storedCaps{{GL_MULTISAMPLE, true}};  // valid capabilities glff records but does not act on yet
  std::vector<AttribFrame> attribStack;  // glPushAttrib
  // A glMaterial outside glBegin/glEnd that Mesa's vbo module still holds as a current value: it
  // reaches the light state at the next FLUSH_CURRENT or draw, and so survives a glPopAttrib that
  // does not flush first (api_attrib.cpp).
  bool materialPending = false;
  ClientArrays arrays;  // vertex arrays, pixel store, client attribute stack (client_arrays.h)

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
  // Attributes sent between glBegin and glEnd since the last flush, or read from an array by the
  // pending array draw: Mesa's vertex format (bits of AttribBit).
  unsigned perVertexAttribs = 0;

  // --- Framebuffer ---
  Framebuffer fb;
  ContextConfig config;
  bool viewportInitialised = false;
  std::function<void()> onFlush;

  // Draws what is pending. Every call that changes state which drawing reads calls it first, as
  // Mesa's FLUSH_VERTICES does.
  void flushVertices();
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
                  const float secondary[3], bool edgeFlag);
void endDraw(ContextImpl& c);

// A GL enum's name, for messages ("GL_LIGHT0"); hex when unknown.
std::string enumName(GLenum e);


}  // namespace glff
