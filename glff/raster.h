// Triangle setup and rasterization with llvmpipe's rules (lp_setup_tri.c, lp_state_setup.c,
// lp_bld_interp.c), and the fragment operations they feed (fragment_ops.cpp).
#pragma once

#include "framebuffer.h"
#include "state.h"
#include "pipeline.h"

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
  bool depthTest = false;
  GLenum depthFunc = GL_LESS;
  bool depthWrite = true;
  ColorOps colorOps;
  float pointSize = 1.0f;
  float lineWidth = 1.0f;
  // glPolygonMode per face after st's rule that a culled face takes the other face's mode
  // (st_atom_rasterizer.c); `unfilled` when either is not GL_FILL, which forces the draw pipeline.
  GLenum modeFront = GL_FILL, modeBack = GL_FILL;
  bool unfilled = false;
  // Lighting off and no per-vertex colour in the draw's format: Mesa's fixed-function fragment
  // program reads the current colour as a constant (ff_fragment_shader.cpp get_gl_Color), which
  // STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED saturates (NaN gives 0). No interpolation at all.
  bool constantColor = false;
  float constant[4] = {};
};

RasterState makeRasterState(ContextImpl& ctx, const DerivedState& ds);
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

// Fragment operations for one pixel (fragment_ops.cpp): depth test, then the colour write.
struct Fragment {
  int x, y;       // gallium pixel coordinates
  float z;        // window z before clamping
  float color[4];
};
}  // namespace glff

#include "fragment_ops.h"
