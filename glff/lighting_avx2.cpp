// The lighting kernel (lighting_kernel.h) compiled for Avx2: lanes::Avx2, 8 vertices at a time.
// CMake compiles this file alone with -mavx2 -mfma; lighting.cpp calls it only on a CPU
// that has them. Nothing but lightKernelsAvx2 may leave this object (isa_objects_test).
#include "lighting_kernel.h"

namespace glff {

#if defined(__AVX2__)
namespace {
constexpr auto kNoFma = staticKernels<lanes::Avx2, false>(std::make_integer_sequence<int, 32>{});
constexpr auto kFma = staticKernels<lanes::Avx2, true>(std::make_integer_sequence<int, 32>{});
}  // namespace

const LightRangeKernel* lightKernelsAvx2(bool fma) { return fma ? kFma.data() : kNoFma.data(); }
#else
const LightRangeKernel* lightKernelsAvx2(bool) { return nullptr; }
#endif

}  // namespace glff
