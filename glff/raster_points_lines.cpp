// Points and lines, llvmpipe's way (lp_setup_point.c try_setup_point, lp_setup_line.c
// try_setup_line; mesa-reference.md B6, B7), and line clipping (draw_pipe_clip.c do_clip_line).
#include <algorithm>
#include <cmath>

#include "clip.h"
#include "mesa_rules.h"
#include "raster.h"

namespace glff {

namespace {

// Perspective-correct planes, as for triangles, but from a line's two ends.
struct LinePlane {
  float a0, dadx, dady;
  float at(float px, float py) const { return mesa::fmuladd(dady, py, mesa::fmuladd(dadx, px, a0)); }
};

// `stq(px, py, out)`: unit 0's interpolated s, t, q at any pixel (the quad's helper pixels too,
// which choose its texture level as in triangles).
template <class Stq>
void shadeAndWrite(const RasterState& rs, int px, int py, float z, const float* color, float fogCoord, Stq stq,
                   LodCache& lodCache) {
  if (px < rs.x0 || px >= rs.x1 || py < rs.y0 || py >= rs.y1) return;
  if (rs.stippleLinesAndPoints && !rs.stippleKeeps(px, py)) return;
  Fragment f;
  f.x = px;
  f.y = py;
  f.z = z;
  float st[2] = {};
  TexLod lod;
  if (rs.texture.enabled) {
    auto coords = [&](float x, float y, float out[2]) {
      float v[3];
      stq(x, y, v);
      divideByQ(v, out);
    };
    coords(static_cast<float>(px), static_cast<float>(py), st);
    lod = pixelLod(rs.texture, px, py, coords, lodCache);
  }
  if (mesa::hostHasFma()) shadeFragment<true>(rs, color, fogCoord, st, lod, f.color);
  else shadeFragment<false>(rs, color, fogCoord, st, lod, f.color);
  writeFragment(rs, f);
}

void gatherColor(const RasterState& rs, const ClipVertex& v, float* out) {
  for (int c = 0; c < 4; ++c) out[c] = rs.constantColor ? rs.currentColor[c] : v.color[kFrontPrimary][c];
  for (int c = 0; c < 3; ++c) out[4 + c] = rs.colorSum ? v.color[kFrontSecondary][c] : 0.0f;
}

inline bool sgn(float v) { return v >= 0.0f; }
inline float frac(float v) { return v - std::floor(v); }

}  // namespace

void rasterPoint(const RasterState& rs, const ClipVertex& v) {
  mesa::DenormalMode::set(true);
  if (!std::isfinite(v.win[0]) || !std::isfinite(v.win[1])) return;
  float size = rs.pointSize;
  size = mesa::clampLikeMesa(size, 0.0f, 255.0f);  // st's CLAMP to [MinSize, MaxSize]: NaN gives 0
  // The 1/256-snapped size rounded to an integer, ties down, at least 1.
  const int fixedWidth = std::max(mesa::kFixedOne, (mesa::iroundAway(size * 256.0f) + 127) & ~255);
  const int iw = fixedWidth / mesa::kFixedOne;
  // Points snap without the half-pixel offset; the -1 is the bottom-edge rule.
  const int X = mesa::iroundAway(v.win[0] * 256.0f);
  // In int as Mesa's, which x86 wraps: an out-of-range INT_MIN minus 1 is INT_MAX, not undefined.
  const int Y = static_cast<int>(static_cast<uint32_t>(mesa::iroundAway(v.win[1] * 256.0f)) - 1u);
  int x0, y0;
  if (iw == 1) {
    x0 = X >> 8;
    y0 = Y >> 8;
  } else if (iw & 1) {
    x0 = (X >> 8) - (iw - 1) / 2;
    y0 = (Y >> 8) - (iw - 1) / 2;
  } else {
    // Also wrapping: Y can be INT_MAX (INT_MIN - 1 above).
    auto plusHalf = [](int v) { return static_cast<int>(static_cast<uint32_t>(v) + 128u); };
    x0 = (plusHalf(X) >> 8) - iw / 2;
    y0 = (plusHalf(Y) >> 8) - iw / 2;
  }
  float color[7];
  gatherColor(rs, v, color);
  // Smooth colours and the fog coordinate go through the perspective divide: (a * oow) * (1/oow),
  // two roundings.
  const float rw = 1.0f / v.win[3];
  if (!rs.flat && !rs.constantColor)
    for (float& c : color) c = (c * v.win[3]) * rw;
  const float fogCoord = (v.fog * v.win[3]) * rw;
  // Texture coordinates are constant over the point: every quad is magnified unless the LOD
  // clamps say otherwise.
  const float stq[3] = {(v.tex[0] * v.win[3]) * rw, (v.tex[1] * v.win[3]) * rw, (v.tex[3] * v.win[3]) * rw};
  auto pointStq = [&](float, float, float out[3]) { std::copy(stq, stq + 3, out); };
  LodCache lodCache;
  for (int py = std::max(y0, rs.y0); py < std::min(y0 + iw, rs.y1); ++py)
    for (int px = std::max(x0, rs.x0); px < std::min(x0 + iw, rs.x1); ++px)
      shadeAndWrite(rs, px, py, v.win[2], color, fogCoord, pointStq, lodCache);
}

void rasterLine(const RasterState& rs, const ClipVertex& v1, const ClipVertex& v2) {
  mesa::DenormalMode::set(true);
  const float x1 = v1.win[0], y1 = v1.win[1], x2 = v2.win[0], y2 = v2.win[1];
  if (!std::isfinite(x1) || !std::isfinite(y1) || !std::isfinite(x2) || !std::isfinite(y2)) return;
  float dx = x1 - x2, dy = y1 - y2;
  const float area = dx * dx + dy * dy;
  if (area == 0.0f) return;
  const float ooa = 1.0f / area;
  // st clamps to [1, 255] (a NaN width becomes 1), lp_setup_line takes MAX2(1.0, width).
  const int wInt = mesa::iroundAway(std::max(1.0f, mesa::clampLikeMesa(rs.lineWidth, 1.0f, 255.0f)));
  const int fw = 256 * wInt;
  auto S = [](float a) { return static_cast<int64_t>(mesa::iroundAway(256.0f * a)); };

  const float x1d = (x1 - std::floor(x1)) - 0.5f, y1d = (y1 - std::floor(y1)) - 0.5f;
  float x2d = (x2 - std::floor(x2)) - 0.5f, y2d = (y2 - std::floor(y2)) - 0.5f;
  float p1x = x1, p1y = y1, p2x = x2, p2y = y2;
  float xo = 0, yo = 0, xoe = 0, yoe = 0;
  float idx = 0, idy = 0;
  int64_t X[4], Y[4];

  if (std::fabs(dx) >= std::fabs(dy)) {
    // x-major: diamond-exit decisions for the first and last pixel.
    const float s = dy / dx;
    if (y2d == -0.5f && dy < 0.0f) y2d = 0.5f;
    bool ds, de;
    if (std::fabs(x1d) + std::fabs(y1d) < 0.5f) ds = true;
    else if (sgn(x1d) == sgn(-dx)) ds = false;
    else if (sgn(-y1d) != sgn(dy)) ds = true;
    else { const float t = frac(y1) + x1d * s; ds = t > 0.0f && t < 1.0f; }
    if (std::fabs(x2d) + std::fabs(y2d) < 0.5f) de = false;
    else if (sgn(x2d) != sgn(-dx)) de = false;
    else if (sgn(-y2d) == sgn(dy)) de = true;
    else { const float t = frac(y2) + x2d * s; de = t > 0.0f && t < 1.0f; }
    const bool wds = sgn(-x1d) != sgn(dx);
    const bool wde = sgn(x2d) == sgn(-dx) || x2d == 0.0f;
    idx = dx * (1.0f + s * s);
    if (dx < 0.0f) {
      std::swap(p1x, p2x);
      std::swap(p1y, p2y);
      if (wds != ds) { xoe = -x1d - 0.5f; yoe = xoe * s; }
      if (wde != de) { xo = -x2d - 0.5f; yo = xo * s; }
    } else {
      if (wds != ds) { xo = -x1d + 0.5f; yo = xo * s; }
      if (wde != de) { xoe = -x2d + 0.5f; yoe = xoe * s; }
    }
    X[0] = X[3] = S((p1x + xo) - 0.5f);
    X[1] = X[2] = S((p2x + xoe) - 0.5f);
    Y[0] = S((p1y + yo) - 0.5f) - fw / 2;
    Y[3] = Y[0] + fw;
    Y[1] = S((p2y + yoe) - 0.5f) - fw / 2;
    Y[2] = Y[1] + fw;
  } else {
    const float r = dx / dy;
    if (x2d == -0.5f && dx < 0.0f) x2d = 0.5f;
    bool ds, de;
    if (std::fabs(x1d) + std::fabs(y1d) < 0.5f) ds = true;
    else if (sgn(-y1d) == sgn(dy)) ds = false;
    else if (sgn(x1d) != sgn(-dx)) ds = true;
    else { const float t = frac(x1) + y1d * r; ds = t > 0.0f && t < 1.0f; }
    if (std::fabs(x2d) + std::fabs(y2d) < 0.5f) de = false;
    else if (sgn(-y2d) != sgn(dy)) de = false;
    else if (sgn(x2d) == sgn(-dx)) de = true;
    else { const float t = frac(x2) + y2d * r; de = t >= 0.0f && t < 1.0f; }
    const bool wds = sgn(y1d) == sgn(dy);
    const bool wde = sgn(-y2d) == sgn(dy) || y2d == 0.0f;
    idy = dy * (1.0f + r * r);
    if (dy > 0.0f) {
      std::swap(p1x, p2x);
      std::swap(p1y, p2y);
      if (wds != ds) { yoe = -y1d + 0.5f; xoe = yoe * r; }
      if (wde != de) { yo = -y2d + 0.5f; xo = yo * r; }
    } else {
      if (wds != ds) { yo = -y1d - 0.5f; xo = yo * r; }
      if (wde != de) { yoe = -y2d - 0.5f; xoe = yoe * r; }
    }
    X[0] = S((p1x + xo) - 0.5f) - fw / 2;
    X[3] = X[0] + fw;
    X[1] = S((p2x + xoe) - 0.5f) - fw / 2;
    X[2] = X[1] + fw;
    Y[0] = Y[3] = S((p1y + yo) - 0.5f);
    Y[1] = Y[2] = S((p2y + yoe) - 0.5f);
  }

  int64_t c[4], dcdx[4], dcdy[4];
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    dcdx[i] = Y[i] - Y[j];
    dcdy[i] = X[i] - X[j];
    c[i] = dcdx[i] * X[i] - dcdy[i] * Y[i];
    if (dcdx[i] < 0 || (dcdx[i] == 0 && dcdy[i] < 0)) c[i] += 1;
  }

  // Attribute planes referred to the original first vertex.
  auto plane = [&](float a1, float a2) {
    const float da = a1 - a2;
    LinePlane p;
    p.dadx = (da * idx) * ooa;
    p.dady = (da * idy) * ooa;
    p.a0 = a1 - (p.dadx * (x1 - 0.5f) + p.dady * (y1 - 0.5f));
    return p;
  };
  const LinePlane zPlane = plane(v1.win[2], v2.win[2]);
  float c1[7], c2[7];
  gatherColor(rs, v1, c1);
  gatherColor(rs, v2, c2);
  const int channels = rs.colorSum ? 7 : 4;
  LinePlane colorPlanes[7];
  LinePlane wPlane{}, fogPlane{}, texPlanes[3]{};
  const bool interpolated = !rs.flat && !rs.constantColor;
  // The fog and texture coordinates are perspective-correct even when flat.
  const bool perspective = interpolated || rs.fog || rs.texture.enabled;
  if (perspective) wPlane = plane(v1.win[3], v2.win[3]);
  if (interpolated)
    for (int ch = 0; ch < channels; ++ch) colorPlanes[ch] = plane(c1[ch] * v1.win[3], c2[ch] * v2.win[3]);
  if (rs.fog) fogPlane = plane(v1.fog * v1.win[3], v2.fog * v2.win[3]);
  if (rs.texture.enabled)
    for (int k = 0; k < 3; ++k) {
      const int c = k == 2 ? 3 : k;
      texPlanes[k] = plane(v1.tex[c] * v1.win[3], v2.tex[c] * v2.win[3]);
    }

  const int64_t minX = std::min({X[0], X[1], X[2], X[3]}), maxX = std::max({X[0], X[1], X[2], X[3]});
  const int64_t minY = std::min({Y[0], Y[1], Y[2], Y[3]}), maxY = std::max({Y[0], Y[1], Y[2], Y[3]});
  const int bx0 = static_cast<int>(std::max<int64_t>(rs.x0, minX >> 8));
  const int bx1 = static_cast<int>(std::min<int64_t>(rs.x1, (maxX >> 8) + 1));
  const int by0 = static_cast<int>(std::max<int64_t>(rs.y0, minY >> 8));
  const int by1 = static_cast<int>(std::min<int64_t>(rs.y1, (maxY >> 8) + 1));
  LodCache lodCache;
  for (int py = by0; py < by1; ++py) {
    for (int px = bx0; px < bx1; ++px) {
      bool inside = true;
      for (int i = 0; i < 4 && inside; ++i) inside = c[i] - 256 * dcdx[i] * px + 256 * dcdy[i] * py > 0;
      if (!inside) continue;
      const float fx = static_cast<float>(px), fy = static_cast<float>(py);
      const float rw = perspective ? 1.0f / wPlane.at(fx, fy) : 0.0f;
      float col[7] = {};
      if (!interpolated) {
        std::copy(c2, c2 + 7, col);  // the second vertex provokes, or the constant colour
      } else {
        for (int ch = 0; ch < channels; ++ch) col[ch] = colorPlanes[ch].at(fx, fy) * rw;
      }
      const float fogCoord = rs.fog ? fogPlane.at(fx, fy) * rw : 0.0f;
      auto stq = [&](float x, float y, float out[3]) {
        const float r = 1.0f / wPlane.at(x, y);
        for (int k = 0; k < 3; ++k) out[k] = texPlanes[k].at(x, y) * r;
      };
      shadeAndWrite(rs, px, py, zPlane.at(fx, fy), col, fogCoord, stq, lodCache);
    }
  }
}

bool clipLine(ClipVertex& v0, ClipVertex& v1, uint32_t planes, const ClipWindow& w) {
  static constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                          {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};
  float t0 = 0, t1 = 0;
  for (int bit = 0; bit < 6; ++bit) {
    if (!(planes & (1u << bit))) continue;
    const float* P = kPlanes[bit];
    const float dp0 = ((v0.clip[0] * P[0] + v0.clip[1] * P[1]) + v0.clip[2] * P[2]) + v0.clip[3] * P[3];
    const float dp1 = ((v1.clip[0] * P[0] + v1.clip[1] * P[1]) + v1.clip[2] * P[2]) + v1.clip[3] * P[3];
    if (!std::isfinite(dp0) || !std::isfinite(dp1)) return false;
    if (dp1 < 0.0f) t1 = std::max(t1, dp1 / (dp1 - dp0));
    if (dp0 < 0.0f) t0 = std::max(t0, dp0 / (dp0 - dp1));
    if (t0 + t1 >= 1.0f) return false;
  }
  // Each clipped end is interpolated from itself, the outside endpoint.
  const ClipVertex a = v0, b = v1;
  auto lerp = [&](ClipVertex& out, const ClipVertex& base, const ClipVertex& other, float t) {
    for (int i = 0; i < 4; ++i) out.clip[i] = base.clip[i] + t * (other.clip[i] - base.clip[i]);
    for (int s = 0; s < 4; ++s)
      for (int c = 0; c < 4; ++c) out.color[s][c] = base.color[s][c] + t * (other.color[s][c] - base.color[s][c]);
    out.fog = base.fog + t * (other.fog - base.fog);
    for (int c = 0; c < 4; ++c) out.tex[c] = base.tex[c] + t * (other.tex[c] - base.tex[c]);
    const float oow = 1.0f / out.clip[3];
    for (int i = 0; i < 3; ++i) out.win[i] = ((out.clip[i] * oow) * w.scale[i]) + w.translate[i];
    out.win[3] = oow;
    out.mask = 0;
  };
  if (a.mask) lerp(v0, a, b, t0);
  if (b.mask) lerp(v1, b, a, t1);
  return true;
}

}  // namespace glff
