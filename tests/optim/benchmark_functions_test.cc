#include "quadtune/optim/benchmark_functions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

TEST(BenchmarkFunctions, VanishAtTheirOptima) {
  const Eigen::Vector3d shift(0.3, -1.2, 2.0);
  for (BenchmarkFunction f :
       {BenchmarkFunction::kSphere, BenchmarkFunction::kRosenbrock, BenchmarkFunction::kRastrigin,
        BenchmarkFunction::kAckley, BenchmarkFunction::kGriewank}) {
    const BenchmarkProblem p(f, 3, shift);
    // Ackley's 20 + e - 20 - e leaves a rounding residue of a few ulps of 20.
    EXPECT_NEAR(p.Evaluate(p.Optimum()).cost, 0.0, 1e-14) << ToString(f);
  }
}

TEST(BenchmarkFunctions, MatchHandComputedValues) {
  const Eigen::Vector2d ones(1.0, 1.0);
  EXPECT_DOUBLE_EQ(Sphere(ones), 2.0);
  // Rosenbrock at (0, 0): 100 (0 - 0)^2 + (1 - 0)^2 = 1.
  EXPECT_DOUBLE_EQ(Rosenbrock(Eigen::Vector2d(0.0, 0.0)), 1.0);
  // Rastrigin at integer points: 10 n + sum z^2 - 10 n = sum z^2.
  EXPECT_NEAR(Rastrigin(Eigen::Vector2d(1.0, -2.0)), 5.0, 1e-12);
  // Rastrigin at half-integers: cos(pi) = -1, so 10 n + sum z^2 + 10 n.
  EXPECT_NEAR(Rastrigin(Eigen::Vector2d(0.5, 0.5)), 40.5, 1e-12);
  // Ackley at (1, 1): -20 exp(-0.2) - exp(1) + 20 + e = 20 (1 - exp(-0.2)).
  EXPECT_NEAR(Ackley(ones), 20.0 * (1.0 - std::exp(-0.2)), 1e-12);
  // Griewank at (pi/2 sqrt(1), 0): 1 + (pi/2)^2 / 4000 - cos(pi/2) cos(0).
  EXPECT_NEAR(Griewank(Eigen::Vector2d(std::numbers::pi / 2, 0.0)),
              1.0 + std::pow(std::numbers::pi / 2, 2) / 4000.0, 1e-12);
}

TEST(BenchmarkProblem, ShiftsTheOptimumButNotTheBox) {
  const BenchmarkProblem p(BenchmarkFunction::kSphere, 2, Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(p.LowerBounds(), Eigen::Vector2d(-5.12, -5.12));
  EXPECT_EQ(p.Optimum(), Eigen::Vector2d(1.0, -2.0));
  const BenchmarkProblem r(BenchmarkFunction::kRosenbrock, 2, Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(r.Optimum(), Eigen::Vector2d(2.0, -1.0));  // shift + (1, 1)
}

TEST(BenchmarkProblem, RejectsBadDimensionsAndShifts) {
  EXPECT_THROW_MESSAGE(BenchmarkProblem(BenchmarkFunction::kRosenbrock, 1),
                       "dimension = 1 for rosenbrock: must be >= 2");
  EXPECT_THROW_MESSAGE(BenchmarkProblem(BenchmarkFunction::kSphere, 2, Eigen::Vector3d(0, 0, 0)),
                       "shift: 3 entries for dimension 2");
  EXPECT_THROW_MESSAGE(
      BenchmarkProblem(BenchmarkFunction::kSphere, 1, Eigen::VectorXd::Constant(1, 9.0)),
      "optimum 9 leaves the box");
}

}  // namespace
}  // namespace quadtune::optim
