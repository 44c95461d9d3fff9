// The PD-on-SO(3) controller through its spec (problems/pd_so3_spec.h), as
// a tuning problem runs it: set-point runs in the full plant, the design
// model refused, gains by name, and SIMD lanes equal to the scalar path bit
// for bit. The law itself is tests/core/pd_so3_test.cc.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/simd.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"
#include "tests/testing/simulation_result.h"

namespace quadtune {
namespace {

// The angle of R_d^T R with R_d = I: acos((trace R - 1) / 2).
double AttitudeAngle(const std::vector<double>& final_state, int rotation_offset) {
  const double trace = final_state[rotation_offset] + final_state[rotation_offset + 4] +
                       final_state[rotation_offset + 8];
  return std::acos(std::min(1.0, (trace - 1.0) / 2.0));
}

Scenario SetPoint(PlantModel model) {
  Scenario s;
  s.name = "pd_so3_test";
  s.plant_model = model;
  s.plant.w_min = 0.0;
  s.plant.w_max = 400.0;
  s.model = s.plant;
  s.initial.euler = {0.3, -0.2, 0.5};
  if (model == PlantModel::kFull) s.references[0] = Signal::Constant(1.0);
  s.simulation.horizon = 8.0;
  s.simulation.time_step = 1e-3;
  return s;
}

TEST(PdSo3Controller, SettlesAltitudeAndAttitudeInTheFullPlant) {
  const Scenario s = SetPoint(PlantModel::kFull);
  SimulationOptions o = s.simulation;
  const SimulationResult r = SimulateScenario(s, PdSo3Spec{}, o);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_NEAR(r.final_state[QuadrotorPlant::kPosition + 2], 1.0, 1e-4);
  EXPECT_LT(AttitudeAngle(r.final_state, QuadrotorPlant::kRotation), 1e-4);
}

TEST(PdSo3Controller, TheDesignModelIsRefused) {
  const Scenario s = SetPoint(PlantModel::kDesign);
  EXPECT_THROW(SimulateScenario(s, PdSo3Spec{}, s.simulation), std::invalid_argument);
}

TEST(PdSo3Controller, GainsByNameRoundTripAndUnknownNamesAreRefused) {
  ControllerSpec spec = PdSo3Spec{};
  EXPECT_EQ(ControllerTypeName(spec), "pd_so3");
  EXPECT_EQ(GainNames(spec), (std::vector<std::string>{"k_R", "k_Omega", "kp_z", "kd_z"}));
  double v = 1.0;
  for (const std::string& name : GainNames(spec)) SetGain(&spec, name, v += 1.0);
  EXPECT_EQ(std::get<PdSo3Spec>(spec).gains.k_R, 2.0);
  EXPECT_EQ(std::get<PdSo3Spec>(spec).gains.kd_z, 5.0);
  EXPECT_EQ(GetGain(spec, "kp_z"), 4.0);
  EXPECT_THROW(SetGain(&spec, "kp_phi", 1.0), std::invalid_argument);
  EXPECT_TRUE(GainConstraints(spec).empty());
}

TEST(PdSo3Controller, LanesEqualTheScalarPathBitForBit) {
  std::vector<int> widths;
  for (int w : SupportedLaneWidths())
    if (w > 1) widths.push_back(w);
  if (widths.empty()) GTEST_SKIP() << "no SIMD lanes in this build";
  // Tame to wild gains: some leave the envelope, each at its own time.
  const std::vector<std::array<double, 4>> gains = {
      {16.0, 7.2, 4.0, 3.6},  {200.0, 0.5, 4.0, 3.6}, {2.0, 20.0, 1.0, 1.0},
      {50.0, 14.0, 9.0, 6.0}, {0.5, 0.2, 0.3, 0.1},   {400.0, 40.0, 40.0, 40.0},
      {8.0, 4.0, 2.0, 2.0},   {30.0, 3.0, 16.0, 1.0}, {1.0, 1.0, 1.0, 1.0}};
  for (PlantModel model : {PlantModel::kFull, PlantModel::kRigidBody}) {
    Scenario s = SetPoint(model);
    s.simulation.horizon = 2.0;
    s.simulation.envelope.max_body_rate = 3.0;
    std::vector<ControllerSpec> specs;
    for (const auto& g : gains) {
      PdSo3Spec p;
      p.gains = {g[0], g[1], g[2], g[3]};
      specs.push_back(p);
    }
    std::vector<SimulationResult> scalar;
    int diverged = 0;
    for (const ControllerSpec& spec : specs) {
      scalar.push_back(SimulateScenario(s, spec, s.simulation));
      diverged += scalar.back().diverged;
    }
    EXPECT_GT(diverged, 0) << "no lane left the envelope: the freezing is not exercised";
    EXPECT_LT(diverged, static_cast<int>(specs.size()));
    for (int width : widths) {
      for (size_t begin = 0; begin < specs.size(); begin += width) {
        std::vector<const ControllerSpec*> pack;
        for (size_t i = begin; i < std::min(specs.size(), begin + width); ++i)
          pack.push_back(&specs[i]);
        const std::vector<SimulationResult> lanes =
            SimulateScenarioLanes(s, pack, s.simulation, width);
        ASSERT_EQ(lanes.size(), pack.size());
        for (size_t m = 0; m < pack.size(); ++m) {
          const SimulationResult &a = lanes[m], &b = scalar[begin + m];
          quadtune::testing::ExpectSameSimulation(
              a, b, "width " + std::to_string(width) + ", spec " + std::to_string(begin + m));
        }
      }
    }
  }
}

}  // namespace
}  // namespace quadtune
