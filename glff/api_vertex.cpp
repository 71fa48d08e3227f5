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

// glTexCoord and glMultiTexCoord of unit 0 with n components (the rest (0, 0, 0, 1)).
void setTexCoord(ContextImpl& c, int n, float s, float t, float r, float q) {
  const float v[4] = {s, t, n >= 3 ? r : 0.0f, n >= 4 ? q : 1.0f};
  attrib(c, kVboTex0, kAttribTex0, n, v, [=](Context& x) {
    switch (n) {
      case 1: x.TexCoord1f(s); break;
      case 2: x.TexCoord2f(s, t); break;
      case 3: x.TexCoord3f(s, t, r); break;
      default: x.TexCoord4f(s, t, r, q);
    }
  });
}

// vbo's MultiTexCoord takes the unit from the low three bits of the target, never an error
// (vbo_attrib_tmp.h: (target & 0x7) + VBO_ATTRIB_TEX0). Units other than 0 are not implemented.
void setMultiTexCoord(ContextImpl& c, GLenum target, int n, float s, float t, float r, float q) {
  if ((target & 7u) == 0) return setTexCoord(c, n, s, t, r, q);
  warnUnimplemented("texture coordinates of units other than 0 (glMultiTexCoord, ignored)");
  c.setError(GL_INVALID_OPERATION);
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

// --- glTexCoord, glMultiTexCoord (unit 0) ---
void Context::exec_TexCoord1d(GLdouble s) { setTexCoord(*impl_, 1, (float)s, 0, 0, 1); }
void Context::exec_TexCoord1f(GLfloat s) { setTexCoord(*impl_, 1, s, 0, 0, 1); }
void Context::exec_TexCoord1i(GLint s) { setTexCoord(*impl_, 1, (float)s, 0, 0, 1); }
void Context::exec_TexCoord1s(GLshort s) { setTexCoord(*impl_, 1, s, 0, 0, 1); }
void Context::exec_TexCoord2d(GLdouble s, GLdouble t) { setTexCoord(*impl_, 2, (float)s, (float)t, 0, 1); }
void Context::exec_TexCoord2f(GLfloat s, GLfloat t) { setTexCoord(*impl_, 2, s, t, 0, 1); }
void Context::exec_TexCoord2i(GLint s, GLint t) { setTexCoord(*impl_, 2, (float)s, (float)t, 0, 1); }
void Context::exec_TexCoord2s(GLshort s, GLshort t) { setTexCoord(*impl_, 2, s, t, 0, 1); }
void Context::exec_TexCoord3d(GLdouble s, GLdouble t, GLdouble r) { setTexCoord(*impl_, 3, (float)s, (float)t, (float)r, 1); }
void Context::exec_TexCoord3f(GLfloat s, GLfloat t, GLfloat r) { setTexCoord(*impl_, 3, s, t, r, 1); }
void Context::exec_TexCoord3i(GLint s, GLint t, GLint r) { setTexCoord(*impl_, 3, (float)s, (float)t, (float)r, 1); }
void Context::exec_TexCoord3s(GLshort s, GLshort t, GLshort r) { setTexCoord(*impl_, 3, s, t, r, 1); }
void Context::exec_TexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  setTexCoord(*impl_, 4, (float)s, (float)t, (float)r, (float)q);
}
void Context::exec_TexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { setTexCoord(*impl_, 4, s, t, r, q); }
void Context::exec_TexCoord4i(GLint s, GLint t, GLint r, GLint q) {
  setTexCoord(*impl_, 4, (float)s, (float)t, (float)r, (float)q);
}
void Context::exec_TexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) { setTexCoord(*impl_, 4, s, t, r, q); }
void Context::exec_TexCoord1dv(const GLdouble* v) { if (v) TexCoord1d(v[0]); }
void Context::exec_TexCoord1fv(const GLfloat* v) { if (v) TexCoord1f(v[0]); }
void Context::exec_TexCoord1iv(const GLint* v) { if (v) TexCoord1i(v[0]); }
void Context::exec_TexCoord1sv(const GLshort* v) { if (v) TexCoord1s(v[0]); }
void Context::exec_TexCoord2dv(const GLdouble* v) { if (v) TexCoord2d(v[0], v[1]); }
void Context::exec_TexCoord2fv(const GLfloat* v) { if (v) TexCoord2f(v[0], v[1]); }
void Context::exec_TexCoord2iv(const GLint* v) { if (v) TexCoord2i(v[0], v[1]); }
void Context::exec_TexCoord2sv(const GLshort* v) { if (v) TexCoord2s(v[0], v[1]); }
void Context::exec_TexCoord3dv(const GLdouble* v) { if (v) TexCoord3d(v[0], v[1], v[2]); }
void Context::exec_TexCoord3fv(const GLfloat* v) { if (v) TexCoord3f(v[0], v[1], v[2]); }
void Context::exec_TexCoord3iv(const GLint* v) { if (v) TexCoord3i(v[0], v[1], v[2]); }
void Context::exec_TexCoord3sv(const GLshort* v) { if (v) TexCoord3s(v[0], v[1], v[2]); }
void Context::exec_TexCoord4dv(const GLdouble* v) { if (v) TexCoord4d(v[0], v[1], v[2], v[3]); }
void Context::exec_TexCoord4fv(const GLfloat* v) { if (v) TexCoord4f(v[0], v[1], v[2], v[3]); }
void Context::exec_TexCoord4iv(const GLint* v) { if (v) TexCoord4i(v[0], v[1], v[2], v[3]); }
void Context::exec_TexCoord4sv(const GLshort* v) { if (v) TexCoord4s(v[0], v[1], v[2], v[3]); }
void Context::exec_MultiTexCoord1d(GLenum target, GLdouble s) { setMultiTexCoord(*impl_, target, 1, (float)s, 0, 0, 1); }
void Context::exec_MultiTexCoord1dv(GLenum target, const GLdouble* v) { if (v) MultiTexCoord1d(target, v[0]); }
void Context::exec_MultiTexCoord1f(GLenum target, GLfloat s) { setMultiTexCoord(*impl_, target, 1, s, 0, 0, 1); }
void Context::exec_MultiTexCoord1fv(GLenum target, const GLfloat* v) { if (v) MultiTexCoord1f(target, v[0]); }
void Context::exec_MultiTexCoord1i(GLenum target, GLint s) { setMultiTexCoord(*impl_, target, 1, (float)s, 0, 0, 1); }
void Context::exec_MultiTexCoord1iv(GLenum target, const GLint* v) { if (v) MultiTexCoord1i(target, v[0]); }
void Context::exec_MultiTexCoord1s(GLenum target, GLshort s) { setMultiTexCoord(*impl_, target, 1, s, 0, 0, 1); }
void Context::exec_MultiTexCoord1sv(GLenum target, const GLshort* v) { if (v) MultiTexCoord1s(target, v[0]); }
void Context::exec_MultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) { setMultiTexCoord(*impl_, target, 2, (float)s, (float)t, 0, 1); }
void Context::exec_MultiTexCoord2dv(GLenum target, const GLdouble* v) { if (v) MultiTexCoord2d(target, v[0], v[1]); }
void Context::exec_MultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) { setMultiTexCoord(*impl_, target, 2, s, t, 0, 1); }
void Context::exec_MultiTexCoord2fv(GLenum target, const GLfloat* v) { if (v) MultiTexCoord2f(target, v[0], v[1]); }
void Context::exec_MultiTexCoord2i(GLenum target, GLint s, GLint t) { setMultiTexCoord(*impl_, target, 2, (float)s, (float)t, 0, 1); }
void Context::exec_MultiTexCoord2iv(GLenum target, const GLint* v) { if (v) MultiTexCoord2i(target, v[0], v[1]); }
void Context::exec_MultiTexCoord2s(GLenum target, GLshort s, GLshort t) { setMultiTexCoord(*impl_, target, 2, s, t, 0, 1); }
void Context::exec_MultiTexCoord2sv(GLenum target, const GLshort* v) { if (v) MultiTexCoord2s(target, v[0], v[1]); }
void Context::exec_MultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) { setMultiTexCoord(*impl_, target, 3, (float)s, (float)t, (float)r, 1); }
void Context::exec_MultiTexCoord3dv(GLenum target, const GLdouble* v) { if (v) MultiTexCoord3d(target, v[0], v[1], v[2]); }
void Context::exec_MultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) { setMultiTexCoord(*impl_, target, 3, s, t, r, 1); }
void Context::exec_MultiTexCoord3fv(GLenum target, const GLfloat* v) { if (v) MultiTexCoord3f(target, v[0], v[1], v[2]); }
void Context::exec_MultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) { setMultiTexCoord(*impl_, target, 3, (float)s, (float)t, (float)r, 1); }
void Context::exec_MultiTexCoord3iv(GLenum target, const GLint* v) { if (v) MultiTexCoord3i(target, v[0], v[1], v[2]); }
void Context::exec_MultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) { setMultiTexCoord(*impl_, target, 3, s, t, r, 1); }
void Context::exec_MultiTexCoord3sv(GLenum target, const GLshort* v) { if (v) MultiTexCoord3s(target, v[0], v[1], v[2]); }
void Context::exec_MultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) { setMultiTexCoord(*impl_, target, 4, (float)s, (float)t, (float)r, (float)q); }
void Context::exec_MultiTexCoord4dv(GLenum target, const GLdouble* v) { if (v) MultiTexCoord4d(target, v[0], v[1], v[2], v[3]); }
void Context::exec_MultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) { setMultiTexCoord(*impl_, target, 4, s, t, r, q); }
void Context::exec_MultiTexCoord4fv(GLenum target, const GLfloat* v) { if (v) MultiTexCoord4f(target, v[0], v[1], v[2], v[3]); }
void Context::exec_MultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) { setMultiTexCoord(*impl_, target, 4, (float)s, (float)t, (float)r, (float)q); }
void Context::exec_MultiTexCoord4iv(GLenum target, const GLint* v) { if (v) MultiTexCoord4i(target, v[0], v[1], v[2], v[3]); }
void Context::exec_MultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) { setMultiTexCoord(*impl_, target, 4, s, t, r, q); }
void Context::exec_MultiTexCoord4sv(GLenum target, const GLshort* v) { if (v) MultiTexCoord4s(target, v[0], v[1], v[2], v[3]); }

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
