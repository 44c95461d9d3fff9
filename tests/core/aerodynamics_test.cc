// The drag model of core/aerodynamics.h against analytic cases: terminal
// speeds of a level, thrust-balanced vehicle pushed by a constant force,
// the force and moment at a given airspeed, wind as relative air, and drag
// power never positive.
#include "quadtune/core/aerodynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/simulator.h"
#include "quadtune/core/so3.h"
#include "tests/core/test_controllers.h"

namespace quadtune {
namespace {

using quadtune::testing::ConstantWrenchController;

VehicleParams Dragged() {
  VehicleParams p;
  p.layout = RotorLayout::kX;
  p.aero.body_drag = {0.02, 0.03, 0.05};
  p.aero.rotor_drag = 1.2e-4;
  p.aero.induced_drag = 2.3e-4;
  return p;
}

SimulationOptions Options(double horizon) {
  SimulationOptions o;
  o.horizon = horizon;
  o.time_step = 1e-3;
  o.record_every = 1000;
  o.envelope.min_altitude = -1e6;
  o.envelope.max_altitude = 1e6;
  o.envelope.max_horizontal = 1e6;
  return o;
}

// Level and thrust-balanced (u1 = m g, ideal motor: every rotor at the hover
// speed w_h), pushed down by a constant force F: the descent settles where
// drag carries F, c_z v^2 + 4 w_h k_z v = F.
TEST(Aerodynamics, ADescentPushedByAConstantForceSettlesAtTheAnalyticTerminalSpeed) {
  const VehicleParams p = Dragged();
  const double force = 0.8;  // N, down
  Disturbance push;
  push.kind = DisturbanceKind::kForceTorque;
  push.channels[0].constant = -force;
  const QuadrotorPlant plant(p, {}, push);
  const ConstantWrenchController hover({p.mass * p.g, 0.0, 0.0, 0.0});
  const SimulationResult r = Simulate(plant, hover, {}, InitialCondition{}, Options(40.0));
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const double wh = p.HoverRotorSpeed(), cz = p.aero.body_drag[2];
  const double lin = 4.0 * wh * p.aero.induced_drag;
  const double v_terminal = (-lin + std::sqrt(lin * lin + 4.0 * cz * force)) / (2.0 * cz);
  const std::vector<double>& last = r.trajectory.rows.back();
  EXPECT_NEAR(-last[r.trajectory.Column("vz")], v_terminal, 1e-9 * v_terminal);
  // Level throughout: the x frame's hub drags balance (no moment).
  EXPECT_NEAR(last[r.trajectory.Column("phi")], 0.0, 1e-12);
  EXPECT_NEAR(last[r.trajectory.Column("theta")], 0.0, 1e-12);
  // And without drag the same push never settles: v = F t / m.
  VehicleParams off = p;
  off.aero = {};
  const QuadrotorPlant free(off, {}, push);
  const SimulationResult f = Simulate(free, hover, {}, InitialCondition{}, Options(2.0));
  EXPECT_NEAR(-f.trajectory.rows.back()[f.trajectory.Column("vz")], force * 2.0 / p.mass, 1e-9);
}

// Horizontal: a constant wind W along x on a level, thrust-balanced
// vehicle at rest. With u = W - v_x the airspeed, m u' = -(c_x u^2 + k u),
// k = 4 w_h k_d, whose solution is u(t) = k u0 / ((k + c_x u0) e^(k t / m)
// - c_x u0): the vehicle drifts towards the wind's speed.
TEST(Aerodynamics, WindIsRelativeAirAVehicleDriftsAsTheAnalyticSolution) {
  VehicleParams p = Dragged();
  p.layout = RotorLayout::kPlus;  // symmetric about x: no moment from an x wind
  Disturbance wind;
  wind.wind = {3.0, 0.0, 0.0};
  const QuadrotorPlant plant(p, {}, wind);
  const ConstantWrenchController hover({p.mass * p.g, 0.0, 0.0, 0.0});
  const SimulationResult r = Simulate(plant, hover, {}, InitialCondition{}, Options(10.0));
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const double k = 4.0 * p.HoverRotorSpeed() * p.aero.rotor_drag, c = p.aero.body_drag[0];
  for (const std::vector<double>& row : r.trajectory.rows) {
    const double t = row[r.trajectory.Column("t")];
    const double u = k * 3.0 / ((k + c * 3.0) * std::exp(k * t / p.mass) - c * 3.0);
    EXPECT_NEAR(3.0 - row[r.trajectory.Column("vx")], u, 1e-9) << t;
    EXPECT_NEAR(row[r.trajectory.Column("theta")], 0.0, 1e-12) << t;
  }
  EXPECT_GT(r.trajectory.rows.back()[r.trajectory.Column("vx")], 1.0);
}

// The wrench at one airspeed, term by term: a level vehicle at velocity
// (V, 0, 0), no rotation, every rotor at w: D = -c_x V^2 e1, H_i = -w k_d V
// e1 at each hub; hubs h above the centre of mass give the pitch moment
// sum r_i x H_i = (0, -4 h w k_d V, 0).
TEST(Aerodynamics, TheWrenchAtOneAirspeedIsTheSumOfItsTerms) {
  VehicleParams p = Dragged();
  const double h = 0.03, a = 0.1;
  p.layout = RotorLayout::kExplicit;
  p.rotor_positions = {{{a, a, h}, {a, -a, h}, {-a, -a, h}, {-a, a, h}}};
  const AeroModel aero(p);
  const Mat3<double> level = RotationFromEuler(0.0, 0.0, 0.0);
  const double v = 4.0, w = 300.0;
  const AeroWrench<double> wr =
      aero.Wrench(level.m.data(), Vec3<double>{v, 0.0, 0.0}, {0.0, 0.0, 0.0},
                  Vec3<double>{0.0, 0.0, 0.0}, std::array<double, 4>{w, w, w, w});
  const double hx = -w * p.aero.rotor_drag * v;
  EXPECT_NEAR(wr.force.x, -p.aero.body_drag[0] * v * v + 4.0 * hx, 1e-14);
  EXPECT_NEAR(wr.force.y, 0.0, 1e-15);
  EXPECT_NEAR(wr.force.z, 0.0, 1e-15);
  EXPECT_NEAR(wr.moment.x, 0.0, 1e-15);
  EXPECT_NEAR(wr.moment.y, 4.0 * h * hx, 1e-15);  // r x H: (h e3) x (hx e1) = h hx e2
  EXPECT_NEAR(wr.moment.z, 0.0, 1e-15);
  // A yaw rate r alone: hub i sees Omega x r_i, in-plane, and the H-forces
  // make a moment against the rate: -4 w k_d r (a^2 + a^2).
  const double rate = 2.0;
  const AeroWrench<double> spin =
      aero.Wrench(level.m.data(), Vec3<double>{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0},
                  Vec3<double>{0.0, 0.0, rate}, std::array<double, 4>{w, w, w, w});
  EXPECT_NEAR(spin.moment.z, -4.0 * w * p.aero.rotor_drag * rate * 2.0 * a * a, 1e-15);
  // Wind is relative air: at rest in wind W is moving at -W in still air.
  const Mat3<double> tilted = RotationFromEuler(0.2, -0.3, 0.7);
  const AeroWrench<double> in_wind =
      aero.Wrench(tilted.m.data(), Vec3<double>{0.0, 0.0, 0.0}, {1.0, -2.0, 0.5},
                  Vec3<double>{0.1, 0.2, -0.3}, std::array<double, 4>{w, w, w, w});
  const AeroWrench<double> moving =
      aero.Wrench(tilted.m.data(), Vec3<double>{-1.0, 2.0, -0.5}, {0.0, 0.0, 0.0},
                  Vec3<double>{0.1, 0.2, -0.3}, std::array<double, 4>{w, w, w, w});
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(in_wind.force[k], moving.force[k]);
    EXPECT_DOUBLE_EQ(in_wind.moment[k], moving.moment[k]);
  }
}

// Drag only takes energy out of the motion relative to the air: its power
// F_b . v_a + M_b . Omega is never positive, at any attitude, airspeed,
// body rate and rotor speeds.
TEST(Aerodynamics, DragPowerIsNeverPositive) {
  VehicleParams p = Dragged();
  p.layout = RotorLayout::kExplicit;
  p.rotor_positions = {
      {{0.12, 0.2, 0.02}, {0.12, -0.2, 0.02}, {-0.12, -0.2, 0.02}, {-0.12, 0.2, 0.02}}};
  const AeroModel aero(p);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), speed(0.0, 800.0);
  for (int n = 0; n < 2000; ++n) {
    const Mat3<double> rot = RotationFromEuler(3 * u(rng), 1.5 * u(rng), 3 * u(rng));
    const Vec3<double> v{10 * u(rng), 10 * u(rng), 10 * u(rng)};
    const std::array<double, 3> wind = {5 * u(rng), 5 * u(rng), 5 * u(rng)};
    const Vec3<double> omega{8 * u(rng), 8 * u(rng), 8 * u(rng)};
    const std::array<double, 4> w = {speed(rng), speed(rng), speed(rng), speed(rng)};
    const AeroWrench<double> wr = aero.Wrench(rot.m.data(), v, wind, omega, w);
    const Vec3<double> rel{v.x - wind[0], v.y - wind[1], v.z - wind[2]};
    const Vec3<double> va = rot.Transpose() * rel;
    const double power = Dot(wr.force, va) + Dot(wr.moment, omega);
    const double scale = (std::fabs(Dot(wr.force, va)) + std::fabs(Dot(wr.moment, omega))) + 1e-30;
    EXPECT_LE(power, 1e-12 * scale) << n;
  }
}

}  // namespace
}  // namespace quadtune
