#include "quadtune/core/linearize.h"

#include <gtest/gtest.h>

#include "quadtune/core/baseline_controller.h"
#include "quadtune/core/quadrotor_plant.h"

namespace quadtune {
namespace {

// The eigenvalue of `modes` nearest to `target`.
std::complex<double> Nearest(const ModalSummary& modes, std::complex<double> target) {
  std::complex<double> best = modes.eigenvalues.front();
  for (const auto& l : modes.eigenvalues)
    if (std::abs(l - target) < std::abs(best - target)) best = l;
  return best;
}

TEST(Linearize, BaselineAtHoverHasThePolesOfItsFourSecondOrderLoops) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  BaselineGains g;  // attitude kp 16, kd 7.2; altitude kp 4, kd 3.6
  const BaselineController<double> controller(p, g);
  std::array<Signal, 4> refs;
  refs[0] = Signal::Constant(1.0);
  InitialCondition hover;
  hover.position = {0.0, 0.0, 1.0};
  const ModalSummary modes = SummarizeModes(LinearizeClosedLoop(plant, controller, refs, hover));
  // At hover each loop is s^2 + kd s + kp = 0 exactly (Euler rates equal body
  // rates, cos(phi) cos(theta) = 1): roots -kd/2 +- i sqrt(kp - kd^2/4).
  const std::complex<double> attitude(-3.6, std::sqrt(16.0 - 3.6 * 3.6));
  const std::complex<double> altitude(-1.8, std::sqrt(4.0 - 1.8 * 1.8));
  EXPECT_LT(std::abs(Nearest(modes, attitude) - attitude), 1e-6);
  EXPECT_LT(std::abs(Nearest(modes, altitude) - altitude), 1e-6);
  EXPECT_EQ(modes.unstable_modes, 0);
  // The slowest decaying mode is the altitude pair: zeta = 0.9, tau = 1/1.8 s.
  EXPECT_NEAR(modes.slowest.real(), -1.8, 1e-6);
  EXPECT_NEAR(modes.slowest_damping, 0.9, 1e-6);
  EXPECT_NEAR(modes.slowest_time_constant_s, 1.0 / 1.8, 1e-6);
  // Marginal: x, vx, y, vy (no position loop), the 6 off-manifold directions
  // of the 9 rotation entries, and the 4 rotor states of the ideal motor.
  EXPECT_EQ(modes.marginal_modes, 4 + 6 + 4);
}

}  // namespace
}  // namespace quadtune
