// Immediate mode as Mesa 22.3's vbo module runs it (vbo_exec_api.c, vbo_exec_draw.c): the vertex
// format, the vertex buffer and the points where vertices are drawn and attributes copied to the
// current state. Mesa decides there which vertices form one draw and when a glColor or glMaterial
// reaches the state that colour material and glPopAttrib see, so glff keeps the same machine:
//
//   attribute call (glColor, glNormal, glMaterial, ...)   the value goes into the format's vertex
//       (ATTR_UNION)                                       (a new attribute, or a larger size,
//                                                          first draws what is pending and copies
//                                                          the open primitive's vertices on:
//                                                          wrap_upgrade_vertex); NeedFlush gets
//                                                          FLUSH_UPDATE_CURRENT
//   glVertex                                               the format's vertex is stored; a full
//                                                          buffer draws and goes on (vtx_wrap)
//   glBegin / glEnd                                        primitives, merged as vbo_merge_draws
//                                                          allows; glEnd sets FLUSH_STORED_VERTICES
//   FLUSH_VERTICES (state calls)                           with stored vertices: draw, copy the
//                                                          format to the current state, empty it
//   FLUSH_CURRENT (glGet of current values, glPushAttrib,  copy the format to the current state,
//       glColorMaterial, glEnable(GL_COLOR_MATERIAL), ...) keep it; NeedFlush becomes
//                                                          ~FLUSH_UPDATE_CURRENT, so the next
//                                                          FLUSH_VERTICES empties the format
//   FLUSH_FOR_DRAW (array draws, glCallList's nodes)       whichever of the two NeedFlush asks for
//
// The current values (ctx->Current, ctx->Light.Material) change only where the format is copied to
// them (vbo_exec_copy_to_current), and with colour material the tracked material follows the
// current colour only then.
#pragma once

#include <cstdint>
#include <vector>

#include "state.h"

namespace glff {

struct ContextImpl;

// The attributes of Mesa's immediate-mode format that glff keeps (VBO_ATTRIB_*), with the materials
// in Mesa's MAT_ATTRIB order: 2 * property + face, properties ambient, diffuse, specular, emission,
// shininess, colour indexes.
enum VboAttrib : int {
  kVboPos = 0,
  kVboNormal,
  kVboColor0,
  kVboColor1,
  kVboFog,
  kVboEdgeFlag,
  kVboTex0,
  kVboMat0,
  kVboMatIndexes = kVboMat0 + 10,  // GL_COLOR_INDEXES, front and back: in the format, never drawn
  kVboAttribCount = kVboMat0 + 12,
};

// VBO_MAX_PRIM (vbo.h): how many primitives the buffer collects before it draws.
constexpr size_t kVboMaxPrims = 64;

// ctx->Driver.NeedFlush bits.
constexpr unsigned kFlushStoredVertices = 1;
constexpr unsigned kFlushUpdateCurrent = 2;

// ctx->Const.glBeginEndBufferSize (PIPE_CAP_GL_BEGIN_END_BUFFER_SIZE, u_screen's default): the
// bytes of the vertex buffer the format's vertices are stored in.
constexpr uint32_t kBeginEndBufferSize = 512 * 1024;

// A vertex as the buffer holds it, for the vertices a wrap copies into the next buffer.
struct VboVertex {
  float pos[4], normal[3], color[4], secondary[3], fog;
  uint8_t edge;
  float tex[4];
  float material[kMaterialAttribs][4];
};

struct VboExec {
  // exec->vtx.attr[].size and .active_size (0: not in the format), and exec->vtx.attrptr[]: the
  // values the next vertex takes.
  uint8_t size[kVboAttribCount] = {};
  uint8_t activeSize[kVboAttribCount] = {};
  float value[kVboAttribCount][4] = {};
  uint32_t vertexSize = 0;  // floats per vertex
  unsigned needFlush = 0;   // ctx->Driver.NeedFlush
  // The buffer: bytes used by earlier draws (persistent mapping: vbo_exec_vtx_flush advances it),
  // and how many vertices fit before it wraps (vbo_compute_max_verts).
  uint32_t bufferUsed = 0;
  uint32_t maxVert = 0;
  bool mapped = false;  // the buffer object has storage (the first wrap_upgrade maps it)
  std::vector<VboVertex> copied;  // exec->vtx.copied
  bool inFormat(int a) const { return size[a] != 0; }
};

// The attribute calls (ATTR_UNION): attribute `a` with `n` components v[0..n-1].
void vboAttrib(ContextImpl& c, int a, int n, const float* v);
// glVertex with n components (the others (0, 0, 1) as glVertex gives them).
void vboVertex(ContextImpl& c, int n, const float v[4]);
void vboBegin(ContextImpl& c, GLenum mode);
void vboEnd(ContextImpl& c);

// The flush macros of main/context.h and what they call (vbo_exec_FlushVertices).
void flushVertices(ContextImpl& c);  // FLUSH_VERTICES
void flushCurrent(ContextImpl& c);   // FLUSH_CURRENT
void flushForDraw(ContextImpl& c);   // FLUSH_FOR_DRAW
// Draws what the buffer holds and keeps the format (vbo_exec_vtx_flush).
void vboDraw(ContextImpl& c);

// The current value of attribute `a` (VboAttrib) as four floats (vbo->current[a].Ptr: an entry of
// ctx->Current.Attrib or ctx->Light.Material.Attrib), and its assignment.
void currentAttrib(const ContextImpl& c, int a, float out[4]);
void setCurrentAttrib(ContextImpl& c, int a, const float v[4]);

// The colour-material update (_mesa_update_color_material): the tracked material properties take
// `color`; true when a value changed.
void updateColorMaterial(ContextImpl& c, const float color[4]);

// The vertices of an open primitive of `count` vertices that continue into the next buffer
// (vbo_copy_vertices): the last `copy`, or for fans, polygons and line loops the first and the
// last (`firstAndLast`). A triangle strip of odd count draws one vertex fewer (`dropLast`).
struct CopiedVertices {
  uint32_t copy = 0;
  bool firstAndLast = false;
  bool dropLast = false;
};
CopiedVertices copiedVertices(GLenum mode, uint32_t count);

}  // namespace glff
