// quadtune's math kernels (core/simd.h) against glibc, and every SIMD lane
// of them against the one-lane kernel, bit for bit. The closed-loop runs on
// lanes are tests/config/lanes_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "quadtune/core/simd.h"

namespace quadtune {
namespace {

// Units in the last place between a and the reference b.
double Ulps(double a, double b) {
  if (a == b) return 0.0;
  const double ulp = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

std::vector<int> BatchWidths() {
  std::vector<int> w;
  for (int width : SupportedLaneWidths())
    if (width > 1) w.push_back(width);
  return w;
}

// MulAdd rounds once: (1 + 2^-30)(1 - 2^-30) - 1 = -2^-60 exactly, where a
// separate multiply rounds the product to 1 and the sum to 0. Every lane
// of every width must fuse as well (xsimd 8's own fma does not).
TEST(MathKernels, MulAddRoundsOnceInEveryPath) {
  const double a = 1.0 + std::ldexp(1.0, -30), b = 1.0 - std::ldexp(1.0, -30);
  const double exact = -std::ldexp(1.0, -60);
  EXPECT_EQ(MulAdd(a, b, -1.0), exact);
  EXPECT_EQ(NegMulAdd(a, b, 1.0), -exact);
  EXPECT_EQ(SumOfProducts(1.0, -1.0, a, b, 0.0, 0.0), exact);  // the first product is rounded
  for (int width : BatchWidths()) {
    DispatchLaneWidth(width, [&]<int W>() {
      using T = Lane<W>;
      const T r = MulAdd(T(a), T(b), T(-1.0));
      for (int l = 0; l < W; ++l) EXPECT_EQ(LaneValue(r, l), exact) << "width " << W;
    });
  }
}

TEST(MathKernels, AgreeWithGlibcWithinAFewUlpsOnThePhysicsRanges) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-20.0, 20.0), unit(-1.0, 1.0), positive(1e-6, 1e3);
  double sin_e = 0, cos_e = 0, tan_e = 0, atan2_e = 0, asin_e = 0, acos_e = 0, exp_e = 0, log_e = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = angle(rng), y = angle(rng), u = unit(rng), p = positive(rng);
    sin_e = std::max(sin_e, Ulps(Sin(x), std::sin(x)));
    cos_e = std::max(cos_e, Ulps(Cos(x), std::cos(x)));
    tan_e = std::max(tan_e, Ulps(Tan(x), std::tan(x)));
    atan2_e = std::max(atan2_e, Ulps(Atan2(y, x), std::atan2(y, x)));
    asin_e = std::max(asin_e, Ulps(Asin(u), std::asin(u)));
    acos_e = std::max(acos_e, Ulps(Acos(u), std::acos(u)));
    exp_e = std::max(exp_e, Ulps(Exp(x * 30.0), std::exp(x * 30.0)));
    log_e = std::max(log_e, Ulps(Log(p), std::log(p)));
  }
  // glibc is correctly rounded or within 1 ulp; Cephes' kernels are within
  // 1-2 ulp of the truth, tan (a quotient) and atan2 (a reflection) one more.
  EXPECT_LE(sin_e, 2.0);
  EXPECT_LE(cos_e, 2.0);
  EXPECT_LE(tan_e, 4.0);
  EXPECT_LE(atan2_e, 3.0);
  EXPECT_LE(asin_e, 2.0);
  EXPECT_LE(acos_e, 2.0);
  EXPECT_LE(exp_e, 2.0);
  EXPECT_LE(log_e, 2.0);
}

TEST(MathKernels, HandleTheSpecialValuesAsC99) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Atan2(0.0, -0.0), M_PI);
  EXPECT_EQ(Atan2(-0.0, -1.0), -M_PI);
  EXPECT_EQ(Atan2(1.0, 0.0), M_PI / 2);
  EXPECT_EQ(Atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(Log(0.0), -inf);
  EXPECT_TRUE(std::isnan(Log(-1.0)));
  EXPECT_EQ(Log(inf), inf);
  EXPECT_NEAR(Log(5e-320), std::log(5e-320), 1e-13);  // subnormal input
  EXPECT_EQ(Exp(1000.0), inf);
  EXPECT_EQ(Exp(-1000.0), 0.0);
  EXPECT_TRUE(std::isnan(Asin(1.5)));
  EXPECT_TRUE(std::isnan(Acos(-1.5)));
  EXPECT_EQ(Acos(1.0), 0.0);
}

template <int W>
void ExpectLanesEqualScalarKernels() {
  using T = Lane<W>;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-10.0, 10.0), unit(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    double x[W], y[W], u[W];
    for (int l = 0; l < W; ++l) x[l] = angle(rng), y[l] = angle(rng), u[l] = unit(rng);
    const T bx = PackLanes<T>(x), by = PackLanes<T>(y), bu = PackLanes<T>(u);
    const T sin = Sin(bx), cos = Cos(bx), tan = Tan(bx), atan2 = Atan2(by, bx), asin = Asin(bu),
            acos = Acos(bu), exp = Exp(bx), log = Log(Abs(by));
    for (int l = 0; l < W; ++l) {
      ASSERT_EQ(LaneValue(sin, l), Sin(x[l]));
      ASSERT_EQ(LaneValue(cos, l), Cos(x[l]));
      ASSERT_EQ(LaneValue(tan, l), Tan(x[l]));
      ASSERT_EQ(LaneValue(atan2, l), Atan2(y[l], x[l]));
      ASSERT_EQ(LaneValue(asin, l), Asin(u[l]));
      ASSERT_EQ(LaneValue(acos, l), Acos(u[l]));
      ASSERT_EQ(LaneValue(exp, l), Exp(x[l]));
      ASSERT_EQ(LaneValue(log, l), Log(std::fabs(y[l])));
    }
  }
}

TEST(MathKernels, EveryLaneEqualsTheScalarKernelBitForBit) {
  for (int w : BatchWidths())
    DispatchLaneWidth(w, []<int W>() { ExpectLanesEqualScalarKernels<W>(); });
}

}  // namespace
}  // namespace quadtune
