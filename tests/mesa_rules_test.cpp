// The numeric primitives of mesa_rules.h against independent math.
#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace glff::mesa
