// Mesa's immediate-mode vertex buffer (vbo_exec_api.c, vbo_exec_draw.c, vbo_exec.c); the shape is
// in vbo_exec.h. The vertex buffer is the context's VertexBatch: its vertices since the last draw,
// and its primitives with their glBegin/glEnd markers.
#include "vbo_exec.h"

#include <algorithm>
#include <cstring>

#include "context_impl.h"
#include "pipeline.h"

namespace glff {

namespace {

// COPY_CLEAN_4V: n components, the rest from (0, 0, 0, 1).
void clean4(float out[4], int n, const float* v) {
  static constexpr float kDefault[4] = {0, 0, 0, 1};
  for (int i = 0; i < 4; ++i) out[i] = i < n ? v[i] : kDefault[i];
}

}  // namespace

void currentAttrib(const ContextImpl& c, int a, float out[4]) {
  const Current& cur = c.current;
  switch (a) {
    case kVboNormal: out[0] = cur.normal[0], out[1] = cur.normal[1], out[2] = cur.normal[2], out[3] = 1; return;
    case kVboColor0: std::copy(cur.color.begin(), cur.color.end(), out); return;
    case kVboColor1: std::copy(cur.secondaryColor.begin(), cur.secondaryColor.end(), out); return;
    case kVboFog: out[0] = cur.fogCoord, out[1] = 0, out[2] = 0, out[3] = 1; return;
    case kVboEdgeFlag: out[0] = cur.edgeFlag ? 1.0f : 0.0f, out[1] = 0, out[2] = 0, out[3] = 1; return;
    case kVboTex0: std::copy(cur.texCoord.begin(), cur.texCoord.end(), out); return;
    default: {
      const int m = a - kVboMat0;
      const Vec4 v = c.lighting.material[m & 1].property(m / 2);
      std::copy(v.begin(), v.end(), out);
    }
  }
}

void setCurrentAttrib(ContextImpl& c, int a, const float v[4]) {
  Current& cur = c.current;
  switch (a) {
    case kVboNormal: std::copy(v, v + 3, cur.normal.begin()); return;
    case kVboColor0: std::copy(v, v + 4, cur.color.begin()); return;
    case kVboColor1: std::copy(v, v + 4, cur.secondaryColor.begin()); return;
    case kVboFog: cur.fogCoord = v[0]; return;
    case kVboEdgeFlag: cur.edgeFlag = v[0] != 0.0f; return;
    case kVboTex0: std::copy(v, v + 4, cur.texCoord.begin()); return;
    default: {
      const int m = a - kVboMat0;
      c.lighting.material[m & 1].setProperty(m / 2, v);
    }
  }
}

namespace {

// The format as the per-vertex attributes of the draw (VertexAttribBit).
unsigned drawAttribs(const VboExec& e) {
  unsigned bits = 0;
  if (e.inFormat(kVboNormal)) bits |= kAttribNormal;
  if (e.inFormat(kVboColor0)) bits |= kAttribColor;
  if (e.inFormat(kVboColor1)) bits |= kAttribSecondary;
  if (e.inFormat(kVboFog)) bits |= kAttribFog;
  if (e.inFormat(kVboEdgeFlag)) bits |= kAttribEdge;
  if (e.inFormat(kVboTex0)) bits |= kAttribTex0;
  for (int m = 0; m < kMaterialAttribs; ++m)
    if (e.inFormat(kVboMat0 + m)) bits |= kAttribMaterial0 << m;
  return bits;
}

// vbo_compute_max_verts: the vertices that fit in what is left of the buffer, less one kept for
// the vertex a line loop adds at glEnd.
uint32_t computeMaxVerts(const VboExec& e) {
  const uint32_t size = e.mapped ? kBeginEndBufferSize : 0;
  if (e.vertexSize == 0) return 0;
  const uint32_t n = (size - e.bufferUsed) / (e.vertexSize * 4);
  return n == 0 ? 0 : n - 1;
}

// A vertex with the format's values, the current ones for the attributes outside it.
VboVertex formatVertex(const ContextImpl& c, const float pos[4]) {
  const VboExec& e = c.vbo;
  VboVertex v;
  std::copy(pos, pos + 4, v.pos);
  float t[4];
  auto take = [&](int a, float* dst, int n) {
    if (e.inFormat(a)) clean4(t, e.size[a], e.value[a]);
    else currentAttrib(c, a, t);
    std::copy(t, t + n, dst);
  };
  take(kVboNormal, v.normal, 3);
  take(kVboColor0, v.color, 4);
  take(kVboColor1, v.secondary, 3);
  take(kVboFog, &v.fog, 1);
  float edge;
  take(kVboEdgeFlag, &edge, 1);
  v.edge = edge != 0.0f;
  take(kVboTex0, v.tex, 4);
  for (int m = 0; m < kMaterialAttribs; ++m)
    if (e.inFormat(kVboMat0 + m)) clean4(v.material[m], e.size[kVboMat0 + m], e.value[kVboMat0 + m]);
  return v;
}

// Flattened: the sixteen push_backs inline (out of line they were 12% of an immediate-mode frame).
[[gnu::flatten]] void pushVertex(ContextImpl& c, const VboVertex& v) {
  VertexBatch& b = c.batch;
  b.x.push_back(v.pos[0]);
  b.y.push_back(v.pos[1]);
  b.z.push_back(v.pos[2]);
  b.w.push_back(v.pos[3]);
  b.nx.push_back(v.normal[0]);
  b.ny.push_back(v.normal[1]);
  b.nz.push_back(v.normal[2]);
  b.r.push_back(v.color[0]);
  b.g.push_back(v.color[1]);
  b.b.push_back(v.color[2]);
  b.a.push_back(v.color[3]);
  b.sr.push_back(v.secondary[0]);
  b.sg.push_back(v.secondary[1]);
  b.sb.push_back(v.secondary[2]);
  b.fog.push_back(v.fog);
  b.edge.push_back(v.edge);
  if (c.vbo.inFormat(kVboTex0)) {
    b.s0.push_back(v.tex[0]);
    b.t0.push_back(v.tex[1]);
    b.r0.push_back(v.tex[2]);
    b.q0.push_back(v.tex[3]);
  }
  for (int m = 0; m < kMaterialAttribs; ++m)
    if (c.vbo.inFormat(kVboMat0 + m))
      for (int ch = 0; ch < 4; ++ch) b.mat[m][ch].push_back(v.material[m][ch]);
}

VboVertex batchVertex(const ContextImpl& c, uint32_t i) {
  const VertexBatch& b = c.batch;
  VboVertex v;
  v.pos[0] = b.x[i], v.pos[1] = b.y[i], v.pos[2] = b.z[i], v.pos[3] = b.w[i];
  v.normal[0] = b.nx[i], v.normal[1] = b.ny[i], v.normal[2] = b.nz[i];
  v.color[0] = b.r[i], v.color[1] = b.g[i], v.color[2] = b.b[i], v.color[3] = b.a[i];
  v.secondary[0] = b.sr[i], v.secondary[1] = b.sg[i], v.secondary[2] = b.sb[i];
  v.fog = b.fog[i];
  v.edge = b.edge[i];
  if (c.vbo.inFormat(kVboTex0)) v.tex[0] = b.s0[i], v.tex[1] = b.t0[i], v.tex[2] = b.r0[i], v.tex[3] = b.q0[i];
  else std::copy(c.current.texCoord.begin(), c.current.texCoord.end(), v.tex);
  for (int m = 0; m < kMaterialAttribs; ++m)
    if (c.vbo.inFormat(kVboMat0 + m))
      for (int ch = 0; ch < 4; ++ch) v.material[m][ch] = b.mat[m][ch][i];
  return v;
}

// vbo_exec_copy_to_current: the format's values become the current ones; a value that changes
// marks its glPopAttrib group, and a changed colour moves the tracked material.
void copyToCurrent(ContextImpl& c) {
  const VboExec& e = c.vbo;
  bool color0Changed = false;
  for (int a = kVboNormal; a < kVboAttribCount; ++a) {
    if (!e.inFormat(a)) continue;
    float now[4], next[4];
    clean4(next, e.size[a], e.value[a]);
    currentAttrib(c, a, now);
    if (std::memcmp(now, next, sizeof now) == 0) continue;
    setCurrentAttrib(c, a, next);
    if (a == kVboColor0) color0Changed = true;
    c.changed(a >= kVboMat0 ? GL_LIGHTING_BIT : GL_CURRENT_BIT);
  }
  if (color0Changed && c.lighting.colorMaterialEnabled) updateColorMaterial(c, c.current.color.data());
}

// vbo_reset_all_attr: the format starts again, empty.
void resetAllAttr(VboExec& e) {
  std::fill(std::begin(e.size), std::end(e.size), 0);
  std::fill(std::begin(e.activeSize), std::end(e.activeSize), 0);
  e.vertexSize = 0;
}

// vbo_exec_copy_vertices: the vertices of the open primitive that the next buffer needs.
void copyVertices(ContextImpl& c) {
  VboExec& e = c.vbo;
  e.copied.clear();
  if (!c.insideBeginEnd) return;  // CurrentExecPrimitive is PRIM_OUTSIDE_BEGIN_END
  Primitive& last = c.batch.prims.back();
  const uint32_t count = last.count;
  const CopiedVertices cv = copiedVertices(c.beginMode, count);
  if (cv.dropLast) last.count -= 1;
  if (cv.firstAndLast) {
    // A line loop continued from an earlier buffer reads from one vertex before its first drawn
    // one (wrap_buffers skipped the copy of vertex 0 it begins with); the "last" vertex is then
    // read at the same offset, one before the real last (vbo_copy_vertices' src -= vertex_size).
    const uint32_t src = c.beginMode == GL_LINE_LOOP && !last.begin ? last.start - 1 : last.start;
    if (cv.copy >= 1) e.copied.push_back(batchVertex(c, src));
    if (cv.copy == 2) e.copied.push_back(batchVertex(c, src + count - 1));
    return;
  }
  for (uint32_t i = count - cv.copy; i < count; ++i) e.copied.push_back(batchVertex(c, last.start + i));
}

void vtxFlush(ContextImpl& c) {
  VboExec& e = c.vbo;
  VertexBatch& b = c.batch;
  const uint32_t vertCount = b.size();
  if (!b.prims.empty() && vertCount) {
    copyVertices(c);
    if (e.copied.size() != vertCount) {
      c.perVertexAttribs = drawAttribs(e);
      drawBatch(c);
    }
  }
  // The persistent mapping goes on where this draw's vertices end; a buffer with less than 1 KiB
  // left is replaced by a new one (vbo_exec_buffer_has_space).
  e.bufferUsed += vertCount * e.vertexSize * 4;
  if (!(kBeginEndBufferSize > e.bufferUsed + 1024)) e.bufferUsed = 0;
  e.maxVert = computeMaxVerts(e);
  b.clear();
}

// vbo_exec_wrap_buffers: draws what the buffer holds; an open primitive goes on in the next one.
void wrapBuffers(ContextImpl& c) {
  VboExec& e = c.vbo;
  auto& prims = c.batch.prims;
  if (prims.empty()) {
    e.copied.clear();
    c.batch.clear();
    return;
  }
  const uint32_t vertCount = c.batch.size();
  Primitive& last = prims.back();
  const bool lastBegin = last.begin;
  uint32_t lastCount = 0;
  if (c.insideBeginEnd) {
    last.count = vertCount - last.start;
    lastCount = last.count;
    last.end = false;
  }
  // An incomplete line loop is drawn as a strip; a later piece skips its copy of vertex 0, which
  // only the last piece draws, to close the loop.
  if (last.mode == GL_LINE_LOOP && lastCount > 0 && !last.end) {
    last.mode = GL_LINE_STRIP;
    if (!lastBegin) {
      ++last.start;
      --last.count;
    }
  }
  if (vertCount) {
    vtxFlush(c);
  } else {
    prims.clear();
    e.copied.clear();
  }
  if (c.insideBeginEnd) {
    Primitive p{c.beginMode, 0, 0, false};
    p.begin = e.copied.size() == lastCount && lastBegin;
    p.end = false;
    c.batch.prims.push_back(p);
  }
}

// vbo_exec_vtx_wrap: the buffer is full.
void vtxWrap(ContextImpl& c) {
  wrapBuffers(c);
  for (const VboVertex& v : c.vbo.copied) pushVertex(c, v);
  c.vbo.copied.clear();
}

// vbo_exec_wrap_upgrade_vertex: attribute `a` joins the format or grows to `newSize`.
void wrapUpgradeVertex(ContextImpl& c, int a, int newSize) {
  VboExec& e = c.vbo;
  const uint32_t lastCount = c.batch.size();
  const int oldSize = e.size[a];
  if (!e.mapped) {  // vbo_exec_vtx_map: the first buffer
    e.mapped = true;
    e.bufferUsed = 0;
  }
  wrapBuffers(c);
  // "Attempt to isolate attributes received outside begin/end so that they don't bloat the vertices."
  if (!c.insideBeginEnd && !oldSize && lastCount > 8 && e.vertexSize) {
    copyToCurrent(c);
    resetAllAttr(e);
  }
  e.size[a] = e.activeSize[a] = static_cast<uint8_t>(newSize);
  e.vertexSize += newSize - oldSize;
  e.maxVert = computeMaxVerts(e);
  // The copied vertices in the new format: a new attribute takes its current value. (A grown one
  // keeps its components; glff stores every attribute with all four already.)
  for (VboVertex& v : e.copied) {
    if (oldSize || a == kVboPos) continue;
    float t[4];
    currentAttrib(c, a, t);
    switch (a) {
      case kVboNormal: std::copy(t, t + 3, v.normal); break;
      case kVboColor0: std::copy(t, t + 4, v.color); break;
      case kVboColor1: std::copy(t, t + 3, v.secondary); break;
      case kVboFog: v.fog = t[0]; break;
      case kVboEdgeFlag: v.edge = t[0] != 0.0f; break;
      case kVboTex0: std::copy(t, t + 4, v.tex); break;
      default:
        if (a - kVboMat0 < kMaterialAttribs) std::copy(t, t + 4, v.material[a - kVboMat0]);
    }
  }
  for (const VboVertex& v : e.copied) pushVertex(c, v);
  e.copied.clear();
}

// vbo_exec_fixup_vertex.
void fixupVertex(ContextImpl& c, int a, int newSize) {
  VboExec& e = c.vbo;
  if (newSize > e.size[a]) {
    wrapUpgradeVertex(c, a, newSize);
  } else if (newSize < e.activeSize[a]) {
    static constexpr float kDefault[4] = {0, 0, 0, 1};
    for (int i = newSize; i <= e.size[a]; ++i) e.value[a][i - 1] = kDefault[i - 1];
    e.activeSize[a] = static_cast<uint8_t>(newSize);
  }
}

// vbo_exec_FlushVertices_internal.
void flushInternal(ContextImpl& c, unsigned flags) {
  VboExec& e = c.vbo;
  if (flags & kFlushStoredVertices) {
    if (c.batch.size()) vtxFlush(c);
    if (e.vertexSize) {
      copyToCurrent(c);
      resetAllAttr(e);
    }
    e.needFlush = 0;
  } else {
    copyToCurrent(c);
    e.needFlush = kFlushStoredVertices;  // ~FLUSH_UPDATE_CURRENT
  }
}

// vbo_exec_FlushVertices: nothing between glBegin and glEnd.
void vboFlushVertices(ContextImpl& c, unsigned flags) {
  if (c.insideBeginEnd) return;
  flushInternal(c, flags);
}

// vbo_try_prim_conversion and vbo_merge_draws (in_dlist false).
void tryVboMerge(ContextImpl& c) {
  auto& prims = c.batch.prims;
  Primitive& cur = prims.back();
  if (cur.mode == GL_LINE_STRIP && cur.count == 2) cur.mode = GL_LINES;
  else if ((cur.mode == GL_TRIANGLE_STRIP || cur.mode == GL_TRIANGLE_FAN) && cur.count == 3) cur.mode = GL_TRIANGLES;
  if (prims.size() < 2) return;
  Primitive& prev = prims[prims.size() - 2];
  if (prev.mode != cur.mode || prev.start + prev.count != cur.start) return;
  switch (prev.mode) {
    case GL_POINTS: break;
    case GL_LINES: if (prev.count % 2) return; break;
    case GL_TRIANGLES: if (prev.count % 3) return; break;
    case GL_QUADS: if (prev.count % 4) return; break;
    default: return;
  }
  prev.count += cur.count;
  prev.end = cur.end;
  prims.pop_back();
}

}  // namespace

CopiedVertices copiedVertices(GLenum mode, uint32_t count) {
  CopiedVertices r;
  switch (mode) {
    case GL_POINTS: break;
    case GL_LINES: r.copy = count % 2; break;
    case GL_TRIANGLES: r.copy = count % 3; break;
    case GL_QUADS: r.copy = count % 4; break;
    case GL_LINE_STRIP: r.copy = std::min(1u, count); break;
    case GL_LINE_LOOP:
    case GL_TRIANGLE_FAN:
    case GL_POLYGON:
      r.copy = std::min(2u, count);
      r.firstAndLast = true;
      break;
    case GL_TRIANGLE_STRIP:
      r.dropLast = count % 2 != 0;  // an even number of triangles keeps the facing
      [[fallthrough]];
    case GL_QUAD_STRIP: r.copy = count <= 1 ? count : 2 + count % 2; break;
    default: break;
  }
  return r;
}

void updateColorMaterial(ContextImpl& c, const float color[4]) {
  const auto mask = c.lighting.trackedMask();
  for (int f = 0; f < 2; ++f)
    for (int prop = 0; prop < 4; ++prop)
      if (mask[f] & (1u << prop)) c.lighting.material[f].setProperty(prop, color);
}

void vboAttrib(ContextImpl& c, int a, int n, const float* v) {
  VboExec& e = c.vbo;
  if (e.activeSize[a] != n) fixupVertex(c, a, n);
  std::copy(v, v + n, e.value[a]);
  e.needFlush |= kFlushUpdateCurrent;
}

void vboVertex(ContextImpl& c, int n, const float v[4]) {
  VboExec& e = c.vbo;
  if (e.size[kVboPos] < n) wrapUpgradeVertex(c, kVboPos, n);
  pushVertex(c, formatVertex(c, v));
  if (c.batch.size() >= e.maxVert) vtxWrap(c);
}

void vboBegin(ContextImpl& c, GLenum mode) {
  VboExec& e = c.vbo;
  // "Heuristic: attempt to isolate attributes occurring outside begin/end pairs."
  if (e.vertexSize && !e.inFormat(kVboPos)) flushInternal(c, kFlushStoredVertices);
  Primitive p{mode, c.batch.size(), 0, false};
  p.begin = true;
  p.end = false;
  c.batch.prims.push_back(p);
  c.insideBeginEnd = true;
  c.beginMode = mode;
}

void vboEnd(ContextImpl& c) {
  VboExec& e = c.vbo;
  auto& prims = c.batch.prims;
  if (!prims.empty()) {
    Primitive& last = prims.back();
    last.count = c.batch.size() - last.start;
    last.end = true;
    if (last.count) e.needFlush |= kFlushStoredVertices;
    // The last piece of a line loop that a wrap split: its vertex 0 (the copy this buffer starts
    // with) is added at the end, and the loop is drawn as a strip from its second vertex.
    if (last.mode == GL_LINE_LOOP && !last.begin) {
      // A piece left empty by wraps that copied nothing (count 0: several new attributes in a row
      // after the loop's first vertices) has no vertex 0 here: Mesa copies the buffer slot at the
      // draw's start onto itself, stale memory that is never drawn (start moves past it, the count
      // is 0). The slot still takes room in the buffer, so glff adds one too.
      pushVertex(c, last.start < c.batch.size() ? batchVertex(c, last.start) : VboVertex{});
      ++last.start;
      last.mode = GL_LINE_STRIP;
    }
    tryVboMerge(c);
  }
  c.insideBeginEnd = false;
  if (prims.size() == kVboMaxPrims) vtxFlush(c);
}

void flushVertices(ContextImpl& c) {
  if (c.vbo.needFlush & kFlushStoredVertices) vboFlushVertices(c, kFlushStoredVertices);
}

void flushCurrent(ContextImpl& c) {
  if (c.vbo.needFlush & kFlushUpdateCurrent) vboFlushVertices(c, kFlushUpdateCurrent);
}

void flushForDraw(ContextImpl& c) {
  if (c.vbo.needFlush) vboFlushVertices(c, c.vbo.needFlush);
}

void vboDraw(ContextImpl& c) { vtxFlush(c); }

void startOwnDraw(ContextImpl& c) {
  // Empty primitives count too: Mesa keeps them in its vbo buffer (glEnd sets no NeedFlush for
  // them, so FLUSH_FOR_DRAW leaves them), where they can later hide a group (drawBatch).
  if (c.batch.size() || !c.batch.prims.empty()) std::swap(c.batch, c.strays);
}

void drawNow(ContextImpl& c, unsigned attribs) {
  c.perVertexAttribs = attribs;
  drawBatch(c);
  if (c.strays.size() || !c.strays.prims.empty()) {
    std::swap(c.batch, c.strays);
    c.strays.clear();
  }
}

}  // namespace glff
