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
//                                           twoside, polygon offset, flatshade, unfilled)
//   rasterTriangle()      raster.cpp        snapping, facing, culling, coverage, interpolation,
//                                           llvmpipe's own polygon offset
//   rasterPoint/Line()    raster_points_lines.cpp
//   shadeFragment()       fragment_shader.h colour sum, fog
//   writeFragment()       fragment_ops.h    alpha test, depth test, blending, colour mask, write
//
// A fragment's colour is computed in the rasterizers (interpolation of the clamped vertex colours
// that lightVertices produced, or the constant current colour), shaded by shadeFragment and
// converted in writeFragment.
#include <cstring>
#include <vector>

#include "clip.h"
#include "mesa_rules.h"
#include "pipeline.h"
#include "raster.h"

namespace glff {

namespace {

// llvmpipe's draw module runs a non-indexed draw in pieces of at most this many vertices
// (draw_pt_vsplit.c); the clipping decision is made per piece.
constexpr uint32_t kVsplitMaxVertices = 4096;
constexpr uint32_t kVsplitIndexedSegment = 1024;

class Assembler {
 public:
  Assembler(const DerivedState& ds, const VertexBatch& in, const VertexOutputs& out, const RasterState& rs)
      : ds_(ds), in_(in), out_(out), rs_(rs), rsStippled_(rs) {
    for (int i = 0; i < 3; ++i) {
      window_.scale[i] = ds.vpScale[i];
      window_.translate[i] = ds.vpTranslate[i];
    }
    rsStippled_.stippleLinesAndPoints = true;
  }

  // llvmpipe flushes the draw module at the end of every draw call (llvmpipe_draw_vbo): state the
  // pipeline stages keep from one triangle to the next starts again.
  void flushDrawModule() {
    offsetChosen_ = false;
    flushUnfilled(rs_);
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
    const uint32_t maxVertices = p.indexed ? kVsplitIndexedSegment : kVsplitMaxVertices;
    if (count <= maxVertices) {
      run(p.mode, p.start, count, pipelineNeeded(p.start, count));
      return;
    }
    // Long draws: pieces of `seg` vertices; strips overlap by first - incr, fans and polygons
    // repeat vertex 0 in every piece.
    const uint32_t seg = maxVertices - (maxVertices - first) % incr;
    const bool fan = p.mode == GL_TRIANGLE_FAN || p.mode == GL_POLYGON;
    if (!fan) {
      for (uint32_t at = 0;; at += seg - (first - incr)) {
        const uint32_t len = std::min(seg, count - at);
        run(p.mode, p.start + at, len, pipelineNeeded(p.start + at, len));
        if (at + len >= count) break;
      }
      return;
    }
    std::vector<uint32_t> idx;
    for (uint32_t at = 1;; at += seg - 2) {
      const uint32_t len = std::min(seg - 1, count - at);
      idx.assign(1, p.start);
      bool clipped = out_.mask[p.start] != 0;
      for (uint32_t i = 0; i < len; ++i) {
        idx.push_back(p.start + at + i);
        clipped |= out_.mask[p.start + at + i] != 0;
      }
      remap_ = idx.data();
      run(p.mode, 0, len + 1, clipped);
      remap_ = nullptr;
      if (at + len >= count) break;
    }
  }

 private:
  const DerivedState& ds_;
  const VertexBatch& in_;
  const VertexOutputs& out_;
  const RasterState& rs_;
  ClipWindow window_;
  bool indexed_ = false;
  // Vertex indices of a fan piece (vertex 0 followed by a window), or null.
  const uint32_t* remap_ = nullptr;
  // The draw module's offset stage: what its first triangle since the last flush chose.
  bool offsetChosen_ = false;
  float offsetFactor_ = 0.0f, offsetUnits_ = 0.0f;
  // Polygon stipple and unfilled polygons: draw_pipe_pstipple.c binds its stipple shader at a draw's
  // first filled triangle and restores the user's at the flush, and llvmpipe sets up what the vbuf
  // stage buffered when that stage flushes, at each change of primitive type (draw_pipe_vbuf.c),
  // with the shader bound then. So the run of unfilled edges or vertices just before that triangle
  // is stippled too, and every one after it; until it comes they wait in unfilled_.
  RasterState rsStippled_;
  bool stippleBound_ = false;
  struct UnfilledPrim {
    bool line;
    ClipVertex a, b;
  };
  std::vector<UnfilledPrim> unfilled_;

  void rasterUnfilled(const RasterState& rs, const UnfilledPrim& u) {
    if (u.line) rasterLine(rs, u.a, u.b);
    else rasterPoint(rs, u.a);
  }
  void flushUnfilled(const RasterState& rs) {
    for (const UnfilledPrim& u : unfilled_) rasterUnfilled(rs, u);
    unfilled_.clear();
  }
  void emitUnfilled(bool line, const ClipVertex& a, const ClipVertex& b) {
    const UnfilledPrim u{line, a, b};
    if (!rs_.polyStipple || stippleBound_) return rasterUnfilled(stippleBound_ ? rsStippled_ : rs_, u);
    if (!unfilled_.empty() && unfilled_.back().line != line) flushUnfilled(rs_);
    unfilled_.push_back(u);
  }
  // A filled triangle reaches the pstipple stage.
  void bindStipple() {
    if (!rs_.polyStipple || stippleBound_) return;
    stippleBound_ = true;
    flushUnfilled(rsStippled_);
  }

  uint32_t index(uint32_t base, uint32_t i) const { return remap_ ? remap_[base + i] : base + i; }

  bool pipelineNeeded(uint32_t start, uint32_t count) const {
    for (uint32_t i = start; i < start + count; ++i)
      if (out_.mask[i] != 0) return true;
    return false;
  }

  void vertex(uint32_t i, ClipVertex& v) const {
    for (int c = 0; c < 4; ++c) {
      v.clip[c] = out_.clip[c][i];
      v.win[c] = out_.win[c][i];
    }
    for (int s = 0; s < 4; ++s)
      for (int c = 0; c < 4; ++c) v.color[s][c] = out_.color[s][c].empty() ? 0.0f : out_.color[s][c][i];
    v.fog = out_.fog.empty() ? 0.0f : out_.fog[i];
    v.mask = out_.mask[i];
    v.edgeflag = in_.edge[i];
  }

  // One primitive run: the direct path (lp_setup_vbuf.c) or the draw pipeline
  // (draw_decompose_tmp.h), which decompose quads differently.
  void run(GLenum mode, uint32_t b, uint32_t n, bool pipeline) {
    // Unfilled polygons, polygon stipple, and offset or two-sided colour done by the draw module send
    // every triangle through the draw pipeline (draw_need_pipeline).
    if (mode >= GL_TRIANGLES) pipeline |= rs_.trianglePipeline;
    // Edge flags of each decomposed triangle (bit i: edge v_i -> v_i+1 is a polygon edge), as
    // draw_decompose_tmp.h sets them; only unfilled polygons read them.
    constexpr unsigned kE0 = 1, kE1 = 2, kE2 = 4;
    auto tri = [&](uint32_t i0, uint32_t i1, uint32_t i2, unsigned edges = 7u) {
      triangle(index(b, i0), index(b, i1), index(b, i2), pipeline, edges);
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
        for (uint32_t i = 2; i < n; ++i) tri(i - 1, i, 0, kE0 | (i == 2 ? kE2 : 0) | (i == n - 1 ? kE1 : 0));
        break;
      case GL_QUADS:
        for (uint32_t i = 0; i + 3 < n; i += 4) {
          if (pipeline || ds_.flat || indexed_) {
            tri(i, i + 1, i + 3, kE0 | kE2);
            tri(i + 1, i + 2, i + 3, kE0 | kE1);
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
            tri(i, i + 1, i + 3, kE0 | kE1);
          } else {
            tri(i, i + 1, i + 3);
            tri(i + 2, i, i + 3);
          }
        }
        break;
      case GL_POINTS:
        for (uint32_t i = 0; i < n; ++i) point(index(b, i));
        break;
      case GL_LINES:
        for (uint32_t i = 0; i + 1 < n; i += 2) line(index(b, i), index(b, i + 1), pipeline);
        break;
      case GL_LINE_STRIP:
      case GL_LINE_LOOP:
        for (uint32_t i = 1; i < n; ++i) line(index(b, i - 1), index(b, i), pipeline);
        if (mode == GL_LINE_LOOP && n >= 2) line(index(b, n - 1), index(b, 0), pipeline);
        break;
    }
  }

  void triangle(uint32_t i0, uint32_t i1, uint32_t i2, bool pipeline, unsigned edges) {
    ClipVertex v[3];
    vertex(i0, v[0]);
    vertex(i1, v[1]);
    vertex(i2, v[2]);
    if (!pipeline) {
      rasterTriangle(rs_, v[0], v[1], v[2], v[2], /*setupFtz=*/true);
      return;
    }
    const uint32_t orMask = v[0].mask | v[1].mask | v[2].mask;
    if (v[0].mask & v[1].mask & v[2].mask) return;  // wholly outside one plane
    if (orMask == 0) {
      pipelineTriangle(v[0], v[1], v[2], v[2], edges);
      return;
    }
    ClipVertex poly[kMaxClipVertices];
    uint8_t polyEdges[kMaxClipVertices];
    const int n = clipTriangle(v[0], v[1], v[2], orMask, window_, poly, edges, polyEdges);
    // The clipped polygon is emitted as a fan whose last vertex is poly[0]; flat shading copies
    // the original provoking vertex's colours to it. Fan triangle i keeps the polygon edge
    // poly[i-1] -> poly[i]; only the first has poly[0] -> poly[1], only the last poly[n-1] -> poly[0].
    for (int i = 2; i < n; ++i) {
      const unsigned e = (polyEdges[i - 1] ? 1u : 0u) | (i == n - 1 && polyEdges[n - 1] ? 2u : 0u) |
                         (i == 2 && polyEdges[0] ? 4u : 0u);
      pipelineTriangle(poly[i - 1], poly[i], poly[0], v[2], e);
    }
  }

  // A triangle leaving the draw pipeline: its cull stage (float determinant) runs before
  // llvmpipe's own fixed-point cull (draw_pipe_cull.c); unfilled polygons then go through the
  // twoside, flatshade and unfilled stages (draw_pipe_twoside.c, _flatshade.c, _unfilled.c).
  void pipelineTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ClipVertex& prov,
                        unsigned edges) {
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
      rasterTriangle(rs_, a, b, c, prov, /*setupFtz=*/false);
      return;
    }
    drawStagesTriangle(a, b, c, prov, edges, det);
  }

  // The draw module's stages after the cull stage, on copies of the vertices: twoside, offset,
  // flatshade, unfilled (draw_pipe_validate.c validate_pipeline builds them in this order).
  void drawStagesTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ClipVertex& prov,
                          unsigned edges, float det) {
    ClipVertex v[3] = {a, b, c};
    ClipVertex p = prov;
    // twoside: back-facing by the float determinant (det * sign < 0, sign -1 for CCW fronts;
    // zero counts as front), the back colours replace the front ones.
    if (rs_.drawTwoSide && det * (rs_.frontCcw ? -1.0f : 1.0f) < 0.0f)
      for (ClipVertex* x : {&v[0], &v[1], &v[2], &p}) {
        std::memcpy(x->color[kFrontPrimary], x->color[kBackPrimary], sizeof x->color[0]);
        std::memcpy(x->color[kFrontSecondary], x->color[kBackSecondary], sizeof x->color[0]);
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
      for (ClipVertex& x : v) x.win[2] = mesa::saturate(x.win[2] + z);
    }
    // flatshade: every vertex takes the provoking vertex's colours (after twoside).
    if (rs_.drawFlatshade && rs_.flat)
      for (ClipVertex& x : v) std::memcpy(x.color, p.color, sizeof x.color);
    if (!rs_.unfilled) {
      bindStipple();
      rasterTriangle(rs_, v[0], v[1], v[2], p, /*setupFtz=*/false);
      return;
    }
    // unfilled: det < 0 is counter-clockwise; zero area takes the back face's mode.
    const bool front = det != 0.0f && ((det < 0.0f) == rs_.frontCcw);
    const GLenum mode = front ? rs_.modeFront : rs_.modeBack;
    if (mode == GL_FILL) {
      bindStipple();
      rasterTriangle(rs_, v[0], v[1], v[2], v[2], /*setupFtz=*/false);
    } else if (mode == GL_LINE) {
      // Each edge needs its polygon-edge flag and its start vertex's edge flag; the order and
      // direction (2->0, 0->1, 1->2) decide the diamond rule and the interpolation base.
      if ((edges & 4) && v[2].edgeflag) emitUnfilled(true, v[2], v[0]);
      if ((edges & 1) && v[0].edgeflag) emitUnfilled(true, v[0], v[1]);
      if ((edges & 2) && v[1].edgeflag) emitUnfilled(true, v[1], v[2]);
    } else {
      if ((edges & 1) && v[0].edgeflag) emitUnfilled(false, v[0], v[0]);
      if ((edges & 2) && v[1].edgeflag) emitUnfilled(false, v[1], v[1]);
      if ((edges & 4) && v[2].edgeflag) emitUnfilled(false, v[2], v[2]);
    }
  }

  void point(uint32_t i) const {
    if (out_.mask[i] != 0) return;  // clip_point drops any point whose own vertex is outside
    ClipVertex v;
    vertex(i, v);
    rasterPoint(rs_, v);
  }

  void line(uint32_t i0, uint32_t i1, bool pipeline) const {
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
    rasterLine(rs_, v[0], v[1]);
  }
};

}  // namespace

void drawBatch(ContextImpl& ctx) {
  VertexBatch& batch = ctx.batch;
  // Nothing to draw: no primitive, no vertex (glBegin/glEnd around nothing), or no pixels.
  if (batch.prims.empty() || batch.size() == 0 || ctx.fb.width == 0) {
    batch.clear();
    return;
  }
  DerivedState ds;
  validate(ctx, ds);  // C-side state math runs in the caller's floating-point mode, as Mesa's does

  mesa::DenormalMode restore;
  mesa::DenormalMode::set(true);  // draw_vbo: FTZ and DAZ for the vertex stages and the clipper
  static thread_local VertexOutputs out;
  const size_t n = batch.size();
  out.resize(n, ds.key.enabled, ds.fogSource != FogSource::None);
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
  if (ds.fogSource != FogSource::None) fogCoordinates(ds, batch, out);
  viewportAndClipMask(ds, out, n);

  const RasterState rs = makeRasterState(ctx, ds);
  Assembler assembler(ds, batch, out, rs);
  // Mesa hands consecutive primitives of one mode to llvmpipe as one multi-draw
  // (st_draw_gallium_multimode), so the draw module is flushed where the mode changes.
  GLenum lastMode = ~0u;
  for (const Primitive& p : batch.prims) {
    if (p.mode != lastMode) assembler.flushDrawModule();
    lastMode = p.mode;
    assembler.draw(p);
  }
  assembler.flushDrawModule();
  batch.clear();
}

}  // namespace glff
