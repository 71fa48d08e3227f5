// Setup and rasterization of one triangle, llvmpipe's way:
//  - vertices snap to a 1/256-pixel grid, rounding to even (calc_fixed_position);
//  - the sign of the fixed-point area decides facing, culling and the back colours (lp_setup_tri.c);
//  - coverage is three exact integer edge functions with the fill convention of do_triangle_ccw
//    (left and bottom edges in GL terms own the pixel centres they pass through);
//  - attribute planes come from the float positions (lp_state_setup.c calc_coef), evaluated per
//    pixel with fused multiply-adds and a perspective divide (lp_bld_interp.c);
//  - a polygon offset from setup is added to every fragment's interpolated z (lp_do_offset_tri).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mesa_rules.h"
#include "raster.h"
#include "raster_span.h"

namespace glff {

void writableRect(const ContextImpl& ctx, int& x0, int& y0, int& x1, int& y1) {
  const int w = ctx.fb.width, h = ctx.fb.height;
  x0 = y0 = 0;
  x1 = w;
  y1 = h;
  if (!ctx.scissor.enabled) return;
  // The box's far edges are sums of GLints, which Mesa computes in int and so wraps on overflow
  // (st_update_scissor, _mesa_intersect_scissor_bounding_box); the rest is done in 64 bits.
  auto wrappedSum = [](int a, int b) {
    return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
  };
  const int64_t sx0 = ctx.scissor.x, sx1 = wrappedSum(ctx.scissor.x, ctx.scissor.width);
  // GL window rows run bottom up; the buffer's top down.
  const int64_t sy0 = int64_t(h) - wrappedSum(ctx.scissor.y, ctx.scissor.height);
  const int64_t sy1 = int64_t(h) - ctx.scissor.y;
  x0 = static_cast<int>(std::clamp<int64_t>(sx0, 0, w));
  x1 = static_cast<int>(std::clamp<int64_t>(sx1, 0, w));
  y0 = static_cast<int>(std::clamp<int64_t>(sy0, 0, h));
  y1 = static_cast<int>(std::clamp<int64_t>(sy1, 0, h));
}

RasterState makeRasterState(ContextImpl& ctx, const DerivedState& ds) {
  RasterState rs;
  rs.fb = &ctx.fb;
  writableRect(ctx, rs.x0, rs.y0, rs.x1, rs.y1);
  rs.cullEnabled = ctx.polygon.cullEnabled;
  rs.cullFace = ctx.polygon.cullFace;
  rs.frontCcw = ctx.polygon.frontFace == GL_CCW;
  const bool twoSided = ds.key.enabled && ds.key.twoSide;
  rs.flat = ds.flat;
  rs.colorSum = ds.colorSum;
  rs.constantColor = !ds.key.enabled && !(ctx.perVertexAttribs & kAttribColor);
  for (int c = 0; c < 4; ++c) rs.currentColor[c] = mesa::saturate(ctx.current.color[c]);
  rs.depthTest = ctx.depth.test && ctx.fb.hasDepth();
  rs.depthFunc = ctx.depth.func;
  rs.depthWrite = ctx.depth.writeMask;
  rs.colorOps = ctx.colorOps;
  rs.pointSize = ctx.pointSize;
  rs.lineWidth = ctx.lineWidth;
  rs.modeFront = ctx.polygon.modeFront;
  rs.modeBack = ctx.polygon.modeBack;
  if (rs.cullEnabled && rs.cullFace == GL_BACK) rs.modeBack = rs.modeFront;
  if (rs.cullEnabled && rs.cullFace == GL_FRONT) rs.modeFront = rs.modeBack;
  rs.unfilled = rs.modeFront != GL_FILL || rs.modeBack != GL_FILL;
  rs.polyStipple = ctx.polygon.stipple;
  if (rs.polyStipple) {
    // st_update_polygon_stipple: invert_stipple by the framebuffer height.
    for (int i = 0; i < 32; ++i) rs.stippleRows[i] = ctx.polygonStipple[(ctx.fb.height - 1 - i) & 31];
  }
  // st_update_rasterizer: line stipple is on only with a pattern other than all ones.
  rs.lineStipple = ctx.lineStipple.enabled && ctx.lineStipple.pattern != 0xffff;
  rs.lineStippleFactor = static_cast<unsigned>(ctx.lineStipple.factor);
  rs.lineStipplePattern = ctx.lineStipple.pattern;
  // Smooth points and lines are not drawn smooth yet (they warn), but their enables still move
  // two-sided colour and polygon offset into the draw module, as llvmpipe's need_pipeline does
  // (without multisampling, which OSMesa buffers never have).
  const bool lineSmooth = ctx.storedCap(GL_LINE_SMOOTH), pointSmooth = ctx.storedCap(GL_POINT_SMOOTH);
  rs.drawStages = rs.unfilled || rs.polyStipple || rs.lineStipple || lineSmooth || pointSmooth;
  rs.twoSide = twoSided && !rs.drawStages;
  rs.drawTwoSide = twoSided && rs.drawStages;
  rs.drawFlatshade = rs.unfilled || rs.lineStipple || lineSmooth;  // validate_pipeline's precalc_flat
  // st's line_rectangular: smooth lines measure the stipple along the line, not the larger axis.
  rs.lineRectangular = lineSmooth;
  // llvmpipe's vertex_info (lp_state_derived.c compute_vertex_info): the position and every
  // fragment shader input, four floats each, and the back colours for two-sided lighting. Unlit
  // without a colour array the fragment program reads the colour as a constant (no COL0).
  const int slots = 1 + (rs.constantColor ? 0 : 1) + (ds.colorSum ? 1 : 0) + (ds.fogSource != FogSource::None ? 1 : 0) +
                    (twoSided ? (ds.colorSum ? 2 : 1) : 0) + (ds.texture.enabled ? 1 : 0);
  rs.vbufMaxVertices = 4096 / (16 * slots);
  rs.trianglePipeline = rs.drawStages && (rs.unfilled || rs.polyStipple || ctx.polygon.anyOffset() || rs.drawTwoSide);

  rs.fog = ds.fogSource != FogSource::None;
  if (rs.fog) {
    const Fog& fog = ctx.fog;
    rs.fogMode = fog.mode == GL_LINEAR ? mesa::FogMode::Linear
                 : fog.mode == GL_EXP  ? mesa::FogMode::Exp
                                       : mesa::FogMode::Exp2;
    rs.fogConstants = ds.fogConstants;
    for (int c = 0; c < 3; ++c) rs.fogColor[c] = fog.color[c];
  }

  // st_update_rasterizer passes the factor and units only while an offset enable is on. The draw
  // module's stage honours the enable of each polygon mode (draw_pipe_offset.c offset_first_tri);
  // llvmpipe's own setup never reads them and offsets every triangle it draws (lp_state_setup.c).
  const Polygon& poly = ctx.polygon;
  if (poly.anyOffset()) {
    rs.offsetFactor = poly.offsetFactor;
    if (rs.drawStages) {
      // The stage converts the units inside draw_vbo, under flush-to-zero (this caller has set it).
      rs.offsetUnits = mesa::offsetUnits(poly.offsetUnits, ctx.fb.depthBits);
      rs.drawOffset = true;
      rs.offsetFill = poly.offsetFill;
      rs.offsetLine = poly.offsetLine;
      rs.offsetPoint = poly.offsetPoint;
    } else {
      rs.offsetUnits = ds.setupOffsetUnits;
      rs.setupOffset = rs.offsetFactor != 0.0f || rs.offsetUnits != 0.0f;
    }
  }
  const ColorOps& ops = rs.colorOps;
  rs.texture = ds.texture;
  rs.spanShadable = ctx.fb.storage == ColorStorage::Unorm8 && !ops.alphaTest && !ops.blend && ops.colorMask[0] &&
                    ops.colorMask[1] && ops.colorMask[2] && ops.colorMask[3] && !rs.polyStipple && !rs.fog &&
                    !rs.texture.enabled;
  return rs;
}

namespace {

// calc_coef4 (lp_state_setup.c): plain float multiplies and subtractions, no FMA.
struct PlaneSetup {
  float x0, y0, dx01s, dy01s, dx20s, dy20s;
  Plane plane(float a0, float a1, float a2) const {
    const float da01 = a0 - a1;
    const float da20 = a2 - a0;
    Plane p;
    p.dadx = da01 * dy20s - da20 * dy01s;
    p.dady = da20 * dx01s - da01 * dx20s;
    p.a0 = a0 - (p.dadx * (x0 - 0.5f) + p.dady * (y0 - 0.5f));
    return p;
  }
};

struct Edge {
  int64_t c, dcdx, dcdy;
};

}  // namespace

namespace {

// The whole of setup and rasterization, instantiated with and without fused multiply-adds.
template <bool Fma>
[[gnu::always_inline]] inline void rasterTriangleT(const RasterState& rs, const ClipVertex& a, const ClipVertex& b,
                                                   const ClipVertex& c, const ClipVertex& provoking, bool setupFtz) {
  const ClipVertex* v[3] = {&a, &b, &c};
  mesa::DenormalMode::set(setupFtz);
  for (const ClipVertex* p : v)
    if (!std::isfinite(p->win[0]) || !std::isfinite(p->win[1])) return;  // see known-differences.md
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = mesa::snapTriangle(v[i]->win[0]);
    Y[i] = mesa::snapTriangle(v[i]->win[1]);
  }
  const int64_t area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1]);
  if (area == 0) return;
  const bool front = (area > 0) == rs.frontCcw;
  if (rs.cullEnabled) {
    if (rs.cullFace == GL_FRONT_AND_BACK) return;
    if ((rs.cullFace == GL_FRONT) == front) return;
  }
  const int face = (rs.twoSide && !front) ? 1 : 0;
  if (area < 0) {
    // Reorder to (v1, v0, v2) so the area is positive; the last vertex stays last.
    std::swap(v[0], v[1]);
    std::swap(X[0], X[1]);
    std::swap(Y[0], Y[1]);
  }

  Edge e[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    e[i].dcdx = Y[i] - Y[j];
    e[i].dcdy = X[i] - X[j];
    e[i].c = e[i].dcdx * X[i] - e[i].dcdy * Y[i];
    // Fill convention: with bottom_edge_rule (Y_0_TOP framebuffers) these edges own their centres.
    if (e[i].dcdx < 0 || (e[i].dcdx == 0 && e[i].dcdy < 0)) e[i].c += 1;
  }

  // Conservative pixel bounds; the edge functions alone decide coverage.
  const int64_t minX = std::min({X[0], X[1], X[2]}), maxX = std::max({X[0], X[1], X[2]});
  const int64_t minY = std::min({Y[0], Y[1], Y[2]}), maxY = std::max({Y[0], Y[1], Y[2]});
  const int bx0 = static_cast<int>(std::max<int64_t>(rs.x0, (minX >> mesa::kSubpixelBits)));
  const int bx1 = static_cast<int>(std::min<int64_t>(rs.x1, (maxX >> mesa::kSubpixelBits) + 1));
  const int by0 = static_cast<int>(std::max<int64_t>(rs.y0, (minY >> mesa::kSubpixelBits)));
  const int by1 = static_cast<int>(std::min<int64_t>(rs.y1, (maxY >> mesa::kSubpixelBits) + 1));
  if (bx0 >= bx1 || by0 >= by1) return;

  // Attribute planes from the float window positions of the reordered vertices.
  PlaneSetup ps;
  ps.x0 = v[0]->win[0];
  ps.y0 = v[0]->win[1];
  const float dx01 = v[0]->win[0] - v[1]->win[0], dy01 = v[0]->win[1] - v[1]->win[1];
  const float dx20 = v[2]->win[0] - v[0]->win[0], dy20 = v[2]->win[1] - v[0]->win[1];
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  ps.dx20s = dx20 * ooa;
  ps.dy20s = dy20 * ooa;
  ps.dx01s = dx01 * ooa;
  ps.dy01s = dy01 * ooa;

  // The planes, and what the span shader needs besides (raster_span.h).
  SpanSetup sp;
  sp.z = ps.plane(v[0]->win[2], v[1]->win[2], v[2]->win[2]);
  const int primary = face ? kBackPrimary : kFrontPrimary;
  const int secondary = face ? kBackSecondary : kFrontSecondary;
  const int channels = rs.colorSum ? 7 : 4;
  auto attr = [&](const ClipVertex* p, int ch) {
    return ch < 4 ? p->color[primary][ch] : p->color[secondary][ch - 4];
  };
  Plane fogPlane{};
  // Perspective-correct attributes: planes of a * (1/w), divided by the 1/w plane per pixel. The fog
  // coordinate is one whatever the shade model. constColor: flat shading's provoking colour, or
  // the constant current colour.
  const bool interpolated = !rs.flat && !rs.constantColor;
  const bool perspective = interpolated || rs.fog || rs.texture.enabled;
  sp.w = perspective ? ps.plane(v[0]->win[3], v[1]->win[3], v[2]->win[3]) : Plane{};
  if (rs.constantColor) {
    std::copy(rs.currentColor, rs.currentColor + 4, sp.constColor);
  } else if (rs.flat) {
    for (int ch = 0; ch < channels; ++ch) sp.constColor[ch] = attr(&provoking, ch);
  } else {
    for (int ch = 0; ch < channels; ++ch)
      sp.color[ch] = ps.plane(attr(v[0], ch) * v[0]->win[3], attr(v[1], ch) * v[1]->win[3],
                              attr(v[2], ch) * v[2]->win[3]);
  }
  if (rs.fog) fogPlane = ps.plane(v[0]->fog * v[0]->win[3], v[1]->fog * v[1]->win[3], v[2]->fog * v[2]->win[3]);
  // Texture coordinates s, t, q: perspective-correct whatever the shade model.
  Plane texPlanes[3] = {};
  if (rs.texture.enabled) {
    static constexpr int kComp[3] = {0, 1, 3};
    for (int k = 0; k < 3; ++k) {
      const int c = kComp[k];
      texPlanes[k] = ps.plane(v[0]->tex[c] * v[0]->win[3], v[1]->tex[c] * v[1]->win[3], v[2]->tex[c] * v[2]->win[3]);
    }
  }
  // Polygon offset, computed by setup and added to every fragment's z.
  const float zOffset =
      rs.setupOffset ? mesa::setupDepthOffset(v[0]->win, v[1]->win, v[2]->win, ooa, rs.offsetFactor, rs.offsetUnits)
                     : 0.0f;
  // Runs of kSpanMin pixels or more go to the span shader where the state allows it (measured: even
  // a 1-pixel run is cheaper there than in the loop below, which GLFF_ISA=scalar still tests).
  constexpr int kSpanMin = 1;
  static const SpanShader kSpanShader = hostVertexIsa() >= VertexIsa::Avx2 ? spanShaderAvx2(Fma) : nullptr;
  static const SmallTriangleShader kSmallShader =
      hostVertexIsa() >= VertexIsa::Avx2 ? smallTriangleShaderAvx2(Fma) : nullptr;
  const SpanShader span = kSpanShader && rs.spanShadable ? kSpanShader : nullptr;
  if (span) {
    sp.interpolated = interpolated;
    sp.perspective = perspective;
    sp.colorSum = rs.colorSum;
    sp.offset = rs.setupOffset;
    sp.zOffset = zOffset;
    sp.depthTest = rs.depthTest;
    sp.depthWrite = rs.depthWrite;
    sp.depthFunc = rs.depthFunc;
    sp.depthBits = rs.fb->depthBits;
    sp.width = rs.fb->width;
    sp.color8 = rs.fb->color8.data();
    sp.depth = rs.fb->depth.data();
  }

  mesa::DenormalMode::set(true);  // lp_rast runs fragments with FTZ/DAZ
  const int64_t one = mesa::kFixedOne;
  // A triangle whose snapped extent is at most kSmallTriangleFixed each way goes to the small-triangle
  // shader whole, with 32-bit edge functions. They are exact there: at a sample P of the pixel
  // rectangle (or up to 7 pixels past its right end, the last group's idle lanes), edge i's value is
  // dcdx (X_i - P.x) - dcdy (Y_i - P.y) + 1 with |dcdx| <= H, |dcdy| <= W (the extents) and
  // |X_i - P.x| <= W + 8 pixels, |Y_i - P.y| <= H + 1 pixel: at most 2 * 16384 * 18432 + 1 < 2^31.
  constexpr int64_t kSmallTriangleFixed = int64_t(64) << mesa::kSubpixelBits;
  if (span && kSmallShader && maxX - minX <= kSmallTriangleFixed && maxY - minY <= kSmallTriangleFixed) {
    SmallTriangle t;
    t.x0 = bx0;
    t.x1 = bx1;
    t.y0 = by0;
    t.y1 = by1;
    for (int i = 0; i < 3; ++i) {
      t.c[i] = static_cast<int32_t>(e[i].c - e[i].dcdx * one * bx0 + e[i].dcdy * one * by0);
      t.dcdx[i] = static_cast<int32_t>(e[i].dcdx * one);
      t.dcdy[i] = static_cast<int32_t>(e[i].dcdy * one);
    }
    kSmallShader(sp, t);
    return;
  }
  const int64_t step0 = e[0].dcdx * one, step1 = e[1].dcdx * one, step2 = e[2].dcdx * one;
  LodCache lodCache;
  for (int py = by0; py < by1; ++py) {
    // The covered pixels of a row are one run (the triangle is convex): find where it starts and
    // ends by stepping the three edge functions, then shade the run.
    int64_t r0 = e[0].c - e[0].dcdx * one * bx0 + e[0].dcdy * one * py;
    int64_t r1 = e[1].c - e[1].dcdx * one * bx0 + e[1].dcdy * one * py;
    int64_t r2 = e[2].c - e[2].dcdx * one * bx0 + e[2].dcdy * one * py;
    int px = bx0;
    while (px < bx1 && !(r0 > 0 && r1 > 0 && r2 > 0)) {
      r0 -= step0;
      r1 -= step1;
      r2 -= step2;
      ++px;
    }
    int x = px;
    while (px < bx1 && r0 > 0 && r1 > 0 && r2 > 0) {
      r0 -= step0;
      r1 -= step1;
      r2 -= step2;
      ++px;
    }
    if (span && px - x >= kSpanMin) x = span(sp, py, x, px);
    // The general path: every state, and what the span shader left.
    for (; x < px; ++x) {
      if (rs.polyStipple && !rs.stippleKeeps(x, py)) continue;
      Fragment f;
      f.x = x;
      f.y = py;
      const float fx = static_cast<float>(x), fy = static_cast<float>(py);
      f.z = sp.z.at<Fma>(fx, fy);
      if (rs.setupOffset) f.z = f.z + zOffset;
      const float rw = perspective ? 1.0f / sp.w.at<Fma>(fx, fy) : 0.0f;
      float col[7];
      if (!interpolated) {
        std::copy(sp.constColor, sp.constColor + channels, col);
      } else {
        for (int ch = 0; ch < channels; ++ch) col[ch] = sp.color[ch].at<Fma>(fx, fy) * rw;
      }
      const float fogCoord = rs.fog ? fogPlane.at<Fma>(fx, fy) * rw : 0.0f;
      float st[2] = {};
      TexLod lod;
      if (rs.texture.enabled) {
        // s/q and t/q at another pixel of the quad, as the fragment program computes them there.
        auto coords = [&](float px, float py, float out[2]) {
          const float r = 1.0f / sp.w.at<Fma>(px, py);
          const float stq[3] = {texPlanes[0].at<Fma>(px, py) * r, texPlanes[1].at<Fma>(px, py) * r,
                                texPlanes[2].at<Fma>(px, py) * r};
          divideByQ(stq, out);
        };
        const float stq[3] = {texPlanes[0].at<Fma>(fx, fy) * rw, texPlanes[1].at<Fma>(fx, fy) * rw,
                              texPlanes[2].at<Fma>(fx, fy) * rw};  // rw: this pixel's, computed above
        divideByQ(stq, st);
        lod = pixelLod(rs.texture, x, py, coords, lodCache);
      }
      shadeFragment<Fma>(rs, col, fogCoord, st, lod, f.color);
      writeFragment(rs, f);
    }
  }
}

#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("fma")]] void rasterTriangleFma(const RasterState& rs, const ClipVertex& a, const ClipVertex& b,
                                              const ClipVertex& c, const ClipVertex& provoking, bool setupFtz) {
  rasterTriangleT<true>(rs, a, b, c, provoking, setupFtz);
}
#else
void rasterTriangleFma(const RasterState& rs, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                       const ClipVertex& provoking, bool setupFtz) {
  rasterTriangleT<true>(rs, a, b, c, provoking, setupFtz);
}
#endif

}  // namespace

void rasterTriangle(const RasterState& rs, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                    const ClipVertex& provoking, bool setupFtz) {
  if (mesa::hostHasFma()) rasterTriangleFma(rs, a, b, c, provoking, setupFtz);
  else rasterTriangleT<false>(rs, a, b, c, provoking, setupFtz);
}

}  // namespace glff
