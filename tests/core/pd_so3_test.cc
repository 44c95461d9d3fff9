// The PD-on-SO(3) controller (core/pd_so3_controller.h): its torque and
// thrust against values worked out by hand, convergence from a large tilt
// on the rigid body and in the full plant, and lanes equal to the scalar
// path bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/pd_so3_controller.h"
#include "core/quadrotor_plant.h"
#include "core/rigid_body_plant.h"
#include "core/simd.h"
#include "core/simulator.h"
#include "problems/cost_evaluator.h"
#include "problems/gains.h"
#include "problems/simulate_scenario.h"

namespace quadtune {
namespace {

Measurement<double> Level() {
  Measurement<double> y;
  y.rotation = Mat3<double>::Identity();
  return y;
}

TEST(PdSo3Controller, RollErrorGivesMinusKRTimesIxxTimesSinOfTheAngle) {
  // R = Rx(a), R_d = I: R_d^T R - R^T R_d = Rx(a) - Rx(-a), whose skew part
  // is 2 sin(a) about x, so e_R = (sin a, 0, 0) and tau = -k_R Ixx sin(a) e1.
  const VehicleParams p;
  PdSo3Gains<double> g;
  g.k_R = 9.0;
  const PdSo3Controller<double> c(p, g);
  const double a = 0.7;
  Measurement<double> y = Level();
  y.rotation = RotationFromEuler(a, 0.0, 0.0);
  const auto ev = c.Evaluate(0.0, y, ReferenceSample{}, nullptr);
  EXPECT_NEAR(ev.error.e_R.x, std::sin(a), 1e-15);
  EXPECT_NEAR(ev.error.e_R.y, 0.0, 1e-15);
  EXPECT_NEAR(ev.error.e_R.z, 0.0, 1e-15);
  EXPECT_NEAR(ev.command[1], -9.0 * p.Ixx * std::sin(a), 1e-15);
  EXPECT_NEAR(ev.command[2], 0.0, 1e-15);
  EXPECT_NEAR(ev.command[3], 0.0, 1e-15);
}

TEST(PdSo3Controller, ErrorIsMeasuredAgainstTheReferenceAttitude) {
  // R = Rz(0.3), R_d = Rz(0.5): R_d^T R = Rz(-0.2), e_R = (0, 0, -sin 0.2).
  const VehicleParams p;
  const PdSo3Controller<double> c(p, PdSo3Gains<double>{});
  Measurement<double> y = Level();
  y.rotation = RotationFromEuler(0.0, 0.0, 0.3);
  ReferenceSample r;
  r.channel[3].value = 0.5;
  const auto ev = c.Evaluate(0.0, y, r, nullptr);
  EXPECT_NEAR(ev.error.e_R.z, -std::sin(0.2), 1e-15);
  EXPECT_NEAR(ev.command[3], -16.0 * p.Izz * -std::sin(0.2), 1e-15);
}

TEST(PdSo3Controller, RateErrorIsDampedAndTheGyroscopicTermCancelled) {
  // R = R_d, Omega = (p, q, r), Omega_d = 0: tau = -k_Omega J Omega + Omega x J Omega,
  // written out by components.
  const VehicleParams v;
  PdSo3Gains<double> g;
  g.k_Omega = 5.0;
  const PdSo3Controller<double> c(v, g);
  Measurement<double> y = Level();
  const double p = 0.4, q = -1.1, r = 2.3;
  y.body_rates = {p, q, r};
  const auto ev = c.Evaluate(0.0, y, ReferenceSample{}, nullptr);
  const double ix = v.Ixx, iy = v.Iyy, iz = v.Izz;
  EXPECT_NEAR(ev.command[1], -5.0 * ix * p + (q * iz * r - r * iy * q), 1e-15);
  EXPECT_NEAR(ev.command[2], -5.0 * iy * q + (r * ix * p - p * iz * r), 1e-15);
  EXPECT_NEAR(ev.command[3], -5.0 * iz * r + (p * iy * q - q * ix * p), 1e-15);
}

TEST(PdSo3Controller, ThrustIsTheAltitudePdOverTheTilt) {
  // u1 = m (g + kp_z (z_d - z) - kd_z z') / R22, R22 = cos(phi) cos(theta).
  const VehicleParams p;
  const PdSo3Controller<double> c(p, PdSo3Gains<double>{});
  Measurement<double> y = Level();
  y.rotation = RotationFromEuler(0.2, -0.1, 0.0);
  y.position.z = 0.25;
  y.velocity.z = 0.5;
  ReferenceSample r;
  r.channel[0].value = 1.0;
  const auto ev = c.Evaluate(0.0, y, r, nullptr);
  const double expected =
      p.mass * (p.g + 4.0 * 0.75 - 3.6 * 0.5) / (std::cos(0.2) * std::cos(-0.1));
  EXPECT_NEAR(ev.command[0], expected, 1e-12);
}

TEST(PdSo3Controller, RejectsNonPositiveGains) {
  PdSo3Gains<double> g;
  g.k_Omega = 0.0;
  EXPECT_THROW(PdSo3Controller<double>(VehicleParams{}, g), std::invalid_argument);
}

// The angle of R_d^T R with R_d = I: acos((trace R - 1) / 2).
double AttitudeAngle(const std::vector<double>& final_state, int rotation_offset) {
  const double trace = final_state[rotation_offset] + final_state[rotation_offset + 4] +
                       final_state[rotation_offset + 8];
  return std::acos(std::min(1.0, (trace - 1.0) / 2.0));
}

TEST(PdSo3Controller, ConvergesFromALargeTiltOnTheRigidBody) {
  // 100 degrees from R_d (beyond the Euler controllers' reach), at rest: the
  // error decays as the second-order loop predicts, e^(-zeta w t) with
  // w = 4 rad/s and zeta = 0.9, so after 6 s it is far below 1e-6 rad.
  const VehicleParams p;
  const RigidBodyPlant plant(p, {}, {});
  const PdSo3Controller<double> c(p, PdSo3Gains<double>{});
  InitialCondition ic;
  ic.euler = {100.0 * M_PI / 180.0, 0.0, 0.0};
  SimulationOptions o;
  o.horizon = 6.0;
  o.time_step = 1e-3;
  o.envelope.max_tilt_deg = 180.0;
  const SimulationResult r = Simulate(plant, c, std::array<Signal, 4>{}, ic, o);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_LT(AttitudeAngle(r.final_state, RigidBodyPlant::kRotation), 1e-6);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::fabs(r.final_state[RigidBodyPlant::kBodyRates + i]), 1e-6);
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
          SCOPED_TRACE("width " + std::to_string(width) + ", spec " + std::to_string(begin + m));
          EXPECT_EQ(a.diverged, b.diverged);
          EXPECT_EQ(a.divergence_time, b.divergence_time);
          EXPECT_EQ(a.steps, b.steps);
          EXPECT_EQ(a.final_state, b.final_state);
          EXPECT_EQ(a.integrals, b.integrals);
          EXPECT_EQ(a.peak_rotor_speed, b.peak_rotor_speed);
        }
      }
    }
  }
}

}  // namespace
}  // namespace quadtune
