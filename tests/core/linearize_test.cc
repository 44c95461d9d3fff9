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

// A first-order motor lag w' = (sqrt(w2_cmd) - w) / tau on each rotor is,
// linearised at hover, a first-order lag on the rotor's squared speed
// (d(w^2) = 2 w0 dw), so on the thrust and on every torque: each loop of the
// baseline controller becomes tau s^3 + s^2 + kd s + kp = 0. With kd = 5,
// kp = 400 and tau = 0.072 s, the 72 ms of a Crazyflie's motors, Routh's
// test (kd < tau kp) makes the attitude loops unstable: the linearisation
// must find those roots, motor states included, not the lag-free ones.
TEST(Linearize, MotorLagAddsAFirstOrderLagToEveryLoop) {
  VehicleParams p;
  p.Jr = 0.0;  // no gyroscopic torque: yaw alone would see Jr Omega_r'
  p.motor_time_constant = 0.072;
  const QuadrotorPlant plant(p, {}, {});
  BaselineGains g;
  g.kp_attitude = {400.0, 400.0, 400.0};
  g.kd_attitude = {5.0, 5.0, 5.0};
  const BaselineController<double> controller(p, g);
  std::array<Signal, 4> refs;
  refs[0] = Signal::Constant(1.0);
  InitialCondition hover;
  hover.position = {0.0, 0.0, 1.0};
  const ModalSummary modes = SummarizeModes(LinearizeClosedLoop(plant, controller, refs, hover));
  // The roots of tau s^3 + s^2 + kd s + kp, from the companion matrix.
  auto cubic_roots = [&](double kd, double kp) {
    Eigen::Matrix3d c;
    c << -1.0 / p.motor_time_constant, -kd / p.motor_time_constant, -kp / p.motor_time_constant,
        1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
    return Eigen::EigenSolver<Eigen::Matrix3d>(c, false).eigenvalues();
  };
  int unstable_attitude_roots = 0;
  for (const auto& [kd, kp] : {std::pair{g.kd_z, g.kp_z}, std::pair{5.0, 400.0}}) {
    const Eigen::Vector3cd roots = cubic_roots(kd, kp);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(Nearest(modes, roots[i]) - roots[i]), 1e-5 * std::abs(roots[i]))
          << "kd " << kd << ", kp " << kp << ": root " << roots[i];
      if (kp == 400.0 && roots[i].real() > 0.0) ++unstable_attitude_roots;
    }
  }
  EXPECT_EQ(unstable_attitude_roots, 2);  // a complex pair
  // That pair in roll, pitch and yaw, and nothing else: the altitude loop
  // (kd_z = 3.6 > tau kp_z = 0.29) stays stable.
  EXPECT_EQ(modes.unstable_modes, 3 * unstable_attitude_roots);
}

}  // namespace
}  // namespace quadtune
