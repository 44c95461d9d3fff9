#include "quadtune/core/rotors.h"

#include <gtest/gtest.h>

#include <random>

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
