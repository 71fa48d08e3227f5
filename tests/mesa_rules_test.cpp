// The numeric primitives of mesa_rules.h against independent math.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "mesa_rules.h"

namespace glff::mesa {
namespace {

TEST(MesaRules, PowMatchesLibmToSixteenBits) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> base(1e-6f, 1.0f), expo(0.0f, 128.0f);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const float x = base(rng), y = expo(rng);
    const double exact = std::pow(double(x), double(y));
    if (exact < 1e-30) continue;
    worst = std::max(worst, std::fabs(pow(x, y) - exact) / exact);
  }
  EXPECT_LT(worst, 2e-5);  // llvmpipe's polynomial: about 1.7e-5 at exponent 128
}

TEST(MesaRules, PowOfZeroIsZeroEvenToThePowerZero) {
  EXPECT_EQ(pow(0.0f, 0.0f), 0.0f);
  EXPECT_EQ(pow(0.0f, 5.0f), 0.0f);
  EXPECT_EQ(pow(1e-40f, 1.0f), 0.0f);  // denormal: zero under DAZ
  EXPECT_EQ(pow(1.0f, 128.0f), 1.0f);
}

TEST(MesaRules, UnormConversionRoundsToEvenAndClamps) {
  EXPECT_EQ(floatToUnorm8(0.5f), 128);  // 127.5 rounds to even
  EXPECT_EQ(floatToUnorm8(1.5f / 255.0f), 2);
  EXPECT_EQ(floatToUnorm8(-0.1f), 0);
  EXPECT_EQ(floatToUnorm8(1.7f), 255);
  EXPECT_EQ(floatToUnorm8(NAN), 0);
  EXPECT_EQ(floatToZ24(1.0f), 0xffffffu);
  EXPECT_EQ(floatToZ24(-3.0f), 0u);
  EXPECT_EQ(clearDepthZ24(0.5), 8388607u);  // truncated in double
}

TEST(MesaRules, SnappingRoundsHalfToEven) {
  // (x - 0.5) * 256: a position 1/512 past a grid point is a tie.
  EXPECT_EQ(snapTriangle(0.5f + 1.0f / 512.0f), 0);
  EXPECT_EQ(snapTriangle(0.5f + 3.0f / 512.0f), 2);
  EXPECT_EQ(snapTriangle(10.5f), 2560);
  EXPECT_EQ(snapTriangle(NAN), INT32_MIN);
}

TEST(MesaRules, DotProductsSumFromTheLastComponent) {
  // (a.z*b.z + a.y*b.y) + a.x*b.x differs from the x-first order for these values.
  const float a[3] = {1.0f, 1e8f, -1e8f}, b[3] = {1.0f, 1.0f, 1.0f};
  EXPECT_EQ(dp3(a, b), (a[2] + a[1]) + a[0]);
  EXPECT_NE(dp3(a, b), (a[0] + a[1]) + a[2]);
}


// --- Fog: Mesa's factor against the GL 1.5 equations (3.24)-(3.26) in double ---

double glFogFactor(FogMode mode, double start, double end, double density, double c) {
  double f = mode == FogMode::Linear ? (end - c) / (end - start)
             : mode == FogMode::Exp  ? std::exp(-density * c)
                                     : std::exp(-(density * c) * (density * c));
  return std::clamp(f, 0.0, 1.0);
}

template <bool Fma>
void checkFogFactors() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(0.0f, 60.0f), dens(0.0f, 0.5f);
  double worst[3] = {0, 0, 0};
  for (int i = 0; i < 100000; ++i) {
    const float start = coord(rng), end = start + 1.0f + coord(rng), density = dens(rng), c = coord(rng);
    const FogConstants k = fogConstants(start, end, density);
    for (FogMode m : {FogMode::Linear, FogMode::Exp, FogMode::Exp2}) {
      const double exact = glFogFactor(m, start, end, density, c);
      worst[static_cast<int>(m)] = std::max(worst[static_cast<int>(m)], std::fabs(fogFactorT<Fma>(m, k, c) - exact));
    }
  }
  // Linear: two float roundings of products up to 60 (measured 2.7e-6); exp/exp2: llvmpipe's
  // degree-5 exp2 polynomial after the density products (measured 2.1e-7).
  EXPECT_LT(worst[0], 5e-6);
  EXPECT_LT(worst[1], 5e-7);
  EXPECT_LT(worst[2], 5e-7);
}

TEST(MesaRules, FogFactorsMatchTheGlEquations) {
  checkFogFactors<false>();
  checkFogFactors<true>();
}

TEST(MesaRules, FogEdgeCasesStayFinite) {
  // start == end: scale 1, the factor is clamp(c - end), never NaN.
  const FogConstants same = fogConstants(5.0f, 5.0f, 1.0f);
  EXPECT_EQ(fogFactorT<false>(FogMode::Linear, same, 4.0f), 0.0f);
  EXPECT_EQ(fogFactorT<false>(FogMode::Linear, same, 5.5f), 0.5f);
  EXPECT_EQ(fogFactorT<false>(FogMode::Linear, same, 9.0f), 1.0f);
  // Density 0 gives exactly 1; a huge one exactly 0 (the exponent clamps at -126.99999).
  EXPECT_EQ(fogFactorT<false>(FogMode::Exp, fogConstants(0, 1, 0.0f), 1e30f), 1.0f);
  EXPECT_EQ(fogFactorT<false>(FogMode::Exp2, fogConstants(0, 1, 0.0f), 3.0f), 1.0f);
  EXPECT_LT(fogFactorT<false>(FogMode::Exp, fogConstants(0, 1, 1e30f), 1.0f), 1e-37f);
  // A NaN factor (an infinite coordinate under linear fog) saturates to 0, as fmax(NaN, 0) does.
  EXPECT_EQ(fogFactorT<false>(FogMode::Linear, fogConstants(0, 1, 1), INFINITY), 0.0f);
  // The blend: f = 1 keeps the colour, f = 0 gives the fog colour, both exactly.
  EXPECT_EQ(fogBlend(0.3f, 0.7f, 1.0f), 0.7f);
  EXPECT_EQ(fogBlend(0.3f, 0.7f, 0.0f), 0.3f);
  EXPECT_NEAR(fogBlend(0.2f, 0.6f, 0.25f), 0.2 * 0.75 + 0.6 * 0.25, 1e-7);
}

TEST(MesaRules, EyeDistancesForFog) {
  // Column-major modelview with a translation and a z row to sum.
  float m[16] = {1, 0, 0.5f, 0, 0, 1, 0.25f, 0, 0, 0, 2, 0, 3, 4, -10, 1};
  EXPECT_EQ(eyeZRow(m, 1, 2, 3, 1), ((1 * -10.0f + 3 * 2.0f) + 2 * 0.25f) + 1 * 0.5f);
  EXPECT_NEAR(eyeRadialDistance(3, 4, 12), 13.0, 2e-6);
}

// --- Polygon offset against the plane's exact slopes ---

TEST(MesaRules, DepthOffsetOfAPlane) {
  // z = 0.002 x - 0.0005 y + 0.3 through three window positions: slopes 0.002 and 0.0005.
  auto z = [](float x, float y) { return 0.002f * x - 0.0005f * y + 0.3f; };
  const float a[3] = {10, 10, z(10, 10)}, b[3] = {50, 20, z(50, 20)}, c[3] = {20, 60, z(20, 60)};
  const float units = offsetUnits(1.0f, 24);
  EXPECT_EQ(units, static_cast<float>(2.0 / 16777215.0));
  EXPECT_EQ(offsetUnits(1.0f, 16), static_cast<float>(2.0 / 65535.0));
  // Setup's reciprocal area of (a, b, c) in its own order.
  const float dx01 = a[0] - b[0], dy01 = a[1] - b[1], dx20 = c[0] - a[0], dy20 = c[1] - a[1];
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  EXPECT_NEAR(setupDepthOffset(a, b, c, ooa, 2.0f, units), 2 * 0.002 + 2.0 / 16777215.0, 1e-6);
  EXPECT_NEAR(setupDepthOffset(a, b, c, ooa, -1.0f, 0.0f), -0.002, 1e-6);
  // The draw stage: det = e.x f.y - e.y f.x with e = a - c, f = b - c.
  const float det = (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]);
  EXPECT_NEAR(drawDepthOffset(a, b, c, det, 2.0f, units), 2 * 0.002 + 2.0 / 16777215.0, 1e-6);
  EXPECT_EQ(saturate(NAN), 0.0f);
  EXPECT_EQ(saturate(-0.0f), 0.0f);
  EXPECT_FALSE(std::signbit(saturate(-0.0f)));
  EXPECT_EQ(saturate(1.5f), 1.0f);
}

// GL_MIRRORED_REPEAT's fold against the GL definition (GL 1.5 section 3.8.7: mirror(f) = f - floor(f)
// on even integer parts, 1 - (f - floor(f)) on odd ones) in double, away from the ties where
// llvmpipe's round-to-even and the definition may pick the other side of an integer.
TEST(MesaRules, MirrorFoldMatchesTheGlDefinition) {
  for (int k = -4000; k <= 4000; ++k) {
    const double s = k * 0.00731 + 0.0001;
    const double fl = std::floor(s), fr = s - fl;
    const double expected = static_cast<long long>(fl) % 2 == 0 ? fr : 1.0 - fr;
    EXPECT_NEAR(mesa::mirrorCoord(static_cast<float>(s)), expected, 1e-5) << s;
  }
  EXPECT_EQ(mesa::mirrorCoord(std::numeric_limits<float>::quiet_NaN()), 0.0f);
  EXPECT_EQ(mesa::mirrorCoord(2.0f), 0.0f);
  EXPECT_EQ(mesa::mirrorCoord(1.0f), 1.0f);
  EXPECT_EQ(mesa::roundEvenFloat(2.5f), 2.0f);
  EXPECT_EQ(mesa::roundEvenFloat(-3.5f), -4.0f);
  EXPECT_EQ(mesa::roundEvenFloat(1e30f), 1e30f);
  // Nearest texels: the fold truncated, at most n - 1; GL_CLAMP_TO_BORDER outside the image.
  EXPECT_EQ(mesa::nearestTexelFloat(-0.1f, 4, GL_MIRRORED_REPEAT, true), 0);
  EXPECT_EQ(mesa::nearestTexelFloat(1.0f, 4, GL_MIRRORED_REPEAT, true), 3);
  EXPECT_EQ(mesa::nearestTexelFloat(1.3f, 4, GL_MIRRORED_REPEAT, true), 2);
  EXPECT_EQ(mesa::nearestTexelFloat(-0.1f, 4, GL_CLAMP_TO_BORDER, true), -1);
  EXPECT_EQ(mesa::nearestTexelFloat(1.0f, 4, GL_CLAMP_TO_BORDER, true), 4);
}

}  // namespace
}  // namespace glff::mesa
