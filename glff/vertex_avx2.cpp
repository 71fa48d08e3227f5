// The vertex stage (lighting_kernel.h, transform_kernel.h) compiled for Avx2: lanes::Avx2, 8
// vertices at a time. CMake compiles this file alone with -mavx2 -mfma; lighting.cpp and transform.cpp
// call it only on a CPU that has them. Nothing but vertexKernelsAvx2 may leave this object
// (isa_objects_test).
#include "lighting_kernel.h"
#include "transform_kernel.h"

namespace glff {

#if defined(__AVX2__) && defined(__FMA__)
namespace {
constexpr auto kLightNoFma = staticKernels<lanes::Avx2, false>(std::make_integer_sequence<int, 32>{});
constexpr auto kLightFma = staticKernels<lanes::Avx2, true>(std::make_integer_sequence<int, 32>{});
constexpr VertexKernels kNoFma{8, kLightNoFma.data(), &transformRange<lanes::Avx2>, &viewportRange<lanes::Avx2, false>};
constexpr VertexKernels kFma{8, kLightFma.data(), &transformRange<lanes::Avx2>, &viewportRange<lanes::Avx2, true>};
}  // namespace

const VertexKernels* vertexKernelsAvx2(bool fma) { return fma ? &kFma : &kNoFma; }
#else
const VertexKernels* vertexKernelsAvx2(bool) { return nullptr; }
#endif

}  // namespace glff
