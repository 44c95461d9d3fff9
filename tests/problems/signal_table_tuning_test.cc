// Signal tables in use (core/signal_table.h, CostEvaluator::set_signal_tables):
// the shipped configs with disturbances, sinusoidal references and mass
// schedules simulate to the same bits with the scenario's table as without
// it, on the scalar path and on every lane width, and a PSO tuning ends
// bit-identical with tables on and off.
#include <gtest/gtest.h>

#include <cstring>

#include "quadtune/config/run_config.h"
#include "quadtune/core/simd.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"
#include "tests/testing/simulation_result.h"

namespace quadtune {
namespace {

config::RunConfig Load(const std::string& name, std::vector<std::string> overrides = {}) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name, overrides);
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class SignalTableRuns : public ::testing::TestWithParam<const char*> {};

TEST_P(SignalTableRuns, SimulateToTheSameBitsWithAndWithoutTheTable) {
  const config::RunConfig rc = Load(GetParam(), {"simulation.record_every=0"});
  Scenario plain = rc.scenario;
  plain.simulation.horizon = std::min(plain.simulation.horizon, 12.0);
  std::vector<Scenario> set = {plain};
  AttachSignalTables(&set);
  const Scenario& tabled = set[0];
  ASSERT_NE(tabled.signal_table, nullptr) << "nothing tabulated: the check would be vacuous";
  ASSERT_EQ(plain.signal_table, nullptr);
  // The gains of the config and a spread of them, so that lanes differ.
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < 8; ++i) {
    ControllerSpec s = rc.controller;
    for (const TunedGain& g : rc.tuning.gains)
      SetGain(&s, g.name, GetGain(rc.controller, g.name) * (1.0 + 0.07 * i));
    specs.push_back(s);
  }
  const SimulationOptions& o = plain.simulation;
  for (size_t i = 0; i < 2; ++i)
    testing::ExpectSameSimulation(SimulateScenario(tabled, specs[i], o),
                                  SimulateScenario(plain, specs[i], o),
                                  "scalar " + std::to_string(i));
  std::vector<const ControllerSpec*> pack;
  for (const ControllerSpec& s : specs) pack.push_back(&s);
  for (int width : {2, 4, 8}) {
    if (!IsSupportedLaneWidth(width)) continue;
    const std::span<const ControllerSpec* const> members(pack.data(), static_cast<size_t>(width));
    const auto with = SimulateScenarioLanes(tabled, members, o, width);
    const auto without = SimulateScenarioLanes(plain, members, o, width);
    for (int l = 0; l < width; ++l)
      testing::ExpectSameSimulation(
          with[l], without[l], "width " + std::to_string(width) + " lane " + std::to_string(l));
  }
}

// roac_setpoint and gac_setpoint have sinusoidal disturbances over a
// window, roac_uncertainty sinusoidal references and a mass schedule.
INSTANTIATE_TEST_SUITE_P(ShippedConfigs, SignalTableRuns,
                         ::testing::Values("roac_setpoint.yaml", "gac_setpoint.yaml",
                                           "roac_uncertainty.yaml"));

optim::Result Tune(const config::RunConfig& rc, const CostEvaluator& evaluator) {
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : rc.tuning.gains)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  optim::OptimizerOptions o = rc.tuning.optimizer;
  o.optimizer = "pso";
  o.threads = 2;
  o.pso.swarm_size = 12;
  o.max_evaluations = 60;
  o.max_iterations = 0;
  o.pso.stall_iterations = 0;
  o.initial_points = {search.transform().ToSearch(problem.InitialPoint())};
  return optim::Minimize(search, o);
}

TEST(SignalTableTuning, PsoEndsBitIdenticalWithTablesOnAndOff) {
  for (const char* name : {"roac_setpoint.yaml", "gac_setpoint_tune.yaml"}) {
    SCOPED_TRACE(name);
    config::RunConfig rc = Load(name);
    rc.scenario.simulation.horizon = std::min(rc.scenario.simulation.horizon, 4.0);
    CostEvaluator on =
        CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
    ASSERT_TRUE(on.signal_tables());
    ASSERT_NE(on.scenarios()[0].signal_table, nullptr) << "vacuous: no table";
    CostEvaluator off = on;
    off.set_signal_tables(false);
    ASSERT_EQ(off.scenarios()[0].signal_table, nullptr);
    const optim::Result a = Tune(rc, on), b = Tune(rc, off);
    EXPECT_EQ(a.best_x, b.best_x);
    EXPECT_TRUE(SameBits(a.best_cost, b.best_cost));
    EXPECT_EQ(a.best_components, b.best_components);
    EXPECT_EQ(a.history, b.history);
    EXPECT_EQ(a.evaluations, b.evaluations);
  }
}

}  // namespace
}  // namespace quadtune
