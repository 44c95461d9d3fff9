#include "quadtune/optim/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "quadtune/optim/minimize.h"
#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

ParameterTransform Mixed() {
  // A linear gain in [-1, 1] and two log-scale gains spanning decades.
  return ParameterTransform(Eigen::Vector3d(-1.0, 0.01, 1e-3), Eigen::Vector3d(1.0, 100.0, 10.0),
                            {Scale::kLinear, Scale::kLog10, Scale::kLog10});
}

TEST(ParameterTransform, MapsBoundsToTheirLogarithms) {
  const ParameterTransform t = Mixed();
  // log10(0.01) = -2, log10(100) = 2, log10(1e-3) = -3, log10(10) = 1.
  EXPECT_TRUE(testing::CompareMatrices(t.SearchLower(), Eigen::Vector3d(-1, -2, -3), 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(t.SearchUpper(), Eigen::Vector3d(1, 2, 1), 1e-15));
}

TEST(ParameterTransform, RoundTripsNaturalAndSearchCoordinates) {
  const ParameterTransform t = Mixed();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d s =
        t.SearchLower() +
        (t.SearchUpper() - t.SearchLower()).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const Eigen::VectorXd x = t.ToNatural(s);
    // pow and log10 are each within an ulp or two: 1e-14 relative is ample.
    EXPECT_TRUE(testing::CompareMatrices(t.ToSearch(x), s, 1e-14, 1e-14));
    EXPECT_TRUE(testing::CompareMatrices(t.ToNatural(t.ToSearch(x)), x, 0.0, 1e-13));
  }
  // The corners map to exactly the natural bounds (clamped, never past them).
  EXPECT_TRUE(testing::CompareMatrices(t.ToNatural(t.SearchUpper()), t.NaturalUpper(), 0.0));
  EXPECT_TRUE(testing::CompareMatrices(t.ToNatural(t.SearchLower()), t.NaturalLower(), 0.0));
}

TEST(ScaleBoundRule, ALog10LowerBoundIsOneWhoseLogarithmIsANumber) {
  // The truth: log10 maps (0, inf) onto the numbers and nothing else to one,
  // down to the smallest subnormal (log10(5e-324) = -323.3).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double lower : {-1.0, -5e-324, -0.0, 0.0, nan, 5e-324, 1e-300, 0.5, 1e308}) {
    EXPECT_EQ(ScaleBoundRule(Scale::kLog10, lower).empty(), std::isfinite(std::log10(lower)))
        << lower;
    EXPECT_EQ(ScaleBoundRule(Scale::kLinear, lower), "") << lower;  // finiteness is checked apart
  }
  EXPECT_EQ(ScaleBoundRule(Scale::kLog10, 0.0), "a log10 parameter needs lower > 0");
}

TEST(ParameterTransform, RejectsBadBoundsNamingTheIndex) {
  EXPECT_THROW_MESSAGE(ParameterTransform(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(2.0, 1.0),
                                          {Scale::kLinear, Scale::kLog10}),
                       "bounds\\[1\\] lower = 0: a log10 parameter needs lower > 0");
  EXPECT_THROW_MESSAGE(ParameterTransform(Eigen::Vector2d(0.0, 3.0), Eigen::Vector2d(1.0, 2.0),
                                          {Scale::kLinear, Scale::kLinear}),
                       "bounds\\[1\\] = \\[3, 2\\]");
  EXPECT_THROW_MESSAGE(
      ParameterTransform(Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 2.0), {Scale::kLinear}),
      "1 scales but bounds of sizes 2 and 2");
  // The search box is what the optimisers move in: a linear [0.1, 1e308] is
  // none (SearchIntervalRule), its log10 [-1, 308] is.
  EXPECT_THROW_MESSAGE(ParameterTransform(Eigen::VectorXd::Constant(1, 0.1),
                                          Eigen::VectorXd::Constant(1, 1e308), {Scale::kLinear}),
                       "bounds\\[0\\] = \\[0\\.1, 1e\\+308\\], searched as \\[0\\.1, "
                       "1e\\+308\\]: the interval widened by its width");
  const ParameterTransform log(Eigen::VectorXd::Constant(1, 0.1),
                               Eigen::VectorXd::Constant(1, 1e308), {Scale::kLog10});
  EXPECT_DOUBLE_EQ(log.SearchUpper()[0], 308.0);
}

TEST(TransformedProblem, EvaluatesTheInnerProblemAtNaturalCoordinates) {
  // Cost in natural units: (log10 k - log10 3)^2, minimum at k = 3.
  const FunctionProblem natural(Eigen::VectorXd::Constant(1, 0.01),
                                Eigen::VectorXd::Constant(1, 100.0), [](const Eigen::VectorXd& k) {
                                  const double d = std::log10(k[0] / 3.0);
                                  return d * d;
                                });
  const TransformedProblem search(natural, std::vector<Scale>{Scale::kLog10});
  EXPECT_DOUBLE_EQ(search.LowerBounds()[0], -2.0);
  // At s = log10(30): k = 30, cost = 1 (one decade away).
  EXPECT_NEAR(search.Evaluate(Eigen::VectorXd::Constant(1, std::log10(30.0))).cost, 1.0, 1e-14);
  OptimizerOptions o;
  o.optimizer = "nlopt:LN_BOBYQA";
  o.seed = 1;
  o.max_evaluations = 500;
  const Result r = Minimize(search, o);
  // BOBYQA on a 1-D quadratic in s: exact up to its tolerances (1e-8 in k).
  EXPECT_NEAR(search.transform().ToNatural(r.best_x)[0], 3.0, 1e-6);
}

}  // namespace
}  // namespace quadtune::optim
