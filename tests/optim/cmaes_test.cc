#include "quadtune/optim/cmaes.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "quadtune/optim/benchmark_functions.h"
#include "quadtune/optim/minimize.h"
#include "tests/optim/half_space_problem.h"
#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

RunOptions Budget(uint64_t seed, int64_t max_evaluations) {
  RunOptions run;
  run.seed = seed;
  run.max_evaluations = max_evaluations;
  return run;
}

// A fixed rotation (Q of the QR of a seeded Gaussian matrix).
Eigen::MatrixXd Rotation(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ();
}

// f = sum_i 10^(6 i / (n - 1)) (R (x - s))_i^2: condition 1e6, axes rotated.
double RotatedEllipsoid(const Eigen::MatrixXd& r, const Eigen::VectorXd& s,
                        const Eigen::VectorXd& x) {
  const Eigen::VectorXd z = r * (x - s);
  double f = 0.0;
  const int n = static_cast<int>(z.size());
  for (int i = 0; i < n; ++i) f += std::pow(10.0, 6.0 * i / (n - 1)) * z[i] * z[i];
  return f;
}

// Records every batch the optimiser sends, in order.
class BatchLog : public ForwardingProblem {
 public:
  using ForwardingProblem::ForwardingProblem;
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                     const EvaluateOptions& options) const override {
    sizes.push_back(static_cast<int>(xs.size()));
    for (const Eigen::VectorXd& x : xs) points.push_back(x);
    thresholds_passed = thresholds_passed || !options.thresholds.empty();
    inner_.EvaluateBatch(xs, out, options);
  }
  mutable std::vector<int> sizes;
  mutable std::vector<Eigen::VectorXd> points;
  mutable bool thresholds_passed = false;
};

TEST(Cmaes, DefaultPopulationIsHansensFourPlusThreeLogN) {
  // 4 + floor(3 ln n): n = 2 -> 6, 5 -> 8, 10 -> 10, 100 -> 17.
  const CmaesOptions o;
  EXPECT_EQ(o.PopulationFor(2), 6);
  EXPECT_EQ(o.PopulationFor(5), 8);
  EXPECT_EQ(o.PopulationFor(10), 10);
  EXPECT_EQ(o.PopulationFor(100), 17);
  CmaesOptions fixed;
  fixed.population = 20;
  EXPECT_EQ(fixed.PopulationFor(3), 20);
}

TEST(Cmaes, ReachesOneInTenBillionOnFiveDimensionalShiftedSphereForFiveSeeds) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 5, Eigen::VectorXd::Constant(5, 1.3));
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Result r = MinimizeCmaes(sphere, Budget(seed, 3000), CmaesOptions{});
    EXPECT_LT(r.best_cost, 1e-10) << "seed " << seed << ": " << r.message;
    EXPECT_LE(r.evaluations, 3000);
    EXPECT_EQ(r.seed, seed);
    // The reported cost is the cost of the reported point (independent check).
    EXPECT_EQ(r.best_cost, Sphere(r.best_x - sphere.Optimum()));
  }
}

TEST(Cmaes, LearnsARotatedIllConditionedEllipsoidInFourDimensions) {
  const int n = 4;
  const Eigen::MatrixXd r = Rotation(n, 5);
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(n, -1.5, 2.0);
  const FunctionProblem problem(
      Eigen::VectorXd::Constant(n, -5.0), Eigen::VectorXd::Constant(n, 5.0),
      [&](const Eigen::VectorXd& x) { return RotatedEllipsoid(r, s, x); });
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    for (bool active : {false, true}) {
      CmaesOptions o;
      o.active = active;
      const Result result = MinimizeCmaes(problem, Budget(seed, 4000), o);
      // f < 1e-10 with condition 1e6 puts every coordinate within 1e-5 of s:
      // the covariance must have learnt the rotated axes.
      EXPECT_LT(result.best_cost, 1e-10)
          << "seed " << seed << " active " << active << ": " << result.message;
      EXPECT_TRUE(testing::CompareMatrices(result.best_x, s, 1e-4));
    }
  }
}

TEST(Cmaes, ReachesOneInTenBillionOnThreeDimensionalRosenbrockForFiveSeeds) {
  const BenchmarkProblem rosenbrock(BenchmarkFunction::kRosenbrock, 3);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Result r = MinimizeCmaes(rosenbrock, Budget(seed, 6000), CmaesOptions{});
    EXPECT_LT(r.best_cost, 1e-10) << "seed " << seed << ": " << r.message;
    EXPECT_TRUE(testing::CompareMatrices(r.best_x, rosenbrock.Optimum(), 1e-4));
  }
}

TEST(Cmaes, EveryGenerationIsOneBatchOfLambdaAndNoThresholdsArePassed) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 5);
  const BatchLog log(sphere);
  CmaesOptions o;
  o.tol_fun = o.tol_x = 0.0;
  const Result r = MinimizeCmaes(log, Budget(3, 800), o);
  ASSERT_EQ(log.sizes.size(), 100u);  // 800 / lambda = 8
  for (int size : log.sizes) EXPECT_EQ(size, 8);
  EXPECT_EQ(r.iterations, 100);
  EXPECT_EQ(r.history.size(), 100u);
  // Exact early stopping has nothing exact to offer CMA-ES (see cmaes.h).
  EXPECT_FALSE(log.thresholds_passed);
}

TEST(Cmaes, SameSeedGivesBitIdenticalResultsAtOneAndTwoThreads) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 5,
                                   Eigen::VectorXd::Constant(5, 0.7));
  for (bool active : {false, true}) {
    CmaesOptions o;
    o.active = active;
    o.restarts = 3;
    RunOptions one = Budget(42, 3000);
    RunOptions two = one;
    two.threads = 2;
    const Result a = MinimizeCmaes(rastrigin, one, o);
    const Result b = MinimizeCmaes(rastrigin, two, o);
    ASSERT_EQ(a.history.size(), b.history.size());
    for (size_t k = 0; k < a.history.size(); ++k) EXPECT_EQ(a.history[k], b.history[k]) << k;
    EXPECT_TRUE(testing::CompareMatrices(a.best_x, b.best_x, 0.0));
    EXPECT_EQ(std::memcmp(&a.best_cost, &b.best_cost, sizeof(double)), 0);
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.message, b.message);
    const Result c = MinimizeCmaes(rastrigin, Budget(43, 3000), o);
    EXPECT_NE(a.history.front().best_cost, c.history.front().best_cost);
  }
}

TEST(Cmaes, StartsFromTheGivenPointOrTheBoxCentre) {
  const FunctionProblem problem(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Constant(2, 10.0),
                                [](const Eigen::VectorXd& x) { return x.squaredNorm(); });
  for (bool given : {false, true}) {
    const BatchLog log(problem);
    RunOptions run = Budget(1, 6000);
    const Eigen::Vector2d start(8.0, 2.0);
    if (given) run.initial_points = {start};
    CmaesOptions o;
    o.initial_sigma = 0.01;  // 0.1 of 10: the first batch stays near its mean
    MinimizeCmaes(log, run, o);
    ASSERT_GE(log.sizes.size(), 1u);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int k = 0; k < log.sizes[0]; ++k) mean += log.points[k];
    mean /= log.sizes[0];
    const Eigen::Vector2d expected = given ? start : Eigen::Vector2d(5.0, 5.0);
    // 6 samples of sd 0.1: their mean is within 0.4 of the centre (> 5 sd).
    EXPECT_TRUE(testing::CompareMatrices(mean, expected, 0.4)) << mean.transpose();
  }
}

TEST(Cmaes, EndsAtTheBoundWhenTheOptimumIsOutsideOrOnTheBoxAndNeverEvaluatesOutside) {
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(4, -1.0);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(4, 2.0);
  // Coordinates 0 and 1 want to go past the bounds, 2 sits on the lower
  // bound, 3 is inside.
  const Eigen::Vector4d target(3.5, -4.0, -1.0, 0.5);
  const Eigen::Vector4d expected(2.0, -1.0, -1.0, 0.5);
  std::atomic<int> outside{0};
  const FunctionProblem problem(lower, upper, [&](const Eigen::VectorXd& x) {
    if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) ++outside;
    return (x - target).squaredNorm();
  });
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    for (bool active : {false, true}) {
      CmaesOptions o;
      o.active = active;
      const Result r = MinimizeCmaes(problem, Budget(seed, 4000), o);
      // TolFun (1e-12 on costs) leaves each coordinate within about
      // sqrt(1e-12) = 1e-6 of its optimum: 1e-5 is the tolerance.
      EXPECT_TRUE(testing::CompareMatrices(r.best_x, expected, 1e-5))
          << "seed " << seed << ": " << r.best_x.transpose() << " " << r.message;
      EXPECT_NEAR(r.best_cost, (expected - target).squaredNorm(), 1e-9);
    }
  }
  EXPECT_EQ(outside.load(), 0);
}

TEST(Cmaes, ResamplingKeepsEveryPointInTheBoxAndLearnsARotatedEllipsoid) {
  const int n = 4;
  const Eigen::MatrixXd r = Rotation(n, 5);
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(n, -1.5, 2.0);
  std::atomic<int> outside{0};
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -5.0);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(n, 5.0);
  const FunctionProblem problem(lower, upper, [&](const Eigen::VectorXd& x) {
    if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) ++outside;
    return RotatedEllipsoid(r, s, x);
  });
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    CmaesOptions o;
    o.boundary = CmaesOptions::Boundary::kResample;
    o.initial_sigma = 1.0;  // a whole box: many first samples are redrawn
    const Result result = MinimizeCmaes(problem, Budget(seed, 4000), o);
    EXPECT_LT(result.best_cost, 1e-10) << "seed " << seed << ": " << result.message;
  }
  EXPECT_EQ(outside.load(), 0);
}

TEST(Cmaes, TolFunRestartsAtTheHandWorkedGenerationsAndDoublesThePopulation) {
  // A constant cost: every generation's costs have range 0, so TolFun fires
  // as soon as its window of 10 + ceil(30 n / lambda) generations is full.
  // n = 2: lambda 6 -> 10 + 10 = 20 generations; 12 -> 10 + 5 = 15;
  // 24 -> 10 + ceil(2.5) = 13. Two restarts: 20 x 6 + 15 x 12 + 13 x 24.
  const FunctionProblem flat(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                             [](const Eigen::VectorXd&) { return 1.0; });
  CmaesOptions o;
  o.restarts = 2;
  const BatchLog log(flat);
  const Result r = MinimizeCmaes(log, Budget(9, 100000), o);
  std::vector<int> expected;
  expected.insert(expected.end(), 20, 6);
  expected.insert(expected.end(), 15, 12);
  expected.insert(expected.end(), 13, 24);
  EXPECT_EQ(log.sizes, expected);
  EXPECT_EQ(r.status, Status::kConverged) << r.message;
  EXPECT_EQ(r.evaluations, 20 * 6 + 15 * 12 + 13 * 24);
  EXPECT_EQ(r.iterations, 48);
  EXPECT_NE(r.message.find("TolFun"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("2 restarts"), std::string::npos) << r.message;

  // Without restarts the run ends at the first stop.
  const BatchLog single(flat);
  const Result s = MinimizeCmaes(single, Budget(9, 100000), CmaesOptions{});
  EXPECT_EQ(single.sizes, std::vector<int>(20, 6));
  EXPECT_EQ(s.status, Status::kConverged);
  // tol_fun = 0 switches TolFun off: the budget ends the run.
  CmaesOptions off;
  off.tol_fun = 0.0;
  const Result b = MinimizeCmaes(flat, Budget(9, 600), off);
  EXPECT_EQ(b.status, Status::kMaxEvaluations);
  EXPECT_EQ(b.evaluations, 600);
}

TEST(Cmaes, TheRestartedRunStartsFromTheNextGivenPoint) {
  const FunctionProblem flat(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Constant(2, 10.0),
                             [](const Eigen::VectorXd&) { return 1.0; });
  CmaesOptions o;
  o.restarts = 1;
  o.initial_sigma = 0.01;
  RunOptions run = Budget(2, 100000);
  run.initial_points = {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(9.0, 3.0)};
  const BatchLog log(flat);
  MinimizeCmaes(log, run, o);
  ASSERT_EQ(log.sizes.size(), 35u);  // 20 generations of 6, then 15 of 12
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int k = 0; k < 12; ++k) mean += log.points[20 * 6 + k];
  mean /= 12.0;
  EXPECT_TRUE(testing::CompareMatrices(mean, Eigen::Vector2d(9.0, 3.0), 0.3)) << mean.transpose();
  run.initial_points.push_back(Eigen::Vector2d(5.0, 5.0));  // three points, two runs
  EXPECT_THROW(MinimizeCmaes(flat, run, o), std::invalid_argument);
}

TEST(Cmaes, TheBudgetIsHardAndAGenerationThatDoesNotFitIsNeverStarted) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 5);  // lambda 8
  for (int64_t budget : {8, 15, 100, 1001}) {
    const BatchLog log(sphere);
    const Result r = MinimizeCmaes(log, Budget(4, budget), CmaesOptions{});
    int64_t points = 0;
    for (int size : log.sizes) points += size;
    EXPECT_EQ(points, budget / 8 * 8) << budget;
    EXPECT_EQ(r.evaluations, points);
    EXPECT_EQ(r.status, Status::kMaxEvaluations) << r.message;
  }
  // A restart whose doubled population no longer fits ends the run.
  const FunctionProblem flat(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                             [](const Eigen::VectorXd&) { return 1.0; });
  CmaesOptions o;
  o.restarts = 5;
  const BatchLog log(flat);
  const Result r = MinimizeCmaes(log, Budget(1, 120 + 11), o);  // 20 x 6, then 12 > 11 left
  EXPECT_EQ(log.sizes, std::vector<int>(20, 6));
  EXPECT_EQ(r.status, Status::kMaxEvaluations) << r.message;
  EXPECT_THROW(MinimizeCmaes(sphere, Budget(1, 7), CmaesOptions{}), std::invalid_argument);
}

TEST(Cmaes, RanksFeasibleBeforeInfeasibleWhateverTheCost) {
  // minimise |x|^2 subject to x0 + x1 >= 1: the optimum (0.5, 0.5) is on the
  // constraint; ranking by cost alone would go to the infeasible (0, 0).
  FunctionProblem problem(Eigen::VectorXd::Constant(2, -2.0), Eigen::VectorXd::Constant(2, 2.0),
                          [](const Eigen::VectorXd& x) { return x.squaredNorm(); });
  problem.AddConstraint("sum", [](const Eigen::VectorXd& x) { return 1.0 - x.sum(); });
  RunOptions run = Budget(6, 3000);
  run.initial_points = {Eigen::Vector2d(-1.5, -1.5)};  // start deep in the infeasible region
  const Result r = MinimizeCmaes(problem, run, CmaesOptions{});
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, Eigen::Vector2d(0.5, 0.5), 1e-3)) << r.message;
  EXPECT_NEAR(r.best_cost, 0.5, 1e-5);
  // Infeasible points are ranked by violation alone: their costs were skipped.
  EXPECT_LT(problem.CostCalls(), r.evaluations);
}

TEST(Cmaes, FindsTheProjectionOntoAHalfSpace) {
  const HalfSpaceProblem h;
  const FunctionProblem problem = h.Make();
  const Result r = MinimizeCmaes(problem, Budget(3, 6000), CmaesOptions{});
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, h.Optimum(), 1e-3)) << r.message;
  ASSERT_EQ(r.best_constraints.size(), 1u);
  EXPECT_LE(r.best_constraints[0], 1e-8);
}

TEST(Cmaes, ReportsInfeasibleAndMinimisesTheViolationWhenNothingIsFeasible) {
  FunctionProblem problem(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                          [](const Eigen::VectorXd& x) { return x.sum(); });
  problem.AddConstraint("impossible", [](const Eigen::VectorXd& x) { return 3.0 - x.sum(); });
  const Result r = MinimizeCmaes(problem, Budget(1, 600), CmaesOptions{});
  EXPECT_EQ(r.status, Status::kInfeasible);
  EXPECT_FALSE(r.feasible);
  // Least violation at the corner (1, 1): violation 1.
  EXPECT_NEAR(r.best_constraints[0], 1.0, 1e-6);
  EXPECT_EQ(problem.CostCalls(), 0);
}

TEST(Cmaes, HonoursTargetIterationsAndCallback) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 3);
  RunOptions run = Budget(1, 100000);
  run.target_cost = 1e-3;
  Result r = MinimizeCmaes(sphere, run, CmaesOptions{});
  EXPECT_EQ(r.status, Status::kTargetReached);
  EXPECT_LE(r.best_cost, 1e-3);
  run = Budget(1, 100000);
  run.max_iterations = 7;
  r = MinimizeCmaes(sphere, run, CmaesOptions{});
  EXPECT_EQ(r.status, Status::kMaxIterations);
  EXPECT_EQ(r.iterations, 7);
  run = Budget(1, 100000);
  run.callback = [](const Progress& p) { return p.iteration == 3; };
  r = MinimizeCmaes(sphere, run, CmaesOptions{});
  EXPECT_EQ(r.status, Status::kStoppedByCallback);
  EXPECT_EQ(r.iterations, 3);
}

TEST(Cmaes, MinimizeRunsItByNameAndChecksTheBudgetForTheDimension) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 10);  // lambda 10
  OptimizerOptions o;
  o.optimizer = "cmaes";
  o.seed = 2;
  o.max_evaluations = 2000;
  const Result r = Minimize(sphere, o);
  EXPECT_EQ(r.optimizer, "cmaes");
  EXPECT_LT(r.best_cost, 1e-6) << r.message;
  const std::vector<std::string> names = OptimizerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "cmaes"), names.end());
  o.max_evaluations = 9;
  try {
    o.Validate(10);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("CmaesOptions::population = 10"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(o.Validate(2));  // lambda 6 <= 9
}

TEST(Cmaes, RejectsInvalidOptionsNamingTheField) {
  auto message = [](auto edit) {
    CmaesOptions o;
    edit(o);
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(message([](CmaesOptions& o) { o.population = 1; }),
            "Invalid CmaesOptions::population = 1: must be 0 (default) or >= 2");
  EXPECT_EQ(message([](CmaesOptions& o) { o.initial_sigma = 0.0; }),
            "Invalid CmaesOptions::initial_sigma = 0: must be in (0, 1]");
  EXPECT_EQ(message([](CmaesOptions& o) { o.restarts = -1; }),
            "Invalid CmaesOptions::restarts = -1: must be >= 0 (0 = off)");
  EXPECT_EQ(message([](CmaesOptions& o) { o.tol_fun = -1.0; }),
            "Invalid CmaesOptions::tol_fun = -1: must be >= 0");
  EXPECT_EQ(message([](CmaesOptions& o) { o.max_condition = 1.0; }),
            "Invalid CmaesOptions::max_condition = 1: must be > 1");
  EXPECT_EQ(message([](CmaesOptions&) {}), "no throw");
}

}  // namespace
}  // namespace quadtune::optim
