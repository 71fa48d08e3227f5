// The parts of mesa_rules.h that are more than one line: llvmpipe's pow and the FMA decision.
#include "mesa_rules.h"

#include <cfloat>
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

namespace {

float asFloat(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
uint32_t asBits(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

// lp_build_polynomial splits even and odd coefficients and evaluates both in x^2 with lp_build_mad
// (llvm.fmuladd), then combines them with one more mad.
template <int N>
float polynomial(float x, const float (&c)[N]) {
  const float x2 = x * x;
  float even = c[N % 2 == 0 ? N - 2 : N - 1];
  for (int i = (N % 2 == 0 ? N - 4 : N - 3); i >= 0; i -= 2) even = fmuladd(x2, even, c[i]);
  float odd = c[N % 2 == 0 ? N - 1 : N - 2];
  for (int i = (N % 2 == 0 ? N - 3 : N - 4); i >= 1; i -= 2) odd = fmuladd(x2, odd, c[i]);
  return fmuladd(odd, x, even);
}

// Minimax coefficients of llvmpipe's approximations (lp_bld_arit.c), rounded to float as gallivm does.
constexpr float kLog2Poly[5] = {2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
                                0.403343858251329912514f, 0.406718052498846252698f};
constexpr float kExp2Poly[6] = {1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
                                0.0558263180532956664775f, 0.00898934009049466391101f,
                                0.00187757667519147912699f};

}  // namespace

float log2Approx(float x) {
  // lp_build_log2_approx: x = 2^e * m, m in [1,2); log2 = y*P(y^2) + e with y = (m-1)/(m+1).
  const uint32_t bits = asBits(x);
  const float e = static_cast<float>(static_cast<int>((bits >> 23) & 0xff) - 127);
  const float m = asFloat((bits & 0x007fffffu) | 0x3f800000u);
  const float y = (m - 1.0f) / (m + 1.0f);
  const float z = y * y;
  return fmuladd(y, polynomial(z, kLog2Poly), e);
}

float exp2Approx(float x) {
  // lp_build_exp2: clamp to [-126.99999, 128], split into integer and fractional parts, 2^ip
  // from exponent bits.
  if (x > 128.0f) x = 128.0f;  // 2^128 is +inf: an overflowing pow stays infinite
  if (!(x >= -126.99999f)) x = -126.99999f;
  const float ip = std::floor(x);
  const float f = x - ip;
  const float twoIp = asFloat(static_cast<uint32_t>(static_cast<int>(ip) + 127) << 23);
  return twoIp * polynomial(f, kExp2Poly);
}

float pow(float x, float y) {
  // The vertex shader runs with denormals treated as zero (draw_vbo sets DAZ), so a denormal base
  // takes the x == 0 branch too.
  if (std::fabs(x) < FLT_MIN) return 0.0f;
  return exp2Approx(log2Approx(x) * y);
}

}  // namespace glff::mesa
