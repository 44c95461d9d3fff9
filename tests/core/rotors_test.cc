#include "quadtune/core/rotors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace quadtune {
namespace {

TEST(RotorModel, AllocationFollowedByMixerIsTheIdentityInsideTheLimits) {
  VehicleParams p;
  p.w_min = 0.0;
  p.w_max = 1000.0;
  const RotorModel rotors(p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> w(100.0, 400.0);
  for (int i = 0; i < 1000; ++i) {
    const RotorSquares<double> w2 = {std::pow(w(rng), 2), std::pow(w(rng), 2), std::pow(w(rng), 2),
                                     std::pow(w(rng), 2)};
    const Wrench<double> u = rotors.Mix(w2);
    const RotorSquares<double> back = rotors.Allocate(u);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[k], w2[k], 1e-9 * w2[k]);
    const Actuation<double> act = rotors.Apply(u);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(act.applied[k], u[k], 1e-12 * (std::fabs(u[k]) + 1.0));
  }
}

TEST(RotorModel, MixerRowsFollowTheThesisMatrix) {
  VehicleParams p;
  const RotorModel rotors(p);
  const double b = p.thrust_coeff, l = p.arm_length, d = p.drag_coeff;
  // One rotor at a time reads off one column of (2.21).
  const Wrench<double> u1 = rotors.Mix<double>({1, 0, 0, 0});
  const Wrench<double> u4 = rotors.Mix<double>({0, 0, 0, 1});
  EXPECT_DOUBLE_EQ(u1[0], b);
  EXPECT_DOUBLE_EQ(u1[1], 0.0);
  EXPECT_DOUBLE_EQ(u1[2], -b * l);
  EXPECT_DOUBLE_EQ(u1[3], -d);
  EXPECT_DOUBLE_EQ(u4[1], b * l);
  EXPECT_DOUBLE_EQ(u4[3], d);
  // u4 = -d sum s_i w_i^2 with s = [+1, -1, +1, -1].
  const RotorSquares<double> w2 = {1.0, 2.0, 3.0, 5.0};
  double expected = 0.0;
  for (int i = 0; i < 4; ++i) expected -= d * p.spin[i] * w2[i];
  EXPECT_NEAR(rotors.Mix(w2)[3], expected, 1e-20);
}

// The torque of rotor i's thrust b w_i^2 e3 acting at its hub r_i, and its
// yaw reaction: r_i x (0, 0, b) + (0, 0, -s_i d), the independent truth for
// one column of the mixer.
std::array<double, 4> Column(const VehicleParams& p, int i) {
  const RotorPosition r = p.RotorPositions()[i];
  const double b = p.thrust_coeff;
  return {b, r[1] * b - r[2] * 0.0, r[2] * 0.0 - r[0] * b, -p.spin[i] * p.drag_coeff};
}

VehicleParams XFrame() {
  VehicleParams p;
  p.layout = RotorLayout::kX;
  p.w_max = 1000.0;
  return p;
}

// An explicit frame of no symmetry the closed forms could lean on: a
// rectangle, 0.12 m forward and back, 0.2 m to the sides, the hubs 2 cm
// above the centre of mass, spins chosen so that yaw stays independent.
VehicleParams RectangleFrame() {
  VehicleParams p;
  p.layout = RotorLayout::kExplicit;
  p.rotor_positions = {
      {{0.12, 0.2, 0.02}, {0.12, -0.2, 0.02}, {-0.12, -0.2, 0.02}, {-0.12, 0.2, 0.02}}};
  p.w_max = 1000.0;
  return p;
}

TEST(RotorModel, XAndExplicitMixersAreTheTorquesOfEachRotorAtItsHub) {
  for (const VehicleParams& p : {XFrame(), RectangleFrame()}) {
    const RotorModel rotors(p);
    EXPECT_FALSE(rotors.is_plus());
    for (int i = 0; i < 4; ++i) {
      RotorSquares<double> e{};
      e[i] = 1.0;
      const Wrench<double> u = rotors.Mix(e);
      const std::array<double, 4> truth = Column(p, i);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(u[k], truth[k], 1e-15 * p.thrust_coeff) << i << k;
    }
  }
  // The 'x' numbering of docs/model.md: rotor 1 front-left, 2 front-right,
  // 3 back-right, 4 back-left, each arm_length / sqrt(2) from both axes.
  const VehicleParams x = XFrame();
  const double a = x.arm_length / std::sqrt(2.0);
  const std::array<RotorPosition, 4> expected = {
      {{a, a, 0.0}, {a, -a, 0.0}, {-a, -a, 0.0}, {-a, a, 0.0}}};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x.RotorPositions()[i][k], expected[i][k], 1e-16);
}

TEST(RotorModel, XFrameHasOneOverRootTwoOfThePlusLeverAndRollMirrorsPitch) {
  const VehicleParams x = XFrame();
  VehicleParams plus = x;
  plus.layout = RotorLayout::kPlus;
  const RotorModel mx(x), mp(plus);
  // Rotor 4 alone: on '+' it sits on +y (roll lever L, no pitch); on 'x' at
  // back-left, with L / sqrt(2) in each.
  const Wrench<double> ux = mx.Mix<double>({0, 0, 0, 1}), up = mp.Mix<double>({0, 0, 0, 1});
  EXPECT_NEAR(ux[1], up[1] / std::sqrt(2.0), 1e-15 * up[1]);
  EXPECT_NEAR(ux[2], up[1] / std::sqrt(2.0), 1e-15 * up[1]);
  // A pure roll torque and a pure pitch torque of the same size ask the same
  // speed changes of the rotors, permuted (the frame is symmetric under a
  // quarter turn, which swaps roll and pitch): the same sizes, each sum 0.
  const double hover = x.HoverRotorSpeed() * x.HoverRotorSpeed();
  const double tau = 0.01;
  const RotorSquares<double> roll = mx.Allocate<double>({x.mass * x.g, tau, 0, 0});
  const RotorSquares<double> pitch = mx.Allocate<double>({x.mass * x.g, 0, tau, 0});
  std::array<double, 4> dr, dp;
  for (int i = 0; i < 4; ++i) {
    dr[i] = roll[i] - hover;
    dp[i] = pitch[i] - hover;
  }
  const double step = tau / (4.0 * x.thrust_coeff * x.arm_length / std::sqrt(2.0));
  const std::array<double, 4> roll_truth = {step, -step, -step, step};   // +y rotors up
  const std::array<double, 4> pitch_truth = {-step, -step, step, step};  // -x rotors up
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(dr[i], roll_truth[i], 1e-9 * step) << i;
    EXPECT_NEAR(dp[i], pitch_truth[i], 1e-9 * step) << i;
  }
}

TEST(RotorModel, HoverTrimIsFourEqualSpeedsOnEveryLayout) {
  for (const VehicleParams& p : {VehicleParams{}, XFrame(), RectangleFrame()}) {
    const RotorModel rotors(p);
    const RotorSquares<double> w2 = rotors.Allocate<double>({p.mass * p.g, 0, 0, 0});
    const double hover = p.HoverRotorSpeed() * p.HoverRotorSpeed();
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(w2[i], hover, 1e-12 * hover);
  }
}

TEST(RotorModel, XAndExplicitAllocationIsTheInverseOfTheMixer) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> w(100.0, 900.0);
  for (const VehicleParams& p : {XFrame(), RectangleFrame()}) {
    const RotorModel rotors(p);
    for (int n = 0; n < 200; ++n) {
      const RotorSquares<double> w2 = {std::pow(w(rng), 2), std::pow(w(rng), 2),
                                       std::pow(w(rng), 2), std::pow(w(rng), 2)};
      const RotorSquares<double> back = rotors.Allocate(rotors.Mix(w2));
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[k], w2[k], 1e-11 * w2[k]);
    }
  }
}

// The '+' frame given as an explicit list (as config.resolved.yaml writes
// it) is the '+' frame: the same closed forms, the same bits.
TEST(RotorModel, PlusGivenAsAnExplicitListKeepsThePlusClosedForms) {
  VehicleParams plus;
  VehicleParams listed = plus;
  listed.layout = RotorLayout::kExplicit;
  listed.rotor_positions = plus.RotorPositions();
  const RotorModel a(plus), b(listed);
  EXPECT_TRUE(a.is_plus());
  EXPECT_TRUE(b.is_plus());
  const Wrench<double> u = {6.1, 0.013, -0.021, 0.0071};
  EXPECT_EQ(a.Allocate(u), b.Allocate(u));
  const RotorSquares<double> w2 = {5.1e4, 4.9e4, 5.3e4, 4.7e4};
  EXPECT_EQ(a.Mix(w2), b.Mix(w2));
  // And the matrix form agrees with the closed forms to round-off.
  for (int k = 0; k < 4; ++k) {
    double m = 0.0;
    for (int i = 0; i < 4; ++i) m += a.mixer()[k][i] * w2[i];
    EXPECT_NEAR(m, a.Mix(w2)[k], 1e-13 * std::fabs(a.Mix(w2)[0]));
  }
}

TEST(VehicleParams, AGeometryWithoutIndependentTorquesOrOffCentreIsRefused) {
  VehicleParams p = XFrame();
  p.rotor_positions = p.RotorPositions();
  p.layout = RotorLayout::kExplicit;
  p.spin = {1.0, 1.0, -1.0, -1.0};  // yaw now moves with pitch: singular
  EXPECT_THROW(p.Validate(), std::invalid_argument);
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_positions"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("independent"), std::string::npos) << e.what();
  }
  VehicleParams line = RectangleFrame();  // all four hubs on the x axis
  line.rotor_positions = {{{0.1, 0, 0}, {0.2, 0, 0}, {-0.1, 0, 0}, {-0.2, 0, 0}}};
  EXPECT_THROW(line.Validate(), std::invalid_argument);
  VehicleParams shifted = RectangleFrame();
  for (RotorPosition& r : shifted.rotor_positions) r[0] += 0.01;
  try {
    shifted.Validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("centre of mass"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(RectangleFrame().Validate());
}

TEST(RotorModel, SaturationClipsAndKeepsTheCommand) {
  VehicleParams p;
  p.w_min = 50.0;
  p.w_max = 300.0;
  const RotorModel rotors(p);
  // Command a thrust far above what four rotors at 300 rad/s make.
  const Wrench<double> u = {20.0, 0.0, 0.0, 0.0};
  const Actuation<double> a = rotors.Apply(u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(a.w2_commanded[i], 300.0 * 300.0);
    EXPECT_DOUBLE_EQ(a.w2_applied[i], 300.0 * 300.0);
  }
  EXPECT_DOUBLE_EQ(a.commanded[0], 20.0);
  EXPECT_NEAR(a.applied[0], 4 * p.thrust_coeff * 300.0 * 300.0, 1e-12);
  // And below the floor.
  const Actuation<double> low = rotors.Apply(Wrench<double>{0.0, 0.0, 0.0, 0.0});
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(low.w2_applied[i], 50.0 * 50.0);
}

TEST(VehicleParams, HoverSpeedMatchesModelMd) {
  // docs/model.md section 1: w_h = sqrt(m g / (4 b)) ~ 225.7 rad/s.
  EXPECT_NEAR(VehicleParams{}.HoverRotorSpeed(), 225.7, 0.05);
}

TEST(VehicleParams, ValidateNamesTheField) {
  VehicleParams p;
  p.mass = -1.0;
  try {
    p.Validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("VehicleParams::mass = -1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace quadtune
