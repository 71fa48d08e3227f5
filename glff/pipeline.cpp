// The order of the stages. Every pixel glff writes comes from here:
//
//   validate()            validate.cpp      lighting key, light vectors, MVP, viewport
//   transformVertices()   transform.cpp     clip position, eye position, eye normal
//   lightVertices()       lighting.cpp      front/back primary/secondary colours per vertex
//   clampColors()         lighting.cpp      [0,1] clamp of every vertex colour
//   fogCoordinates()      transform.cpp     the fog coordinate (with fog on)
//   viewportAndClipMask() transform.cpp     window coordinates and clip masks
//   Assembler::draw()     below             primitives from the ten modes, provoking vertex,
//                                           the draw-pipeline decision, clipping (clip.cpp), and
//                                           the draw module's stages for unfilled polygons (cull,
//                                           twoside, polygon offset, flatshade, unfilled) and
//                                           line stipple
//   rasterTriangle()      raster.cpp        snapping, facing, culling, coverage, interpolation,
//                                           llvmpipe's own polygon offset
//   rasterPoint/Line()    raster_points_lines.cpp
//                         (run by the raster threads of raster_threads.cpp, each on its band of
//                         rows, for draws big enough; else by the Assembler itself)
//   shadeFragment()       fragment_shader.h colour sum, fog
//   writeFragment()       fragment_ops.h    alpha test, depth test, blending, colour mask, write
//
// A fragment's colour is computed in the rasterizers (interpolation of the clamped vertex colours
// that lightVertices produced, or the constant current colour), shaded by shadeFragment and
// converted in writeFragment.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "clip.h"
#include "mesa_rules.h"
#include "pipeline.h"
#include "raster.h"
#include "raster_threads.h"

namespace glff {

namespace {

// llvmpipe's draw module runs a draw in pieces (draw_pt_vsplit.c); the clipping decision is made
// per piece. A non-indexed draw of up to kVsplitMaxVertices is one piece, an indexed one of up to
// kVsplitSegment. Longer draws are cut into pieces of kVsplitMaxVertices (non-indexed) or
// kVsplitSegment (indexed) vertices, but fans, polygons and line loops always into pieces of
// kVsplitSegment (one fewer for loops, which add the closing vertex).
constexpr uint32_t kVsplitMaxVertices = 4096;
constexpr uint32_t kVsplitSegment = 1024;

// Where the Assembler's primitives go: straight to the rasterizer, or to the raster threads
// (raster_threads.h), which run them in the same order.
struct RasterSink {
  RasterThreads* threads = nullptr;
  const RasterState* states[RasterThreads::kMaxStates] = {};
  int index(const RasterState& rs) const { return &rs == states[0] ? 0 : 1; }
  void triangle(const RasterState& rs, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                const ClipVertex& provoking, bool setupFtz) {
    if (threads) threads->triangle(index(rs), a, b, c, provoking, setupFtz);
    else rasterTriangle(rs, a, b, c, provoking, setupFtz);
  }
  void line(const RasterState& rs, const ClipVertex& a, const ClipVertex& b) {
    if (threads) threads->line(index(rs), a, b);
    else rasterLine(rs, a, b);
  }
  void point(const RasterState& rs, const ClipVertex& a) {
    if (threads) threads->point(index(rs), a);
    else rasterPoint(rs, a);
  }
};

class Assembler {
 public:
  Assembler(const DerivedState& ds, const VertexBatch& in, const VertexOutputs& out, const RasterState& rs,
            uint32_t& stippleCounter, RasterThreads* threads, int set)
      : ds_(ds), in_(in), out_(out), rs_(rs), stippleCounter_(stippleCounter), rsStippled_(rs) {
    for (int i = 0; i < 3; ++i) {
      window_.scale[i] = ds.vpScale[i];
      window_.translate[i] = ds.vpTranslate[i];
    }
    rsStippled_.stippleLinesAndPoints = true;
    raster_.states[0] = &rs_;
    raster_.states[1] = &rsStippled_;
    if (threads) {
      raster_.threads = threads;
      threads->begin(raster_.states, RasterThreads::kMaxStates, &out_, set);
    }
  }
  Assembler(const Assembler&) = delete;
  Assembler& operator=(const Assembler&) = delete;

  // Hands what is still recorded to the raster threads; true when they have work left
  // (ContextImpl::syncRaster waits for it).
  bool handOverRaster() {
    if (!raster_.threads) return false;
    raster_.threads->flush();
    return true;
  }

  // llvmpipe flushes the draw module at the end of every draw call (llvmpipe_draw_vbo): state the
  // pipeline stages keep from one triangle to the next starts again.
  void flushDrawModule() {
    offsetChosen_ = false;
    vbufFlush(rs_);
    vbufReopen_ = false;
    stippleBound_ = false;
  }

  void draw(const Primitive& p) {
    // vsplit segments: the first primitive's vertex count and the increment per primitive decide
    // where a long draw is cut (u_split_prim); strips overlap by first - incr vertices.
    uint32_t first = 1, incr = 1;
    switch (p.mode) {
      case GL_POINTS: break;
      case GL_LINES: first = incr = 2; break;
      case GL_LINE_STRIP: case GL_LINE_LOOP: first = 2; incr = 1; break;
      case GL_TRIANGLES: first = incr = 3; break;
      case GL_TRIANGLE_STRIP: case GL_TRIANGLE_FAN: case GL_POLYGON: first = 3; incr = 1; break;
      case GL_QUADS: first = incr = 4; break;
      case GL_QUAD_STRIP: first = 4; incr = 2; break;
    }
    if (p.count < first) return;
    const uint32_t count = p.count - (p.count - first) % incr;  // drop an incomplete last primitive
    indexed_ = p.indexed;
    const uint32_t maxVertices = p.indexed ? kVsplitSegment : kVsplitMaxVertices;
    splitBefore_ = splitAfter_ = false;
    if (count <= maxVertices) {
      run(p.mode, p.start, count, pipelineNeeded(p.start, count));
      return;
    }
    // Long draws (draw_split_tmp.h): pieces of `seg` vertices; strips overlap by first - incr, fans
    // and polygons repeat vertex 0 in every piece, a line loop is drawn as strips of one vertex
    // fewer and the last piece closes it back to vertex 0. The pieces after the first continue the
    // primitive (DRAW_SPLIT_BEFORE), those before the last go on (DRAW_SPLIT_AFTER).
    const bool fan = p.mode == GL_TRIANGLE_FAN || p.mode == GL_POLYGON;
    const bool loop = p.mode == GL_LINE_LOOP;
    const uint32_t room = loop ? kVsplitSegment - 1 : fan ? kVsplitSegment : maxVertices;
    uint32_t seg = room - (room - first) % incr;
    // A strip piece holds an even number of triangles, so that the next starts with the same winding.
    if (p.mode == GL_TRIANGLE_STRIP && !(((seg - first) / incr) & 1)) seg -= incr;
    std::vector<uint32_t> idx;
    auto piece = [&](GLenum mode, bool before, bool after) {
      splitBefore_ = before;
      splitAfter_ = after;
      bool clipped = false;
      for (uint32_t i : idx) clipped |= out_.mask[slot(i)] != 0;
      remap_ = idx.data();
      run(mode, 0, static_cast<uint32_t>(idx.size()), clipped);
      remap_ = nullptr;
    };
    if (!fan) {
      for (uint32_t at = 0;; at += seg - (first - incr)) {
        const uint32_t len = std::min(seg, count - at);
        const bool last = at + len >= count;
        idx.clear();
        for (uint32_t i = 0; i < len; ++i) idx.push_back(p.start + at + i);
        if (loop && last && at > 0) idx.push_back(p.start);
        piece(loop ? GL_LINE_STRIP : p.mode, at > 0, !last);
        if (last) break;
      }
      return;
    }
    for (uint32_t at = 1;; at += seg - 2) {
      const uint32_t len = std::min(seg - 1, count - at);
      const bool last = at + len >= count;
      idx.assign(1, p.start);
      for (uint32_t i = 0; i < len; ++i) idx.push_back(p.start + at + i);
      piece(p.mode, at > 1, !last);
      if (last) break;
    }
  }

 private:
  const DerivedState& ds_;
  const VertexBatch& in_;
  const VertexOutputs& out_;
  const RasterState& rs_;
  RasterSink raster_;
  ClipWindow window_;
  bool indexed_ = false;
  // Vertex indices of a piece of a long draw, or null.
  const uint32_t* remap_ = nullptr;
  // Whether the piece being drawn continues a split primitive, or is continued by the next.
  bool splitBefore_ = false, splitAfter_ = false;
  // The line-stipple stage's pattern counter (draw_pipe_stipple.c), kept by the context from one
  // draw to the next as the stage keeps it: it runs on along a strip and around a polygon's edges,
  // and is reset, while the stage is in the pipeline, by the primitives that carry
  // DRAW_PIPE_RESET_STIPPLE and by every point and filled triangle that reaches the stage.
  uint32_t& stippleCounter_;
  void resetStipple() {
    if (rs_.lineStipple) stippleCounter_ = 0;
  }
  // The draw module's offset stage: what its first triangle since the last flush chose.
  bool offsetChosen_ = false;
  float offsetFactor_ = 0.0f, offsetUnits_ = 0.0f;
  // Polygon stipple and unfilled polygons: draw_pipe_pstipple.c binds its stipple shader at a draw's
  // first filled triangle and restores the user's at the flush, and llvmpipe sets up what the vbuf
  // stage buffered when that stage flushes (draw_pipe_vbuf.c), with the shader bound then. So the
  // unfilled edges or vertices still in that buffer when the triangle comes are stippled too, and
  // every one after it; until it comes they wait in unfilled_, as they wait in the vbuf stage.
  RasterState rsStippled_;
  bool stippleBound_ = false;
  struct UnfilledPrim {
    bool line;
    ClipVertex a, b;
  };
  std::vector<UnfilledPrim> unfilled_;
  // The vbuf stage's buffer while lines and points wait: it flushes at a change between lines and
  // points (vbuf_first_line, vbuf_first_point), and when a primitive would overflow it (check_space:
  // 2 vertices and 2 indices for a line, 1 for a point, against vbufMaxVertices and
  // LP_MAX_VBUF_INDEXES); after such a flush the next primitive flushes again, because the flush
  // resets the stage's entry points to the first_* ones. A vertex takes a slot once per buffer: the
  // same id (ClipVertex::id) is the same vertex_header.
  static constexpr int kVbufMaxIndices = 1020;  // LP_MAX_VBUF_INDEXES (lp_setup_vbuf.c)
  int vbufVertices_ = 0, vbufIndices_ = 0;
  bool vbufReopen_ = false;
  std::vector<uint64_t> vbufEmitted_;
  // Vertex ids: the run's serial and the vertex's slot in the run (its element's slot in vsplit's
  // vertex cache for indexed draws), or a new id for each copy a stage makes (dup_vert).
  uint64_t runSerial_ = 0, copySerial_ = 0;
  std::vector<uint32_t> cacheSlot_;  // per batch vertex of the current indexed run
  uint64_t newVertexId() { return (1ull << 63) | copySerial_++; }
  uint64_t vertexId(uint32_t i) const {
    return (runSerial_ << 32) | (indexed_ && !cacheSlot_.empty() ? cacheSlot_[i] : i);
  }

  void rasterUnfilled(const RasterState& rs, const UnfilledPrim& u) {
    if (u.line) raster_.line(rs, u.a, u.b);
    else raster_.point(rs, u.a);
  }
  void flushUnfilled(const RasterState& rs) {
    for (const UnfilledPrim& u : unfilled_) rasterUnfilled(rs, u);
    unfilled_.clear();
  }
  void vbufFlush(const RasterState& rs) {
    flushUnfilled(rs);
    vbufVertices_ = vbufIndices_ = 0;
    vbufEmitted_.clear();  // draw_reset_vertex_ids
  }
  void vbufEmit(const ClipVertex& v) {
    if (std::find(vbufEmitted_.begin(), vbufEmitted_.end(), v.id) != vbufEmitted_.end()) return;
    vbufEmitted_.push_back(v.id);
    ++vbufVertices_;
  }
  void emitUnfilled(bool line, const ClipVertex& a, const ClipVertex& b) {
    const UnfilledPrim u{line, a, b};
    if (!rs_.polyStipple || stippleBound_) return rasterUnfilled(stippleBound_ ? rsStippled_ : rs_, u);
    if (vbufReopen_ || (!unfilled_.empty() && unfilled_.back().line != line)) vbufFlush(rs_);
    vbufReopen_ = false;
    const int nr = line ? 2 : 1;
    if (vbufVertices_ + nr > rs_.vbufMaxVertices || vbufIndices_ + nr > kVbufMaxIndices) {
      vbufFlush(rs_);
      vbufReopen_ = true;
    }
    vbufIndices_ += nr;
    vbufEmit(a);
    if (line) vbufEmit(b);
    unfilled_.push_back(u);
  }
  // A filled triangle reaches the pstipple stage.
  void bindStipple() {
    if (!rs_.polyStipple || stippleBound_) return;
    stippleBound_ = true;
    vbufFlush(rsStippled_);
    vbufReopen_ = false;
  }

  // The vertex each element of an indexed run becomes (draw_pt_vsplit_tmp.h). A whole primitive
  // of at most a segment whose elements span no more values than it has elements is fetched
  // directly (vsplit_primitive): one vertex per element value. Otherwise vsplit's cache
  // (vsplit_add_cache) maps elements to vertices through 256 direct-mapped entries, so an element
  // shares the earlier vertex only while no other element has displaced it.
  void fillCacheSlots(uint32_t b, uint32_t n) {
    cacheSlot_.assign(in_.streamSize(), 0);
    uint32_t lo = ~0u, hi = 0;
    for (uint32_t k = 0; k < n; ++k) {
      lo = std::min(lo, in_.element[index(b, k)]);
      hi = std::max(hi, in_.element[index(b, k)]);
    }
    if (!remap_ && n <= kVsplitSegment && hi - lo <= n - 1) {
      for (uint32_t k = 0; k < n; ++k) cacheSlot_[index(b, k)] = in_.element[index(b, k)] - lo;
      return;
    }
    uint32_t fetches[256], slots[256] = {}, next = 0;
    std::fill(std::begin(fetches), std::end(fetches), ~0u);
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t i = index(b, k);
      const uint32_t e = in_.element[i], h = e % 256;
      if (fetches[h] != e) {
        fetches[h] = e;
        slots[h] = next++;
      }
      cacheSlot_[i] = slots[h];
    }
  }

  uint32_t index(uint32_t base, uint32_t i) const { return remap_ ? remap_[base + i] : base + i; }
  // The batch vertex at stream position i (VertexBatch::ref).
  uint32_t slot(uint32_t i) const { return in_.ref.empty() ? i : in_.ref[i]; }

  bool pipelineNeeded(uint32_t start, uint32_t count) const {
    for (uint32_t i = start; i < start + count; ++i)
      if (out_.mask[slot(i)] != 0) return true;
    return false;
  }

  // Stream position i as a ClipVertex.
  void vertex(uint32_t i, ClipVertex& v) const {
    v.id = vertexId(i);
    i = slot(i);
    loadClipVertex(out_, i, v);
    v.edgeflag = in_.edge[i];
  }

  // One primitive run: the direct path (lp_setup_vbuf.c) or the draw pipeline
  // (draw_decompose_tmp.h), which decompose quads differently.
  void run(GLenum mode, uint32_t b, uint32_t n, bool pipeline) {
    // Unfilled polygons, polygon stipple, and offset or two-sided colour done by the draw module send
    // every triangle through the draw pipeline (draw_need_pipeline).
    if (mode >= GL_TRIANGLES) pipeline |= rs_.trianglePipeline;
    // Each run is a new vertex buffer of the draw module; only the vbuf model reads the ids.
    ++runSerial_;
    cacheSlot_.clear();
    if (rs_.polyStipple && rs_.unfilled && !stippleBound_ && indexed_ && in_.element.size() == in_.streamSize())
      fillCacheSlots(b, n);
    // Edge flags of each decomposed triangle (bit i: edge v_i -> v_i+1 is a polygon edge), as
    // draw_decompose_tmp.h sets them; only unfilled polygons read them.
    // Which of them reset the line-stipple counter: every triangle of the three triangle modes, the
    // first of each quad, the first of each polygon piece.
    constexpr unsigned kE0 = 1, kE1 = 2, kE2 = 4;
    auto tri = [&](uint32_t i0, uint32_t i1, uint32_t i2, unsigned edges = 7u, bool reset = true) {
      triangle(index(b, i0), index(b, i1), index(b, i2), pipeline, edges, reset);
    };
    switch (mode) {
      case GL_TRIANGLES:
        for (uint32_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2);
        break;
      case GL_TRIANGLE_STRIP:
        for (uint32_t i = 2; i < n; ++i) tri(i + (i & 1) - 2, i - (i & 1) - 1, i);
        break;
      case GL_TRIANGLE_FAN:
        for (uint32_t i = 2; i < n; ++i) tri(0, i - 1, i);
        break;
      case GL_POLYGON:
        // The edges back to vertex 0 are the polygon's only at its true start and end.
        for (uint32_t i = 2; i < n; ++i)
          tri(i - 1, i, 0, kE0 | (i == 2 && !splitBefore_ ? kE2 : 0) | (i == n - 1 && !splitAfter_ ? kE1 : 0), i == 2);
        break;
      case GL_QUADS:
        for (uint32_t i = 0; i + 3 < n; i += 4) {
          if (pipeline || (ds_.flat && !rs_.constantColor) || indexed_) {
            tri(i, i + 1, i + 3, kE0 | kE2);
            tri(i + 1, i + 2, i + 3, kE0 | kE1, false);
          } else {
            // rect(v0,v1,v2,v0,v2,v3): the diagonal 0-2 of non-indexed smooth unclipped draws.
            tri(i, i + 1, i + 2);
            tri(i, i + 2, i + 3);
          }
        }
        break;
      case GL_QUAD_STRIP:
        for (uint32_t i = 0; i + 3 < n; i += 2) {
          if (pipeline) {
            tri(i + 2, i, i + 3, kE0 | kE2);
            tri(i, i + 1, i + 3, kE0 | kE1, false);
          } else {
            tri(i, i + 1, i + 3);
            tri(i + 2, i, i + 3);
          }
        }
        break;
      case GL_POINTS:
        for (uint32_t i = 0; i < n; ++i) point(index(b, i), pipeline);
        break;
      // Line stipple sends every line through the draw pipeline. Each separate line resets the
      // stipple counter, a strip or loop only at its first line (not in a continuing piece).
      case GL_LINES:
        for (uint32_t i = 0; i + 1 < n; i += 2) line(index(b, i), index(b, i + 1), pipeline, true);
        break;
      case GL_LINE_STRIP:
      case GL_LINE_LOOP:
        for (uint32_t i = 1; i < n; ++i) line(index(b, i - 1), index(b, i), pipeline, i == 1 && !splitBefore_);
        if (mode == GL_LINE_LOOP && n >= 2) line(index(b, n - 1), index(b, 0), pipeline, false);
        break;
    }
  }

  void triangle(uint32_t i0, uint32_t i1, uint32_t i2, bool pipeline, unsigned edges, bool reset) {
    if (!pipeline) {
      // llvmpipe's own setup of the vertices as they are: the raster threads read them in place,
      // or they are loaded with only what setup reads.
      if (raster_.threads) return raster_.threads->batchTriangle(0, slot(i0), slot(i1), slot(i2));
      const unsigned slots = rasterColorSlots(rs_);
      ClipVertex v[3];
      loadRasterVertex(out_, slot(i0), slots, v[0]);
      loadRasterVertex(out_, slot(i1), slots, v[1]);
      loadRasterVertex(out_, slot(i2), slots, v[2]);
      rasterTriangle(rs_, v[0], v[1], v[2], v[2], /*setupFtz=*/true);
      return;
    }
    ClipVertex v[3];
    vertex(i0, v[0]);
    vertex(i1, v[1]);
    vertex(i2, v[2]);
    const uint32_t orMask = v[0].mask | v[1].mask | v[2].mask;
    if (v[0].mask & v[1].mask & v[2].mask) return;  // wholly outside one plane
    if (orMask == 0) {
      pipelineTriangle(v[0], v[1], v[2], v[2], edges, reset);
      return;
    }
    ClipVertex poly[kMaxClipVertices];
    uint8_t polyEdges[kMaxClipVertices];
    const int n = clipTriangle(v[0], v[1], v[2], orMask, window_, poly, edges, polyEdges);
    for (int i = 0; i < n; ++i)
      if (poly[i].id == kNewClipVertex) poly[i].id = newVertexId();
    // The clipped polygon is emitted as a fan whose last vertex is poly[0]; flat shading copies
    // the original provoking vertex's colours to it. Fan triangle i keeps the polygon edge
    // poly[i-1] -> poly[i]; only the first has poly[0] -> poly[1], only the last poly[n-1] -> poly[0].
    // The first resets the line-stipple counter, whatever the triangle's own flag (emit_poly).
    for (int i = 2; i < n; ++i) {
      const unsigned e = (polyEdges[i - 1] ? 1u : 0u) | (i == n - 1 && polyEdges[n - 1] ? 2u : 0u) |
                         (i == 2 && polyEdges[0] ? 4u : 0u);
      pipelineTriangle(poly[i - 1], poly[i], poly[0], v[2], e, i == 2);
    }
  }

  // A triangle leaving the draw pipeline: its cull stage (float determinant) runs before
  // llvmpipe's own fixed-point cull (draw_pipe_cull.c); unfilled polygons then go through the
  // twoside, flatshade and unfilled stages (draw_pipe_twoside.c, _flatshade.c, _unfilled.c).
  void pipelineTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ClipVertex& prov,
                        unsigned edges, bool reset) {
    const float ex = a.win[0] - c.win[0], ey = a.win[1] - c.win[1];
    const float fx = b.win[0] - c.win[0], fy = b.win[1] - c.win[1];
    const float det = ex * fy - ey * fx;
    if (rs_.cullEnabled) {
      const unsigned cullBits = rs_.cullFace == GL_FRONT ? 1u : rs_.cullFace == GL_BACK ? 2u : 3u;
      if (det != 0.0f) {
        const bool ccw = det < 0.0f;
        const unsigned face = ccw == rs_.frontCcw ? 1u : 2u;
        if (face & cullBits) return;
      } else if (cullBits & 2u) {
        return;  // zero area counts as back-facing
      }
    }
    if (!rs_.drawStages) {
      raster_.triangle(rs_, a, b, c, prov, /*setupFtz=*/false);
      return;
    }
    drawStagesTriangle(a, b, c, prov, edges, det, reset);
  }

  // The draw module's stages after the cull stage, on copies of the vertices: twoside, offset,
  // flatshade, unfilled (draw_pipe_validate.c validate_pipeline builds them in this order).
  void drawStagesTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ClipVertex& prov,
                          unsigned edges, float det, bool reset) {
    ClipVertex v[3] = {a, b, c};
    ClipVertex p = prov;
    // twoside: back-facing by the float determinant (det * sign < 0, sign -1 for CCW fronts;
    // zero counts as front), the back colours replace the front ones.
    // Each stage that changes a vertex works on a copy (dup_vert), a new vertex for the vbuf stage.
    if (rs_.drawTwoSide && det * (rs_.frontCcw ? -1.0f : 1.0f) < 0.0f) {
      for (ClipVertex* x : {&v[0], &v[1], &v[2], &p}) {
        std::memcpy(x->color[kFrontPrimary], x->color[kBackPrimary], sizeof x->color[0]);
        std::memcpy(x->color[kFrontSecondary], x->color[kBackSecondary], sizeof x->color[0]);
      }
      for (ClipVertex& x : v) x.id = newVertexId();
    }
    // offset (draw_pipe_offset.c): its first triangle after a flush picks the factor and units for
    // all that follow, by that triangle's polygon mode and the enable for it, zero when off; every
    // triangle then has its z moved by the offset and saturated, even by a zero offset.
    if (rs_.drawOffset) {
      if (!offsetChosen_) {
        const bool ccw = det < 0.0f;
        const GLenum mode = rs_.modeFront != rs_.modeBack && ccw != rs_.frontCcw ? rs_.modeBack : rs_.modeFront;
        const bool on = mode == GL_FILL ? rs_.offsetFill : mode == GL_LINE ? rs_.offsetLine : rs_.offsetPoint;
        offsetFactor_ = on ? rs_.offsetFactor : 0.0f;
        offsetUnits_ = on ? rs_.offsetUnits : 0.0f;
        offsetChosen_ = true;
      }
      const float z = mesa::drawDepthOffset(a.win, b.win, c.win, det, offsetFactor_, offsetUnits_);
      for (ClipVertex& x : v) {
        x.win[2] = mesa::saturate(x.win[2] + z);
        x.id = newVertexId();
      }
    }
    // flatshade: every vertex takes the provoking vertex's colours (after twoside). The stage runs
    // whenever it is in the pipeline, smooth shading too, and copies the two vertices that are not
    // the provoking one (flatshade_tri_2).
    if (rs_.drawFlatshade) {
      if (rs_.flat)
        for (ClipVertex& x : v) std::memcpy(x.color, p.color, sizeof x.color);
      v[0].id = newVertexId();
      v[1].id = newVertexId();
    }
    if (!rs_.unfilled) {
      bindStipple();
      resetStipple();  // stipple_reset_tri
      raster_.triangle(rs_, v[0], v[1], v[2], p, /*setupFtz=*/false);
      return;
    }
    // unfilled: det < 0 is counter-clockwise; zero area takes the back face's mode.
    const bool front = det != 0.0f && ((det < 0.0f) == rs_.frontCcw);
    const GLenum mode = front ? rs_.modeFront : rs_.modeBack;
    if (mode == GL_FILL) {
      bindStipple();
      resetStipple();
      raster_.triangle(rs_, v[0], v[1], v[2], v[2], /*setupFtz=*/false);
    } else if (mode == GL_LINE) {
      // Each edge needs its polygon-edge flag and its start vertex's edge flag; the order and
      // direction (2->0, 0->1, 1->2) decide the diamond rule, the interpolation base and where the
      // stipple pattern runs from.
      if (reset) resetStipple();
      auto edge = [&](const ClipVertex& from, const ClipVertex& to) {
        if (!rs_.lineStipple) return emitUnfilled(true, from, to);
        stippleLine(from, to, [&](const ClipVertex& s, const ClipVertex& e) { emitUnfilled(true, s, e); });
      };
      if ((edges & 4) && v[2].edgeflag) edge(v[2], v[0]);
      if ((edges & 1) && v[0].edgeflag) edge(v[0], v[1]);
      if ((edges & 2) && v[1].edgeflag) edge(v[1], v[2]);
    } else {
      auto vertexPoint = [&](const ClipVertex& x) {
        resetStipple();  // stipple_reset_point
        emitUnfilled(false, x, x);
      };
      if ((edges & 1) && v[0].edgeflag) vertexPoint(v[0]);
      if ((edges & 2) && v[1].edgeflag) vertexPoint(v[1]);
      if ((edges & 4) && v[2].edgeflag) vertexPoint(v[2]);
    }
  }

  // The line-stipple stage (draw_pipe_stipple.c stipple_line): the line's length in pixels is its
  // larger window extent, max(|dx|, |dy|) (its Euclidean length for smooth lines); pixel i along it is on when bit ((counter + i) / factor)
  // mod 16 of the pattern is set. Each run of on pixels is emitted as a line from t0 to t1 of the
  // way, its vertices interpolated linearly in window space (screen_interp: position with 1/w,
  // colours, texture coordinates and fog coordinate alike); the counter then moves on by the length rounded up.
  template <class Emit>
  void stippleLine(const ClipVertex& a, const ClipVertex& b, Emit emit) {
    const float x0 = a.win[0], x1 = b.win[0], y0 = a.win[1], y1 = b.win[1];
    float length;
    if (rs_.lineRectangular) {
      const float dx = x1 - x0, dy = y1 - y0;
      length = std::sqrt(dx * dx + dy * dy);
    } else {
      const float dx = x0 > x1 ? x0 - x1 : x1 - x0;
      const float dy = y0 > y1 ? y0 - y1 : y1 - y0;
      length = dx > dy ? dx : dy;  // MAX2: a NaN dx gives dy
    }
    // ceilf converted to int; beyond int's range x86's conversion gives INT_MIN, which draws
    // nothing and moves the counter by 2^31 (window coordinates this long cannot come from a
    // clipped line inside a viewport, but a line inside the guard band can be long).
    int intLength = 0;
    if (std::isfinite(length)) {
      const float up = std::ceil(length);
      intLength = up < 2147483648.0f ? static_cast<int>(up) : INT32_MIN;
    }
    auto segment = [&](float t0, float t1) {
      ClipVertex s = a, e = b;  // emit_segment: a copy (dup_vert) for an end that moved
      if (t0 > 0.0f) {
        screenInterp(s, t0, a, b);
        s.id = newVertexId();
      }
      if (t1 < 1.0f) {
        screenInterp(e, t1, a, b);
        e.id = newVertexId();
      }
      emit(s, e);
    };
    const unsigned factor = rs_.lineStippleFactor;
    const unsigned pattern = rs_.lineStipplePattern;
    float start = 0.0f;
    bool state = false;
    for (int i = 0; i < intLength; ++i) {
      const bool on = (pattern >> (((stippleCounter_ + static_cast<uint32_t>(i)) / factor) & 0xfu)) & 1u;
      if (on == state) continue;
      if (state) segment(start / length, static_cast<float>(i) / length);
      else start = static_cast<float>(i);
      state = on;
    }
    if (state && start < length) segment(start / length, 1.0f);
    stippleCounter_ += static_cast<uint32_t>(intLength);
  }

  static void screenInterp(ClipVertex& out, float t, const ClipVertex& a, const ClipVertex& b) {
    auto mix = [t](float u, float v) { return u + t * (v - u); };
    for (int i = 0; i < 4; ++i) out.win[i] = mix(a.win[i], b.win[i]);
    for (int s = 0; s < 4; ++s)
      for (int c = 0; c < 4; ++c) out.color[s][c] = mix(a.color[s][c], b.color[s][c]);
    for (int c = 0; c < 4; ++c) out.tex[c] = mix(a.tex[c], b.tex[c]);
    out.fog = mix(a.fog, b.fog);
  }

  void point(uint32_t i, bool pipeline) {
    if (out_.mask[slot(i)] != 0) return;  // clip_point drops any point whose own vertex is outside
    if (pipeline) resetStipple();   // stipple_reset_point: the unfilled edges of a later draw see it
    ClipVertex v;
    vertex(i, v);
    raster_.point(rs_, v);
  }

  void line(uint32_t i0, uint32_t i1, bool pipeline, bool reset) {
    ClipVertex v[2];
    vertex(i0, v[0]);
    vertex(i1, v[1]);
    if (v[0].mask & v[1].mask) return;
    if (pipeline && (v[0].mask | v[1].mask)) {
      float provoking[4][4];
      std::memcpy(provoking, v[1].color, sizeof provoking);
      if (!clipLine(v[0], v[1], v[0].mask | v[1].mask, window_)) return;
      // Flat lines keep the provoking (second) endpoint's colour even when it was clipped.
      if (ds_.flat) std::memcpy(v[1].color, provoking, sizeof provoking);
    }
    if (!rs_.lineStipple) return raster_.line(rs_, v[0], v[1]);
    // The flatshade stage before the stipple stage gives both ends the provoking colours, so that
    // every piece is drawn in them.
    if (ds_.flat) std::memcpy(v[0].color, v[1].color, sizeof v[0].color);
    if (reset) stippleCounter_ = 0;
    stippleLine(v[0], v[1], [&](const ClipVertex& s, const ClipVertex& e) { raster_.line(rs_, s, e); });
  }
};

}  // namespace

void loadClipVertex(const VertexOutputs& out, uint32_t i, ClipVertex& v) {
  for (int c = 0; c < 4; ++c) {
    v.clip[c] = out.clip[c][i];
    v.win[c] = out.win[c][i];
  }
  for (int s = 0; s < 4; ++s)
    for (int c = 0; c < 4; ++c) v.color[s][c] = out.color[s][c].empty() ? 0.0f : out.color[s][c][i];
  v.fog = out.fog.empty() ? 0.0f : out.fog[i];
  for (int c = 0; c < 4; ++c) v.tex[c] = out.tex[c].empty() ? 0.0f : out.tex[c][i];
  v.mask = out.mask[i];
}

void loadRasterVertex(const VertexOutputs& out, uint32_t i, unsigned slots, ClipVertex& v) {
  for (int c = 0; c < 4; ++c) v.win[c] = out.win[c][i];
  for (int s = 0; s < 4; ++s)
    if (slots & (1u << s))
      for (int c = 0; c < 4; ++c) v.color[s][c] = out.color[s][c][i];
  v.fog = out.fog.empty() ? 0.0f : out.fog[i];
  if (!out.tex[0].empty())
    for (int c = 0; c < 4; ++c) v.tex[c] = out.tex[c][i];
}

void drawBatch(ContextImpl& ctx) {
  VertexBatch& batch = ctx.batch;
  // Nothing to draw: no primitive, no vertex (glBegin/glEnd around nothing), or no pixels.
  if (batch.prims.empty() || batch.size() == 0 || ctx.fb.width == 0) {
    batch.clear();
    return;
  }
  DerivedState ds;
  validate(ctx, ds);  // C-side state math runs in the caller's floating-point mode, as Mesa's does

  // Big enough draws go to the raster threads; the image is the same either way. Two threaded
  // draws can be in flight: this one's vertex stage writes one of two sets of vertex outputs
  // while the threads still rasterize the previous draw from the other, once the draw before
  // that, which used this set, is done. A draw on this thread first waits for all of them.
  RasterThreads* threads = nullptr;
  if (rasterThreadCount() > 1 && batch.streamSize() >= rasterThreadMinVertices()) {
    if (!ctx.rasterThreads) ctx.rasterThreads = std::make_shared<RasterThreads>(rasterThreadCount());
    threads = ctx.rasterThreads.get();
  }
  int set = 0;
  if (threads) {
    set = ctx.outputsSet ^= 1;
    threads->waitForSet(set);
  } else if (ctx.rasterPending) {
    ctx.syncRaster();
  }
  mesa::DenormalMode restore;
  mesa::DenormalMode::set(true);  // draw_vbo: FTZ and DAZ for the vertex stages and the clipper
  if (!ctx.vertexOutputs[set]) ctx.vertexOutputs[set] = std::make_shared<VertexOutputs>();
  VertexOutputs& out = *ctx.vertexOutputs[set];
  const size_t n = batch.size();
  out.resize(n, ds.key.enabled, ds.fogSource != FogSource::None, ds.texture.enabled);
  transformVertices(ds, batch, out);
  if (ds.key.enabled) {
    lightVertices(ds, batch, out);
  } else {
    // Lighting off: the vertex colours pass through.
    std::memcpy(out.color[kFrontPrimary][0].data(), batch.r.data(), n * sizeof(float));
    std::memcpy(out.color[kFrontPrimary][1].data(), batch.g.data(), n * sizeof(float));
    std::memcpy(out.color[kFrontPrimary][2].data(), batch.b.data(), n * sizeof(float));
    std::memcpy(out.color[kFrontPrimary][3].data(), batch.a.data(), n * sizeof(float));
  }
  clampColors(ds, out, n);
  if (ctx.onVertices) ctx.onVertices(ctx, batch, out);
  if (ds.fogSource != FogSource::None) fogCoordinates(ds, batch, out);
  if (ds.texture.enabled)
    textureCoordinates(ds, batch, (ctx.perVertexAttribs & kAttribTex0) != 0, ctx.current.texCoord.data(), out);
  viewportAndClipMask(ds, out, n);

  const RasterState rs = makeRasterState(ctx, ds);
  Assembler assembler(ds, batch, out, rs, ctx.drawStippleCounter, threads, set);
  // Mesa hands consecutive primitives of one mode to llvmpipe as one multi-draw
  // (st_draw_gallium_multimode), so the draw module is flushed where the mode changes. llvmpipe
  // returns at once from a multi-draw whose first draw is empty (llvmpipe_draw_vbo: `if
  // (!draws[0].count) return`), so an empty glBegin/glEnd loses the primitives of its mode that
  // follow it in the same buffer.
  GLenum lastMode = ~0u;
  bool skipGroup = false;
  for (const Primitive& p : batch.prims) {
    if (p.mode != lastMode) {
      assembler.flushDrawModule();
      skipGroup = p.count == 0;
    }
    lastMode = p.mode;
    if (!skipGroup) assembler.draw(p);
  }
  assembler.flushDrawModule();
  ctx.rasterPending = assembler.handOverRaster();
  batch.clear();
}

}  // namespace glff

