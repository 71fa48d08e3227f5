// Display lists: compiling (glNewList ... glEndList) and replaying (glCallList, glCallLists), with
// Mesa 22.3's rules (main/dlist.c for commands, vbo/vbo_save_api.c and vbo_save_draw.c for
// vertices). See display_list.h for the shape of a list.
#include "display_list.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "context_impl.h"

namespace glff {

namespace {

// MAX_LIST_NESTING (main/config.h): deeper glCallList calls are ignored.
constexpr int kMaxListNesting = 64;

// One attribute of a vertex from a call's values (bit: one VertexAttribBit).
void setAttrib(ListVertex& x, unsigned bit, const float* v) {
  switch (bit) {
    case kAttribNormal: std::copy(v, v + 3, x.normal); break;
    case kAttribColor: std::copy(v, v + 4, x.color); break;
    case kAttribSecondary: std::copy(v, v + 3, x.secondary); break;
    case kAttribEdge: x.edge = v[0] != 0.0f; break;
    case kAttribFog: x.fog = v[0]; break;
    case kAttribTex0: std::copy(v, v + 4, x.tex); break;
    default:
      for (int i = 0; i < kMaterialAttribs; ++i)
        if (bit == (kAttribMaterial0 << i)) std::copy(v, v + 4, x.material[i]);
  }
}

// A GL error found while compiling is stored in the list and raised when it runs
// (_mesa_compile_error); with GL_COMPILE_AND_EXECUTE the executed call raises it now as well.
void compileError(ContextImpl& c, GLenum error) {
  c.lists.building->commands.push_back([error](Context& x) { x.impl().setError(error); });
  if (c.lists.executeToo()) c.setError(error);
}

// u_prim_vertex_count's minimum vertex count per mode.
uint32_t minVertices(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES: case GL_LINE_LOOP: case GL_LINE_STRIP: return 2;
    case GL_QUADS: case GL_QUAD_STRIP: return 4;
    default: return 3;
  }
}

// vbo_try_prim_conversion: a 2-vertex line strip is a line, a 3-vertex strip or fan a triangle.
void tryPrimConversion(ListPrim& p) {
  if (p.mode == GL_LINE_STRIP && p.count == 2) p.mode = GL_LINES;
  else if ((p.mode == GL_TRIANGLE_STRIP || p.mode == GL_TRIANGLE_FAN) && p.count == 3) p.mode = GL_TRIANGLES;
}

// vbo_merge_draws with in_dlist: consecutive independent primitives of one mode whose first
// block is complete.
bool mergeDraws(ListPrim& p0, const ListPrim& p1) {
  if (p0.mode != p1.mode || p0.start + p0.count != p1.start) return false;
  switch (p0.mode) {
    case GL_POINTS: break;
    case GL_LINES: if (p0.count % 2) return false; break;
    case GL_TRIANGLES: if (p0.count % 3) return false; break;
    case GL_QUADS: if (p0.count % 4) return false; break;
    default: return false;
  }
  p0.count += p1.count;
  p0.end = p1.end;
  return true;
}

// compile_vertex_list: the line-loop conversion, merge_prims, then the index stream, in which
// consecutive primitives of one mode (except loops, fans, quad strips and polygons) share a draw:
// triangle strips joined by degenerate triangles, line strips turned into lines next to other
// lines, and a primitive with too few vertices padded with its last one.
void compileNode(VertexNode& n) {
  if (n.vertices.empty()) return;  // glBegin/glEnd without vertices draws nothing
  n.lastVertex = static_cast<uint32_t>(n.vertices.size() - 1);
  std::vector<ListPrim> prims = n.prims;
  ListPrim& last = prims.back();
  if (last.mode == GL_LINE_LOOP) {  // convert_line_loop_to_strip
    if (last.end && last.count > 0) {
      const ListVertex first = n.vertices[last.start];  // a copy: push_back may reallocate
      n.vertices.push_back(first);
      ++last.count;
    }
    if (!last.begin && last.count > 0) {
      ++last.start;
      --last.count;
    }
    last.mode = GL_LINE_STRIP;
  }
  size_t kept = 0;  // merge_prims
  for (size_t i = 1; i < prims.size(); ++i) {
    tryPrimConversion(prims[i]);
    if (!mergeDraws(prims[kept], prims[i])) prims[++kept] = prims[i];
  }
  prims.resize(kept + 1);
  n.prims = prims;  // the loopback replay uses these

  n.indices.clear();
  n.draws.clear();
  std::vector<uint32_t>& idx = n.indices;
  for (size_t i = 0; i < prims.size(); ++i) {
    const ListPrim& p = prims[i];
    if (p.count == 0) continue;
    GLenum mode = p.mode == GL_LINE_STRIP ? GL_LINES : p.mode;
    const bool merge = !n.draws.empty() && mode == n.draws.back().mode && mode != GL_LINE_LOOP &&
                       mode != GL_TRIANGLE_FAN && mode != GL_QUAD_STRIP && mode != GL_POLYGON;
    if (merge && mode == GL_TRIANGLE_STRIP) {
      const uint32_t triCount = n.draws.back().count - 2;
      idx.push_back(idx.back());
      idx.push_back(p.start);
      n.draws.back().count += 2;
      if (triCount % 2) {  // keep the winding of what follows
        idx.push_back(p.start);
        ++n.draws.back().count;
      }
    }
    const size_t first = idx.size();
    const bool toLines = p.mode == GL_LINE_STRIP &&
                         (merge || (i + 1 < prims.size() &&
                                    (prims[i + 1].mode == GL_LINE_STRIP || prims[i + 1].mode == GL_LINES)));
    if (toLines) {
      for (uint32_t j = 0; j < p.count; ++j) {
        idx.push_back(p.start + j);
        if (j && j != p.count - 1) idx.push_back(p.start + j);
      }
    } else {
      mode = p.mode;
      for (uint32_t j = 0; j < p.count; ++j) idx.push_back(p.start + j);
    }
    for (uint32_t j = p.count; j < minVertices(mode); ++j) idx.push_back(p.start + p.count - 1);
    const uint32_t added = static_cast<uint32_t>(idx.size() - first);
    if (merge) n.draws.back().count += added;
    else n.draws.push_back(Primitive{mode, static_cast<uint32_t>(first), added, /*indexed=*/true});
    n.draws.back().mode = mode;
  }
}

}  // namespace

// The parts of display lists that run Context's own calls (a friend of Context).
struct ListCompiler {
  // SAVE_FLUSH_VERTICES: a state call ends the open vertex node (not inside glBegin/glEnd).
  static void closeNode(ContextImpl& c) {
    ListState& L = c.lists;
    if (L.savePrim == ListState::SavePrim::Inside || !L.node) return;
    std::shared_ptr<VertexNode> node = std::move(L.node);
    L.node.reset();
    store(c, std::move(node));
  }

  // compile_vertex_list, and copy_to_current: the compiler's view of the current values.
  static void store(ContextImpl& c, std::shared_ptr<VertexNode> node) {
    ListState& L = c.lists;
    saveCopyToCurrent(L, node->format);
    if (node->prims.empty()) return;
    compileNode(*node);
    L.building->nodes.push_back(node);
    L.building->commands.push_back([node](Context& x) { playNode(x, *node); });
    // GL_COMPILE_AND_EXECUTE runs a node once it is complete, in immediate mode
    // (compile_vertex_list's loopback), so glBegin is not open in the meantime.
    if (L.executeToo()) {
      ListInternalScope running(L);
      loopback(*c.owner, *node);
    }
  }

  // upgrade_vertex and wrap_buffers: an attribute first given inside a primitive, after the node
  // already has vertices, ends the node there; the primitive goes on in a new node, starting with
  // the vertices it still needs (vbo_copy_vertices), which take the attribute's value from before.
  static void wrap(ContextImpl& c, unsigned bit) {
    ListState& L = c.lists;
    std::shared_ptr<VertexNode> old = std::move(L.node);
    ListPrim& p = old->prims.back();
    p.count = static_cast<uint32_t>(old->vertices.size()) - p.start;
    const uint32_t count = p.count;
    std::vector<ListVertex> copied;
    auto tail = [&](uint32_t n) {
      for (uint32_t i = count - n; i < count; ++i) copied.push_back(old->vertices[p.start + i]);
    };
    switch (p.mode) {
      case GL_POINTS: break;
      case GL_LINES: tail(count % 2); break;
      case GL_TRIANGLES: tail(count % 3); break;
      case GL_QUADS: tail(count % 4); break;
      case GL_LINE_STRIP: tail(std::min(1u, count)); break;
      case GL_LINE_LOOP: case GL_TRIANGLE_FAN: case GL_POLYGON:
        if (count >= 1) copied.push_back(old->vertices[p.start]);
        if (count >= 2) copied.push_back(old->vertices[p.start + count - 1]);
        break;
      case GL_TRIANGLE_STRIP: case GL_QUAD_STRIP:
        tail(count <= 1 ? count : 2 + count % 2);
        if (p.mode == GL_TRIANGLE_STRIP) p.count -= count % 2;  // an even number of triangles
        break;
    }
    auto next = std::make_shared<VertexNode>();
    next->format = old->format | bit;
    next->noCurrentUpdate = old->noCurrentUpdate;
    next->wrapCount = static_cast<uint32_t>(copied.size());
    next->prims.push_back(ListPrim{p.mode, 0, 0, false, false});
    store(c, std::move(old));
    if (!copied.empty() && !(L.known & bit)) L.useLoopback = true;  // dangling_attr_ref
    for (ListVertex& v : copied) {
      copyAttribs(v, L.seen, bit);
      next->vertices.push_back(v);
    }
    L.node = std::move(next);
  }

  // The save module's copy_to_current: the values of the vertex being built, for the attributes of
  // `format`, become the compiler's current values (ListState.CurrentAttrib and CurrentMaterial,
  // which save_Materialfv compares a glMaterial outside glBegin/glEnd with).
  static void saveCopyToCurrent(ListState& L, unsigned format) {
    copyAttribs(L.seen, L.vtx, format);
    for (int i = 0; i < kMaterialAttribs; ++i)
      if (format & (kAttribMaterial0 << i)) std::copy(L.vtx.material[i], L.vtx.material[i] + 4, L.material[i]);
  }

  static void copyAttribs(ListVertex& to, const ListVertex& from, unsigned bits) {
    if (bits & kAttribNormal) std::copy(from.normal, from.normal + 3, to.normal);
    if (bits & kAttribColor) std::copy(from.color, from.color + 4, to.color);
    if (bits & kAttribSecondary) std::copy(from.secondary, from.secondary + 3, to.secondary);
    if (bits & kAttribEdge) to.edge = from.edge;
    if (bits & kAttribFog) to.fog = from.fog;
    if (bits & kAttribTex0) std::copy(from.tex, from.tex + 4, to.tex);
    for (int i = 0; i < kMaterialAttribs; ++i)
      if (bits & (kAttribMaterial0 << i)) std::copy(from.material[i], from.material[i] + 4, to.material[i]);
  }

  static void record(ContextImpl& c, ListCommand command) {
    closeNode(c);
    c.lists.building->commands.push_back(std::move(command));
  }

  // vbo_save_playback_vertex_list: one indexed multi-draw over the node's vertices, the attributes
  // it does not store taken from the current state; then its last vertex's become current.
  static void playNode(Context& x, const VertexNode& n) {
    ContextImpl& c = x.impl();
    c.flushForDraw();
    if (c.insideBeginEnd && n.prims.front().begin) {
      c.setError(GL_INVALID_OPERATION);  // "draw operation inside glBegin/End"
      return;
    }
    if (n.loopback || c.insideBeginEnd) {
      loopback(x, n);
      return;
    }
    startOwnDraw(c);
    VertexBatch& b = c.batch;
    const Current& cur = c.current;
    for (uint32_t i : n.indices) {
      const ListVertex& v = n.vertices[i];
      const float* nrm = (n.format & kAttribNormal) ? v.normal : cur.normal.data();
      const float* col = (n.format & kAttribColor) ? v.color : cur.color.data();
      const float* sec = (n.format & kAttribSecondary) ? v.secondary : cur.secondaryColor.data();
      b.x.push_back(v.pos[0]);
      b.y.push_back(v.pos[1]);
      b.z.push_back(v.pos[2]);
      b.w.push_back(v.pos[3]);
      b.nx.push_back(nrm[0]);
      b.ny.push_back(nrm[1]);
      b.nz.push_back(nrm[2]);
      b.r.push_back(col[0]);
      b.g.push_back(col[1]);
      b.b.push_back(col[2]);
      b.a.push_back(col[3]);
      b.sr.push_back(sec[0]);
      b.sg.push_back(sec[1]);
      b.sb.push_back(sec[2]);
      b.fog.push_back((n.format & kAttribFog) ? v.fog : cur.fogCoord);
      b.edge.push_back(((n.format & kAttribEdge) ? v.edge : cur.edgeFlag) ? 1 : 0);
      if (n.format & kAttribTex0) {
        b.s0.push_back(v.tex[0]);
        b.t0.push_back(v.tex[1]);
        b.r0.push_back(v.tex[2]);
        b.q0.push_back(v.tex[3]);
      }
      if ((n.format & kAttribMaterials))
        for (int m = 0; m < kMaterialAttribs; ++m)
          if (n.format & (kAttribMaterial0 << m))
            for (int ch = 0; ch < 4; ++ch) b.mat[m][ch].push_back(v.material[m][ch]);
    }
    // What the node stores is what varies per vertex in this draw.
    b.prims = n.draws;
    drawNow(c, n.format);
    if (!n.noCurrentUpdate) copyToCurrent(c, n);
  }

  // playback_copy_to_current: the node's last stored vertex (before the line-loop copy) becomes
  // current; a value that changes marks its glPopAttrib group (copy_vao), a changed colour moves
  // the tracked material.
  static void copyToCurrent(ContextImpl& c, const VertexNode& n) {
    if (n.vertices.empty()) return;
    const ListVertex& v = n.vertices[n.lastVertex];
    bool colorChanged = false;
    auto copy = [&](unsigned bit, int attr, const float* value, int size) {
      if (!(n.format & bit)) return;
      float now[4], next[4] = {0, 0, 0, 1};
      std::copy(value, value + size, next);
      currentAttrib(c, attr, now);
      if (std::memcmp(now, next, sizeof now) == 0) return;
      setCurrentAttrib(c, attr, next);
      colorChanged |= attr == kVboColor0;
      c.changed(attr >= kVboMat0 ? GL_LIGHTING_BIT : GL_CURRENT_BIT);
    };
    const float edge = v.edge ? 1.0f : 0.0f;
    copy(kAttribNormal, kVboNormal, v.normal, 3);
    copy(kAttribColor, kVboColor0, v.color, 4);
    copy(kAttribSecondary, kVboColor1, v.secondary, 3);
    copy(kAttribFog, kVboFog, &v.fog, 1);
    copy(kAttribEdge, kVboEdgeFlag, &edge, 1);
    copy(kAttribTex0, kVboTex0, v.tex, 4);
    for (int i = 0; i < kMaterialAttribs; ++i) copy(kAttribMaterial0 << i, kVboMat0 + i, v.material[i], 4);
    if (colorChanged && c.lighting.colorMaterialEnabled) c.updateColorMaterial();
  }

  // _vbo_loopback_vertex_list: the node as immediate-mode calls.
  static void loopback(Context& x, const VertexNode& n) {
    for (const ListPrim& p : n.prims) {
      if (p.begin) x.Begin(p.mode);
      // A continued primitive starts with vertices the immediate-mode replay has already sent.
      for (uint32_t j = p.start + (p.begin ? 0 : std::min(n.wrapCount, p.count)); j < p.start + p.count; ++j) {
        const ListVertex& v = n.vertices[j];
        // Materials go in as the vertex attributes they are (loopback's VertexAttrib*fvNV by the
        // node's attribute size), not through glMaterial: colour material does not filter them.
        for (int i = 0; i < kMaterialAttribs; ++i)
          if (n.format & (kAttribMaterial0 << i)) vboAttrib(x.impl(), kVboMat0 + i, i / 2 == 4 ? 1 : 4, v.material[i]);
        if (n.format & kAttribNormal) x.Normal3fv(v.normal);
        if (n.format & kAttribColor) x.Color4fv(v.color);
        if (n.format & kAttribSecondary) x.SecondaryColor3fv(v.secondary);
        if (n.format & kAttribFog) x.FogCoordf(v.fog);
        if (n.format & kAttribEdge) x.EdgeFlag(v.edge ? GL_TRUE : GL_FALSE);
        if (n.format & kAttribTex0) x.TexCoord4fv(v.tex);
        x.Vertex4fv(v.pos);
      }
      if (p.end) x.End();
    }
  }

  // execute_list: runs a list's commands; a name without a list does nothing.
  static void execute(Context& x, GLuint name) {
    ListState& L = x.impl().lists;
    auto it = L.lists.find(name);
    if (name == 0 || it == L.lists.end()) return;
    const std::shared_ptr<const DisplayList> list = it->second;  // alive even if the list deletes itself
    ListInternalScope guard(L);
    for (const ListCommand& command : list->commands) command(x);
  }

  // A glCallList or glCallLists compiled into a list (OPCODE_CALL_LIST(S)): one level deeper, up
  // to MAX_LIST_NESTING; the compiled glCallList runs the list without glCallList's own checks.
  template <class Call>
  static void nested(Context& x, Call call) {
    ListState& L = x.impl().lists;
    if (L.callDepth >= kMaxListNesting) return;
    ++L.callDepth;
    call();
    --L.callDepth;
  }
};

void listCompileError(ContextImpl& c, GLenum error) { compileError(c, error); }

bool listExecuteToo(const ContextImpl& c) { return c.lists.executeToo(); }

bool listRecording(const ContextImpl& c) { return c.lists.compiling() && c.lists.internal == 0; }

void listRecord(ContextImpl& c, ListCommand command) { ListCompiler::record(c, std::move(command)); }

bool listBegin(ContextImpl& c, GLenum mode, bool noCurrentUpdate) {
  ListState& L = c.lists;
  // A recursive glBegin (_save_Begin, whatever the mode) or a bad mode (save_Begin) is compiled
  // as the error, and not run now.
  if (L.savePrim == ListState::SavePrim::Inside) {
    compileError(c, GL_INVALID_OPERATION);
    return false;
  }
  if (mode > GL_POLYGON) {
    compileError(c, GL_INVALID_ENUM);
    return false;
  }
  L.savePrim = ListState::SavePrim::Inside;
  if (!L.node) L.node = std::make_shared<VertexNode>();
  L.node->noCurrentUpdate = noCurrentUpdate;  // vbo_save_NotifyBegin: the last glBegin decides
  L.node->prims.push_back(ListPrim{mode, static_cast<uint32_t>(L.node->vertices.size()), 0, true, false});
  return false;  // runs with its node
}

bool listEnd(ContextImpl& c) {
  ListState& L = c.lists;
  if (L.savePrim != ListState::SavePrim::Inside) {
    ListCompiler::record(c, [](Context& x) { x.End(); });  // replayed: an error unless inside glBegin
  } else {
    ListPrim& p = L.node->prims.back();
    p.count = static_cast<uint32_t>(L.node->vertices.size()) - p.start;
    p.end = true;
    L.savePrim = ListState::SavePrim::Outside;
    return false;  // runs with its node
  }
  return L.executeToo();
}

bool listInsideBeginEnd(const ContextImpl& c) { return c.lists.savePrim == ListState::SavePrim::Inside; }

void listAttrib(ContextImpl& c, unsigned bit, const float* v) {
  ListState& L = c.lists;
  const VertexNode& n = *L.node;
  if (!(n.format & bit)) {
    // upgrade_vertex: the node so far is stored (wrap_buffers), then copy_to_current, then the
    // attribute joins the format.
    if (!n.vertices.empty()) ListCompiler::wrap(c, bit);
    ListCompiler::saveCopyToCurrent(L, L.node->format & ~bit);
    L.node->format |= bit;
  }
  setAttrib(L.vtx, bit, v);
}

void listSeen(ContextImpl& c, unsigned bit, const float* v) {
  ListState& L = c.lists;
  L.known |= bit;
  setAttrib(L.seen, bit, v);
}

void listVertex(ContextImpl& c, const float pos[4]) {
  ListState& L = c.lists;
  std::copy(pos, pos + 4, L.vtx.pos);
  L.node->vertices.push_back(L.vtx);
}

bool listMaterial(ContextImpl& c, GLenum face, GLenum pname, const float* params) {
  ListState& L = c.lists;
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
    compileError(c, GL_INVALID_ENUM);
    return L.executeToo();
  }
  // Material attribute pairs (front, back) that pname sets, and how many values it reads.
  int first = -1, second = -1, args = 4;
  switch (pname) {
    case GL_AMBIENT: first = 0; break;
    case GL_DIFFUSE: first = 2; break;
    case GL_SPECULAR: first = 4; break;
    case GL_EMISSION: first = 6; break;
    case GL_SHININESS: first = 8; args = 1; break;
    case GL_AMBIENT_AND_DIFFUSE: first = 0; second = 2; break;
    case GL_COLOR_INDEXES: first = 10; args = 3; break;
    default:
      compileError(c, GL_INVALID_ENUM);
      return L.executeToo();
  }
  const bool front = face != GL_BACK, back = face != GL_FRONT;
  if (listInsideBeginEnd(c)) {
    // _save_Materialfv: per-vertex attributes; a bad shininess is a compile-time error.
    if (pname == GL_SHININESS && (params[0] < 0.0f || params[0] > 128.0f)) {
      compileError(c, GL_INVALID_VALUE);
      return L.executeToo();
    }
    if (pname == GL_COLOR_INDEXES) return L.executeToo();  // no colour-index mode
    const float v[4] = {params[0], args > 1 ? params[1] : 0.0f, args > 1 ? params[2] : 0.0f,
                        args > 1 ? params[3] : 1.0f};
    for (int attr : {first, second}) {
      if (attr < 0) continue;
      if (front) listAttrib(c, kAttribMaterial0 << attr, v);
      if (back) listAttrib(c, kAttribMaterial0 << (attr + 1), v);
    }
    return false;  // runs with its node
  }
  // save_Materialfv runs the call before it compiles the open node, so under
  // GL_COMPILE_AND_EXECUTE the node's vertices are lit with the new material.
  if (L.executeToo()) {
    ListInternalScope now(L);
    c.owner->Materialfv(face, pname, params);
  }
  // A value equal to the one compiled last for every attribute it sets is dropped.
  unsigned bits = 0;
  for (int attr : {first, second}) {
    if (attr < 0) continue;
    if (front) bits |= 1u << attr;
    if (back) bits |= 1u << (attr + 1);
  }
  const float v4[4] = {params[0], args > 1 ? params[1] : 0.0f, args > 1 ? params[2] : 0.0f, args > 3 ? params[3] : 1.0f};
  for (int i = 0; i < kMaterialAttribs; ++i)
    if (bits & (1u << i)) listSeen(c, kAttribMaterial0 << i, v4);
  for (int i = 0; i < 12; ++i) {
    if (!(bits & (1u << i))) continue;
    if (L.materialSize[i] == args && std::equal(params, params + args, L.material[i])) {
      bits &= ~(1u << i);
    } else {
      L.materialSize[i] = args;
      std::copy(params, params + args, L.material[i]);
    }
  }
  if (bits) {
    std::array<float, 4> a{};
    std::copy(params, params + args, a.begin());
    ListCompiler::record(c, [=](Context& x) { x.Materialfv(face, pname, a.data()); });
  }
  return false;
}

void listShadeModel(ContextImpl& c, GLenum mode) {
  ListState& L = c.lists;
  if (listInsideBeginEnd(c)) return compileError(c, GL_INVALID_OPERATION);  // ASSERT_OUTSIDE_SAVE_BEGIN_END
  // As save_Materialfv: run first, so the open node is drawn in the new mode. A mode equal to the
  // one compiled last is not compiled, and ends no node (the next primitive may join it).
  if (L.executeToo()) {
    ListInternalScope now(L);
    c.owner->ShadeModel(mode);
  }
  if (L.shadeModel == mode) return;
  L.shadeModel = mode;
  ListCompiler::record(c, [mode](Context& x) { x.ShadeModel(mode); });
}

bool ListNames::contains(GLuint n) const {
  auto it = ranges_.upper_bound(n);
  if (it == ranges_.begin()) return false;
  --it;
  return n < it->second;
}

void ListNames::erase(uint64_t first, uint64_t end) {
  auto it = ranges_.upper_bound(first);
  if (it != ranges_.begin()) --it;
  while (it != ranges_.end() && it->first < end) {
    const uint64_t a = it->first, b = it->second;
    if (b <= first) {
      ++it;
      continue;
    }
    it = ranges_.erase(it);
    if (a < first) ranges_[a] = first;
    if (b > end) {
      ranges_[end] = b;
      break;
    }
  }
}

void ListNames::insert(uint64_t first, uint64_t end) {
  erase(first, end);
  auto it = ranges_.emplace(first, end).first;
  auto next = std::next(it);
  if (next != ranges_.end() && next->first == end) {
    it->second = next->second;
    ranges_.erase(next);
  }
  if (it != ranges_.begin()) {
    auto prev = std::prev(it);
    if (prev->second == first) {
      prev->second = it->second;
      ranges_.erase(it);
    }
  }
}

GLuint ListNames::firstFree(uint64_t count) const {
  constexpr uint64_t kLast = ~GLuint(0) - 1;  // the largest name _mesa_HashFindFreeKeyBlock tries
  uint64_t candidate = 1;
  for (const auto& [a, b] : ranges_) {
    if (a >= candidate + count) break;
    candidate = std::max(candidate, b);
  }
  return candidate + count - 1 <= kLast ? static_cast<GLuint>(candidate) : 0;
}

// --- The list entry points (dlist.c) ---

namespace {

void forgetCompiledState(ListState& L) {
  // invalidate_saved_current_state: after glCallList the compiler knows nothing of the state.
  std::fill(std::begin(L.materialSize), std::end(L.materialSize), 0);
  L.shadeModel = 0;
  L.known = 0;
}

// dlist_fallback: glCallList or glEndList inside a glBegin/glEnd being compiled cuts the primitive
// open, and the list is then replayed in immediate mode.
void cutOpenPrimitive(ContextImpl& c) {
  ListState& L = c.lists;
  if (L.savePrim != ListState::SavePrim::Inside) return;
  ListPrim& p = L.node->prims.back();
  p.count = static_cast<uint32_t>(L.node->vertices.size()) - p.start;
  p.end = false;
  L.node->loopback = true;
  L.useLoopback = true;
  L.savePrim = ListState::SavePrim::Outside;
}

}  // namespace

void Context::exec_NewList(GLuint name, GLenum mode) {
  ContextImpl& c = *impl_;
  ListState& L = c.lists;
  if (L.compiling()) return c.setError(GL_INVALID_OPERATION);  // save_NewList, whatever the arguments
  c.flushCurrent();  // _mesa_NewList: FLUSH_CURRENT, before the begin/end check
  GLFF_OUTSIDE_BEGIN_END(c);
  if (name == 0) return c.setError(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c.setError(GL_INVALID_ENUM);
  L.name = name;
  L.mode = mode;
  L.building = std::make_shared<DisplayList>();
  L.savePrim = ListState::SavePrim::Outside;
  L.node.reset();
  L.vtx = ListVertex{};
  L.useLoopback = false;
  forgetCompiledState(L);
}

void Context::exec_EndList() {
  ContextImpl& c = *impl_;
  ListState& L = c.lists;
  if (!L.compiling()) return c.setError(GL_INVALID_OPERATION);
  if (L.executeToo() && L.savePrim == ListState::SavePrim::Inside) c.setError(GL_INVALID_OPERATION);
  cutOpenPrimitive(c);
  L.savePrim = ListState::SavePrim::Outside;
  ListCompiler::closeNode(c);
  c.flushVertices();
  // replace_op_vertex_list_recursively: one node that needs immediate-mode replay makes them all.
  if (L.useLoopback)
    for (auto& node : L.building->nodes) node->loopback = true;
  L.lists[L.name] = std::move(L.building);
  L.names.insert(L.name, uint64_t(L.name) + 1);
  L.maxKey = std::max(L.maxKey, L.name);
  L.name = 0;
  L.mode = 0;
  L.building.reset();
  L.node.reset();
}

void Context::exec_CallList(GLuint list) {
  ContextImpl& c = *impl_;
  ListState& L = c.lists;
  if (listRecording(c)) {
    cutOpenPrimitive(c);
    ListCompiler::record(c, [list](Context& x) { ListCompiler::nested(x, [&] { ListCompiler::execute(x, list); }); });
    forgetCompiledState(L);
    L.savePrim = ListState::SavePrim::Unknown;
    if (!L.executeToo()) return;
  }
  c.flushCurrent();
  if (list == 0) return c.setError(GL_INVALID_VALUE);
  ListCompiler::execute(*this, list);  // level 1 (callDepth starts there): a list calling itself runs 64 times
}

namespace {

int callListsTypeSize(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
  }
}

// The i-th name of glCallLists' array, before glListBase is added.
int64_t callListsName(GLenum type, const void* lists, GLsizei i) {
  const auto* ub = static_cast<const GLubyte*>(lists);
  auto load = [&](auto tag) {
    decltype(tag) v;
    std::memcpy(&v, ub + sizeof v * static_cast<size_t>(i), sizeof v);
    return v;
  };
  switch (type) {
    case GL_BYTE: return load(GLbyte{});
    case GL_UNSIGNED_BYTE: return ub[i];
    case GL_SHORT: return load(GLshort{});
    case GL_UNSIGNED_SHORT: return load(GLushort{});
    case GL_INT: return load(GLint{});
    case GL_UNSIGNED_INT: return load(GLuint{});
    case GL_FLOAT: {
      // Mesa's (int) cast: x86's cvttss2si truncates, and gives INT_MIN for NaN or out of range.
      const float f = load(GLfloat{});
      return f > -2147483648.0f && f < 2147483648.0f ? static_cast<int>(f) : INT32_MIN;
    }
    // Byte offsets in size_t: n can pass 2^29 names.
    case GL_2_BYTES: return ub[2 * size_t(i)] * 256 + ub[2 * size_t(i) + 1];
    case GL_3_BYTES: return ub[3 * size_t(i)] * 65536 + ub[3 * size_t(i) + 1] * 256 + ub[3 * size_t(i) + 2];
    default: {
      const size_t k = 4 * size_t(i);
      return int64_t(ub[k]) * 16777216 + ub[k + 1] * 65536 + ub[k + 2] * 256 + ub[k + 3];
    }
  }
}

}  // namespace

void Context::exec_CallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  ContextImpl& c = *impl_;
  ListState& L = c.lists;
  if (listRecording(c)) {
    cutOpenPrimitive(c);
    // save_CallLists copies the names when the count and the type make sense.
    std::shared_ptr<std::vector<uint8_t>> copy;
    const int size = callListsTypeSize(type);
    if (n > 0 && size > 0 && lists) {
      const auto* p = static_cast<const uint8_t*>(lists);
      copy = std::make_shared<std::vector<uint8_t>>(p, p + static_cast<size_t>(n) * size);
    }
    ListCompiler::record(c, [n, type, copy](Context& x) {
      ListCompiler::nested(x, [&] { x.CallLists(n, type, copy ? copy->data() : nullptr); });
    });
    forgetCompiledState(L);
    L.savePrim = ListState::SavePrim::Unknown;
    if (!L.executeToo()) return;
  }
  if (type < GL_BYTE || type > GL_4_BYTES) return c.setError(GL_INVALID_ENUM);
  if (n < 0) return c.setError(GL_INVALID_VALUE);
  if (n == 0 || !lists) return;
  const GLuint base = L.base;  // read once: a list that calls glListBase does not move the rest
  for (GLsizei i = 0; i < n; ++i)
    ListCompiler::execute(*this, static_cast<GLuint>(base + callListsName(type, lists, i)));
}

GLuint Context::exec_GenLists(GLsizei range) {
  ContextImpl& c = *impl_;
  c.flushVertices();
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return 0;
  }
  if (range < 0) {
    c.setError(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  ListState& L = c.lists;
  // _mesa_HashFindFreeKeyBlock: above the largest name used so far, else the first free block.
  constexpr GLuint kMaxName = ~GLuint(0) - 1;
  const GLuint base = kMaxName - static_cast<GLuint>(range) > L.maxKey ? L.maxKey + 1 : L.names.firstFree(range);
  if (!base) return 0;
  L.names.insert(base, uint64_t(base) + static_cast<uint64_t>(range));  // reserved (empty lists in Mesa)
  L.maxKey = std::max(L.maxKey, base + static_cast<GLuint>(range) - 1);
  return base;
}

void Context::exec_DeleteLists(GLuint list, GLsizei range) {
  ContextImpl& c = *impl_;
  c.flushVertices();
  GLFF_OUTSIDE_BEGIN_END(c);
  if (range < 0) return c.setError(GL_INVALID_VALUE);
  auto& lists = c.lists.lists;
  const uint64_t end = uint64_t(list) + static_cast<uint64_t>(range);
  c.lists.names.erase(list, end);
  if (static_cast<uint64_t>(range) <= lists.size()) {
    for (uint64_t i = list; i < end; ++i) lists.erase(static_cast<GLuint>(i));
  } else {
    std::erase_if(lists, [&](const auto& kv) { return kv.first >= list && kv.first < end; });
  }
}

GLboolean Context::exec_IsList(GLuint list) {
  ContextImpl& c = *impl_;
  c.flushVertices();
  if (c.insideBeginEnd) {
    c.setError(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  return c.lists.names.contains(list) ? GL_TRUE : GL_FALSE;
}

void Context::exec_ListBase(GLuint base) {
  ContextImpl& c = *impl_;
  c.flushVertices();
  GLFF_OUTSIDE_BEGIN_END(c);
  c.changed(GL_LIST_BIT);  // FLUSH_VERTICES(ctx, 0, GL_LIST_BIT)
  c.lists.base = base;
}

}  // namespace glff
