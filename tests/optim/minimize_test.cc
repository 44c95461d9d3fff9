// One body over every optimiser behind Minimize: the common options (seed,
// target cost, progress callback, budgets) must mean the same everywhere.
#include "quadtune/optim/minimize.h"

#include <gtest/gtest.h>

#include <limits>

#include "quadtune/optim/benchmark_functions.h"
#include "tests/optim/half_space_problem.h"
#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

OptimizerOptions Options(const std::string& optimizer, uint64_t seed, int64_t max_evaluations) {
  OptimizerOptions o;
  o.optimizer = optimizer;
  o.seed = seed;
  o.max_evaluations = max_evaluations;
  return o;
}

class EveryOptimizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOptimizer, StopsWhenTheCallbackAsksAndReportsIt) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 3, Eigen::Vector3d(0.5, -1.0, 2.0));
  OptimizerOptions o = Options(GetParam(), 5, 100000);
  int calls = 0;
  Progress last;
  o.callback = [&](const Progress& p) {
    ++calls;
    EXPECT_GE(p.evaluations, last.evaluations);  // progress only moves forward
    EXPECT_LE(p.best_cost, last.evaluations == 0 ? INFINITY : last.best_cost);
    last = p;
    return calls == 3;
  };
  const Result r = Minimize(sphere, o);
  EXPECT_EQ(r.status, Status::kStoppedByCallback) << r.message;
  EXPECT_EQ(calls, 3);  // no call after the one that asked to stop
  EXPECT_EQ(r.evaluations, last.evaluations);
  EXPECT_EQ(r.history.size(), 3u);
  EXPECT_EQ(r.history.back().best_cost, r.best_cost);
  EXPECT_EQ(r.optimizer, GetParam());
  EXPECT_EQ(r.seed, 5u);
}

TEST_P(EveryOptimizer, StopsAtTheTargetCost) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2, Eigen::Vector2d(0.5, -1.0));
  OptimizerOptions o = Options(GetParam(), 5, 200000);
  o.target_cost = 1e-2;  // loose enough for random search to hit it quickly
  const Result r = Minimize(sphere, o);
  EXPECT_EQ(r.status, Status::kTargetReached) << r.message;
  EXPECT_LE(r.best_cost, 1e-2);
  EXPECT_LT(r.evaluations, 200000);
  // It stopped at the first iteration that reached the target.
  ASSERT_GE(r.history.size(), 1u);
  for (size_t k = 0; k + 1 < r.history.size(); ++k) EXPECT_GT(r.history[k].best_cost, 1e-2);
}

TEST_P(EveryOptimizer, RespectsTheEvaluationBudget) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 3);
  const Result r = Minimize(rastrigin, Options(GetParam(), 1, 300));
  EXPECT_LE(r.evaluations, 300) << r.message;
  EXPECT_GT(r.evaluations, 0);
  EXPECT_EQ(r.best_cost, Rastrigin(r.best_x));  // the reported point has the reported cost
}

TEST_P(EveryOptimizer, IsReproducibleFromItsSeed) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 3);
  const Result a = Minimize(rastrigin, Options(GetParam(), 9, 400));
  const Result b = Minimize(rastrigin, Options(GetParam(), 9, 400));
  EXPECT_EQ(a.history, b.history);
  EXPECT_TRUE(testing::CompareMatrices(a.best_x, b.best_x, 0.0));
}

TEST_P(EveryOptimizer, RejectsAnUnsetSeed) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  OptimizerOptions o;
  o.optimizer = GetParam();
  EXPECT_THROW_MESSAGE(Minimize(sphere, o), "Invalid RunOptions::seed = unset");
}

INSTANTIATE_TEST_SUITE_P(Optimizers, EveryOptimizer,
                         ::testing::Values("pso", "cmaes", "random", "ipopt", "nlopt:LN_COBYLA",
                                           "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX",
                                           "nlopt:LN_NELDERMEAD", "nlopt:GN_DIRECT_L",
                                           "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:GN_ESCH",
                                           "nlopt:G_MLSL_LDS"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(Minimize, RejectsAnUnknownOptimizerNamingItAndListingTheValidOnes) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  EXPECT_THROW_MESSAGE(Minimize(sphere, Options("psoo", 1, 100)),
                       "Invalid OptimizerOptions::optimizer = 'psoo': must be one of pso, cmaes, "
                       "random, ipopt, nlopt:<ALG> .*LN_COBYLA");
  EXPECT_THROW_MESSAGE(Minimize(sphere, Options("nlopt:LN_FOO", 1, 100)),
                       "NloptOptions::algorithm = 'LN_FOO'");
}

TEST(Minimize, ListsEveryOptimizerName) {
  const std::vector<std::string> names = OptimizerNames();
  for (const char* expected :
       {"pso", "cmaes", "random", "ipopt", "nlopt:LN_COBYLA", "nlopt:G_MLSL_LDS"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

TEST(Minimize, ValidatesTheChosenOptimizersOptions) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  OptimizerOptions o = Options("pso", 1, 100);
  o.pso.swarm_size = 0;
  EXPECT_THROW_MESSAGE(Minimize(sphere, o), "Invalid PsoOptions::swarm_size = 0: must be > 0");
  o = Options("random", 1, 100);
  o.random.batch_size = -1;
  EXPECT_THROW_MESSAGE(Minimize(sphere, o), "Invalid RandomSearchOptions::batch_size = -1");
  o = Options("ipopt", 1, 100);
  o.ipopt.starts = 0;
  EXPECT_THROW_MESSAGE(Minimize(sphere, o), "Invalid IpoptOptions::starts = 0");
  o = Options("pso", 1, 0);
  EXPECT_THROW_MESSAGE(Minimize(sphere, o), "Invalid RunOptions::max_evaluations = 0: must be > 0");
  o = Options("pso", 1, 100);
  o.threads = 0;
  EXPECT_THROW_MESSAGE(Minimize(sphere, o), "Invalid RunOptions::threads = 0: must be >= 1");
}

TEST(Minimize, EveryConstrainedOptimizerEndsFeasibleOnTheHalfSpace) {
  const HalfSpaceProblem h;
  const FunctionProblem problem = h.Make();
  for (const char* name : {"pso", "ipopt", "nlopt:LN_COBYLA", "nlopt:GN_ISRES", "nlopt:LN_SBPLX"}) {
    const Result r = Minimize(problem, Options(name, 2, 6000));
    EXPECT_TRUE(r.feasible) << name << ": " << r.message;
    ASSERT_EQ(r.best_constraints.size(), 1u) << name;
    EXPECT_LE(r.best_constraints[0], 1e-8) << name;  // RunOptions::constraint_tolerance
    // Feasible points cost at least the constrained optimum, less what the
    // 1e-8 violation allowance buys: |grad f| = 0.2 times 1e-8 / ||n|| < 1e-9.
    EXPECT_GE(r.best_cost, h.OptimalCost() - 1e-9) << name;
  }
}

}  // namespace
}  // namespace quadtune::optim
