#include "quadtune/optim/nlopt_minimizer.h"

#include <gtest/gtest.h>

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

NloptOptions Algorithm(const std::string& name) {
  NloptOptions o;
  o.algorithm = name;
  return o;
}

TEST(Nlopt, CobylaFindsTheProjectionOntoAHalfSpaceToOneMillionth) {
  const HalfSpaceProblem h;
  const FunctionProblem problem = h.Make();
  const Result r = MinimizeNlopt(problem, Budget(1, 2000), Algorithm("LN_COBYLA"));
  EXPECT_TRUE(r.feasible) << r.message;
  // COBYLA's linear models are exact for the linear constraint, so the
  // projection is found to its x tolerance (1e-10 relative), far below 1e-6.
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, h.Optimum(), 1e-6)) << r.message;
  EXPECT_NEAR(r.best_cost, h.OptimalCost(), 1e-9);
  EXPECT_EQ(r.optimizer, "nlopt:LN_COBYLA");
}

TEST(Nlopt, BobyqaTakesConstraintsThroughAuglag) {
  const HalfSpaceProblem h;
  const FunctionProblem problem = h.Make();
  const Result r = MinimizeNlopt(problem, Budget(1, 5000), Algorithm("LN_BOBYQA"));
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_NE(r.message.find("AUGLAG"), std::string::npos) << r.message;
  // The augmented Lagrangian converges to the multiplier from outside-in;
  // 1e-4 is what its default penalty updates reach within the budget.
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, h.Optimum(), 1e-4)) << r.message;
}

TEST(Nlopt, LocalAlgorithmsSolveRosenbrock) {
  const BenchmarkProblem rosenbrock(BenchmarkFunction::kRosenbrock, 2);
  for (const char* name : {"LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD"}) {
    RunOptions run = Budget(4, 6000);
    run.initial_points = {Eigen::Vector2d(-1.2, 1.0)};  // the classic start
    const Result r = MinimizeNlopt(rosenbrock, run, Algorithm(name));
    // 1e-6 in f: all three reach it (COBYLA, with linear models, does not:
    // 5e-5 measured) from (-1.2, 1) well within 6000 evaluations.
    EXPECT_LT(r.best_cost, 1e-6) << name << ": " << r.message;
  }
}

TEST(Nlopt, GlobalAlgorithmsFindTheShiftedAckleyOptimum) {
  const BenchmarkProblem ackley(BenchmarkFunction::kAckley, 2, Eigen::Vector2d(0.5, -0.3));
  struct Case {
    const char* name;
    double bound;  // what each reaches in 4000 evaluations, with margin
  };
  // DIRECT-L, CRS2 and MLSL (with BOBYQA) polish to ~1e-10 (measured);
  // the evolutionary ISRES and ESCH only get into the central basin (f below
  // ~2.6, the nearest local minima), measured 0.22 and 0.20 for seed 2.
  for (const Case& c : {Case{"GN_DIRECT_L", 1e-6}, Case{"GN_CRS2_LM", 1e-6},
                        Case{"G_MLSL_LDS", 1e-6}, Case{"GN_ISRES", 1.0}, Case{"GN_ESCH", 1.0}}) {
    const Result r = MinimizeNlopt(ackley, Budget(2, 4000), Algorithm(c.name));
    EXPECT_LT(r.best_cost, c.bound) << c.name << ": " << r.message;
    EXPECT_LE(r.evaluations, 4000) << c.name;
  }
}

TEST(Nlopt, MultiStartSharesTheBudgetAndDependsOnTheSeed) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 3);
  NloptOptions options = Algorithm("LN_BOBYQA");
  options.starts = 4;
  const Result a = MinimizeNlopt(rastrigin, Budget(1, 800), options);
  const Result b = MinimizeNlopt(rastrigin, Budget(2, 800), options);
  EXPECT_LE(a.evaluations, 800);
  EXPECT_EQ(a.message.find("start 3") != std::string::npos, true) << a.message;
  // Different seeds draw different start points, so the histories differ.
  EXPECT_NE(a.history.front().best_cost, b.history.front().best_cost);
  // The same seed repeats exactly.
  const Result a2 = MinimizeNlopt(rastrigin, Budget(1, 800), options);
  EXPECT_EQ(a.history, a2.history);
}

TEST(Nlopt, ExceptionInTheObjectivePropagatesCleanly) {
  int calls = 0;
  const FunctionProblem problem(Eigen::VectorXd::Constant(2, -1.0), Eigen::VectorXd::Ones(2),
                                [&](const Eigen::VectorXd& x) -> double {
                                  if (++calls == 7) throw std::runtime_error("simulation blew up");
                                  return x.squaredNorm();
                                });
  for (const char* name : {"LN_COBYLA", "GN_DIRECT_L", "G_MLSL_LDS"}) {
    calls = 0;
    EXPECT_THROW_MESSAGE(MinimizeNlopt(problem, Budget(1, 100), Algorithm(name)),
                         "simulation blew up");
    EXPECT_EQ(calls, 7) << name << ": NLopt must stop at the first exception";
  }
}

TEST(Nlopt, RejectsInvalidOptionsNamingThem) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  EXPECT_THROW_MESSAGE(
      MinimizeNlopt(sphere, Budget(1, 100), Algorithm("LN_COBYLAA")),
      "Invalid NloptOptions::algorithm = 'LN_COBYLAA': must be one of .*LN_COBYLA");
  EXPECT_THROW_MESSAGE(MinimizeNlopt(sphere, Budget(1, 100), Algorithm("LD_LBFGS")),
                       "algorithm = 'LD_LBFGS'");
  NloptOptions local = Algorithm("G_MLSL_LDS");
  local.local_algorithm = "GN_DIRECT";
  EXPECT_THROW_MESSAGE(MinimizeNlopt(sphere, Budget(1, 100), local),
                       "NloptOptions::local_algorithm = 'GN_DIRECT'");
  NloptOptions starts = Algorithm("LN_SBPLX");
  starts.starts = 0;
  EXPECT_THROW_MESSAGE(MinimizeNlopt(sphere, Budget(1, 100), starts),
                       "NloptOptions::starts = 0: must be >= 1");
  const HalfSpaceProblem h;
  EXPECT_THROW_MESSAGE(MinimizeNlopt(h.Make(), Budget(1, 100), Algorithm("G_MLSL_LDS")),
                       "cannot handle the problem's 1 inequality constraint");
}

}  // namespace
}  // namespace quadtune::optim
