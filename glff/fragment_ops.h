// Per-fragment operations (GL 1.5 chapter 4): the depth test against the integer depth buffer,
// then the colour write. llvmpipe converts window z to the buffer's unorm format before comparing
// (lp_bld_depth.c), and colours to unorm8 with a clamp and round-to-even (lp_bld_conv.c); a float
// colour buffer receives the fragment colour unclamped (GL_FIXED_ONLY clamp rule).
#pragma once

#include "mesa_rules.h"
#include "raster.h"

namespace glff {

inline bool depthPasses(GLenum func, uint32_t z, uint32_t stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return z < stored;
    case GL_EQUAL: return z == stored;
    case GL_LEQUAL: return z <= stored;
    case GL_GREATER: return z > stored;
    case GL_NOTEQUAL: return z != stored;
    case GL_GEQUAL: return z >= stored;
    default: return true;  // GL_ALWAYS
  }
}

inline void writeFragment(const RasterState& rs, const Fragment& f) {
  Framebuffer& fb = *rs.fb;
  const size_t index = static_cast<size_t>(f.y) * static_cast<size_t>(fb.width) + static_cast<size_t>(f.x);
  if (rs.depthTest) {
    const uint32_t z = fb.depthBits == 16 ? mesa::floatToZ16(f.z) : mesa::floatToZ24(f.z);
    if (!depthPasses(rs.depthFunc, z, fb.depth[index])) return;
    if (rs.depthWrite) fb.depth[index] = z;
  }
  if (fb.storage == ColorStorage::Unorm8) {
    uint8_t* p = &fb.color8[index * 4];
    for (int c = 0; c < 4; ++c) p[c] = mesa::floatToUnorm8(f.color[c]);
  } else {
    float* p = &fb.colorF[index * 4];
    for (int c = 0; c < 4; ++c) p[c] = f.color[c];
  }
}

}  // namespace glff
