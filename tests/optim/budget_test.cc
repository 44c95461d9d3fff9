// Budgets are hard: every optimiser, on budgets that are multiples of
// nothing, evaluates at most max_evaluations points, and reports exactly the
// number of points it evaluated. The truth is counted outside the optimiser,
// by a wrapper around the problem.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/optim/benchmark_functions.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/problem.h"
#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

// Counts every point handed to EvaluateBatch, whoever asks for it.
class CountingProblem : public ForwardingProblem {
 public:
  using ForwardingProblem::ForwardingProblem;
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                     const EvaluateOptions& options) const override {
    points_ += static_cast<int64_t>(xs.size());
    inner_.EvaluateBatch(xs, out, options);
  }
  int64_t points() const { return points_.load(); }

 private:
  mutable std::atomic<int64_t> points_{0};
};

// Rastrigin with a fine ripple: many local minima and a finite-difference
// gradient that misleads, so that gradient methods backtrack often (Ipopt's
// line search tries several points per iteration) and converge late.
FunctionProblem RippledRastrigin(int n) {
  return FunctionProblem(Eigen::VectorXd::Constant(n, -5.12), Eigen::VectorXd::Constant(n, 5.12),
                         [](const Eigen::VectorXd& x) {
                           double ripple = 0.0;
                           for (Eigen::Index i = 0; i < x.size(); ++i) {
                             ripple += 1e-3 * std::sin(3e4 * x[i]);
                           }
                           return Rastrigin(x) + ripple;
                         });
}

struct Case {
  std::string optimizer;
  int starts = 1;  // for nlopt and ipopt
};

std::vector<Case> EveryOptimizer() {
  std::vector<Case> cases = {{"pso"}, {"cmaes"}, {"random"}, {"ipopt", 1}, {"ipopt", 3}};
  for (const std::string& name : OptimizerNames()) {
    if (name.rfind("nlopt:", 0) != 0) continue;
    cases.push_back({name, 1});
    cases.push_back({name, 4});
  }
  return cases;
}

TEST(Budget, EveryOptimizerEvaluatesAtMostMaxEvaluationsAndCountsThemExactly) {
  constexpr int kDimension = 3;
  const FunctionProblem inner = RippledRastrigin(kDimension);
  for (const int64_t budget : {45, 601, 3001}) {
    for (const Case& c : EveryOptimizer()) {
      SCOPED_TRACE(c.optimizer + " starts " + std::to_string(c.starts) + " budget " +
                   std::to_string(budget));
      const CountingProblem problem(inner);
      OptimizerOptions o;
      o.optimizer = c.optimizer;
      o.seed = 7;
      o.max_evaluations = budget;
      o.nlopt.starts = c.starts;
      o.ipopt.starts = c.starts;
      o.ipopt.tolerance = 1e-14;  // let the budget, not convergence, end most runs
      Result r;
      try {
        r = Minimize(problem, o);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "threw: " << e.what();
        continue;
      }
      EXPECT_LE(problem.points(), budget) << r.message;
      EXPECT_EQ(r.evaluations, problem.points()) << r.message;
      for (const HistoryEntry& h : r.history) EXPECT_LE(h.evaluations, budget);
    }
  }
}

TEST(Budget, IpoptStopsInsideAnIterationWithStatusMaxEvaluations) {
  const FunctionProblem inner = RippledRastrigin(3);
  for (const int64_t budget : {45, 601, 3001}) {
    SCOPED_TRACE("budget " + std::to_string(budget));
    const CountingProblem problem(inner);
    OptimizerOptions o;
    o.optimizer = "ipopt";
    o.seed = 7;
    o.max_evaluations = budget;
    o.ipopt.tolerance = 1e-14;
    const Result r = Minimize(problem, o);
    EXPECT_LE(problem.points(), budget);
    EXPECT_EQ(r.evaluations, problem.points());
    // The ripple keeps Ipopt from converging: the budget ends every run.
    EXPECT_EQ(r.status, Status::kMaxEvaluations) << r.message;
    std::cout << "budget " << budget << ": " << r.evaluations << " evaluations, " << r.message
              << "\n";
  }
}

TEST(Budget, IpoptRefusesMoreStartsThanTheBudgetCanRun) {
  const FunctionProblem problem = RippledRastrigin(3);  // 2 n + 1 = 7 points per start
  OptimizerOptions o;
  o.optimizer = "ipopt";
  o.seed = 1;
  o.max_evaluations = 45;
  o.ipopt.starts = 7;  // 7 * 7 = 49 > 45
  EXPECT_THROW_MESSAGE(Minimize(problem, o),
                       "Invalid IpoptOptions::starts = 7: .*7 \\* 7 = 49.*max_evaluations = "
                       "45; lower starts to at most 6");
  EXPECT_THROW_MESSAGE(o.Validate(3), "Invalid IpoptOptions::starts = 7");
  EXPECT_THROW_MESSAGE(MinimizeIpopt(problem, o, o.ipopt), "Invalid IpoptOptions::starts");
  o.ipopt.starts = 6;  // 42 <= 45 runs, and within budget
  const Result r = Minimize(problem, o);
  EXPECT_LE(r.evaluations, 45);
  EXPECT_GT(r.evaluations, 0);
}

TEST(Budget, NloptAndPsoRefuseBudgetsThatCannotRunOnce) {
  const FunctionProblem problem = RippledRastrigin(3);
  OptimizerOptions o;
  o.seed = 1;
  o.max_evaluations = 45;
  o.optimizer = "nlopt:LN_COBYLA";
  o.nlopt.starts = 46;
  EXPECT_THROW_MESSAGE(Minimize(problem, o),
                       "Invalid NloptOptions::starts = 46: more starts "
                       "than max_evaluations = 45");
  o.optimizer = "pso";
  o.pso.swarm_size = 46;
  EXPECT_THROW_MESSAGE(o.Validate(),
                       "Invalid PsoOptions::swarm_size = 46: larger than "
                       "max_evaluations = 45");
}

}  // namespace
}  // namespace quadtune::optim
