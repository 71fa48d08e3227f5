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

}  // namespace

// An attribute call joins the vertex format (vbo_exec_fixup_vertex). A new attribute makes Mesa
// draw the pending vertices first (vbo_exec_wrap_upgrade_vertex): inside glBegin/glEnd that ends
// merging (glff does not split the open primitive); outside, after more than 8 vertices, the
// format starts again with the new attribute alone ("isolate attributes received outside
// begin/end"), otherwise it keeps what it had.
void upgradeFormat(ContextImpl& c) {
  if (c.insideBeginEnd) {
    c.mergeable = false;
    c.mergeWithPrevious = false;
  } else {
    const uint32_t pending = c.batch.size();
    c.drawPending();
    if (pending > 8) {
      c.perVertexAttribs = 0;
      c.formatHasPosition = false;
    }
  }
}

void noteAttrib(ContextImpl& c, unsigned bit) {
  if (c.perVertexAttribs & bit) return;
  upgradeFormat(c);
  c.perVertexAttribs |= bit;
}

namespace {

// A current attribute that changes marks GL_CURRENT_BIT (Mesa does it when vbo copies the value to
// ctx->Current and it differs).
template <class T>
void setCurrent(ContextImpl& c, T& field, T value) {
  if (!(field == value)) c.changed(GL_CURRENT_BIT);
  field = value;
}

void setColor(ContextImpl& c, float r, float g, float b, float a) {
  const float v[4] = {r, g, b, a};
  if (!listCompileAttrib(c, kAttribColor, v, [=](Context& x) { x.Color4f(r, g, b, a); })) return;
  noteAttrib(c, kAttribColor);
  setCurrent(c, c.current.color, Vec4{r, g, b, a});
  if (c.lighting.colorMaterialEnabled) c.updateColorMaterial();
}

void setNormal(ContextImpl& c, float x, float y, float z) {
  const float v[3] = {x, y, z};
  if (!listCompileAttrib(c, kAttribNormal, v, [=](Context& q) { q.Normal3f(x, y, z); })) return;
  noteAttrib(c, kAttribNormal);
  setCurrent(c, c.current.normal, Vec3{x, y, z});
}

void setSecondary(ContextImpl& c, float r, float g, float b) {
  const float v[3] = {r, g, b};
  if (!listCompileAttrib(c, kAttribSecondary, v, [=](Context& x) { x.SecondaryColor3f(r, g, b); })) return;
  noteAttrib(c, kAttribSecondary);
  setCurrent(c, c.current.secondaryColor, Vec4{r, g, b, 1.0f});
}

void setFogCoord(ContextImpl& c, float f) {
  if (!listCompileAttrib(c, kAttribFog, &f, [=](Context& x) { x.FogCoordf(f); })) return;
  noteAttrib(c, kAttribFog);
  setCurrent(c, c.current.fogCoord, f);
}

void vertex(ContextImpl& c, float x, float y, float z, float w) {
  if (listRecording(c)) {
    const float pos[4] = {x, y, z, w};
    if (listInsideBeginEnd(c)) return listVertex(c, pos);  // runs with its node
    listRecord(c, [=](Context& q) { q.Vertex4f(x, y, z, w); });  // replayed inside an outer glBegin
    if (!listExecuteToo(c)) return;
  }
  // Outside glBegin/glEnd a vertex only sets the current position (Mesa records no error).
  if (!c.insideBeginEnd) return;
  c.formatHasPosition = true;
  const float pos[4] = {x, y, z, w};
  appendVertex(c, pos, c.current.normal.data(), c.current.color.data(), c.current.secondaryColor.data(),
               c.current.fogCoord, c.current.edgeFlag);
  // The vertex carries the format's material values.
  VertexBatch& b = c.batch;
  if (c.perVertexAttribs & kAttribMaterials) {
    for (int i = 0; i < kMaterialAttribs; ++i) {
      if (!(c.perVertexAttribs & (kAttribMaterial0 << i))) continue;
      for (int ch = 0; ch < 4; ++ch) {
        std::vector<float>& m = b.mat[i][ch];
        m.resize(b.size() - 1, c.execMaterial[i][ch]);  // keeps the arrays whole in any case
        m.push_back(c.execMaterial[i][ch]);
      }
    }
  }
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
                  const float secondary[3], float fogCoord, bool edgeFlag) {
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
  b.fog.push_back(fogCoord);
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
  // _mesa_Begin: a format of attributes without a position (all set outside glBegin/glEnd) starts
  // again, so those attributes are constants to the draw.
  if (c.perVertexAttribs != 0 && !c.formatHasPosition) {
    c.copyFormatMaterialsToState();  // vbo_exec_FlushVertices_internal: copy_to_current first
    c.perVertexAttribs = 0;
    c.storedVertices = false;
  }
  c.insideBeginEnd = true;
  c.beginMode = mode;
  // Whether the previous primitive may still take this one in at glEnd: nothing flushed or changed
  // the vertex format since it ended.
  c.mergeWithPrevious = c.mergeable && !c.batch.prims.empty();
  c.batch.prims.push_back(Primitive{mode, c.batch.size(), 0, false});
}

void Context::exec_End() {
  ContextImpl& c = *impl_;
  if (listRecording(c) && !listEnd(c)) return;
  if (!c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return;
  }
  c.insideBeginEnd = false;
  c.mergeable = true;
  // try_vbo_merge (vbo_exec_api.c): a 3-vertex strip or fan becomes GL_TRIANGLES and a 2-vertex
  // line strip GL_LINES (vbo_try_prim_conversion), then the primitive joins the previous one if
  // vbo_merge_draws allows it.
  auto& prims = c.batch.prims;
  Primitive& cur = prims.back();
  if (cur.count > 0) c.storedVertices = true;
  if ((cur.mode == GL_TRIANGLE_STRIP || cur.mode == GL_TRIANGLE_FAN) && cur.count == 3) cur.mode = GL_TRIANGLES;
  if (cur.mode == GL_LINE_STRIP && cur.count == 2) cur.mode = GL_LINES;
  if (c.mergeWithPrevious && canMerge(prims[prims.size() - 2], cur.mode)) {
    prims[prims.size() - 2].count += cur.count;
    prims.pop_back();
  }
  // vbo_exec's primitive list holds VBO_MAX_PRIM entries; a full list is drawn at once.
  if (prims.size() == kVboMaxPrims) c.drawPending();
}

// --- glVertex ---
void Context::exec_Vertex2d(GLdouble x, GLdouble y) { vertex(*impl_, (float)x, (float)y, 0, 1); }
void Context::exec_Vertex2f(GLfloat x, GLfloat y) { vertex(*impl_, x, y, 0, 1); }
void Context::exec_Vertex2i(GLint x, GLint y) { vertex(*impl_, (float)x, (float)y, 0, 1); }
void Context::exec_Vertex2s(GLshort x, GLshort y) { vertex(*impl_, x, y, 0, 1); }
void Context::exec_Vertex3d(GLdouble x, GLdouble y, GLdouble z) { vertex(*impl_, (float)x, (float)y, (float)z, 1); }
void Context::exec_Vertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex(*impl_, x, y, z, 1); }
void Context::exec_Vertex3i(GLint x, GLint y, GLint z) { vertex(*impl_, (float)x, (float)y, (float)z, 1); }
void Context::exec_Vertex3s(GLshort x, GLshort y, GLshort z) { vertex(*impl_, x, y, z, 1); }
void Context::exec_Vertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(*impl_, (float)x, (float)y, (float)z, (float)w);
}
void Context::exec_Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vertex(*impl_, x, y, z, w); }
void Context::exec_Vertex4i(GLint x, GLint y, GLint z, GLint w) { vertex(*impl_, (float)x, (float)y, (float)z, (float)w); }
void Context::exec_Vertex4s(GLshort x, GLshort y, GLshort z, GLshort w) { vertex(*impl_, x, y, z, w); }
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
void Context::exec_Color3b(GLbyte r, GLbyte g, GLbyte b) { setColor(*impl_, byteToFloat(r), byteToFloat(g), byteToFloat(b), 1); }
void Context::exec_Color3d(GLdouble r, GLdouble g, GLdouble b) { setColor(*impl_, (float)r, (float)g, (float)b, 1); }
void Context::exec_Color3f(GLfloat r, GLfloat g, GLfloat b) { setColor(*impl_, r, g, b, 1); }
void Context::exec_Color3i(GLint r, GLint g, GLint b) { setColor(*impl_, intToFloat(r), intToFloat(g), intToFloat(b), 1); }
void Context::exec_Color3s(GLshort r, GLshort g, GLshort b) {
  setColor(*impl_, shortToFloat(r), shortToFloat(g), shortToFloat(b), 1);
}
void Context::exec_Color3ub(GLubyte r, GLubyte g, GLubyte b) {
  setColor(*impl_, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b), 1);
}
void Context::exec_Color3ui(GLuint r, GLuint g, GLuint b) {
  setColor(*impl_, uintToFloat(r), uintToFloat(g), uintToFloat(b), 1);
}
void Context::exec_Color3us(GLushort r, GLushort g, GLushort b) {
  setColor(*impl_, ushortToFloat(r), ushortToFloat(g), ushortToFloat(b), 1);
}
void Context::exec_Color4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  setColor(*impl_, byteToFloat(r), byteToFloat(g), byteToFloat(b), byteToFloat(a));
}
void Context::exec_Color4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  setColor(*impl_, (float)r, (float)g, (float)b, (float)a);
}
void Context::exec_Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { setColor(*impl_, r, g, b, a); }
void Context::exec_Color4i(GLint r, GLint g, GLint b, GLint a) {
  setColor(*impl_, intToFloat(r), intToFloat(g), intToFloat(b), intToFloat(a));
}
void Context::exec_Color4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  setColor(*impl_, shortToFloat(r), shortToFloat(g), shortToFloat(b), shortToFloat(a));
}
void Context::exec_Color4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  setColor(*impl_, ubyteToFloat(r), ubyteToFloat(g), ubyteToFloat(b), ubyteToFloat(a));
}
void Context::exec_Color4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  setColor(*impl_, uintToFloat(r), uintToFloat(g), uintToFloat(b), uintToFloat(a));
}
void Context::exec_Color4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  setColor(*impl_, ushortToFloat(r), ushortToFloat(g), ushortToFloat(b), ushortToFloat(a));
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
  if (!listCompileAttrib(*impl_, kAttribEdge, &v, [=](Context& x) { x.EdgeFlag(flag); })) return;
  noteAttrib(*impl_, kAttribEdge);
  setCurrent(*impl_, impl_->current.edgeFlag, flag != GL_FALSE);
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
