// `cost.references: auto` (config/cost_references.h) on the shipped set-point
// configs: J at the initial gains is the sum of the grouped weights, the
// references are the raw terms there, a term that is 0 falls back to the
// vehicle's unit, the resolved config re-loads to the same numbers, and a bad
// value is refused at its key. The truths are independent of the resolver:
// the raw-unit config's own terms, TuningProblem's start point as tune
// evaluates it, and the vehicle's m g.
#include "quadtune/config/cost_references.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using config::LoadRunConfig;
using config::RunConfig;

std::string Config(const std::string& name) {
  return std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name;
}

// J at the tuning's start point as `tune` scores it (its evaluator over the
// config's scenario set, which is the nominal scenario alone here).
AggregatedCost CostAtStart(const RunConfig& rc) {
  const CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  return evaluator.Evaluate(problem.SpecFor(problem.InitialPoint()));
}

void ExpectNear(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::fabs(expected)) << actual << " vs " << expected;
}

TEST(AutoReferences, MakeJAtTheInitialGainsTheSumOfTheWeightsOnTheThesisVehicle) {
  const RunConfig rc = LoadRunConfig(Config("roac_setpoint.yaml"), {"cost.references=auto"});
  ASSERT_TRUE(rc.auto_references.enabled);
  EXPECT_TRUE(rc.auto_references.notes.empty());
  const AggregatedCost c = CostAtStart(rc);
  ExpectNear(c.J, 3.0);
  ExpectNear(c.SIVCL, 1.0);
  ExpectNear(c.SST, 1.0);
  ExpectNear(c.SLRS, 1.0);
  // The references are the raw-unit config's terms at the same point.
  const RunConfig raw = LoadRunConfig(Config("roac_setpoint.yaml"), {});
  EXPECT_FALSE(raw.auto_references.enabled);
  const AggregatedCost r = CostAtStart(raw);
  EXPECT_EQ(rc.cost.sivcl_reference, r.SIVCL);
  EXPECT_EQ(rc.cost.sst_reference, r.SST);
  EXPECT_EQ(rc.cost.slrs_reference, r.SLRS);
  // Other weights: each term is its weight at the start.
  const RunConfig w =
      LoadRunConfig(Config("roac_setpoint.yaml"), {"cost.references=auto",
                                                   "cost.weights={sivcl: 2, sst: 3, "
                                                   "slrs: 0.5}"});
  const AggregatedCost cw = CostAtStart(w);
  ExpectNear(cw.J, 5.5);
  ExpectNear(cw.SIVCL, 2.0);
  ExpectNear(cw.SST, 3.0);
  ExpectNear(cw.SLRS, 0.5);
}

TEST(AutoReferences, UseTheTuningsStartPointElseTheControllersGains) {
  // No tuning section: the controller's gains (hover.yaml's baseline PD).
  const RunConfig hover = LoadRunConfig(Config("hover.yaml"), {"cost.references=auto"});
  const RunConfig hover_raw = LoadRunConfig(Config("hover.yaml"), {});
  const CostBreakdown raw =
      EvaluateCost(SimulateScenario(hover_raw.scenario, hover_raw.controller), hover_raw.cost);
  EXPECT_EQ(hover.cost.sst_reference, raw.SST);
  EXPECT_EQ(hover.cost.slrs_reference, raw.SLRS);
  // A gain's `initial` moves the start point, and the references with it.
  const std::string gains = "tuning.gains=[{name: Lambda, lower: 0.2, upper: 20, initial: 5}]";
  const RunConfig moved =
      LoadRunConfig(Config("roac_setpoint.yaml"), {"cost.references=auto", gains});
  const RunConfig base = LoadRunConfig(Config("roac_setpoint.yaml"), {"cost.references=auto"});
  EXPECT_NE(moved.cost.sst_reference, base.cost.sst_reference);
  ExpectNear(CostAtStart(moved).J, 3.0);
  const RunConfig moved_raw = LoadRunConfig(Config("roac_setpoint.yaml"), {gains});
  EXPECT_EQ(moved.cost.slrs_reference, CostAtStart(moved_raw).SLRS);
}

TEST(AutoReferences, FollowTheCostKindTuneSwitchesTo) {
  RunConfig rc = LoadRunConfig(Config("roac_setpoint.yaml"), {"cost.references=auto"});
  config::SetCostKind(&rc, CostKind::kItae);
  const AggregatedCost itae = CostAtStart(rc);
  ExpectNear(itae.J, 3.0);
  ExpectNear(itae.SST, 1.0);
  config::SetCostKind(&rc, CostKind::kThesis);
  ExpectNear(CostAtStart(rc).J, 3.0);
}

TEST(AutoReferences, GiveATermThatIsZeroAtTheStartTheVehiclesUnit) {
  // hover.yaml's rotors never leave their limits: SIVCL is 0 at its gains.
  const RunConfig rc = LoadRunConfig(Config("hover.yaml"), {"cost.references=auto"});
  const double m_g = rc.scenario.model.mass * rc.scenario.model.g;  // 0.65 kg x 9.81 m/s^2
  EXPECT_EQ(rc.cost.sivcl_reference, m_g);
  ASSERT_EQ(rc.auto_references.notes.size(), 1u);
  EXPECT_TRUE(std::regex_search(
      rc.auto_references.notes[0],
      std::regex(R"(^sivcl: 0 at the initial gains; reference 6\.37\d* \(N s: m g x 1 s\)$)")))
      << rc.auto_references.notes[0];
  const CostBreakdown c = EvaluateCost(SimulateScenario(rc.scenario, rc.controller), rc.cost);
  EXPECT_EQ(c.SIVCL, 0.0);
  ExpectNear(c.J, 2.0);
  // Saturating gains are charged in units of m g x 1 s.
  const RunConfig hard_raw = LoadRunConfig(Config("hover.yaml"), {"vehicle.w_max=228"});
  RunConfig hard = LoadRunConfig(Config("hover.yaml"), {"cost.references=auto"});
  const CostBreakdown violating_raw =
      EvaluateCost(SimulateScenario(hard_raw.scenario, hard_raw.controller), hard_raw.cost);
  ASSERT_GT(violating_raw.SIVCL, 0.0);
  hard.scenario.model.w_max = hard.scenario.plant.w_max = 228.0;
  const CostBreakdown violating =
      EvaluateCost(SimulateScenario(hard.scenario, hard.controller), hard.cost);
  EXPECT_EQ(violating.SIVCL, violating_raw.SIVCL / m_g);
  // A zero weight keeps the raw reference and says so.
  const RunConfig z =
      LoadRunConfig(Config("roac_setpoint.yaml"), {"cost.references=auto", "cost.weights.slrs=0"});
  EXPECT_EQ(z.cost.slrs_reference, 1.0);
  ASSERT_EQ(z.auto_references.notes.size(), 1u);
  EXPECT_EQ(z.auto_references.notes[0], "slrs: weight 0; reference 1 (raw units)");
  ExpectNear(CostAtStart(z).J, 2.0);
}

TEST(AutoReferences, TreatATermThatIsRoundOffAtARestingStartAsZero) {
  // hover.yaml without its initial tilt starts at rest on its reference:
  // SLRS there is round-off (about 4e-15 N s), which as a divisor made every
  // candidate's J its own noise times 1e14.
  const RunConfig rc =
      LoadRunConfig(Config("hover.yaml"), {"cost.references=auto", "initial.euler_deg=[0, 0, 0]"});
  const RunConfig raw = LoadRunConfig(Config("hover.yaml"), {"initial.euler_deg=[0, 0, 0]"});
  const double slrs = EvaluateCost(SimulateScenario(raw.scenario, raw.controller), raw.cost).SLRS;
  ASSERT_GT(slrs, 0.0);
  ASSERT_LT(slrs, 1e-12);
  const double m_g = rc.scenario.model.mass * rc.scenario.model.g;
  EXPECT_EQ(rc.cost.slrs_reference, m_g);
  ASSERT_EQ(rc.auto_references.notes.size(), 3u);  // SIVCL and SST are exactly 0
  EXPECT_TRUE(std::regex_search(rc.auto_references.notes[1],
                                std::regex(R"(^slrs: 0 up to round-off at the initial gains )"
                                           R"(\([0-9.]+e-15, below 1e-09 of the fallback\); )"
                                           R"(reference 6\.37\d* \(N s: m g x 1 s\)$)")))
      << rc.auto_references.notes[1];
  EXPECT_EQ(rc.cost.sst_reference, 1.0);
  EXPECT_EQ(EvaluateCost(SimulateScenario(rc.scenario, rc.controller), rc.cost).J, slrs / m_g);
}

TEST(AutoReferences, SurviveTheResolvedConfig) {
  const RunConfig rc = LoadRunConfig(Config("nano_setpoint.yaml"), {});
  const std::string text = config::EmitYaml(rc.resolved);
  EXPECT_NE(text.find("references: auto"), std::string::npos) << text;
  const RunConfig again = config::ParseRunConfig(text, "config.resolved.yaml");
  EXPECT_EQ(again.cost.sivcl_reference, rc.cost.sivcl_reference);
  EXPECT_EQ(again.cost.sst_reference, rc.cost.sst_reference);
  EXPECT_EQ(again.cost.slrs_reference, rc.cost.slrs_reference);
  EXPECT_EQ(config::EmitYaml(again.resolved), text);
}

TEST(AutoReferences, RefuseAnythingButAutoOrAMapAtTheKey) {
  const std::string rule = R"(: must be auto \(each term divided by its value at the initial )"
                           R"(gains\) or a map \{sivcl, sst, slrs\} of numbers > 0)";
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("cost:\n  references: automatic\n", "bad.yaml"),
                       R"(^bad\.yaml:2:15: cost\.references = automatic)" + rule);
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("cost:\n  references: 2\n", "bad.yaml"),
                       R"(^bad\.yaml:2:15: cost\.references = 2)" + rule);
  EXPECT_THROW_MESSAGE(config::ParseRunConfig("cost:\n  references: [1, 1, 1]\n", "bad.yaml"),
                       R"(^bad\.yaml:2:15: cost\.references = \(a list\))" + rule);
}

// --- configs/nano_setpoint.yaml ---------------------------------------------

TEST(NanoSetpoint, LoadsWithTheIdentifiedVehicleAndHoversNear1500RadPerSecond) {
  const RunConfig rc = LoadRunConfig(Config("nano_setpoint.yaml"), {});
  const VehicleParams& v = rc.scenario.model;
  EXPECT_EQ(v.mass, 0.027);
  EXPECT_EQ(v.thrust_coeff, 2.88e-8);
  EXPECT_EQ(v.w_max, 2500.0);
  // Trim: four rotors carry m g, f = b w^2.
  const double trim = std::sqrt(0.027 * 9.81 / (4.0 * 2.88e-8));
  EXPECT_NEAR(trim, 1516.3, 0.1);
  EXPECT_NEAR(v.HoverRotorSpeed(), trim, 1e-9 * trim);
  // The run ends near hover at the true mass (1.25 x nominal): over the last
  // 2 s the rotors' mean is within 2 % of sqrt(1.25) x trim (the slow z
  // oscillation of docs/roac.md is still decaying there).
  const SimulationResult run = SimulateScenario(rc.scenario, rc.controller);
  ASSERT_FALSE(run.diverged);
  const int t = run.trajectory.Column("t");
  ASSERT_GE(t, 0);
  double sum = 0.0;
  int n = 0;
  for (const std::vector<double>& row : run.trajectory.rows) {
    if (row[t] < 8.0) continue;
    for (int i = 1; i <= 4; ++i) {
      const int column = run.trajectory.Column("w" + std::to_string(i));
      ASSERT_GE(column, 0);
      sum += row[column];
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, std::sqrt(1.25) * trim, 0.02 * std::sqrt(1.25) * trim);
}

TEST(NanoSetpoint, StartsAtTheSumOfTheWeights) {
  const RunConfig rc = LoadRunConfig(Config("nano_setpoint.yaml"), {});
  ASSERT_TRUE(rc.auto_references.enabled);
  EXPECT_TRUE(rc.auto_references.notes.empty());
  const AggregatedCost c = CostAtStart(rc);
  EXPECT_FALSE(c.any_diverged);
  ExpectNear(c.J, 3.0);
}

}  // namespace
}  // namespace quadtune
