// Immediate mode's entry points: glBegin/glEnd, glVertex and the vertex attribute calls, with
// their conversions (GL 1.5 table 2.9). They go into a display list being compiled, or into Mesa's
// vertex format and buffer (vbo_exec.cpp), which decide what is drawn together and when a value
// becomes current.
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

}  // namespace

namespace {

// An attribute call (vbo_attrib_tmp.h): into the display list being compiled, or into Mesa's
// vertex format (vbo_exec.h), as `n` floats.
template <class Replay>
void attrib(ContextImpl& c, int vboAttr, unsigned listBit, int n, const float* v, Replay replay) {
  if (!listCompileAttrib(c, listBit, v, replay)) return;
  vboAttrib(c, vboAttr, n, v);
}

void setColor(ContextImpl& c, int n, float r, float g, float b, float a) {
  const float v[4] = {r, g, b, a};
  attrib(c, kVboColor0, kAttribColor, n, v, [=](Context& x) { n == 3 ? x.Color3f(r, g, b) : x.Color4f(r, g, b, a); });
}

void setNormal(ContextImpl& c, float x, float y, float z) {
  const float v[3] = {x, y, z};
  attrib(c, kVboNormal, kAttribNormal, 3, v, [=](Context& q) { q.Normal3f(x, y, z); });
}

void setSecondary(ContextImpl& c, float r, float g, float b) {
  const float v[3] = {r, g, b};
  attrib(c, kVboColor1, kAttribSecondary, 3, v, [=](Context& x) { x.SecondaryColor3f(r, g, b); });
}

void setFogCoord(ContextImpl& c, float f) {
  attrib(c, kVboFog, kAttribFog, 1, &f, [=](Context& x) { x.FogCoordf(f); });
}

// glVertex with n components (x, y, z, w as glVertex completes them).
void vertex(ContextImpl& c, int n, float x, float y, float z, float w) {
  const float pos[4] = {x, y, z, w};
  if (listRecording(c)) {
    if (listInsideBeginEnd(c)) return listVertex(c, pos);  // runs with its node
    listRecord(c, [=](Context& q) { q.Vertex4f(x, y, z, w); });  // replayed inside an outer glBegin
    if (!listExecuteToo(c)) return;
  }
  vboVertex(c, n, pos);
}

}  // namespace

void Context::exec_Begin(GLenum mode) {
  ContextImpl& c = *impl_;
  if (listRecording(c) && !listBegin(c, mode, /*noCurrentUpdate=*/false)) return;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (mode > GL_POLYGON) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  vboBegin(c, mode);
}

void Context::exec_End() {
  ContextImpl& c = *impl_;
  if (listRecording(c) && !listEnd(c)) return;
  if (!c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  vboEnd(c);
}

// --- glVertex ---
void Context::exec_Vertex2d(GLdouble x, GLdouble y) { vertex(*impl_, 2, (float)x, (float)y, 0, 1); }
void Context::exec_Vertex2f(GLfloat x, GLfloat y) { vertex(*impl_, 2, x, y, 0, 1); }
void Context::exec_Vertex2i(GLint x, GLint y) { vertex(*impl_, 2, (float)x, (float)y, 0, 1); }
void Context::exec_Vertex2s(GLshort x, GLshort y) { vertex(*impl_, 2, x, y, 0, 1); }
void Context::exec_Vertex3d(GLdouble x, GLdouble y, GLdouble z) { vertex(*impl_, 3, (float)x, (float)y, (float)z, 1); }
void Context::exec_Vertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex(*impl_, 3, x, y, z, 1); }
void Context::exec_Vertex3i(GLint x, GLint y, GLint z) { vertex(*impl_, 3, (float)x, (float)y, (float)z, 1); }
void Context::exec_Vertex3s(GLshort x, GLshort y, GLshort z) { vertex(*impl_, 3, x, y, z, 1); }
void Context::exec_Vertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(*impl_, 4, (float)x, (float)y, (float)z, (float)w);
}
void Context::exec_Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vertex(*impl_, 4, x, y, z, w); }
void Context::exec_Vertex4i(GLint x, GLint y, GLint z, GLint w) { vertex(*impl_, 4, (float)x, (float)y, (float)z, (float)w); }
void Context::exec_Vertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { vertex(*impl_, 4, x, y, z, w); }
void Context::exec_Vertex2dv(const GLdouble* v) { if (v) Vertex2d(v[0], v[1]); }
void Context::exec_Vertex2fv(const GLfloat* v) { if (v) Vertex2f(v[0], v[1]); }
void Context::exec_Vertex2iv(const GLint* v) { if (v) Vertex2i(v[0], v[1]); }
void Context::exec_Vertex2sv(const GLshort* v) { if (v) Vertex2s(v[0], v[1]); }
void Context::exec_Vertex3dv(const GLdouble* v) { if (v) Vertex3d(v[0], v[1], v[2]); }
void Context::exec_Vertex3fv(const GLfloat* v) { if (v) Vertex3f(v[0], v[1], v[2]); }
void Context::exec_Vertex3iv(const GLint* v) { if (v) Vertex3i(v[0], v[1], v[2]); }
void Context::exec_Vertex3sv(const GLshort* v) { if (v) Vertex3s(v[0], v[1], v[2]); }
void Context::exec_Vertex4dv(const GLdouble* v) { if (v) Vertex4d(v[0], v[1], v[2], v[3]); }
void Context::exec_Vertex4fv(const GLfloat* v) { if (v) Vertex4f(v[0], v[1], v[2], v[3]); }
void Context::exec_Vertex4iv(const GLint* v) { if (v) Vertex4i(v[0], v[1], v[2], v[3]); }
void Context::exec_Vertex4sv(const GLshort* v) { if (v) Vertex4s(v[0], v[1], v[2], v[3]); }

// --- glNormal ---
void Context::exec_Normal3b(GLbyte x, GLbyte y, GLbyte z) { setNormal(*impl_, byteToFloat(x), byteToFloat(y), byteToFloat(z)); }
void Context::exec_Normal3d(GLdouble x, GLdouble y, GLdouble z) { setNormal(*impl_, (float)x, (float)y, (float)z); }
void Context::exec_Normal3f(GLfloat x, GLfloat y, GLfloat z) { setNormal(*impl_, x, y, z); }
void Context::exec_Normal3i(GLint x, GLint y, GLint z) { setNormal(*impl_, intToFloat(x), intToFloat(y), intToFloat(z)); }
void Context::exec_Normal3s(GLshort x, GLshort y, GLshort z) {
  setNormal(*impl_, shortToFloat(x), shortToFloat(y), shortToFloat(z));
}
void Context::exec_Normal3bv(const GLbyte* v) { if (v) Normal3b(v[0], v[1], v[2]); }
void Context::exec_Normal3dv(const GLdouble* v) { if (v) Normal3d(v[0], v[1], v[2]); }
void Context::exec_Normal3fv(const GLfloat* v) { if (v) Normal3f(v[0], v[1], v[2]); }
void Context::exec_Normal3iv(const GLint* v) { if (v) Normal3i(v[0], v[1], v[2]); }
void Context::exec_Normal3sv(const GLshort* v) { if (v) Normal3s(v[0], v[1], v[2]); }

// --- glColor ---
void Context::exec_Color3b(GLbyte r, GLbyte g, GLbyte b) { setColor(*impl_, 3, byteToFloat(r), byteToFloat(g), byteToFloat(b), 1); }
void Context::exec_Color3d(GLdouble r, GLdouble g, GLdouble b) { setColor(*impl_, 3, (float)r, (float)g, (float)b, 1); }
void Context::exec_Color3f(GLfloat r, GLfloat g, GLfloat b) { setColor(*impl_, 3, r, g, b, 1); }
void Context::exec_Color3i(GLint r, GLint g, GLint b) { setColor(*impl_, 3, intToFloat(r), intToFloat(g), intToFloat(b), 1); }
void Context::exec_Color3s(GLshort r, GLshort g, GLshort b) {
  setColor(*impl_, 3, shortToFloat(r), shortToFloat(g), shortToFloat(b), 1);
}
void Context::exec_Color3ub(GLubyte r, GLubyte g, GLubyte b) {
  setColor(*impl_, 3, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b), 1);
}
void Context::exec_Color3ui(GLuint r, GLuint g, GLuint b) {
  setColor(*impl_, 3, uintToFloat(r), uintToFloat(g), uintToFloat(b), 1);
}
void Context::exec_Color3us(GLushort r, GLushort g, GLushort b) {
  setColor(*impl_, 3, ushortToFloat(r), ushortToFloat(g), ushortToFloat(b), 1);
}
void Context::exec_Color4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  setColor(*impl_, 4, byteToFloat(r), byteToFloat(g), byteToFloat(b), byteToFloat(a));
}
void Context::exec_Color4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  setColor(*impl_, 4, (float)r, (float)g, (float)b, (float)a);
}
void Context::exec_Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { setColor(*impl_, 4, r, g, b, a); }
void Context::exec_Color4i(GLint r, GLint g, GLint b, GLint a) {
  setColor(*impl_, 4, intToFloat(r), intToFloat(g), intToFloat(b), intToFloat(a));
}
void Context::exec_Color4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  setColor(*impl_, 4, shortToFloat(r), shortToFloat(g), shortToFloat(b), shortToFloat(a));
}
void Context::exec_Color4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  setColor(*impl_, 4, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b), ubyteToFloat(a));
}
void Context::exec_Color4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  setColor(*impl_, 4, uintToFloat(r), uintToFloat(g), uintToFloat(b), uintToFloat(a));
}
void Context::exec_Color4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  setColor(*impl_, 4, ushortToFloat(r), ushortToFloat(g), ushortToFloat(b), ushortToFloat(a));
}
void Context::exec_Color3bv(const GLbyte* v) { if (v) Color3b(v[0], v[1], v[2]); }
void Context::exec_Color3dv(const GLdouble* v) { if (v) Color3d(v[0], v[1], v[2]); }
void Context::exec_Color3fv(const GLfloat* v) { if (v) Color3f(v[0], v[1], v[2]); }
void Context::exec_Color3iv(const GLint* v) { if (v) Color3i(v[0], v[1], v[2]); }
void Context::exec_Color3sv(const GLshort* v) { if (v) Color3s(v[0], v[1], v[2]); }
void Context::exec_Color3ubv(const GLubyte* v) { if (v) Color3ub(v[0], v[1], v[2]); }
void Context::exec_Color3uiv(const GLuint* v) { if (v) Color3ui(v[0], v[1], v[2]); }
void Context::exec_Color3usv(const GLushort* v) { if (v) Color3us(v[0], v[1], v[2]); }
void Context::exec_Color4bv(const GLbyte* v) { if (v) Color4b(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4dv(const GLdouble* v) { if (v) Color4d(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4fv(const GLfloat* v) { if (v) Color4f(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4iv(const GLint* v) { if (v) Color4i(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4sv(const GLshort* v) { if (v) Color4s(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4ubv(const GLubyte* v) { if (v) Color4ub(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4uiv(const GLuint* v) { if (v) Color4ui(v[0], v[1], v[2], v[3]); }
void Context::exec_Color4usv(const GLushort* v) { if (v) Color4us(v[0], v[1], v[2], v[3]); }

// --- glSecondaryColor (GL 1.4), the float forms ---
void Context::exec_SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) { setSecondary(*impl_, r, g, b); }
void Context::exec_SecondaryColor3fv(const GLfloat* v) { if (v) SecondaryColor3f(v[0], v[1], v[2]); }
void Context::exec_SecondaryColor3d(GLdouble r, GLdouble g, GLdouble b) { setSecondary(*impl_, (float)r, (float)g, (float)b); }
void Context::exec_SecondaryColor3dv(const GLdouble* v) { if (v) SecondaryColor3d(v[0], v[1], v[2]); }
void Context::exec_SecondaryColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  setSecondary(*impl_, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b));
}
void Context::exec_SecondaryColor3ubv(const GLubyte* v) { if (v) SecondaryColor3ub(v[0], v[1], v[2]); }

// --- glFogCoord (GL 1.4): allowed between glBegin and glEnd like any vertex attribute ---
void Context::exec_FogCoordf(GLfloat f) { setFogCoord(*impl_, f); }
void Context::exec_FogCoordfv(const GLfloat* f) { if (f) FogCoordf(*f); }
void Context::exec_FogCoordd(GLdouble f) { setFogCoord(*impl_, static_cast<float>(f)); }
void Context::exec_FogCoorddv(const GLdouble* f) { if (f) FogCoordd(*f); }

// --- glEdgeFlag ---
void Context::exec_EdgeFlag(GLboolean flag) {
  const float v = flag ? 1.0f : 0.0f;
  attrib(*impl_, kVboEdgeFlag, kAttribEdge, 1, &v, [=](Context& x) { x.EdgeFlag(flag); });
}
void Context::exec_EdgeFlagv(const GLboolean* flag) { if (flag) EdgeFlag(*flag); }

// --- glRect: Mesa draws it as one GL_QUADS (main/draw.c _mesa_Rectf) ---
void Context::exec_Rectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  ContextImpl& c = *impl_;
  // Compiled, a rectangle is a GL_QUADS block of the list's vertex node (save_Rectf).
  if (c.insideBeginEnd && !listRecording(c)) {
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
void Context::exec_Rectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) { Rectf((float)x1, (float)y1, (float)x2, (float)y2); }
void Context::exec_Recti(GLint x1, GLint y1, GLint x2, GLint y2) { Rectf((float)x1, (float)y1, (float)x2, (float)y2); }
void Context::exec_Rects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { Rectf(x1, y1, x2, y2); }
void Context::exec_Rectfv(const GLfloat* a, const GLfloat* b) { if (a && b) Rectf(a[0], a[1], b[0], b[1]); }
void Context::exec_Rectdv(const GLdouble* a, const GLdouble* b) { if (a && b) Rectd(a[0], a[1], b[0], b[1]); }
void Context::exec_Rectiv(const GLint* a, const GLint* b) { if (a && b) Recti(a[0], a[1], b[0], b[1]); }
void Context::exec_Rectsv(const GLshort* a, const GLshort* b) { if (a && b) Rects(a[0], a[1], b[0], b[1]); }

}  // namespace glff
