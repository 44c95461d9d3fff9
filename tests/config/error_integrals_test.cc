// Skipping the output-error integrals (SimulationOptions::error_integrals,
// what a thesis-cost tuning does): on the shipped configs of every
// controller, a run without them reports every number of the run with them
// bit for bit except the IAE, ISE and ITAE integrals themselves, which stay
// 0; the lanes still equal the scalar path; the cost evaluator's J is the
// same; an ITAE cost and a requirement on an error integral keep them.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/simd.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/requirement.h"
#include "quadtune/problems/run_metrics.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"
#include "tests/testing/simulation_result.h"

namespace quadtune {
namespace {

config::RunConfig Config(const std::string& name, std::vector<std::string> overrides) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name, overrides);
}

bool IsErrorIntegral(const std::string& name) {
  return name.rfind("iae_", 0) == 0 || name.rfind("ise_", 0) == 0 || name.rfind("itae_", 0) == 0;
}

// `with` and `without` (the same run, error integrals on and off) agree
// bit for bit except in the error integrals, which are 0 without. Returns
// how many error integrals were nonzero with them on.
int ExpectSameButTheErrorIntegrals(const SimulationResult& with, const SimulationResult& without,
                                   const std::string& what) {
  SCOPED_TRACE(what);
  SimulationResult masked = with;
  int nonzero = 0;
  const size_t offset = with.final_state.size() - with.integrals.size();
  for (size_t i = 0; i < with.integral_names.size(); ++i) {
    if (!IsErrorIntegral(with.integral_names[i])) continue;
    nonzero += with.integrals[i] != 0.0;
    EXPECT_EQ(without.integrals[i], 0.0) << with.integral_names[i];
    masked.integrals[i] = 0.0;
    masked.final_state[offset + i] = 0.0;
  }
  quadtune::testing::ExpectSameSimulation(without, masked, what);
  return nonzero;
}

struct Case {
  const char* config;
  std::vector<std::string> overrides;
  std::vector<std::string> gains;
  std::vector<std::vector<double>> values;  // one spec each; some leave the envelope
};

std::vector<Case> Cases() {
  return {
      {"roac_setpoint.yaml",
       {"simulation.horizon=1.5", "simulation.envelope.max_tilt_deg=16",
        "simulation.envelope.max_body_rate=0.8"},
       {"Lambda", "Gamma1", "K_D"},
       {{1.5, 1.3, 1.2}, {20.0, 20.0, 0.2}, {4.0, 2.0, 1.5}, {0.2, 0.05, 20.0}, {8.0, 4.8, 1.8}}},
      {"gac_tune.yaml",
       {"simulation.horizon=2.0", "simulation.envelope.max_body_rate=1.0"},
       {"k_R", "k_Omega", "c"},
       {{0.4, 0.296, 1.0}, {5.0, 0.05, 0.01}, {0.05, 5.0, 2.0}, {1.0, 1.0, 0.5}, {3.0, 0.1, 1.5}}},
      {"gac_tune.yaml",
       {"simulation.horizon=1.0", "plant.model=full", "simulation.envelope.max_tilt_deg=85",
        "disturbance.kind=acceleration"},
       {"k_R", "k_Omega", "c"},
       {{0.4, 0.296, 1.0}, {1.0, 1.0, 0.5}, {3.0, 0.1, 1.5}}},
      {"baseline_tune.yaml",
       {"simulation.horizon=1.0", "simulation.control.mode=sampled"},
       {"kp_z", "kd_z", "kp_attitude", "kd_attitude"},
       {{4.0, 3.6, 16.0, 7.2}, {40.0, 0.1, 400.0, 0.05}, {9.0, 5.0, 36.0, 12.0}}},
      {"pd_so3_setpoint_tune.yaml", {"simulation.horizon=1.0"}, {}, {{}}},
      {"nano_tune.yaml", {"simulation.horizon=1.0"}, {}, {{}}},
  };
}

std::vector<ControllerSpec> Specs(const config::RunConfig& rc, const Case& c) {
  std::vector<ControllerSpec> specs;
  for (const std::vector<double>& v : c.values) {
    ControllerSpec s = rc.controller;
    for (size_t i = 0; i < c.gains.size(); ++i) SetGain(&s, c.gains[i], v[i]);
    specs.push_back(s);
  }
  return specs;
}

TEST(ErrorIntegrals, SkippingThemChangesNothingButThemForEveryControllerOnEveryPath) {
  for (const Case& c : Cases()) {
    const config::RunConfig rc = Config(c.config, c.overrides);
    SimulationOptions with = rc.scenario.simulation, without = with;
    with.record_every = without.record_every = 0;
    without.error_integrals = false;
    const std::vector<ControllerSpec> specs = Specs(rc, c);
    std::vector<SimulationResult> scalar_without;
    int nonzero = 0, diverged = 0;
    for (size_t i = 0; i < specs.size(); ++i) {
      const std::string what = std::string(c.config) + ", spec " + std::to_string(i);
      const SimulationResult a = SimulateScenario(rc.scenario, specs[i], with);
      scalar_without.push_back(SimulateScenario(rc.scenario, specs[i], without));
      nonzero += ExpectSameButTheErrorIntegrals(a, scalar_without.back(), what);
      diverged += a.diverged;
      // The thesis cost reads none of them.
      CostOptions thesis = rc.cost;
      thesis.kind = CostKind::kThesis;
      EXPECT_EQ(EvaluateCost(a, thesis).J, EvaluateCost(scalar_without.back(), thesis).J) << what;
    }
    // Without them, as with them, every lane is the scalar run.
    for (int width : SupportedLaneWidths()) {
      if (width == 1) continue;
      std::vector<const ControllerSpec*> pack;
      for (const ControllerSpec& s : specs) pack.push_back(&s);
      for (size_t begin = 0; begin < specs.size(); begin += width) {
        std::vector<const ControllerSpec*> part(
            pack.begin() + begin, pack.begin() + std::min(specs.size(), begin + width));
        const std::vector<SimulationResult> lanes =
            SimulateScenarioLanes(rc.scenario, part, without, width);
        for (size_t m = 0; m < part.size(); ++m)
          quadtune::testing::ExpectSameSimulation(
              lanes[m], scalar_without[begin + m],
              std::string(c.config) + ", width " + std::to_string(width));
      }
    }
    // The comparison saw real integrals (and, for the wild gains, runs that
    // stopped at the envelope).
    EXPECT_GT(nonzero, 0) << c.config;
    if (specs.size() >= 5) EXPECT_GT(diverged, 0) << c.config;
  }
}

TEST(ErrorIntegrals, CostEvaluatorSkipsThemOnlyWhereTheCostDoesNotReadThem) {
  const config::RunConfig rc = Config("gac_tune.yaml", {"simulation.horizon=1.0"});
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < 11; ++i) {  // a partial pack at every width
    ControllerSpec s = rc.controller;
    SetGain(&s, "k_R", 0.2 + 0.3 * i);
    specs.push_back(s);
  }
  for (CostKind kind : {CostKind::kThesis, CostKind::kItae}) {
    CostOptions cost = rc.cost;
    cost.kind = kind;
    const CostEvaluator evaluator({rc.scenario}, cost, rc.aggregation);
    std::vector<AggregatedCost> full(specs.size()), lean(specs.size());
    evaluator.Evaluate(specs, full, nullptr, {}, true);
    evaluator.Evaluate(specs, lean, nullptr, {}, false);
    for (size_t i = 0; i < specs.size(); ++i) {
      SCOPED_TRACE(ToString(kind) + ", spec " + std::to_string(i));
      EXPECT_EQ(lean[i].J, full[i].J);
      EXPECT_EQ(lean[i].SST, full[i].SST);
      EXPECT_GT(full[i].members[0].iae[0], 0.0);
      // An ITAE cost reads them, so they stay; a thesis cost's are 0.
      EXPECT_EQ(lean[i].members[0].itae[0],
                kind == CostKind::kItae ? full[i].members[0].itae[0] : 0.0);
      EXPECT_EQ(lean[i].members[0].iae[0],
                kind == CostKind::kItae ? full[i].members[0].iae[0] : 0.0);
    }
  }
}

// MeasureCost's metrics that read an error integral: exactly those under
// iae, ise and itae, the ones TuningProblem::ReadsErrorIntegrals names. A
// new cost metric computed from them would show here.
TEST(ErrorIntegrals, OnlyTheIaeIseAndItaeCostMetricsDependOnThem) {
  const config::RunConfig rc = Config("roac_setpoint.yaml", {"simulation.horizon=1.0"});
  SimulationOptions with = rc.scenario.simulation, without = with;
  with.record_every = without.record_every = 0;
  without.error_integrals = false;
  const RunMetrics a =
      MeasureCost(EvaluateCost(SimulateScenario(rc.scenario, rc.controller, with), rc.cost));
  const RunMetrics b =
      MeasureCost(EvaluateCost(SimulateScenario(rc.scenario, rc.controller, without), rc.cost));
  const MetricCatalog catalog = MetricCatalog::Probe(rc.scenario, rc.controller, rc.cost);
  const CostEvaluator evaluator({rc.scenario}, rc.cost, rc.aggregation);
  int differ = 0;
  for (size_t k = 0; k < catalog.keys.size(); ++k) {
    if (catalog.sources[k] != Requirement::Source::kCost) continue;
    const std::string& key = catalog.keys[k];
    const std::optional<double> va = a.Number(key), vb = b.Number(key);
    Requirement r;
    r.metric = key;
    r.source = Requirement::Source::kCost;
    const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains, {r});
    if (va == vb) {
      // Equal values: whether the problem keeps the integrals is harmless,
      // but a key it keeps them for must be one that depends on them.
      if (problem.ReadsErrorIntegrals()) EXPECT_EQ(*va, 0.0) << key;
      continue;
    }
    ++differ;
    EXPECT_TRUE(problem.ReadsErrorIntegrals()) << key << " depends on the error integrals";
  }
  EXPECT_EQ(differ, 12) << "iae, ise and itae of z, phi, theta and psi";
}

TEST(ErrorIntegrals, ATuningWithARequirementOnAnErrorIntegralMeasuresIt) {
  const config::RunConfig rc = Config("gac_tune.yaml", {"simulation.horizon=1.0"});
  const CostEvaluator evaluator({rc.scenario}, rc.cost, rc.aggregation);
  Requirement iae;
  iae.metric = "iae.attitude_error";
  iae.bound = Requirement::Bound::kMax;
  iae.limit = 0.05;
  iae.source = Requirement::Source::kCost;
  Requirement overshoot = iae;
  overshoot.metric = "overshoot_pct.attitude_error";
  overshoot.limit = 10.0;
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains, {iae, overshoot});
  EXPECT_TRUE(problem.ReadsErrorIntegrals());
  EXPECT_FALSE(
      TuningProblem(evaluator, rc.controller, rc.tuning.gains, {overshoot}).ReadsErrorIntegrals());
  EXPECT_FALSE(TuningProblem(evaluator, rc.controller, rc.tuning.gains).ReadsErrorIntegrals());

  const Eigen::VectorXd x = problem.InitialPoint();
  std::vector<Eigen::VectorXd> xs = {x};
  std::vector<optim::Evaluation> out(1);
  problem.EvaluateBatch(xs, out, {});
  // The truth: the same metric from a run that integrates everything.
  const AggregatedCost full = evaluator.Evaluate(problem.SpecFor(x));
  const std::optional<double> value = MeasureCost(full.members[0]).Number(iae.metric);
  ASSERT_TRUE(value.has_value());
  EXPECT_GT(*value, 0.0);
  const size_t at = out[0].constraints.size() - 2;  // the requirements come last, in order
  EXPECT_EQ(out[0].constraints[at], iae.Constraint(value));
  EXPECT_EQ(out[0].cost, full.J);
}

}  // namespace
}  // namespace quadtune
