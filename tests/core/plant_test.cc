#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "quadtune/core/baseline_controller.h"
#include "quadtune/core/concepts.h"
#include "quadtune/core/design_model_plant.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/simulator.h"
#include "tests/core/test_controllers.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using quadtune::testing::CompareMatrices;
using quadtune::testing::ConstantWrenchController;

std::array<Signal, 4> ZeroReferences() { return {}; }

SimulationOptions Options(double horizon, double dt) {
  SimulationOptions o;
  o.horizon = horizon;
  o.time_step = dt;
  o.envelope.min_altitude = -1e6;  // free fall leaves any sensible envelope
  o.envelope.max_body_rate = 1e3;
  o.envelope.max_tilt_deg = 180.0;  // a tumbling body is no divergence here
  return o;
}

TEST(QuadrotorPlant, TorqueFreeRigidBodyConservesEnergyAndAngularMomentum) {
  VehicleParams p;
  p.Ixx = 5e-3;  // three distinct inertias: the motion tumbles
  p.w_min = 0.0;
  const QuadrotorPlant plant(p, {}, {});
  const ConstantWrenchController zero({0.0, 0.0, 0.0, 0.0});  // no thrust, no torque, Omega_r = 0
  InitialCondition ic;
  ic.euler = {0.1, -0.2, 0.3};
  ic.body_rates = {1.0, 2.0, 0.5};
  SimulationOptions opt = Options(10.0, 1e-3);
  opt.record_every = 100;
  const SimulationResult r = Simulate(plant, zero, ZeroReferences(), ic, opt);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;

  const Eigen::Vector3d inertia(p.Ixx, p.Iyy, p.Izz);
  auto energy_and_momentum = [&](const std::vector<double>& row, const Trajectory& tr) {
    const Eigen::Vector3d w(row[tr.Column("p")], row[tr.Column("q")], row[tr.Column("r")]);
    const Mat3<double> rot =
        RotationFromEuler(row[tr.Column("phi")], row[tr.Column("theta")], row[tr.Column("psi")]);
    const Eigen::Vector3d jw = inertia.cwiseProduct(w);
    return std::make_pair(0.5 * w.dot(jw), Eigen::Vector3d(ToEigen(rot) * jw));
  };
  const auto [e0, h0] = energy_and_momentum(r.trajectory.rows.front(), r.trajectory);
  for (const auto& row : r.trajectory.rows) {
    const auto [e, h] = energy_and_momentum(row, r.trajectory);
    EXPECT_NEAR(e, e0, 1e-9 * e0);  // the bound: 1e-9 relative over 10 s at 1 kHz
    EXPECT_TRUE(CompareMatrices(h, h0, 0.0, 1e-9));
  }
  // Orthogonality of R straight from the state (not through Euler angles).
  const Mat3<double> rot = QuadrotorPlant::Rotation(r.final_state.data());
  EXPECT_LE((ToEigen(rot).transpose() * ToEigen(rot) - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

// The simulator holds the unwrapped yaw between steps through
// UnwrappedYaw, which must be Measure's euler.z exactly (the next step's
// measurements unwrap against it), whatever the attitude and the previous
// yaw (several turns away included).
TEST(QuadrotorPlant, UnwrappedYawIsTheMeasuredYawBitForBit) {
  const QuadrotorPlant plant(VehicleParams{}, {}, {});
  const RigidBodyPlant rigid(VehicleParams{}, {}, {}, {});
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), turns(-20.0, 20.0);
  std::array<double, QuadrotorPlant::kStateSize> x{};
  const std::array<double, 4> held = {250.0, 250.0, 250.0, 250.0};
  for (int trial = 0; trial < 2000; ++trial) {
    const Mat3<double> r = RotationFromEuler(angle(rng), 0.5 * angle(rng), angle(rng));
    for (int k = 0; k < 9; ++k) x[QuadrotorPlant::kRotation + k] = r.m[k];
    const double psi_previous = turns(rng);
    EXPECT_EQ(plant.UnwrappedYaw(x.data(), psi_previous),
              plant.Measure(x.data(), psi_previous, held).euler.z)
        << "trial " << trial;
    // The attitude-only plant (GAC's) holds R at another offset.
    std::array<double, RigidBodyPlant::kStateSize> xr{};
    for (int k = 0; k < 9; ++k) xr[RigidBodyPlant::kRotation + k] = r.m[k];
    EXPECT_EQ(rigid.UnwrappedYaw(xr.data(), psi_previous),
              rigid.Measure(xr.data(), psi_previous, held).euler.z)
        << "trial " << trial;
  }
}

TEST(QuadrotorPlant, ZeroThrustFallsAsAParabola) {
  VehicleParams p;
  p.w_min = 0.0;
  const QuadrotorPlant plant(p, {}, {});
  const ConstantWrenchController zero({0.0, 0.0, 0.0, 0.0});
  InitialCondition ic;
  ic.position = {0.0, 0.0, 10.0};
  const double horizon = 3.0;
  const SimulationResult r = Simulate(plant, zero, ZeroReferences(), ic, Options(horizon, 1e-3));
  // RK4 is exact on a quadratic in t: z(t) = z0 - g t^2 / 2.
  const double expected = 10.0 - 0.5 * p.g * horizon * horizon;
  EXPECT_NEAR(r.final_state[QuadrotorPlant::kPosition + 2], expected, 1e-9);
  EXPECT_NEAR(r.final_state[QuadrotorPlant::kVelocity + 2], -p.g * horizon, 1e-9);
}

TEST(QuadrotorPlant, HoverThrustWithZeroTorqueStaysAtRest) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  const ConstantWrenchController hover({p.mass * p.g, 0.0, 0.0, 0.0});
  InitialCondition ic;
  ic.position = {1.0, -2.0, 3.0};
  const SimulationResult r = Simulate(plant, hover, ZeroReferences(), ic, Options(10.0, 1e-3));
  ASSERT_FALSE(r.diverged);
  const double* x = r.final_state.data();
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(x[1], -2.0, 1e-12);
  EXPECT_NEAR(x[2], 3.0, 1e-10);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(x[QuadrotorPlant::kVelocity + i], 0.0, 1e-11);
    EXPECT_NEAR(x[QuadrotorPlant::kBodyRates + i], 0.0, 1e-14);
  }
}

TEST(QuadrotorPlant, GyroscopicTorqueMatchesModelMd) {
  // tau_gyro = [-Jr Omega_r q, +Jr Omega_r p, 0] for an ideal motor.
  VehicleParams p;
  p.Jr = 1e-3;  // large, so the term is visible against round-off
  const QuadrotorPlant plant(p, {}, {});
  std::array<double, QuadrotorPlant::kStateSize> x{}, xdot{};
  plant.SetInitialState(InitialCondition{{}, {}, {}, {0.5, -0.7, 0.0}}, x.data());
  const RotorSquares<double> w2 = {300.0 * 300.0, 200.0 * 200.0, 300.0 * 300.0, 200.0 * 200.0};
  Actuation<double> act;
  act.w2_applied = w2;
  act.applied = plant.rotors().Mix(w2);
  PlantDerivative(plant, 0.0, x.data(), act, plant.MassPropertiesAt(0.0), xdot.data());
  const double omega_r = 300.0 - 200.0 + 300.0 - 200.0;  // s = [+1 -1 +1 -1]
  const double q = -0.7, pr = 0.5;
  // Omega x J Omega vanishes here only if r = 0 and Ixx = Iyy: both hold.
  EXPECT_NEAR(xdot[QuadrotorPlant::kBodyRates + 0] * p.Ixx, act.applied[1] - p.Jr * omega_r * q,
              1e-15);
  EXPECT_NEAR(xdot[QuadrotorPlant::kBodyRates + 1] * p.Iyy, act.applied[2] + p.Jr * omega_r * pr,
              1e-15);
}

TEST(QuadrotorPlant, ParameterScheduleChangesMassAtTheStatedTime) {
  VehicleParams p;
  ParameterSchedule s;
  s.changes = {{10.0, 2.0, {2.0, 2.0, 2.0}}, {20.0, 3.0, {3.0, 3.0, 3.0}}};
  const QuadrotorPlant plant(p, s, {});
  EXPECT_DOUBLE_EQ(plant.MassPropertiesAt(9.999).mass, p.mass);
  EXPECT_DOUBLE_EQ(plant.MassPropertiesAt(10.0).mass, 2.0 * p.mass);  // additive: 1 + 100 %
  EXPECT_DOUBLE_EQ(plant.MassPropertiesAt(25.0).inertia[2], 3.0 * p.Izz);
  // A hover thrust for the nominal mass then sinks the heavier vehicle.
  const ConstantWrenchController hover({p.mass * p.g, 0.0, 0.0, 0.0});
  SimulationOptions o = Options(12.0, 1e-3);
  const SimulationResult r = Simulate(plant, hover, ZeroReferences(), InitialCondition{}, o);
  // From t = 10 s: z'' = u1/(2m) - g = -g/2, so z(12) = -g/2 * 2^2 / 2 = -g.
  EXPECT_NEAR(r.final_state[2], -p.g, 1e-9);
}

TEST(QuadrotorPlant, AccelerationDisturbanceEntersAsMassTimesAcceleration) {
  VehicleParams p;
  Disturbance d;
  d.channels[0] = Signal::Constant(0.5);  // m/s^2 upwards
  const QuadrotorPlant plant(p, {}, d);
  const ConstantWrenchController hover({p.mass * p.g, 0.0, 0.0, 0.0});
  const SimulationResult r =
      Simulate(plant, hover, ZeroReferences(), InitialCondition{}, Options(2.0, 1e-3));
  EXPECT_NEAR(r.final_state[2], 0.5 * 0.5 * 4.0, 1e-9);
}

// The three plants hold the vehicle, its schedule and the disturbance in one
// shared base (core/plant_base.h): each reads the schedule as
// ParameterSchedule::At does and refuses what VehicleParams::Validate and
// ParameterSchedule::Validate refuse, with their messages.
template <class P>
void ExpectHoldsAndReadsTheSchedule(const VehicleParams& p, const ParameterSchedule& s,
                                    const Disturbance& d) {
  const P plant(p, s, d);
  EXPECT_EQ(plant.params().mass, p.mass);
  EXPECT_EQ(plant.schedule().changes.size(), s.changes.size());
  EXPECT_EQ(plant.disturbance().channels[3].constant, d.channels[3].constant);
  for (double t : {0.0, 4.999, 5.0, 7.5, 100.0}) {
    const MassProperties expected = s.At(p, t);
    const MassProperties got = plant.MassPropertiesAt(t);
    EXPECT_EQ(got.mass, expected.mass) << "t = " << t;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(got.inertia[k], expected.inertia[k]) << "t = " << t;
  }
}

template <class P>
std::string ConstructionError(const VehicleParams& p, const ParameterSchedule& s) {
  try {
    const P plant(p, s, {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

template <class Validated>
std::string ValidateError(const Validated& v) {
  try {
    v.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Plants, EveryPlantHoldsItsVehicleAndReadsTheScheduleAsParameterScheduleAt) {
  VehicleParams p;
  ParameterSchedule s;
  s.changes = {{5.0, 1.5, {1.2, 1.3, 1.4}}};
  Disturbance d;
  d.channels[3] = Signal::Constant(0.25);
  ExpectHoldsAndReadsTheSchedule<QuadrotorPlant>(p, s, d);
  ExpectHoldsAndReadsTheSchedule<DesignModelPlant>(p, s, d);
  ExpectHoldsAndReadsTheSchedule<RigidBodyPlant>(p, s, d);
}

TEST(Plants, EveryPlantRefusesInvalidParametersFirstThenAnInvalidSchedule) {
  VehicleParams bad;
  bad.mass = -1.0;
  ParameterSchedule unsorted;
  unsorted.changes = {{5.0, 2.0, {1.0, 1.0, 1.0}}, {4.0, 3.0, {1.0, 1.0, 1.0}}};
  const std::string params_error = ValidateError(bad);
  const std::string schedule_error = ValidateError(unsorted);
  ASSERT_NE(params_error, "(no error)");
  ASSERT_NE(schedule_error, "(no error)");
  // Both wrong: the parameters are reported.
  EXPECT_EQ(ConstructionError<QuadrotorPlant>(bad, unsorted), params_error);
  EXPECT_EQ(ConstructionError<DesignModelPlant>(bad, unsorted), params_error);
  EXPECT_EQ(ConstructionError<RigidBodyPlant>(bad, unsorted), params_error);
  EXPECT_EQ(ConstructionError<QuadrotorPlant>(VehicleParams{}, unsorted), schedule_error);
  EXPECT_EQ(ConstructionError<DesignModelPlant>(VehicleParams{}, unsorted), schedule_error);
  EXPECT_EQ(ConstructionError<RigidBodyPlant>(VehicleParams{}, unsorted), schedule_error);
}

TEST(Plants, ThePlantsWithRotorsStartAtHoverAndMeasureEffortFromTrim) {
  VehicleParams p;
  ParameterSchedule s;
  s.changes = {{0.0, 2.0, {1.0, 1.0, 1.0}}};  // in force from t = 0
  const QuadrotorPlant full(p, s, {});
  const DesignModelPlant design(p, s, {});
  // Four rotors carry the true initial mass: 4 b w^2 = 2 m g.
  const double hover = std::sqrt(2.0 * p.mass * p.g / (4.0 * p.thrust_coeff));
  EXPECT_DOUBLE_EQ(full.InitialRotorSpeed(), hover);
  EXPECT_EQ(design.InitialRotorSpeed(), full.InitialRotorSpeed());
  const MassProperties mass = full.MassPropertiesAt(0.0);
  EXPECT_DOUBLE_EQ(full.TrimThrust(mass), 2.0 * p.mass * p.g);
  EXPECT_EQ(design.TrimThrust(mass), full.TrimThrust(mass));
  const ActuatorCostConstants a = full.ActuatorCost(), b = design.ActuatorCost();
  EXPECT_EQ(a.thrust_coeff, p.thrust_coeff);
  EXPECT_EQ(a.w2_min, p.w_min * p.w_min);
  EXPECT_EQ(a.w2_max, p.w_max * p.w_max);
  EXPECT_EQ(b.thrust_coeff, a.thrust_coeff);
  EXPECT_EQ(b.w2_min, a.w2_min);
  EXPECT_EQ(b.w2_max, a.w2_max);
}

}  // namespace
}  // namespace quadtune
