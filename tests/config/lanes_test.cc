// The batched engine against the scalar path on the shipped configs: every
// SIMD lane of ROAC, GAC and the baseline against the one-lane run, bit for
// bit, including lanes that diverge early; the cost evaluator at several lane
// widths and thread counts. The math kernels alone are
// tests/core/math_kernels_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/simd.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"
#include "tests/testing/simulation_result.h"

namespace quadtune {
namespace {

std::vector<int> BatchWidths() {
  std::vector<int> w;
  for (int width : SupportedLaneWidths())
    if (width > 1) w.push_back(width);
  return w;
}

// Runs `specs` on lanes of every supported width (packs of `width`, the
// last one padded) and each alone on the scalar path, and compares.
int ExpectLanesMatchScalar(const Scenario& scenario, const std::vector<ControllerSpec>& specs) {
  SimulationOptions options = scenario.simulation;
  options.record_every = 0;
  std::vector<SimulationResult> scalar;
  int diverged = 0;
  for (const ControllerSpec& s : specs) {
    scalar.push_back(SimulateScenario(scenario, s, options));
    diverged += scalar.back().diverged;
  }
  for (int width : BatchWidths()) {
    for (size_t begin = 0; begin < specs.size(); begin += width) {
      std::vector<const ControllerSpec*> pack;
      for (size_t i = begin; i < std::min(specs.size(), begin + width); ++i)
        pack.push_back(&specs[i]);
      const std::vector<SimulationResult> lanes =
          SimulateScenarioLanes(scenario, pack, options, width);
      if (lanes.size() != pack.size()) {
        ADD_FAILURE() << "SimulateScenarioLanes returned " << lanes.size() << " results for "
                      << pack.size();
        return diverged;
      }
      for (size_t m = 0; m < pack.size(); ++m)
        quadtune::testing::ExpectSameSimulation(
            lanes[m], scalar[begin + m],
            "width " + std::to_string(width) + ", spec " + std::to_string(begin + m));
    }
  }
  return diverged;
}

config::RunConfig Config(const std::string& name, std::vector<std::string> overrides) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name, overrides);
}

// Gains from tame to wild: the wild ones leave the envelope early, at
// different times, so frozen lanes sit beside running ones.
std::vector<ControllerSpec> Spread(const ControllerSpec& base,
                                   const std::vector<std::string>& names,
                                   const std::vector<std::vector<double>>& values) {
  std::vector<ControllerSpec> specs;
  for (const std::vector<double>& v : values) {
    ControllerSpec s = base;
    for (size_t i = 0; i < names.size(); ++i) SetGain(&s, names[i], v[i]);
    specs.push_back(s);
  }
  return specs;
}

TEST(Lanes, RoacLanesEqualTheScalarPathIncludingLanesThatDivergeEarly) {
  // A tight envelope (the start is at 10 deg of tilt) so that the gains that
  // swing wide leave it, each at its own time.
  const config::RunConfig rc =
      Config("roac_setpoint.yaml", {"simulation.horizon=1.5", "simulation.envelope.max_tilt_deg=16",
                                    "simulation.envelope.max_body_rate=0.8"});
  const std::vector<ControllerSpec> specs = Spread(rc.controller, {"Lambda", "Gamma1", "K_D"},
                                                   {{1.5, 1.3, 1.2},
                                                    {20.0, 20.0, 0.2},
                                                    {4.0, 2.0, 1.5},
                                                    {0.2, 0.05, 20.0},
                                                    {8.0, 4.8, 1.8},
                                                    {20.0, 0.05, 0.2},
                                                    {2.5, 1.0, 3.0},
                                                    {12.0, 20.0, 0.3},
                                                    {1.0, 0.5, 0.8},
                                                    {6.0, 3.0, 2.0},
                                                    {15.0, 15.0, 15.0}});
  const int diverged = ExpectLanesMatchScalar(rc.scenario, specs);
  std::cout << diverged << " of " << specs.size() << " ROAC runs diverged\n";
  EXPECT_GE(diverged, 2) << "the wild gains are meant to leave the envelope";
  EXPECT_LT(diverged, static_cast<int>(specs.size()) - 2);
}

TEST(Lanes, RoacLanesEqualTheScalarPathOnTheDesignModelWithNoiseAndDelay) {
  const config::RunConfig rc = Config(
      "roac_setpoint.yaml", {"simulation.horizon=0.6", "plant.model=design",
                             "measurement.attitude_std_deg=0.1", "measurement.delay_steps=2"});
  ExpectLanesMatchScalar(rc.scenario,
                         Spread(rc.controller, {"Lambda", "K_D"},
                                {{1.5, 1.2}, {3.0, 2.0}, {0.5, 0.8}, {20.0, 0.2}, {5.0, 5.0}}));
}

// The 'x' and explicit frames go through the mixer's matrix form, not the
// '+' closed forms, and drag adds its own terms: every lane still equals the
// scalar path, with a motor lag and rotors at their limits.
TEST(Lanes, XAndExplicitFramesAndDragGiveTheScalarPathsBitsOnEveryLane) {
  const std::vector<std::vector<std::string>> cases = {
      {"vehicle.layout=x"},
      {"vehicle.rotors=[{position: [0.12, 0.2, 0.02], spin: 1}, {position: [0.12, -0.2, 0.02], "
       "spin: -1}, {position: [-0.12, -0.2, 0.02], spin: 1}, {position: [-0.12, 0.2, 0.02], "
       "spin: -1}]"},
      // Drag and wind: the lanes' square roots and products as the scalar's.
      {"vehicle.layout=x",
       "vehicle.aero={body_drag: [0.02, 0.02, 0.04], rotor_drag: 1.2e-4, induced_drag: 2.3e-4}",
       "disturbance.wind=[2, -1, 0]"}};
  for (std::vector<std::string> overrides : cases) {
    for (const char* o : {"simulation.horizon=1.0", "vehicle.motor_time_constant=0.02",
                          "simulation.envelope.max_tilt_deg=30"})
      overrides.push_back(o);
    const config::RunConfig rc = Config("roac_setpoint.yaml", overrides);
    ExpectLanesMatchScalar(rc.scenario, Spread(rc.controller, {"Lambda", "Gamma1", "K_D"},
                                               {{1.5, 1.3, 1.2},
                                                {20.0, 20.0, 0.2},
                                                {4.0, 2.0, 1.5},
                                                {0.2, 0.05, 20.0},
                                                {8.0, 4.8, 1.8}}));
  }
}

TEST(Lanes, GacLanesEqualTheScalarPathWithConesOnTheRigidBodyAndInTheFullPlant) {
  const config::RunConfig rigid = Config("gac_tune.yaml", {"simulation.horizon=2.0"});
  const std::vector<std::vector<double>> gains = {{0.4, 0.296, 1.0}, {5.0, 0.05, 0.01},
                                                  {0.05, 5.0, 2.0},  {1.0, 1.0, 0.5},
                                                  {3.0, 0.1, 1.5},   {0.2, 0.2, 0.2}};
  ExpectLanesMatchScalar(rigid.scenario, Spread(rigid.controller, {"k_R", "k_Omega", "c"}, gains));
  const config::RunConfig full = Config(
      "gac_tune.yaml", {"simulation.horizon=1.0", "plant.model=full",
                        "simulation.envelope.max_tilt_deg=85", "disturbance.kind=acceleration"});
  ExpectLanesMatchScalar(full.scenario, Spread(full.controller, {"k_R", "k_Omega", "c"}, gains));
}

// The altitude loop's gains go lane by lane; with ki_z > 0 the integral state
// is integrated and clamped in every lane as on the scalar path, with z
// regulated or not.
TEST(Lanes, GacAltitudeIntegralLanesEqualTheScalarPathBitForBit) {
  const std::vector<std::vector<double>> gains = {{0.4, 4.0, 3.6, 2.0},  {1.5, 9.0, 5.0, 8.0},
                                                  {0.8, 1.0, 1.5, 0.3},  {2.0, 25.0, 8.0, 40.0},
                                                  {0.4, 0.5, 0.4, 20.0}, {0.05, 40.0, 0.2, 60.0}};
  const std::vector<std::string> names = {"k_R", "kp_z", "kd_z", "ki_z"};
  for (const char* regulate : {"false", "true"}) {
    const config::RunConfig rc = Config(
        "gac_setpoint.yaml", {"simulation.horizon=3.0", "controller.gac.altitude.ki_z=1",
                              "controller.gac.altitude.integral_limit=2",
                              std::string("controller.gac.altitude.regulate_z=") + regulate});
    const std::vector<ControllerSpec> specs = Spread(rc.controller, names, gains);
    ExpectLanesMatchScalar(rc.scenario, specs);
    // The integral state is there: the joint state has one more value than at ki_z = 0.
    SimulationOptions o = rc.scenario.simulation;
    o.record_every = 0;
    ControllerSpec off = specs[0];
    SetGain(&off, "ki_z", 0.0);
    EXPECT_EQ(SimulateScenario(rc.scenario, specs[0], o).final_state.size(),
              SimulateScenario(rc.scenario, off, o).final_state.size() + 1);
  }
}

// A run that records computes the Euler angles for its trajectory; GAC's
// tuning runs skip them (GAC never reads them). Neither may change a number.
TEST(Lanes, RecordingATrajectoryChangesNoResultForGacOrRoac) {
  for (const char* name : {"gac_tune.yaml", "roac_setpoint.yaml"}) {
    const config::RunConfig rc = Config(name, {"simulation.horizon=1.0"});
    SimulationOptions quiet = rc.scenario.simulation, recording = quiet;
    quiet.record_every = 0;
    recording.record_every = 7;
    const SimulationResult a = SimulateScenario(rc.scenario, rc.controller, recording);
    const SimulationResult b = SimulateScenario(rc.scenario, rc.controller, quiet);
    EXPECT_FALSE(a.trajectory.rows.empty()) << name;
    quadtune::testing::ExpectSameSimulation(a, b, name);
  }
}

TEST(Lanes, BaselineLanesEqualTheScalarPathInSampledModeIncludingDivergence) {
  const config::RunConfig rc =
      Config("baseline_tune.yaml", {"simulation.horizon=1.0", "simulation.control.mode=sampled"});
  const int diverged = ExpectLanesMatchScalar(
      rc.scenario, Spread(rc.controller, {"kp_z", "kd_z", "kp_attitude", "kd_attitude"},
                          {{4.0, 3.6, 16.0, 7.2},
                           {40.0, 0.1, 400.0, 0.05},
                           {1.0, 1.0, 4.0, 3.0},
                           {9.0, 5.0, 36.0, 12.0},
                           {100.0, 0.01, 900.0, 0.01}}));
  EXPECT_GE(diverged, 1);
}

TEST(Lanes, CostEvaluatorIsBitIdenticalForAnyLaneWidthAndThreadCount) {
  config::RunConfig rc = Config("roac_setpoint.yaml", {"simulation.horizon=0.5"});
  ScenarioSampling sampling;
  sampling.samples = 2;
  sampling.seed = 5;
  sampling.mass_factor = {Distribution::Kind::kUniform, 0.9, 1.1};
  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, sampling, rc.cost, rc.aggregation);
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < 11; ++i) {  // 11: a partial pack at every width
    ControllerSpec s = rc.controller;
    SetGain(&s, "Lambda", 0.5 + 1.7 * i);
    SetGain(&s, "K_D", 0.3 + 0.4 * i);
    specs.push_back(s);
  }
  std::vector<AggregatedCost> reference;
  for (int lanes : SupportedLaneWidths()) {
    for (int threads : {1, 2}) {
      evaluator.set_lanes(lanes);
      optim::ThreadPool pool(threads);
      std::vector<AggregatedCost> out(specs.size());
      evaluator.Evaluate(specs, out, &pool);
      if (reference.empty()) {
        ASSERT_EQ(lanes, 1);
        reference = out;
        continue;
      }
      for (size_t i = 0; i < specs.size(); ++i) {
        SCOPED_TRACE("lanes " + std::to_string(lanes) + ", threads " + std::to_string(threads));
        // Bitwise equality: a PSO amplifies any difference.
        EXPECT_EQ(out[i].J, reference[i].J);
        EXPECT_EQ(out[i].SIVCL, reference[i].SIVCL);
        EXPECT_EQ(out[i].SST, reference[i].SST);
        EXPECT_EQ(out[i].SLRS, reference[i].SLRS);
        EXPECT_EQ(out[i].any_diverged, reference[i].any_diverged);
      }
    }
  }
}

TEST(Lanes, AnUnsupportedWidthIsRejectedWithTheSupportedOnes) {
  config::RunConfig rc = Config("roac_setpoint.yaml", {});
  CostEvaluator evaluator = CostEvaluator::FromSampling(rc.scenario, {}, rc.cost, rc.aggregation);
  try {
    evaluator.set_lanes(3);
    FAIL() << "lanes = 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Invalid lanes = 3: this build supports 1"),
              std::string::npos)
        << e.what();
  }
}

// The normalised law on SIMD lanes equals the scalar path bit for bit (as the
// tests above check the default law), on the full plant with
// rotor limits, observer and disturbance (roac_setpoint), at gains from
// tame to wild, with m_hat on a tight bound.
TEST(RoacNormalisedAdaptation, LanesEqualTheScalarPathBitForBit) {
  const config::RunConfig rc =
      config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml",
                            {"simulation.horizon=1.0", "controller.roac.adaptation.normalised=true",
                             "controller.roac.projection.lower_factor=0.9",
                             "controller.roac.projection.upper_factor=1.3"});
  ASSERT_TRUE(std::get<RoacSpec>(rc.controller).normalised_adaptation);
  SimulationOptions options = rc.scenario.simulation;
  options.record_every = 0;
  const std::vector<std::vector<double>> values = {
      {1.5, 1.3, 1.2}, {4.0, 20.0, 1.5}, {0.5, 0.05, 0.8}, {8.0, 4.8, 1.8}, {2.5, 100.0, 3.0}};
  std::vector<ControllerSpec> specs;
  for (const auto& v : values) {
    ControllerSpec s = rc.controller;
    SetGain(&s, "Lambda", v[0]);
    SetGain(&s, "Gamma1", v[1]);
    SetGain(&s, "K_D", v[2]);
    specs.push_back(s);
  }
  std::vector<SimulationResult> scalar;
  for (const ControllerSpec& s : specs) scalar.push_back(SimulateScenario(rc.scenario, s, options));
  for (int width : SupportedLaneWidths()) {
    if (width == 1) continue;
    for (size_t begin = 0; begin < specs.size(); begin += width) {
      std::vector<const ControllerSpec*> pack;
      for (size_t i = begin; i < std::min(specs.size(), begin + width); ++i)
        pack.push_back(&specs[i]);
      const std::vector<SimulationResult> lanes =
          SimulateScenarioLanes(rc.scenario, pack, options, width);
      ASSERT_EQ(lanes.size(), pack.size());
      for (size_t m = 0; m < pack.size(); ++m) {
        const SimulationResult &a = lanes[m], &b = scalar[begin + m];
        const std::string where =
            "width " + std::to_string(width) + ", spec " + std::to_string(begin + m);
        EXPECT_EQ(a.diverged, b.diverged) << where;
        EXPECT_EQ(a.steps, b.steps) << where;
        ASSERT_EQ(a.final_state.size(), b.final_state.size()) << where;
        for (size_t i = 0; i < a.final_state.size(); ++i)
          EXPECT_EQ(a.final_state[i], b.final_state[i]) << where << ", state " << i;
        EXPECT_EQ(a.integrals, b.integrals) << where;
      }
    }
  }
  // And it is a different law: the same gains without the option differ.
  ControllerSpec plain = specs[0];
  std::get<RoacSpec>(plain).normalised_adaptation = false;
  EXPECT_NE(SimulateScenario(rc.scenario, plain, options).final_state, scalar[0].final_state);
}

}  // namespace
}  // namespace quadtune
