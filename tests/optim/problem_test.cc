#include "quadtune/optim/problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "quadtune/optim/minimize.h"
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

// A box near the doubles' end: the optimisers move by up to its width, so
// from there a candidate became inf or NaN (Python's minimize with bounds
// +-1e308 handed the objective inf and returned x = inf).
TEST(SearchIntervalRule, RefusesABoxWhoseMovesLeaveTheDoubles) {
  EXPECT_EQ(SearchIntervalRule(-1.0, 1.0), "");
  EXPECT_EQ(SearchIntervalRule(2.0, 2.0), "");    // a fixed parameter
  EXPECT_EQ(SearchIntervalRule(0.0, 8e307), "");  // 8e307 + 8e307 = 1.6e308
  EXPECT_EQ(SearchIntervalRule(3.0, 2.0), "must be finite with lower <= upper");
  EXPECT_EQ(SearchIntervalRule(0.0, INFINITY), "must be finite with lower <= upper");
  EXPECT_EQ(SearchIntervalRule(NAN, 1.0), "must be finite with lower <= upper");
  const std::string widened = "the interval widened by its width on either side must stay finite";
  for (const auto& [lo, hi] :
       std::vector<std::pair<double, double>>{{-1e308, 1e308}, {0.1, 1e308}, {1e308, 1.7e308}}) {
    EXPECT_NE(SearchIntervalRule(lo, hi).find(widened), std::string::npos) << lo << " " << hi;
  }
}

// The problem a minimiser receives, checked before the first evaluation.
class CountingBox : public Problem {
 public:
  CountingBox(double lower, double upper) : lower_(lower), upper_(upper) {}
  int Dimension() const override { return 2; }
  Eigen::VectorXd LowerBounds() const override { return Eigen::Vector2d(lower_, lower_); }
  Eigen::VectorXd UpperBounds() const override { return Eigen::Vector2d(upper_, upper_); }
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                     const EvaluateOptions&) const override {
    for (size_t i = 0; i < xs.size(); ++i) {
      ++calls;
      out[i].status = EvaluationStatus::kOk;
      out[i].cost = xs[i].cwiseAbs().sum();
    }
  }
  mutable int calls = 0;

 private:
  double lower_, upper_;
};

TEST(ValidateProblem, RefusesBoundsOfPlusMinus1e308BeforeAnyEvaluation) {
  for (const std::string optimizer : {"pso", "cmaes", "random"}) {
    const CountingBox box(-1e308, 1e308);
    OptimizerOptions options;
    options.optimizer = optimizer;
    options.seed = 1;
    options.max_evaluations = 200;
    EXPECT_THROW_MESSAGE(Minimize(box, options),
                         "^Invalid Problem bounds\\[0\\] = \\[-1e\\+308, 1e\\+308\\]: the "
                         "interval widened by its width on either side must stay finite");
    EXPECT_EQ(box.calls, 0) << optimizer;
  }
  // A box well inside the doubles runs as before.
  const CountingBox box(-1e300, 1e300);
  OptimizerOptions options;
  options.seed = 1;
  options.max_evaluations = 200;
  const Result r = Minimize(box, options);
  EXPECT_TRUE(std::isfinite(r.best_cost));
  EXPECT_TRUE(r.best_x.allFinite());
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
