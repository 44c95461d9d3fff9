// The one tuning set-up (jobs/tuning_setup.h): what it resolves, checked
// against the config's own numbers, and the refusals it owns.
#include "quadtune/jobs/tuning_setup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>

#include "quadtune/core/simd.h"
#include "quadtune/jobs/tune.h"
#include "tests/testing/matchers.h"

namespace quadtune::jobs {
namespace {

const std::string kConfigs = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";

config::RunConfig Roac(std::vector<std::string> extra = {}) {
  extra.insert(extra.begin(), {"simulation.horizon=1.0", "tuning.max_evaluations=60"});
  return config::LoadRunConfig(kConfigs + "roac_setpoint.yaml", extra);
}

// roac_setpoint searches Lambda, Gamma1 and K_D on log10 over the boxes the
// config writes: the search box is the log10 of each bound, and the start
// maps back to the problem's initial point.
TEST(TuningSetup, SearchesLogScaledGainsOnTheLog10OfTheirBoxes) {
  const TuningSetup setup(Roac());
  const double lower[3] = {0.2, 0.05, 0.2}, upper[3] = {20.0, 20.0, 20.0};
  const Eigen::VectorXd lo = setup.search().LowerBounds(), hi = setup.search().UpperBounds();
  ASSERT_EQ(lo.size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(lo[i], std::log10(lower[i])) << i;
    EXPECT_DOUBLE_EQ(hi[i], std::log10(upper[i])) << i;
  }
  ASSERT_EQ(setup.options().initial_points.size(), 1u);
  const Eigen::VectorXd back =
      setup.search().transform().ToNatural(setup.options().initial_points[0]);
  EXPECT_TRUE(testing::CompareMatrices(back, setup.problem().InitialPoint(), 0.0, 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(setup.start(), setup.problem().InitialPoint(), 0.0, 0.0));
}

// tuning.threads: 0 is every hardware thread, within limits.max_threads.
TEST(TuningSetup, ResolvesZeroThreadsToTheHardwareWithinTheCap) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(TuningSetup(Roac({"tuning.threads=0"})).options().threads, hardware);
  EXPECT_EQ(TuningSetup(Roac({"tuning.threads=0", "limits.max_threads=1"})).options().threads, 1);
  EXPECT_EQ(TuningSetup(Roac({"tuning.threads=2"})).options().threads, 2);
}

// PSO minimises the thesis cost; a local method, under cost_kind auto, the
// ITAE surrogate (config::ResolveCostKind): the setup's config says which.
TEST(TuningSetup, ResolvesTheCostKindForTheOptimiser) {
  EXPECT_EQ(TuningSetup(Roac()).config().cost.kind, CostKind::kThesis);
  EXPECT_EQ(TuningSetup(Roac({"tuning.optimizer=nlopt:LN_SBPLX"})).config().cost.kind,
            CostKind::kItae);
}

TEST(TuningSetup, RefusesWhatCannotBeTunedBeforeAnySimulation) {
  EXPECT_THROW_MESSAGE(
      TuningSetup(config::LoadRunConfig(kConfigs + "hover.yaml", {"simulation.horizon=1.0"})),
      "hover\\.yaml: no tuning: section with gains to tune");
  TuningSetupOptions three;
  three.lanes = 3;
  three.lanes_label = "--lanes";
  EXPECT_THROW_MESSAGE(TuningSetup(Roac(), three), "^--lanes 3: this build supports 1");
  // MLSL takes no constraints: GAC's Lyapunov bound c is one (the NLopt
  // adapter's rule, met here before the run).
  const config::RunConfig gac = config::LoadRunConfig(
      kConfigs + "gac_tune.yaml",
      {"simulation.horizon=1.0", "tuning.optimizer=nlopt:G_MLSL_LDS", "tuning.max_evaluations=60"});
  EXPECT_THROW_MESSAGE(TuningSetup{gac}, "cannot handle the problem's 1 inequality constraint");
  EXPECT_THROW_MESSAGE(
      TuningSetup(config::LoadRunConfig(kConfigs + "roac_setpoint.yaml", {"tuning.gains=[]"})),
      "no tuning: section with gains to tune|gains");
}

// The same config tunes to the same numbers whichever entry point is used:
// RunTuning from the config, and from a setup built once.
TEST(TuningSetup, RunTuningFromTheConfigAndFromASetupAgreeBitForBit) {
  const config::RunConfig rc = Roac({"tuning.threads=1"});
  const TuneReport a = RunTuning(rc);
  const TuningSetup setup(rc);
  const TuneReport b = RunTuning(setup);
  EXPECT_EQ(a.result.best_cost, b.result.best_cost);
  EXPECT_TRUE(testing::CompareMatrices(a.best_natural, b.best_natural, 0.0, 0.0));
  EXPECT_EQ(a.result.evaluations, 60);
  EXPECT_LE(a.result.best_cost, a.initial_cost);  // the start is in the first swarm
}

// With a gain tolerance every J the report prints is on the objective that
// was tuned (the crossed aggregate): the start, the best and its history;
// J_own_gains is the best on the scenario set alone.
TEST(TuningSetup, ARobustTuningReportsItsStartAndItsBestOnTheObjectiveTuned) {
  const TuningSetup setup(Roac({"tuning.max_evaluations=8", "tuning.pso.swarm_size=4",
                                "tuning.threads=1", "tuning.robust.gain_tolerance=0.05"}));
  ASSERT_EQ(setup.problem().gain_offsets().size(), 9u);
  const TuneReport r = RunTuning(setup);
  const TuningProblem& problem = setup.problem();
  const CostEvaluator& evaluator = setup.evaluator();
  EXPECT_EQ(r.gain_members, 9u);
  EXPECT_DOUBLE_EQ(r.gain_tolerance, 0.05);
  EXPECT_EQ(r.initial_cost, problem.Evaluate(setup.start()).cost);
  EXPECT_NE(r.initial_cost, evaluator.Evaluate(problem.SpecFor(setup.start())).J);
  EXPECT_EQ(r.result.best_cost, problem.Evaluate(r.best_natural).cost);
  EXPECT_EQ(r.J_own_gains, evaluator.Evaluate(problem.SpecFor(r.best_natural)).J);
  EXPECT_LE(r.result.best_cost, r.initial_cost);  // the start is in the first swarm
}

}  // namespace
}  // namespace quadtune::jobs
