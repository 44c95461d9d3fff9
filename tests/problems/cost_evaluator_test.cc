#include "quadtune/problems/cost_evaluator.h"

#include <gtest/gtest.h>

#include "quadtune/problems/simulate_scenario.h"

namespace quadtune {
namespace {

Scenario ShortStep() {
  Scenario s;
  s.name = "step";
  s.references[0] = Signal::Constant(1.0);
  s.initial.euler = {0.17, 0.17, 0.17};
  s.disturbance.channels[1] = Signal{0.0, {}, {{0.25, 3.0, 1.0}}};
  s.simulation.horizon = 1.0;
  s.simulation.settling_bands = {{0.02, 0.01}, {0.02, 0.0087}, {0.02, 0.0087}, {0.02, 0.0087}};
  return s;
}

std::vector<ControllerSpec> Batch() {
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < 7; ++i) {
    BaselineSpec b;
    b.gains.kp_attitude = {8.0 + 3.0 * i, 16.0, 16.0 + i};
    b.gains.kd_z = 2.0 + 0.3 * i;
    specs.push_back(b);
  }
  return specs;
}

CostEvaluator Evaluator() {
  ScenarioSampling sampling;
  sampling.samples = 3;
  sampling.seed = 11;
  sampling.mass_factor = {Distribution::Kind::kUniform, 0.9, 1.1};
  sampling.disturbance_phase = {Distribution::Kind::kUniform, -1.0, 1.0};
  sampling.noise.attitude_std = 1e-3;
  AggregationOptions agg;
  agg.rule = Aggregation::kCvar;
  agg.cvar_level = 0.5;
  return CostEvaluator::FromSampling(ShortStep(), sampling, CostOptions{}, agg);
}

TEST(CostEvaluator, TheSameBatchIsBitIdenticalAtOneTwoAndFourThreads) {
  const CostEvaluator evaluator = Evaluator();
  const std::vector<ControllerSpec> specs = Batch();
  std::vector<std::vector<AggregatedCost>> results;
  for (int threads : {1, 2, 4}) {
    optim::ThreadPool pool(threads);
    std::vector<AggregatedCost> out(specs.size());
    evaluator.Evaluate(specs, out, &pool);
    results.push_back(out);
  }
  for (size_t r = 1; r < results.size(); ++r) {
    for (size_t i = 0; i < specs.size(); ++i) {
      // Bitwise equality, not a tolerance: the PSO amplifies any difference.
      const AggregatedCost &a = results[r][i], &b = results[0][i];
      EXPECT_EQ(a.J, b.J);
      EXPECT_EQ(a.SIVCL, b.SIVCL);
      EXPECT_EQ(a.SST, b.SST);
      EXPECT_EQ(a.SLRS, b.SLRS);
      EXPECT_EQ(a.any_diverged, b.any_diverged);
      EXPECT_EQ(a.shares, b.shares);
      ASSERT_EQ(a.members.size(), b.members.size());
      for (size_t s = 0; s < b.members.size(); ++s) {
        EXPECT_EQ(a.members[s].J, b.members[s].J);
        EXPECT_EQ(a.members[s].SIVCL, b.members[s].SIVCL);
        EXPECT_EQ(a.members[s].SST, b.members[s].SST);
        EXPECT_EQ(a.members[s].SLRS, b.members[s].SLRS);
      }
    }
  }
}

TEST(CostEvaluator, AggregateMatchesIndependentSimulationsOfEachMember) {
  const CostEvaluator evaluator = Evaluator();
  const ControllerSpec spec = Batch()[2];
  const AggregatedCost agg = evaluator.Evaluate(spec);
  ASSERT_EQ(agg.members.size(), 4u);
  // Recompute each member directly and the CVaR(0.5) of 4 = mean of the worst 2.
  std::vector<double> js;
  for (const Scenario& s : evaluator.scenarios())
    js.push_back(EvaluateCost(SimulateScenario(s, spec), CostOptions{}).J);
  std::vector<double> sorted = js;
  std::sort(sorted.rbegin(), sorted.rend());
  EXPECT_DOUBLE_EQ(agg.J, 0.5 * (sorted[0] + sorted[1]));
  EXPECT_NEAR(agg.J, agg.SIVCL + agg.SST + agg.SLRS, 1e-12 * agg.J);
  for (size_t s = 0; s < js.size(); ++s) EXPECT_EQ(agg.members[s].J, js[s]);
}

}  // namespace
}  // namespace quadtune

namespace quadtune {
namespace {

TEST(CostEvaluator, AGainSetThatOverflowsToNanGetsTheDivergencePenaltyAndIsFlagged) {
  const CostEvaluator evaluator({ShortStep()}, CostOptions{}, AggregationOptions{});
  BaselineSpec wild;
  // kp and kd near the largest double: the commanded torques overflow to
  // +-inf and their differences to NaN within the first stage.
  wild.gains.kp_attitude = {1e308, 1e308, 1e308};
  wild.gains.kd_attitude = {1e308, 1e308, 1e308};
  const AggregatedCost c = evaluator.Evaluate(ControllerSpec{wild});
  EXPECT_TRUE(c.any_diverged);
  EXPECT_TRUE(std::isfinite(c.J));
  // Ranked below every finished run: at least the divergence base, which
  // lies above the cap on a finished run's cost.
  EXPECT_GE(c.J, kDivergedCostBase);
  EXPECT_GT(kDivergedCostBase, kFinishedCostCap);
  for (double v : {c.SIVCL, c.SST, c.SLRS}) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace quadtune
