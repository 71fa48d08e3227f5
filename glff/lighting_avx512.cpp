// The lighting kernel (lighting_kernel.h) compiled for Avx512: lanes::Avx512, 16 vertices at a time.
// CMake compiles this file alone with -mavx512f; lighting.cpp calls it only on a CPU
// that has them. Nothing but lightKernelsAvx512 may leave this object (isa_objects_test).
// GCC 12's _mm512_sqrt_ps passes _mm512_undefined_ps(), which -Wmaybe-uninitialized reports.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "lighting_kernel.h"

namespace glff {

#if defined(__AVX512F__)
namespace {
constexpr auto kNoFma = staticKernels<lanes::Avx512, false>(std::make_integer_sequence<int, 32>{});
constexpr auto kFma = staticKernels<lanes::Avx512, true>(std::make_integer_sequence<int, 32>{});
}  // namespace

const LightRangeKernel* lightKernelsAvx512(bool fma) { return fma ? kFma.data() : kNoFma.data(); }
#else
const LightRangeKernel* lightKernelsAvx512(bool) { return nullptr; }
#endif

}  // namespace glff
