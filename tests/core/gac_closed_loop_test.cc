// GAC in closed loop on the attitude-only rigid body: the Lyapunov function
// (3.82) along a simulated trajectory. The shipped GAC configs, run, and
// their metrics are tests/config/gac_simulation_test.cc.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "quadtune/core/gac_controller.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/simulator.h"
#include "tests/core/gac_testing.h"

namespace quadtune {
namespace {

using quadtune::testing::PublishedGeometry;

double Column(const Trajectory& tr, const std::vector<double>& row, const std::string& name) {
  const int c = tr.Column(name);
  EXPECT_GE(c, 0) << name;
  return row.at(c);
}

TEST(GacController, LyapunovFunctionDoesNotIncreaseWithoutDisturbanceOrAdaptation) {
  // (3.81)-(3.83): V = 1/2 Omega^T J Omega + k_R Psi, V' = -k_Omega ||Omega||^2.
  // The published manoeuvre, Delta = 0, k_Delta = 0, recorded every step.
  VehicleParams p;
  const RigidBodyPlant plant(p, {}, {});
  GacGains<double> gains;
  gains.k_Delta = 0.0;
  GacSettings settings;
  settings.geometry = PublishedGeometry();
  const GacController<double> controller(p, gains, settings);
  InitialCondition ic;
  ic.euler = {0.0, 0.0, 225.0 * M_PI / 180.0};
  SimulationOptions o;
  o.horizon = 10.0;
  o.time_step = 1e-3;
  o.record_every = 1;
  o.envelope.max_tilt_deg = 180.0;
  const SimulationResult r = Simulate(plant, controller, std::array<Signal, 4>{}, ic, o);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const Trajectory& tr = r.trajectory;
  double previous = INFINITY, v0 = 0.0, largest_rise = 0.0;
  for (const auto& row : tr.rows) {
    const double wx = Column(tr, row, "p"), wy = Column(tr, row, "q"), wz = Column(tr, row, "r");
    const double v = 0.5 * (p.Ixx * wx * wx + p.Iyy * wy * wy + p.Izz * wz * wz) +
                     gains.k_R * Column(tr, row, "Psi");
    if (previous == INFINITY) v0 = v;
    largest_rise = std::max(largest_rise, v - previous);
    previous = v;
  }
  // RK4 at 1 ms: the local error of V is O(dt^5) ~ 1e-15 relative per step;
  // 1e-10 of V(0) per step is integration error, any real increase is not.
  EXPECT_LE(largest_rise, 1e-10 * v0);
  EXPECT_LT(previous, 1e-3 * v0);  // and it decays: the manoeuvre completes
}

}  // namespace
}  // namespace quadtune
