#include "quadtune/optim/pso.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "quadtune/optim/benchmark_functions.h"
#include "quadtune/optim/random_search.h"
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

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(Pso, ConstrictionFactorMatchesClercsValue) {
  // Clerc and Kennedy (2002): phi = 4.1 gives chi = 0.72984 (to 5 digits).
  EXPECT_NEAR(ConstrictionFactor(4.1), 0.72984, 1e-5);
}

TEST(Pso, ReachesOneMillionthOnTenDimensionalShiftedSphereForFiveSeeds) {
  // Shifted so the optimum is not at the box centre.
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 10, Eigen::VectorXd::Constant(10, 1.3));
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    // Budget: 20000 evaluations (500 generations of 40); the default
    // constriction swarm gets below 1e-6 in roughly 200 generations.
    const Result r = MinimizePso(sphere, Budget(seed, 20000), PsoOptions{});
    EXPECT_LT(r.best_cost, 1e-6) << "seed " << seed << ": " << r.message;
    EXPECT_LE(r.evaluations, 20000);
    EXPECT_EQ(r.seed, seed);
    // The reported cost is the cost of the reported point (independent check).
    EXPECT_EQ(r.best_cost, Sphere(r.best_x - sphere.Optimum()));
  }
}

TEST(Pso, ReachesOneHundredthOnTwoDimensionalRosenbrockForFiveSeeds) {
  const BenchmarkProblem rosenbrock(BenchmarkFunction::kRosenbrock, 2);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    // Budget: 4000 evaluations (100 generations of 40).
    const Result r = MinimizePso(rosenbrock, Budget(seed, 4000), PsoOptions{});
    EXPECT_LT(r.best_cost, 1e-2) << "seed " << seed << ": " << r.message;
    // f < 1e-2 confines x to the curved valley near (1, 1): |x - 1| < 0.5.
    EXPECT_TRUE(testing::CompareMatrices(r.best_x, rosenbrock.Optimum(), 0.5));
  }
}

TEST(Pso, MedianBeatsRandomSearchOnTenDimensionalRastriginWithTheSameBudget) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 10);
  std::vector<double> pso, random;
  for (uint64_t seed = 1; seed <= 7; ++seed) {
    const RunOptions run = Budget(seed, 8000);
    pso.push_back(MinimizePso(rastrigin, run, PsoOptions{}).best_cost);
    random.push_back(MinimizeRandomSearch(rastrigin, run, RandomSearchOptions{}).best_cost);
  }
  EXPECT_LT(Median(pso), Median(random));
}

TEST(Pso, SameSeedGivesBitIdenticalHistoryAtOneAndTwoThreads) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 5);
  RunOptions one = Budget(42, 2000);
  RunOptions two = one;
  two.threads = 2;
  const Result a = MinimizePso(rastrigin, one, PsoOptions{});
  const Result b = MinimizePso(rastrigin, two, PsoOptions{});
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t k = 0; k < a.history.size(); ++k) {
    // Exact equality: evaluation order and arithmetic must not depend on threads.
    EXPECT_EQ(a.history[k], b.history[k]) << "iteration " << k;
  }
  EXPECT_TRUE(testing::CompareMatrices(a.best_x, b.best_x, 0.0));
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(Pso, DifferentSeedsGiveDifferentRuns) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 5);
  const Result a = MinimizePso(rastrigin, Budget(1, 800), PsoOptions{});
  const Result b = MinimizePso(rastrigin, Budget(2, 800), PsoOptions{});
  EXPECT_NE(a.history.front().best_cost, b.history.front().best_cost);
}

TEST(Pso, FindsTheProjectionOntoAHalfSpaceWithFeasibilityRules) {
  const HalfSpaceProblem h;
  const FunctionProblem problem = h.Make();
  ASSERT_GT(h.n.dot(h.a), h.b);  // a is infeasible, so the constraint is active
  // A swarm can only improve on a best point that sits on an active
  // constraint inside the wedge between the boundary and the cost's level
  // set, whose angle ~ |tangential gradient| / |gradient| shrinks as it
  // closes in; so PSO's accuracy on active constraints is limited. With a
  // 0.1 outside the boundary, 20000 evaluations measured 1e-4 to 3e-4 over
  // seeds (a 5 units away: 1e-3 to 6e-3; see HalfSpaceProblem).
  const Result r = MinimizePso(problem, Budget(3, 20000), PsoOptions{});
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_TRUE(testing::CompareMatrices(r.best_x, h.Optimum(), 1e-3)) << r.message;
  ASSERT_EQ(r.best_constraints.size(), 1u);
  EXPECT_LE(r.best_constraints[0], 1e-8);  // RunOptions::constraint_tolerance default
  // Deb's rules never need an infeasible point's cost, so some were skipped.
  EXPECT_LT(problem.CostCalls(), r.evaluations);
}

TEST(Pso, ReportsInfeasibleWhenNoPointSatisfiesTheConstraints) {
  FunctionProblem problem(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                          [](const Eigen::VectorXd& x) { return x.sum(); });
  problem.AddConstraint("impossible", [](const Eigen::VectorXd& x) { return 3.0 - x.sum(); });
  const Result r = MinimizePso(problem, Budget(1, 400), PsoOptions{});
  EXPECT_EQ(r.status, Status::kInfeasible);
  EXPECT_FALSE(r.feasible);
  // Deb's rules push towards least violation: x = (1, 1), violation 1.
  EXPECT_NEAR(r.best_constraints[0], 1.0, 1e-2);
  EXPECT_EQ(problem.CostCalls(), 0);
}

struct VariantCase {
  const char* name;
  PsoOptions options;
};

class PsoVariant : public ::testing::TestWithParam<VariantCase> {};

TEST_P(PsoVariant, ConvergesOnShiftedSphereAndKeepsParticlesInTheBox) {
  std::atomic<int> outside{0};
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(4, -1.0);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(4, 2.0);
  const Eigen::VectorXd optimum = Eigen::VectorXd::Constant(4, 1.9);  // near a bound
  FunctionProblem problem(lower, upper, [&](const Eigen::VectorXd& x) {
    if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) ++outside;
    return (x - optimum).squaredNorm();
  });
  const Result r = MinimizePso(problem, Budget(11, 8000), GetParam().options);
  EXPECT_EQ(outside.load(), 0);
  // 1e-6 in 200 generations holds for every variant here; the slowest (ring,
  // inertia) still gains many decades beyond it on this 4-D bowl.
  EXPECT_LT(r.best_cost, 1e-6) << r.message;
}

PsoOptions Variant(auto edit) {
  PsoOptions o;
  edit(o);
  return o;
}

INSTANTIATE_TEST_SUITE_P(
    Variants, PsoVariant,
    ::testing::Values(VariantCase{"ConstrictionGlobalReflect", PsoOptions{}},
                      VariantCase{"InertiaDecreasing", Variant([](PsoOptions& o) {
                                    o.velocity_rule = PsoOptions::VelocityRule::kInertia;
                                    o.cognitive = o.social = 1.49445;
                                  })},
                      VariantCase{"InertiaConstant", Variant([](PsoOptions& o) {
                                    o.velocity_rule = PsoOptions::VelocityRule::kInertia;
                                    o.inertia_start = o.inertia_end = 0.7298;
                                    o.cognitive = o.social = 1.49618;
                                  })},
                      VariantCase{"RingTopology", Variant([](PsoOptions& o) {
                                    o.topology = PsoOptions::Topology::kRing;
                                    o.ring_neighbours = 2;
                                  })},
                      VariantCase{"Absorbing", Variant([](PsoOptions& o) {
                                    o.boundary = PsoOptions::Boundary::kAbsorb;
                                  })},
                      VariantCase{"UniformInitialisation", Variant([](PsoOptions& o) {
                                    o.initialization = PsoOptions::Initialization::kUniform;
                                  })}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Pso, LatinHypercubePutsOneParticlePerStratumInEveryDimension) {
  // Record the first generation through the callback-free route: a problem
  // that stores the points of its first batch.
  std::vector<Eigen::VectorXd> first;
  class Recorder : public FunctionProblem {
   public:
    Recorder(std::vector<Eigen::VectorXd>* first)
        : FunctionProblem(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Constant(3, 4.0),
                          [](const Eigen::VectorXd& x) { return x.sum(); }),
          first_(first) {}
    void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                       const EvaluateOptions& o) const override {
      if (first_->empty()) first_->assign(xs.begin(), xs.end());
      FunctionProblem::EvaluateBatch(xs, out, o);
    }

   private:
    std::vector<Eigen::VectorXd>* first_;
  } recorder(&first);
  PsoOptions options;
  options.swarm_size = 8;
  MinimizePso(recorder, Budget(5, 8), options);
  ASSERT_EQ(first.size(), 8u);
  for (int d = 0; d < 3; ++d) {
    std::vector<int> count(8, 0);
    for (const auto& x : first) ++count[static_cast<int>(x[d] / 0.5)];  // width 4 / 8 strata
    EXPECT_EQ(count, std::vector<int>(8, 1)) << "dimension " << d;
  }
}

TEST(Pso, SeedsTheSwarmWithGivenStartingPoints) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 3, Eigen::VectorXd::Constant(3, 0.7));
  RunOptions run = Budget(9, 40);
  run.initial_points = {sphere.Optimum()};
  const Result r = MinimizePso(sphere, run, PsoOptions{});
  // One generation only: the given optimum must be the best point, cost 0.
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.evaluations, 40);
  EXPECT_EQ(r.best_cost, 0.0);
  EXPECT_EQ(r.best_x, sphere.Optimum());
}

TEST(Pso, StopsWhenStalled) {
  // A constant cost never improves after the first generation.
  const FunctionProblem flat(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                             [](const Eigen::VectorXd&) { return 1.0; });
  PsoOptions options;
  options.stall_iterations = 5;
  const Result r = MinimizePso(flat, Budget(1, 100000), options);
  EXPECT_EQ(r.status, Status::kStalled);
  EXPECT_EQ(r.iterations, 6);  // the initial generation plus 5 without improvement
}

TEST(Pso, StopsAtTheIterationBudget) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 3);
  RunOptions run = Budget(1, 100000);
  run.max_iterations = 7;
  const Result r = MinimizePso(sphere, run, PsoOptions{});
  EXPECT_EQ(r.status, Status::kMaxIterations);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_EQ(r.evaluations, 7 * 40);
  EXPECT_EQ(r.history.size(), 7u);
}

TEST(Pso, ResumedRunEndsIdenticalToAnUninterruptedOne) {
  const BenchmarkProblem rastrigin(BenchmarkFunction::kRastrigin, 4);
  std::vector<PsoState> checkpoints;
  PsoOptions options;
  options.checkpoint_every = 10;
  options.checkpoint_callback = [&](const PsoState& s) { checkpoints.push_back(s); };
  const RunOptions run = Budget(77, 3000);
  const Result full = MinimizePso(rastrigin, run, options);
  ASSERT_GE(checkpoints.size(), 3u);
  EXPECT_EQ(checkpoints[1].iteration, 20);

  PsoOptions resumed_options;
  resumed_options.resume_from = checkpoints[1];
  const Result resumed = MinimizePso(rastrigin, run, resumed_options);
  EXPECT_EQ(resumed.status, full.status);
  EXPECT_EQ(resumed.evaluations, full.evaluations);
  EXPECT_EQ(resumed.best_cost, full.best_cost);  // exact: same arithmetic
  EXPECT_TRUE(testing::CompareMatrices(resumed.best_x, full.best_x, 0.0));
  ASSERT_EQ(resumed.history.size(), full.history.size());
  for (size_t k = 0; k < full.history.size(); ++k) EXPECT_EQ(resumed.history[k], full.history[k]);
}

TEST(Pso, RejectsInvalidOptionsNamingTheField) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  auto with = [](auto edit) {
    PsoOptions o;
    edit(o);
    return o;
  };
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, Budget(1, 100), with([](auto& o) { o.swarm_size = 0; })),
                       "Invalid PsoOptions::swarm_size = 0: must be > 0");
  EXPECT_THROW_MESSAGE(
      MinimizePso(sphere, Budget(1, 100), with([](auto& o) { o.cognitive = o.social = 1.5; })),
      "PsoOptions::cognitive \\+ social = 3: must be > 4");
  EXPECT_THROW_MESSAGE(
      MinimizePso(sphere, Budget(1, 100), with([](auto& o) { o.max_velocity_fraction = 0; })),
      "PsoOptions::max_velocity_fraction = 0");
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, Budget(1, 100), with([](auto& o) {
                                     o.topology = PsoOptions::Topology::kRing;
                                     o.ring_neighbours = 0;
                                   })),
                       "PsoOptions::ring_neighbours = 0");
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, Budget(1, 100), with([](auto& o) {
                                     o.velocity_rule = PsoOptions::VelocityRule::kInertia;
                                     o.inertia_start = 1.2;
                                   })),
                       "PsoOptions::inertia_start = 1.2");
  EXPECT_THROW_MESSAGE(
      MinimizePso(sphere, Budget(1, 100), with([](auto& o) { o.checkpoint_every = 5; })),
      "PsoOptions::checkpoint_callback");
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, Budget(1, 10), PsoOptions{}),
                       "RunOptions::max_evaluations = 10: must be >= PsoOptions::swarm_size = 40");
  RunOptions unseeded;
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, unseeded, PsoOptions{}), "RunOptions::seed = unset");
  RunOptions outside = Budget(1, 100);
  outside.initial_points = {Eigen::Vector2d(0.0, 9.0)};
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, outside, PsoOptions{}),
                       "initial_points\\[0\\]\\[1\\] = 9: must lie within the bounds");
  PsoOptions bad_state;
  bad_state.resume_from = PsoState{};
  EXPECT_THROW_MESSAGE(MinimizePso(sphere, Budget(1, 100), bad_state), "PsoOptions::resume_from");
}

}  // namespace
}  // namespace quadtune::optim
