// The parts of mesa_rules.h that are more than one line: llvmpipe's pow and the FMA decision.
#include "mesa_rules.h"

#include <cstdlib>

namespace glff::mesa {

bool hostHasFma() {
  // GLFF_FMA=0/1 overrides the CPU check, to reproduce llvmpipe on a host of the other kind.
  static const bool fma = [] {
    if (const char* env = std::getenv("GLFF_FMA")) return env[0] == '1';
#if defined(__x86_64__) || defined(__i386__)
    return __builtin_cpu_supports("fma") && __builtin_cpu_supports("avx");
#else
    return true;
#endif
  }();
  return fma;
}

float pow(float x, float y) { return hostHasFma() ? powT<true>(x, y) : powT<false>(x, y); }

}  // namespace glff::mesa
