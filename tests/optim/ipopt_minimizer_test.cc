#include "quadtune/optim/ipopt_minimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quadtune/optim/benchmark_functions.h"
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

TEST(Ipopt, FindsTheProjectionOntoAHalfSpaceToOneMillionth) {
  const HalfSpaceProblem h;
  const FunctionProblem problem = h.Make();
  const Result r = MinimizeIpopt(problem, Budget(1, 3000), IpoptOptions{});
  EXPECT_EQ(r.status, Status::kConverged) << r.message;
  EXPECT_TRUE(r.feasible) << r.message;
  // Central differences are exact for a quadratic and a linear constraint up
  // to rounding (~1e-10), so Ipopt's tol = 1e-9 leaves x within 1e-6.
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, h.Optimum(), 1e-6)) << r.message;
}

TEST(Ipopt, SolvesRosenbrockFromTheClassicStart) {
  const BenchmarkProblem rosenbrock(BenchmarkFunction::kRosenbrock, 2);
  RunOptions run = Budget(1, 5000);
  run.initial_points = {Eigen::Vector2d(-1.2, 1.0)};
  const Result r = MinimizeIpopt(rosenbrock, run, IpoptOptions{});
  // L-BFGS with finite differences reaches ~1e-10 here; 1e-6 leaves margin
  // for the gradient error of order h^2 * f''' ~ 1e-9.
  EXPECT_LT(r.best_cost, 1e-6) << r.message;
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, rosenbrock.Optimum(), 1e-3));
}

TEST(Ipopt, EvaluatesEachGradientAsOneBatchOfTwoNPoints) {
  std::vector<size_t> batch_sizes;
  class Recorder : public FunctionProblem {
   public:
    explicit Recorder(std::vector<size_t>* sizes)
        : FunctionProblem(
              Eigen::VectorXd::Constant(3, -2.0), Eigen::VectorXd::Constant(3, 2.0),
              [](const Eigen::VectorXd& x) { return (x.array() - 0.5).square().sum(); }),
          sizes_(sizes) {}
    void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                       const EvaluateOptions& o) const override {
      sizes_->push_back(xs.size());
      FunctionProblem::EvaluateBatch(xs, out, o);
    }

   private:
    std::vector<size_t>* sizes_;
  } recorder(&batch_sizes);
  const Result r = MinimizeIpopt(recorder, Budget(1, 1000), IpoptOptions{});
  EXPECT_EQ(r.status, Status::kConverged) << r.message;
  for (size_t s : batch_sizes) EXPECT_TRUE(s == 1 || s == 6) << s;  // a point, or 2n = 6
  EXPECT_NE(std::find(batch_sizes.begin(), batch_sizes.end(), 6u), batch_sizes.end());
}

TEST(Ipopt, ExceptionInTheObjectivePropagatesCleanly) {
  int calls = 0;
  const FunctionProblem problem(Eigen::VectorXd::Constant(2, -1.0), Eigen::VectorXd::Ones(2),
                                [&](const Eigen::VectorXd& x) -> double {
                                  if (++calls == 12) throw std::runtime_error("simulation blew up");
                                  return (x.array() - 0.3).square().sum();
                                });
  EXPECT_THROW_MESSAGE(MinimizeIpopt(problem, Budget(1, 1000), IpoptOptions{}),
                       "simulation blew up");
  // After the throw, Ipopt gets no further evaluations. On one thread the
  // batch in flight runs inline in index order, so it ends at the throwing
  // point: call 12.
  EXPECT_EQ(calls, 12);
}

TEST(Ipopt, PassesOptionsThroughAndRejectsUnknownOnes) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2, Eigen::Vector2d(1.0, -1.0));
  IpoptOptions options;
  options.ipopt_options = {{"max_iter", 2}};
  const Result r = MinimizeIpopt(sphere, Budget(1, 1000), options);
  EXPECT_EQ(r.status, Status::kMaxIterations) << r.message;
  options.ipopt_options = {{"no_such_option", std::string("yes")}};
  EXPECT_THROW_MESSAGE(MinimizeIpopt(sphere, Budget(1, 1000), options),
                       "IpoptOptions::ipopt_options\\['no_such_option'\\]");
  IpoptOptions step;
  step.finite_difference_relative_step = 0.0;
  EXPECT_THROW_MESSAGE(MinimizeIpopt(sphere, Budget(1, 1000), step),
                       "IpoptOptions::finite_difference_relative_step = 0");
}

TEST(Ipopt, MultiStartFindsTheDeeperOfTwoWells) {
  // f = (x^2 - 4)^2 + x: wells near x = +2 (f ~ 2) and x = -2 (f ~ -2).
  const auto f = [](const Eigen::VectorXd& x) {
    return (x[0] * x[0] - 4.0) * (x[0] * x[0] - 4.0) + x[0];
  };
  const FunctionProblem wells(Eigen::VectorXd::Constant(1, -4.0), Eigen::VectorXd::Constant(1, 4.0),
                              f);
  // Truth by a fine grid (spacing 1e-5: the minimum value is within 1e-9).
  double truth = INFINITY;
  for (double x = -4.0; x <= 4.0; x += 1e-5)
    truth = std::min(truth, f(Eigen::VectorXd::Constant(1, x)));
  RunOptions run = Budget(3, 2000);
  run.initial_points = {Eigen::VectorXd::Constant(1, 2.0)};  // at the bottom of the shallow well
  const Result one = MinimizeIpopt(wells, run, IpoptOptions{});
  IpoptOptions many;
  many.starts = 8;
  const Result multi = MinimizeIpopt(wells, run, many);
  EXPECT_GT(one.best_cost, 1.0);  // stuck in the shallow well, as expected of a local method
  EXPECT_NEAR(multi.best_cost, truth, 1e-8) << multi.message;
  EXPECT_LE(multi.evaluations, 2000);
}

}  // namespace
}  // namespace quadtune::optim
