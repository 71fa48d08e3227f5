// The matrix stacks (GL 1.5 section 2.11.2). The arithmetic and Mesa's flag bookkeeping are in
// matrix.cpp; this file adds the stacks, the current mode and the errors (main/matrix.c).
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

void Context::MatrixMode(GLenum mode) {
  ContextImpl& c = *impl_;
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    c.setError(GL_INVALID_ENUM);
    return;
  }
  c.matrixMode = mode;
}

void Context::PushMatrix() {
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

void Context::PopMatrix() {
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

void Context::LoadIdentity() { onTop(*impl_, [](Matrix& m) { return apiLoadIdentity(m); }); }
void Context::LoadMatrixf(const GLfloat* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadMatrixf(t, m); });
}
void Context::LoadMatrixd(const GLdouble* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadMatrixd(t, m); });
}
void Context::MultMatrixf(const GLfloat* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultMatrixf(t, m); });
}
void Context::MultMatrixd(const GLdouble* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultMatrixd(t, m); });
}
void Context::LoadTransposeMatrixf(const GLfloat* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadTransposeMatrixf(t, m); });
}
void Context::LoadTransposeMatrixd(const GLdouble* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiLoadTransposeMatrixd(t, m); });
}
void Context::MultTransposeMatrixf(const GLfloat* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultTransposeMatrixf(t, m); });
}
void Context::MultTransposeMatrixd(const GLdouble* m) {
  onTopFrom(*impl_, m, [m](Matrix& t) { return apiMultTransposeMatrixd(t, m); });
}
void Context::Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  onTop(*impl_, [=](Matrix& t) { return apiRotatef(t, a, x, y, z); });
}
void Context::Rotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  onTop(*impl_, [=](Matrix& t) { return apiRotated(t, a, x, y, z); });
}
void Context::Translatef(GLfloat x, GLfloat y, GLfloat z) {
  onTop(*impl_, [=](Matrix& t) { return apiTranslatef(t, x, y, z); });
}
void Context::Translated(GLdouble x, GLdouble y, GLdouble z) {
  onTop(*impl_, [=](Matrix& t) { return apiTranslated(t, x, y, z); });
}
void Context::Scalef(GLfloat x, GLfloat y, GLfloat z) {
  onTop(*impl_, [=](Matrix& t) { return apiScalef(t, x, y, z); });
}
void Context::Scaled(GLdouble x, GLdouble y, GLdouble z) {
  onTop(*impl_, [=](Matrix& t) { return apiScaled(t, x, y, z); });
}
void Context::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  onTop(*impl_, [=](Matrix& m) { return apiFrustum(m, l, r, b, t, n, f); });
}
void Context::Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  onTop(*impl_, [=](Matrix& m) { return apiOrtho(m, l, r, b, t, n, f); });
}

}  // namespace glff
