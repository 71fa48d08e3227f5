#pragma once

#include <cstdint>

#include "pipeline.h"

namespace glff {

// Mesa's MAX_CLIPPED_VERTICES (draw_pipe_clip.c, 2 * (6 + 8 user planes) + 1): a convex triangle
// gains at most one vertex per plane, but rounding can make the polygon alternate across a plane;
// a clip that would pass this many vertices, or create more than this many plus one, drops the
// triangle, as do_clip_tri does.
constexpr int kMaxClipVertices = 29;

struct ClipWindow {
  float scale[3], translate[3];
};

// Clips triangle (v0, v1, v2) against the planes whose bits are set in `planes` (clip-mask bit
// order). Writes the clipped polygon to `out` and returns its vertex count (0: nothing left).
// `edges` has bit i set when the triangle's edge i (v_i -> v_i+1) is a real polygon edge; on
// return edgesOut[k] says the same of the clipped polygon's edge out[k] -> out[k+1]. Edges along a
// frustum plane are not real (draw_pipe_clip.c: only unfilled polygons look at them).
int clipTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2, uint32_t planes,
                 const ClipWindow& w, ClipVertex* out, unsigned edges = 7, uint8_t* edgesOut = nullptr);

}  // namespace glff
