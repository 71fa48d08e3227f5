// Immediate mode: glBegin/glEnd and the vertex attribute calls. Vertices collect in the context's
// VertexBatch (structure of arrays); consecutive glBegin/glEnd blocks merge into one draw the way
// Mesa's vbo module merges them (vbo_exec_api.c vbo_merge_draws), because llvmpipe decides some
// things per draw (quad diagonal, clipping path).
#include "context_impl.h"
#include "mesa_rules.h"

namespace glff {

namespace {

using mesa::byteToFloat;
using mesa::ubyteToFloat;
using mesa::shortToFloat;
using mesa::ushortToFloat;
using mesa::intToFloat;
using mesa::uintToFloat;

// An attribute call. Outside glBegin/glEnd, one that is not yet part of the pending vertices'
// format makes Mesa flush them first (vbo_exec_wrap_upgrade_vertex); inside, it ends merging.
void noteAttrib(ContextImpl& c, unsigned bit) {
  if (c.perVertexAttribs & bit) return;
  if (c.insideBeginEnd) {
    c.perVertexAttribs |= bit;
    c.mergeable = false;
  } else if (c.batch.size() > 0) {
    c.flushVertices();
  }
}

void setColor(ContextImpl& c, float r, float g, float b, float a) {
  noteAttrib(c, kAttrColor);
  c.current.color = {r, g, b, a};
  if (c.lighting.colorMaterialEnabled) c.updateColorMaterial();
}

void setNormal(ContextImpl& c, float x, float y, float z) {
  noteAttrib(c, kAttrNormal);
  c.current.normal = {x, y, z};
}

void setSecondary(ContextImpl& c, float r, float g, float b) {
  noteAttrib(c, kAttrSecondary);
  c.current.secondaryColor = {r, g, b, 1.0f};
}

void vertex(ContextImpl& c, float x, float y, float z, float w) {
  // Outside glBegin/glEnd a vertex only sets the current position (Mesa records no error).
  if (!c.insideBeginEnd) return;
  const float pos[4] = {x, y, z, w};
  appendVertex(c, pos, c.current.normal.data(), c.current.color.data(), c.current.secondaryColor.data(),
               c.current.edgeFlag);
}

// vbo_merge_draws: only these modes merge, and only after a complete last primitive.
bool canMerge(const Primitive& p, GLenum mode) {
  if (p.mode != mode) return false;
  switch (mode) {
    case GL_POINTS: return true;
    case GL_LINES: return p.count % 2 == 0;
    case GL_TRIANGLES: return p.count % 3 == 0;
    case GL_QUADS: return p.count % 4 == 0;
    default: return false;
  }
}

}  // namespace

void appendVertex(ContextImpl& c, const float pos[4], const float normal[3], const float color[4],
                  const float secondary[3], bool edgeFlag) {
  VertexBatch& b = c.batch;
  b.x.push_back(pos[0]);
  b.y.push_back(pos[1]);
  b.z.push_back(pos[2]);
  b.w.push_back(pos[3]);
  b.nx.push_back(normal[0]);
  b.ny.push_back(normal[1]);
  b.nz.push_back(normal[2]);
  b.r.push_back(color[0]);
  b.g.push_back(color[1]);
  b.b.push_back(color[2]);
  b.a.push_back(color[3]);
  b.sr.push_back(secondary[0]);
  b.sg.push_back(secondary[1]);
  b.sb.push_back(secondary[2]);
  b.edge.push_back(edgeFlag ? 1 : 0);
  b.prims.back().count++;
}

void beginDraw(ContextImpl& c, GLenum mode, bool indexed) {
  c.flushVertices();
  c.batch.prims.push_back(Primitive{mode, c.batch.size(), 0, indexed});
}

void endDraw(ContextImpl& c) {
  // A draw call is a draw of its own: the next glBegin does not merge into it.
  c.mergeable = false;
  c.flushVertices();
}

void Context::Begin(GLenum mode) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (mode > GL_POLYGON) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  c.insideBeginEnd = true;
  c.beginMode = mode;
  VertexBatch& b = c.batch;
  if (c.mergeable && !b.prims.empty() && canMerge(b.prims.back(), mode)) return;
  b.prims.push_back(Primitive{mode, b.size(), 0, false});
}

void Context::End() {
  ContextImpl& c = *impl_;
  if (!c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  c.insideBeginEnd = false;
  c.mergeable = true;
}

// --- glVertex ---
void Context::Vertex2d(GLdouble x, GLdouble y) { vertex(*impl_, (float)x, (float)y, 0, 1); }
void Context::Vertex2f(GLfloat x, GLfloat y) { vertex(*impl_, x, y, 0, 1); }
void Context::Vertex2i(GLint x, GLint y) { vertex(*impl_, (float)x, (float)y, 0, 1); }
void Context::Vertex2s(GLshort x, GLshort y) { vertex(*impl_, x, y, 0, 1); }
void Context::Vertex3d(GLdouble x, GLdouble y, GLdouble z) { vertex(*impl_, (float)x, (float)y, (float)z, 1); }
void Context::Vertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex(*impl_, x, y, z, 1); }
void Context::Vertex3i(GLint x, GLint y, GLint z) { vertex(*impl_, (float)x, (float)y, (float)z, 1); }
void Context::Vertex3s(GLshort x, GLshort y, GLshort z) { vertex(*impl_, x, y, z, 1); }
void Context::Vertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(*impl_, (float)x, (float)y, (float)z, (float)w);
}
void Context::Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vertex(*impl_, x, y, z, w); }
void Context::Vertex4i(GLint x, GLint y, GLint z, GLint w) { vertex(*impl_, (float)x, (float)y, (float)z, (float)w); }
void Context::Vertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { vertex(*impl_, x, y, z, w); }
void Context::Vertex2dv(const GLdouble* v) { if (v) Vertex2d(v[0], v[1]); }
void Context::Vertex2fv(const GLfloat* v) { if (v) Vertex2f(v[0], v[1]); }
void Context::Vertex2iv(const GLint* v) { if (v) Vertex2i(v[0], v[1]); }
void Context::Vertex2sv(const GLshort* v) { if (v) Vertex2s(v[0], v[1]); }
void Context::Vertex3dv(const GLdouble* v) { if (v) Vertex3d(v[0], v[1], v[2]); }
void Context::Vertex3fv(const GLfloat* v) { if (v) Vertex3f(v[0], v[1], v[2]); }
void Context::Vertex3iv(const GLint* v) { if (v) Vertex3i(v[0], v[1], v[2]); }
void Context::Vertex3sv(const GLshort* v) { if (v) Vertex3s(v[0], v[1], v[2]); }
void Context::Vertex4dv(const GLdouble* v) { if (v) Vertex4d(v[0], v[1], v[2], v[3]); }
void Context::Vertex4fv(const GLfloat* v) { if (v) Vertex4f(v[0], v[1], v[2], v[3]); }
void Context::Vertex4iv(const GLint* v) { if (v) Vertex4i(v[0], v[1], v[2], v[3]); }
void Context::Vertex4sv(const GLshort* v) { if (v) Vertex4s(v[0], v[1], v[2], v[3]); }

// --- glNormal ---
void Context::Normal3b(GLbyte x, GLbyte y, GLbyte z) { setNormal(*impl_, byteToFloat(x), byteToFloat(y), byteToFloat(z)); }
void Context::Normal3d(GLdouble x, GLdouble y, GLdouble z) { setNormal(*impl_, (float)x, (float)y, (float)z); }
void Context::Normal3f(GLfloat x, GLfloat y, GLfloat z) { setNormal(*impl_, x, y, z); }
void Context::Normal3i(GLint x, GLint y, GLint z) { setNormal(*impl_, intToFloat(x), intToFloat(y), intToFloat(z)); }
void Context::Normal3s(GLshort x, GLshort y, GLshort z) {
  setNormal(*impl_, shortToFloat(x), shortToFloat(y), shortToFloat(z));
}
void Context::Normal3bv(const GLbyte* v) { if (v) Normal3b(v[0], v[1], v[2]); }
void Context::Normal3dv(const GLdouble* v) { if (v) Normal3d(v[0], v[1], v[2]); }
void Context::Normal3fv(const GLfloat* v) { if (v) Normal3f(v[0], v[1], v[2]); }
void Context::Normal3iv(const GLint* v) { if (v) Normal3i(v[0], v[1], v[2]); }
void Context::Normal3sv(const GLshort* v) { if (v) Normal3s(v[0], v[1], v[2]); }

// --- glColor ---
void Context::Color3b(GLbyte r, GLbyte g, GLbyte b) { setColor(*impl_, byteToFloat(r), byteToFloat(g), byteToFloat(b), 1); }
void Context::Color3d(GLdouble r, GLdouble g, GLdouble b) { setColor(*impl_, (float)r, (float)g, (float)b, 1); }
void Context::Color3f(GLfloat r, GLfloat g, GLfloat b) { setColor(*impl_, r, g, b, 1); }
void Context::Color3i(GLint r, GLint g, GLint b) { setColor(*impl_, intToFloat(r), intToFloat(g), intToFloat(b), 1); }
void Context::Color3s(GLshort r, GLshort g, GLshort b) {
  setColor(*impl_, shortToFloat(r), shortToFloat(g), shortToFloat(b), 1);
}
void Context::Color3ub(GLubyte r, GLubyte g, GLubyte b) {
  setColor(*impl_, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b), 1);
}
void Context::Color3ui(GLuint r, GLuint g, GLuint b) {
  setColor(*impl_, uintToFloat(r), uintToFloat(g), uintToFloat(b), 1);
}
void Context::Color3us(GLushort r, GLushort g, GLushort b) {
  setColor(*impl_, ushortToFloat(r), ushortToFloat(g), ushortToFloat(b), 1);
}
void Context::Color4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  setColor(*impl_, byteToFloat(r), byteToFloat(g), byteToFloat(b), byteToFloat(a));
}
void Context::Color4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  setColor(*impl_, (float)r, (float)g, (float)b, (float)a);
}
void Context::Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { setColor(*impl_, r, g, b, a); }
void Context::Color4i(GLint r, GLint g, GLint b, GLint a) {
  setColor(*impl_, intToFloat(r), intToFloat(g), intToFloat(b), intToFloat(a));
}
void Context::Color4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  setColor(*impl_, shortToFloat(r), shortToFloat(g), shortToFloat(b), shortToFloat(a));
}
void Context::Color4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  setColor(*impl_, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b), ubyteToFloat(a));
}
void Context::Color4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  setColor(*impl_, uintToFloat(r), uintToFloat(g), uintToFloat(b), uintToFloat(a));
}
void Context::Color4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  setColor(*impl_, ushortToFloat(r), ushortToFloat(g), ushortToFloat(b), ushortToFloat(a));
}
void Context::Color3bv(const GLbyte* v) { if (v) Color3b(v[0], v[1], v[2]); }
void Context::Color3dv(const GLdouble* v) { if (v) Color3d(v[0], v[1], v[2]); }
void Context::Color3fv(const GLfloat* v) { if (v) Color3f(v[0], v[1], v[2]); }
void Context::Color3iv(const GLint* v) { if (v) Color3i(v[0], v[1], v[2]); }
void Context::Color3sv(const GLshort* v) { if (v) Color3s(v[0], v[1], v[2]); }
void Context::Color3ubv(const GLubyte* v) { if (v) Color3ub(v[0], v[1], v[2]); }
void Context::Color3uiv(const GLuint* v) { if (v) Color3ui(v[0], v[1], v[2]); }
void Context::Color3usv(const GLushort* v) { if (v) Color3us(v[0], v[1], v[2]); }
void Context::Color4bv(const GLbyte* v) { if (v) Color4b(v[0], v[1], v[2], v[3]); }
void Context::Color4dv(const GLdouble* v) { if (v) Color4d(v[0], v[1], v[2], v[3]); }
void Context::Color4fv(const GLfloat* v) { if (v) Color4f(v[0], v[1], v[2], v[3]); }
void Context::Color4iv(const GLint* v) { if (v) Color4i(v[0], v[1], v[2], v[3]); }
void Context::Color4sv(const GLshort* v) { if (v) Color4s(v[0], v[1], v[2], v[3]); }
void Context::Color4ubv(const GLubyte* v) { if (v) Color4ub(v[0], v[1], v[2], v[3]); }
void Context::Color4uiv(const GLuint* v) { if (v) Color4ui(v[0], v[1], v[2], v[3]); }
void Context::Color4usv(const GLushort* v) { if (v) Color4us(v[0], v[1], v[2], v[3]); }

// --- glSecondaryColor (GL 1.4), the float forms ---
void Context::SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) { setSecondary(*impl_, r, g, b); }
void Context::SecondaryColor3fv(const GLfloat* v) { if (v) SecondaryColor3f(v[0], v[1], v[2]); }
void Context::SecondaryColor3d(GLdouble r, GLdouble g, GLdouble b) { setSecondary(*impl_, (float)r, (float)g, (float)b); }
void Context::SecondaryColor3dv(const GLdouble* v) { if (v) SecondaryColor3d(v[0], v[1], v[2]); }
void Context::SecondaryColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  setSecondary(*impl_, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b));
}
void Context::SecondaryColor3ubv(const GLubyte* v) { if (v) SecondaryColor3ub(v[0], v[1], v[2]); }

// --- glEdgeFlag ---
void Context::EdgeFlag(GLboolean flag) {
  noteAttrib(*impl_, kAttrEdge);
  impl_->current.edgeFlag = flag != GL_FALSE;
}
void Context::EdgeFlagv(const GLboolean* flag) { if (flag) EdgeFlag(*flag); }

// --- glRect: Mesa draws it as one GL_QUADS (main/draw.c _mesa_Rectf) ---
void Context::Rectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  Begin(GL_QUADS);
  Vertex2f(x1, y1);
  Vertex2f(x2, y1);
  Vertex2f(x2, y2);
  Vertex2f(x1, y2);
  End();
}
void Context::Rectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) { Rectf((float)x1, (float)y1, (float)x2, (float)y2); }
void Context::Recti(GLint x1, GLint y1, GLint x2, GLint y2) { Rectf((float)x1, (float)y1, (float)x2, (float)y2); }
void Context::Rects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { Rectf(x1, y1, x2, y2); }
void Context::Rectfv(const GLfloat* a, const GLfloat* b) { if (a && b) Rectf(a[0], a[1], b[0], b[1]); }
void Context::Rectdv(const GLdouble* a, const GLdouble* b) { if (a && b) Rectd(a[0], a[1], b[0], b[1]); }
void Context::Rectiv(const GLint* a, const GLint* b) { if (a && b) Recti(a[0], a[1], b[0], b[1]); }
void Context::Rectsv(const GLshort* a, const GLshort* b) { if (a && b) Rects(a[0], a[1], b[0], b[1]); }

}  // namespace glff
