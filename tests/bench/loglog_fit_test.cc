// FitLogLog (bench/loglog_fit.h) against power laws whose exponent is known.
#include "bench/loglog_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace quadtune::bench {
namespace {

TEST(LogLogFit, RecoversAnExactPowerLaw) {
  for (double k : {1.0, 0.0, -1.0, 0.5, 2.25}) {
    std::vector<double> x = {5.0, 10.0, 20.0, 40.0}, y;
    for (double xi : x) y.push_back(3.7 * std::pow(xi, k));
    const LogLogFit f = FitLogLog(x, y);
    EXPECT_NEAR(f.exponent, k, 1e-12) << k;
    EXPECT_NEAR(f.coefficient, 3.7, 1e-11) << k;
    EXPECT_NEAR(f.r_squared, 1.0, 1e-12) << k;
    EXPECT_EQ(f.points, 4);
  }
}

TEST(LogLogFit, TwoPointsGiveTheirSlope) {
  const std::vector<double> x = {1.0, 2.0}, y = {10.0, 5.0};
  EXPECT_NEAR(FitLogLog(x, y).exponent, -1.0, 1e-15);
}

// Multiplicative noise of 5 % around y = 2 x: the least-squares slope of a
// long, seeded series lies near 1, and r^2 drops below 1. The slope's
// standard error here is about 0.05 / (sd of log x * sqrt(n)) < 0.01.
TEST(LogLogFit, NoisyPowerLawGivesAnExponentNearTheTrueOne) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> x, y;
  for (int i = 0; i < 200; ++i) {
    const double xi = 10.0 + 110.0 * i / 199.0;
    x.push_back(xi);
    y.push_back(2.0 * xi * std::exp(noise(rng)));
  }
  const LogLogFit f = FitLogLog(x, y);
  EXPECT_NEAR(f.exponent, 1.0, 0.03);
  EXPECT_NEAR(f.coefficient, 2.0, 0.2);
  EXPECT_LT(f.r_squared, 1.0);
  EXPECT_GT(f.r_squared, 0.9);
}

TEST(LogLogFit, FlatDataHasExponentZero) {
  const std::vector<double> x = {5.0, 10.0, 20.0, 40.0}, y = {12.0, 12.0, 12.0, 12.0};
  const LogLogFit f = FitLogLog(x, y);
  EXPECT_EQ(f.exponent, 0.0);
  EXPECT_DOUBLE_EQ(f.coefficient, 12.0);
}

TEST(LogLogFit, RefusesWhatHasNoLogarithmOrNoSlope) {
  const std::vector<double> one = {1.0}, two = {1.0, 2.0}, three = {1.0, 2.0, 3.0};
  const std::vector<double> nonpositive = {1.0, 0.0}, same = {3.0, 3.0};
  EXPECT_THROW(FitLogLog(one, one), std::invalid_argument);
  EXPECT_THROW(FitLogLog(two, three), std::invalid_argument);
  EXPECT_THROW(FitLogLog(two, nonpositive), std::invalid_argument);
  EXPECT_THROW(FitLogLog(nonpositive, two), std::invalid_argument);
  EXPECT_THROW(FitLogLog(same, two), std::invalid_argument);
}

}  // namespace
}  // namespace quadtune::bench
