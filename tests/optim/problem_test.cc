#include "optim/problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

FunctionProblem Disk() {
  // f = x0 + 2 x1 on the box, with g = x0^2 + x1^2 - 1 <= 0 (the unit disk).
  FunctionProblem p(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2),
                    [](const Eigen::VectorXd& x) { return x[0] + 2 * x[1]; });
  p.AddConstraint("unit_disk", [](const Eigen::VectorXd& x) { return x.squaredNorm() - 1.0; });
  return p;
}

TEST(FunctionProblem, FillsEachOutputByIndexAtAnyThreadCount) {
  const FunctionProblem p = Disk();
  std::vector<Eigen::VectorXd> xs;
  for (int i = 0; i < 50; ++i) xs.push_back(Eigen::Vector2d(0.03 * i - 0.7, 0.5 - 0.02 * i));
  ThreadPool pool(3);
  std::vector<Evaluation> serial(xs.size()), parallel(xs.size());
  p.EvaluateBatch(xs, serial, {});
  EvaluateOptions threaded;
  threaded.pool = &pool;
  p.EvaluateBatch(xs, parallel, threaded);
  for (size_t i = 0; i < xs.size(); ++i) {
    EXPECT_EQ(serial[i].status, EvaluationStatus::kOk);
    EXPECT_EQ(serial[i].cost, xs[i][0] + 2 * xs[i][1]);  // the function itself, exactly
    EXPECT_EQ(parallel[i].cost, serial[i].cost);
    EXPECT_EQ(parallel[i].constraints, serial[i].constraints);
  }
}

TEST(FunctionProblem, SkipsTheCostOfInfeasiblePointsWhenAsked) {
  const FunctionProblem p = Disk();
  const std::vector<Eigen::VectorXd> xs = {Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(1.5, 1.5)};
  std::vector<Evaluation> out(2);
  EvaluateOptions skip;
  skip.skip_cost_when_infeasible = true;
  p.EvaluateBatch(xs, out, skip);
  EXPECT_EQ(out[0].status, EvaluationStatus::kOk);
  EXPECT_EQ(out[1].status, EvaluationStatus::kSkippedInfeasible);
  EXPECT_TRUE(std::isinf(out[1].cost));
  EXPECT_EQ(out[1].constraints[0], 3.5);  // 1.5^2 + 1.5^2 - 1, exact in binary
  EXPECT_EQ(p.CostCalls(), 1);
}

TEST(FunctionProblem, FlagsNonFiniteCostsAsDiverged) {
  const FunctionProblem p(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1),
                          [](const Eigen::VectorXd& x) { return x[0] > 0.5 ? NAN : x[0]; });
  EXPECT_EQ(p.Evaluate(Eigen::VectorXd::Constant(1, 0.2)).status, EvaluationStatus::kOk);
  const Evaluation e = p.Evaluate(Eigen::VectorXd::Constant(1, 0.7));
  EXPECT_EQ(e.status, EvaluationStatus::kDiverged);
  EXPECT_TRUE(std::isinf(e.cost));
}

TEST(FunctionProblem, RejectsInvertedOrNonFiniteBoundsNamingTheIndex) {
  auto f = [](const Eigen::VectorXd&) { return 0.0; };
  EXPECT_THROW_MESSAGE(FunctionProblem(Eigen::Vector2d(0, 3), Eigen::Vector2d(1, 2), f),
                       "Invalid FunctionProblem bounds\\[1\\] = \\[3, 2\\]: must be finite "
                       "with lower <= upper");
  EXPECT_THROW_MESSAGE(FunctionProblem(Eigen::Vector2d(0, -INFINITY), Eigen::Vector2d(1, 2), f),
                       "bounds\\[1\\]");
  EXPECT_THROW_MESSAGE(FunctionProblem(Eigen::VectorXd(0), Eigen::VectorXd(0), f), "dimension = 0");
  EXPECT_THROW_MESSAGE(FunctionProblem(Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1), f),
                       "lower has 2 entries, upper has 3");
  FunctionProblem p(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), f);
  EXPECT_THROW_MESSAGE(p.SetParameterNames({"a"}), "1 names for dimension 2");
}

TEST(Problem, DefaultNamesAreNumbered) {
  const FunctionProblem p = Disk();
  EXPECT_EQ(p.ParameterNames(), (std::vector<std::string>{"x0", "x1"}));
  EXPECT_EQ(p.ConstraintNames(), (std::vector<std::string>{"unit_disk"}));
  EXPECT_NO_THROW(ValidateProblem(p));
}

TEST(TotalViolation, SumsPositivePartsAndTreatsNanAsInfinite) {
  EXPECT_EQ(TotalViolation(std::vector<double>{-1.0, 0.5, 2.0}), 2.5);
  EXPECT_TRUE(std::isinf(TotalViolation(std::vector<double>{-1.0, NAN})));
  EXPECT_EQ(TotalViolation(std::vector<double>{}), 0.0);
}

}  // namespace
}  // namespace quadtune::optim
