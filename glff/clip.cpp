// Clipping against the six view-volume planes in clip space, as the draw module does it
// (draw_pipe_clip.c do_clip_tri): Sutherland-Hodgman one plane at a time in bit order, new vertices
// interpolated from the edge endpoint nearer the plane, the result emitted as a fan whose last
// vertex is the polygon's first.
#include "clip.h"

#include <cmath>

namespace glff {

namespace {

// The planes in clip-mask bit order: w-x, w+x, w-y, w+y, w+z, w-z.
constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                 {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};

// Plain C float, left to right; the zero products take part, so inf or NaN poisons dp.
inline float planeDistance(const float* c, const float* p) {
  return ((c[0] * p[0] + c[1] * p[1]) + c[2] * p[2]) + c[3] * p[3];
}

// base + t*(other - base) for every interpolated component, then the window position in C
// (not fused), which the new vertex needs because the JIT viewport ran before clipping.
void interpolate(ClipVertex& out, const ClipVertex& base, const ClipVertex& other, float t, const ClipWindow& w) {
  for (int i = 0; i < 4; ++i) out.clip[i] = base.clip[i] + t * (other.clip[i] - base.clip[i]);
  for (int s = 0; s < 4; ++s)
    for (int c = 0; c < 4; ++c) out.color[s][c] = base.color[s][c] + t * (other.color[s][c] - base.color[s][c]);
  out.fog = base.fog + t * (other.fog - base.fog);
  for (int c = 0; c < 4; ++c) out.tex[c] = base.tex[c] + t * (other.tex[c] - base.tex[c]);
  out.mask = 0;
  out.id = kNewClipVertex;
  const float oow = 1.0f / out.clip[3];
  for (int i = 0; i < 3; ++i) out.win[i] = ((out.clip[i] * oow) * w.scale[i]) + w.translate[i];
  out.win[3] = oow;
}

}  // namespace

int clipTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2, uint32_t planes,
                 const ClipWindow& w, ClipVertex* out, unsigned edges, uint8_t* edgesOut) {
  ClipVertex bufA[kMaxClipVertices], bufB[kMaxClipVertices];
  uint8_t flagsA[kMaxClipVertices], flagsB[kMaxClipVertices];
  ClipVertex* in = bufA;
  ClipVertex* next = bufB;
  uint8_t* inFlags = flagsA;
  uint8_t* nextFlags = flagsB;
  in[0] = v0;
  in[1] = v1;
  in[2] = v2;
  for (int i = 0; i < 3; ++i) inFlags[i] = (edges >> i) & 1;
  int n = 3;
  int created = 0;  // new vertices so far (Mesa's tmpnr)
  for (int bit = 0; bit < 6 && n >= 3; ++bit) {
    if (!(planes & (1u << bit))) continue;
    if (n >= kMaxClipVertices) return 0;
    const float* P = kPlanes[bit];
    float dp[kMaxClipVertices];
    for (int i = 0; i < n; ++i) {
      dp[i] = planeDistance(in[i].clip, P);
      if (!std::isfinite(dp[i])) return 0;  // util_is_inf_or_nan: the whole triangle goes
    }
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const ClipVertex& prev = in[i];
      const ClipVertex& cur = in[j];
      const bool prevIn = dp[i] >= 0.0f;
      const bool curIn = dp[j] >= 0.0f;
      if (prevIn) {
        if (m >= kMaxClipVertices) return 0;
        nextFlags[m] = inFlags[i];  // prev -> (cur or the new vertex) keeps the cut edge's flag
        next[m++] = prev;
      }
      if (prevIn != curIn) {
        if (created++ >= kMaxClipVertices + 1 || m >= kMaxClipVertices) return 0;
        const float dIn = prevIn ? dp[i] : dp[j];
        const float dOut = prevIn ? dp[j] : dp[i];
        const ClipVertex& inside = prevIn ? prev : cur;
        const ClipVertex& outside = prevIn ? cur : prev;
        // The base is whichever endpoint is closer to the plane; the inside one on a tie.
        const bool outsideBase = std::fabs(dOut) < dIn;
        const ClipVertex& base = outsideBase ? outside : inside;
        const ClipVertex& other = outsideBase ? inside : outside;
        // Under the draw module's FTZ (pipeline.cpp) a denormal t is 0.
        const float t = std::fabs(outsideBase ? dOut : dIn) / (dIn - dOut);
        interpolate(next[m], base, other, t, w);
        // Either way the new vertex takes the cut edge's flag; leaving a frustum plane its own
        // edge flag is 0, so the edge along the plane (which starts here) is never drawn;
        // entering, it takes the outside vertex's edge flag (draw_pipe_clip.c).
        nextFlags[m] = inFlags[i];
        next[m].edgeflag = prevIn ? 0 : outside.edgeflag;
        ++m;
      }
    }
    std::swap(in, next);
    std::swap(inFlags, nextFlags);
    n = m;
  }
  if (n < 3) return 0;
  for (int i = 0; i < n; ++i) {
    out[i] = in[i];
    if (edgesOut) edgesOut[i] = inFlags[i];
  }
  return n;
}

}  // namespace glff
