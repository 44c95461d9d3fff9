// The PD-on-SO(3) controller (core/pd_so3_controller.h): its torque and
// thrust against values worked out by hand and convergence from a large
// tilt on the rigid body. Through its spec (the full plant, gains by name,
// lanes) it is tests/problems/pd_so3_spec_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "quadtune/core/pd_so3_controller.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/simulator.h"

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

}  // namespace
}  // namespace quadtune
