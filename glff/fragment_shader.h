// The fixed-function fragment program Mesa generates (ff_fragment_shader.cpp) as llvmpipe runs it,
// after interpolation and before the fragment operations: texturing (texture_sample.h) combines the
// texel with the primary colour, the secondary colour is added (colour sum), then fog blends the
// RGB towards the fog colour (GL 1.5 sections 3.8 to 3.10). Nothing is clamped here: RGBA8 buffers
// clamp at the conversion, float buffers never.
#pragma once

#include "mesa_rules.h"
#include "raster.h"
#include "texture_sample.h"

namespace glff {

// `col` holds the interpolated primary RGBA and, with colour sum, the secondary RGB at [4..6];
// `fogCoord` the interpolated fog coordinate (read only with fog on); `st` unit 0's coordinates
// divided by q and `lod` its quad's level and filter choice (read only with texturing on).
template <bool Fma>
inline void shadeFragment(const RasterState& rs, const float* col, float fogCoord, const float* st, const TexLod& lod,
                          float out[4]) {
  for (int c = 0; c < 4; ++c) out[c] = col[c];
  if (rs.texture.enabled) textureFragment(rs.texture, st, lod, out, rs.constantColor);
  if (rs.colorSum)
    for (int c = 0; c < 3; ++c) out[c] = out[c] + col[4 + c];
  if (rs.fog) {
    const float f = mesa::fogFactorT<Fma>(rs.fogMode, rs.fogConstants, fogCoord);
    for (int c = 0; c < 3; ++c) out[c] = mesa::fogBlend(rs.fogColor[c], out[c], f);
  }
}

}  // namespace glff
