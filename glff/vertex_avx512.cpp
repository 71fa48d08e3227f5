// The vertex stage (lighting_kernel.h, transform_kernel.h) compiled for Avx512: lanes::Avx512, 16
// vertices at a time. CMake compiles this file alone with -mavx512f; lighting.cpp and transform.cpp
// call it only on a CPU that has them. Nothing but vertexKernelsAvx512 may leave this object
// (isa_objects_test).
// GCC 12's _mm512_sqrt_ps passes _mm512_undefined_ps(), which -Wmaybe-uninitialized reports.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "lighting_kernel.h"
#include "transform_kernel.h"

namespace glff {

#if defined(__AVX512F__)
namespace {
constexpr auto kLightNoFma = staticKernels<lanes::Avx512, false>(std::make_integer_sequence<int, 32>{});
constexpr auto kLightFma = staticKernels<lanes::Avx512, true>(std::make_integer_sequence<int, 32>{});
constexpr VertexKernels kNoFma{16, kLightNoFma.data(), &transformRange<lanes::Avx512>, &viewportRange<lanes::Avx512, false>};
constexpr VertexKernels kFma{16, kLightFma.data(), &transformRange<lanes::Avx512>, &viewportRange<lanes::Avx512, true>};
}  // namespace

const VertexKernels* vertexKernelsAvx512(bool fma) { return fma ? &kFma : &kNoFma; }
#else
const VertexKernels* vertexKernelsAvx512(bool) { return nullptr; }
#endif

}  // namespace glff
