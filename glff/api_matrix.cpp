// The matrix stacks (GL 1.5 section 2.11.2). The arithmetic and Mesa's flag bookkeeping are in
// matrix.cpp; this file adds the stacks, the current mode and the errors (main/matrix.c).
#include <array>
#include "context_impl.h"

namespace glff {

namespace {

// Runs a matrix operation on the current stack's top: flushes pending vertices first (Mesa's
// FLUSH_VERTICES), records the error the operation returns.
template <class Op>
void onTop(ContextImpl& c, Op op) {
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  c.flushVertices();
  const uint32_t err = op(c.currentStack().top());
  if (err) c.setError(static_cast<GLenum>(err));
}

// The forms that take a matrix: a null one returns at once, without flushing (main/matrix.c
// `if (!m) return;`), but only after the glBegin/glEnd check of Mesa's dispatch.
template <class T, class Op>
void onTopFrom(ContextImpl& c, const T* m, Op op) {
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (m) onTop(c, op);
}

}  // namespace

void Context::exec_MatrixMode(GLenum mode) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  if (c.matrixMode != mode || mode == GL_TEXTURE) c.changed(GL_TRANSFORM_BIT);  // _mesa_MatrixMode
  c.matrixMode = mode;
}

void Context::exec_PushMatrix() {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  MatrixStack& s = c.currentStack();
  if (static_cast<int>(s.stack.size()) >= s.maxDepth) {
    c.setError(GL_STACK_OVERFLOW);
    return;
  }
  pushAnalyse(s.top());
  s.stack.push_back(s.top());
}

void Context::exec_PopMatrix() {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  MatrixStack& s = c.currentStack();
  if (s.stack.size() <= 1) {
    c.setError(GL_STACK_UNDERFLOW);
    return;
  }
  c.flushVertices();
  s.stack.pop_back();
}

void Context::exec_LoadIdentity() { onTop(*impl_, [](Matrix& m) { return apiLoadIdentity(m); }); }
// A matrix argument, copied into a display list being compiled.
template <class T>
std::array<T, 16> copy16(const T* m) {
  std::array<T, 16> a;
  std::copy(m, m + 16, a.begin());
  return a;
}

void Context::exec_LoadMatrixf(const GLfloat* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.LoadMatrixf(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadMatrixf(t, m); });
}
void Context::exec_LoadMatrixd(const GLdouble* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.LoadMatrixd(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadMatrixd(t, m); });
}
void Context::exec_MultMatrixf(const GLfloat* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.MultMatrixf(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultMatrixf(t, m); });
}
void Context::exec_MultMatrixd(const GLdouble* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.MultMatrixd(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultMatrixd(t, m); });
}
void Context::exec_LoadTransposeMatrixf(const GLfloat* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.LoadTransposeMatrixf(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadTransposeMatrixf(t, m); });
}
void Context::exec_LoadTransposeMatrixd(const GLdouble* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.LoadTransposeMatrixd(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadTransposeMatrixd(t, m); });
}
void Context::exec_MultTransposeMatrixf(const GLfloat* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.MultTransposeMatrixf(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultTransposeMatrixf(t, m); });
}
void Context::exec_MultTransposeMatrixd(const GLdouble* m) {
  if (m && !listCompileState(*impl_, [a = copy16(m)](Context& x) { x.MultTransposeMatrixd(a.data()); })) return;
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultTransposeMatrixd(t, m); });
}
void Context::exec_Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  onTop(*impl_, [=](Matrix& t) { return apiRotatef(t, a, x, y, z); });
}
void Context::exec_Rotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  onTop(*impl_, [=](Matrix& t) { return apiRotated(t, a, x, y, z); });
}
void Context::exec_Translatef(GLfloat x, GLfloat y, GLfloat z) {
  onTop(*impl_, [=](Matrix& t) { return apiTranslatef(t, x, y, z); });
}
void Context::exec_Translated(GLdouble x, GLdouble y, GLdouble z) {
  onTop(*impl_, [=](Matrix& t) { return apiTranslated(t, x, y, z); });
}
void Context::exec_Scalef(GLfloat x, GLfloat y, GLfloat z) {
  onTop(*impl_, [=](Matrix& t) { return apiScalef(t, x, y, z); });
}
void Context::exec_Scaled(GLdouble x, GLdouble y, GLdouble z) {
  onTop(*impl_, [=](Matrix& t) { return apiScaled(t, x, y, z); });
}
void Context::exec_Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  onTop(*impl_, [=](Matrix& m) { return apiFrustum(m, l, r, b, t, n, f); });
}
void Context::exec_Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  onTop(*impl_, [=](Matrix& m) { return apiOrtho(m, l, r, b, t, n, f); });
}

}  // namespace glff
