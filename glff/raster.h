// Triangle setup and rasterization with llvmpipe's rules (lp_setup_tri.c, lp_state_setup.c,
// lp_bld_interp.c), and the fragment program and operations they feed (fragment_shader.h, fragment_ops.h).
#pragma once

#include "framebuffer.h"
#include "mesa_rules.h"
#include "state.h"
#include "pipeline.h"
#include "texture.h"

namespace glff {

struct RasterState {
  Framebuffer* fb = nullptr;
  // Pixel rectangle that may be written, gallium rows (scissor and framebuffer), [x0,x1) x [y0,y1).
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool cullEnabled = false;
  GLenum cullFace = GL_BACK;
  bool frontCcw = true;
  bool twoSide = false;   // choose the back colours for back-facing triangles
  bool flat = false;      // constant colours from the provoking vertex
  bool colorSum = false;  // add the secondary colour per fragment
  // Unlit and without a per-vertex colour, the fragment program reads the current colour as a
  // constant (ff_fragment_shader.cpp get_source; STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED saturates it)
  // instead of interpolating equal vertex colours, which perspective division would round.
  bool constantColor = false;
  float currentColor[4] = {};
  bool depthTest = false;
  GLenum depthFunc = GL_LESS;
  bool depthWrite = true;
  ColorOps colorOps;
  float pointSize = 1.0f;
  float lineWidth = 1.0f;
  // glPolygonMode per face after st's rule that a culled face takes the other face's mode
  // (st_atom_rasterizer.c); `unfilled` when either is not GL_FILL.
  GLenum modeFront = GL_FILL, modeBack = GL_FILL;
  bool unfilled = false;
  // llvmpipe's need_pipeline (lp_state_rasterizer.c): with an unfilled mode, polygon or line stipple the
  // draw module does two-sided colour, polygon offset and the stages after them, not llvmpipe's
  // setup. trianglePipeline: triangles then all go through the draw pipeline (draw_need_pipeline).
  bool drawStages = false;
  bool trianglePipeline = false;
  bool drawTwoSide = false;    // the twoside stage, by the float determinant (draw_pipe_twoside.c)
  bool drawFlatshade = false;  // the flatshade stage (validate_pipeline's precalc_flat)
  // The vertices the draw module's vbuf stage holds before it hands them to llvmpipe's setup
  // (draw_pipe_vbuf.c vbuf_alloc_vertices): LP_MAX_VBUF_SIZE bytes over the vertex size.
  int vbufMaxVertices = 0;
  // Polygon stipple: rows in gallium order (st inverts them for the Y_0_TOP buffer), bit 31 the
  // leftmost pixel of each 32; draw's pstipple stage kills the other fragments of filled polygons.
  bool polyStipple = false;
  uint32_t stippleRows[32] = {};
  // The pstipple stage's shader is bound, so lines and points are stippled too (see Assembler).
  bool stippleLinesAndPoints = false;
  // Line stipple, done by the draw module's stipple stage on every line and unfilled edge
  // (Assembler::stippleLine): st's line_stipple_enable, the factor in [1, 256], the pattern.
  bool lineStipple = false;
  unsigned lineStippleFactor = 1;
  uint16_t lineStipplePattern = 0xffff;
  bool lineRectangular = false;
  bool stippleKeeps(int px, int py) const { return (stippleRows[py & 31] << (px & 31)) & 0x80000000u; }
  // Fog in the fragment program (fragment_shader.h).
  bool fog = false;
  mesa::FogMode fogMode = mesa::FogMode::Exp;
  mesa::FogConstants fogConstants{};
  float fogColor[3] = {};
  // Polygon offset. llvmpipe draws filled triangles itself and adds setupOffset's offset per
  // fragment; with an unfilled mode every triangle goes through the draw module, whose offset stage
  // moves the vertices instead (drawOffset). Factor and units as setup uses them (offsetUnits).
  bool setupOffset = false;
  bool drawOffset = false;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;  // the draw stage's per-mode enables
  float offsetFactor = 0.0f, offsetUnits = 0.0f;
  // The fragment state the span shader handles (raster_span.h): RGBA8, no alpha test, no blend,
  // every colour channel written, no polygon stipple, no fog. Decided once per draw.
  bool spanShadable = false;
  // Texture unit 0 (validate.cpp): sampled per fragment by the fragment program.
  TextureDraw texture;
};

RasterState makeRasterState(ContextImpl& ctx, const DerivedState& ds);

// The colour slots (bit ColorSlot) rasterTriangle reads of its vertices: the front primary, the
// secondary with the colour sum, the back ones where two-sided lighting picks them.
inline unsigned rasterColorSlots(const RasterState& rs) {
  return (1u << kFrontPrimary) | (rs.colorSum ? 1u << kFrontSecondary : 0u) |
         (rs.twoSide ? (1u << kBackPrimary) | (rs.colorSum ? 1u << kBackSecondary : 0u) : 0u);
}
// The pixels drawing and glClear may write, gallium rows: the framebuffer, cut by the scissor box
// when the scissor test is on; [x0,x1) x [y0,y1), empty when x0 >= x1 or y0 >= y1.
void writableRect(const ContextImpl& ctx, int& x0, int& y0, int& x1, int& y1);

// Draws one triangle. `provoking` is the vertex whose colours flat shading uses. `setupFtz` says
// whether setup runs with denormals flushed (direct draws) or not (draw-pipeline output).
void rasterTriangle(const RasterState& rs, const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                    const ClipVertex& provoking, bool setupFtz);

// Points and lines (raster_points_lines.cpp).
void rasterPoint(const RasterState& rs, const ClipVertex& v);
void rasterLine(const RasterState& rs, const ClipVertex& v1, const ClipVertex& v2);
struct ClipWindow;
// Clips a line in place against the planes in `planes`; false when nothing is left.
bool clipLine(ClipVertex& v0, ClipVertex& v1, uint32_t planes, const ClipWindow& w);

// One fragment on its way to the fragment operations (fragment_ops.h).
struct Fragment {
  int x, y;       // gallium pixel coordinates
  float z;        // window z before clamping
  float color[4];
};
}  // namespace glff

#include "fragment_shader.h"
#include "fragment_ops.h"
