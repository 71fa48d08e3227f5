// The span shader (raster_span.h) compiled for AVX2 + FMA: 8 pixels a step. CMake compiles this
// file alone with -mavx2 -mfma; raster.cpp calls it only on a CPU that has them. Nothing but
// spanShaderAvx2 and smallTriangleShaderAvx2 may leave this object (isa_objects_test).
#include "raster_span.h"

namespace glff {

#if defined(__AVX2__) && defined(__FMA__)
SpanShader spanShaderAvx2(bool fma) { return fma ? &shadeSpan<lanes::Avx2, true> : &shadeSpan<lanes::Avx2, false>; }
SmallTriangleShader smallTriangleShaderAvx2(bool fma) {
  return fma ? &shadeSmallTriangle<lanes::Avx2, true> : &shadeSmallTriangle<lanes::Avx2, false>;
}
#else
SpanShader spanShaderAvx2(bool) { return nullptr; }
SmallTriangleShader smallTriangleShaderAvx2(bool) { return nullptr; }
#endif

}  // namespace glff
