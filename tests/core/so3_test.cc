#include "quadtune/core/so3.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using quadtune::testing::CompareMatrices;

Vec3<double> RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Vec3<double> v{n(rng), n(rng), n(rng)};
  return (1.0 / Norm(v)) * v;
}

// Angles from tiny to just below pi, where Log switches branches.
std::vector<double> TestAngles() {
  return {0.0, 1e-12, 1e-8, 1e-5, 9.9e-5, 1.01e-4,     1e-3,       0.1,
          1.0, 2.0,   2.9,  3.0,  3.1,    M_PI - 1e-4, M_PI - 1e-6};
}

TEST(So3, VeeInvertsHat) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n;
  for (int i = 0; i < 100; ++i) {
    const Vec3<double> w{n(rng), n(rng), n(rng)};
    EXPECT_TRUE(CompareMatrices(ToEigen(Vee(Hat(w))), ToEigen(w), 0.0));
    // Hat(w) v = w x v.
    const Vec3<double> v{n(rng), n(rng), n(rng)};
    EXPECT_TRUE(CompareMatrices(ToEigen(Hat(w) * v), ToEigen(Cross(w, v)), 1e-15, 1e-15));
  }
}

TEST(So3, ExpIsARotationAndMatchesEigenAngleAxis) {
  std::mt19937_64 rng(2);
  for (double angle : TestAngles()) {
    for (int i = 0; i < 20; ++i) {
      const Vec3<double> axis = RandomUnit(rng);
      const Mat3<double> r = Exp(angle * axis);
      // Independent truth: Eigen's AngleAxis.
      const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, ToEigen(axis)).toRotationMatrix();
      EXPECT_TRUE(CompareMatrices(ToEigen(r), expected, 1e-15, 0.0)) << "angle " << angle;
      EXPECT_TRUE(CompareMatrices(ToEigen(r.Transpose() * r), Eigen::Matrix3d::Identity(),
                                  4e-15));  // a few ulps of 1
    }
  }
}

TEST(So3, LogInvertsExpIncludingSmallAndNearPiAngles) {
  std::mt19937_64 rng(3);
  for (double angle : TestAngles()) {
    for (int i = 0; i < 50; ++i) {
      const Vec3<double> w = angle * RandomUnit(rng);
      const Vec3<double> back = Log(Exp(w));
      // Near pi the rotation fixes the angle only to ~sqrt(eps)-level axis
      // information in the skew part; the symmetric branch keeps 1e-9.
      EXPECT_TRUE(CompareMatrices(ToEigen(back), ToEigen(w), 1e-9, 1e-9)) << "angle " << angle;
    }
  }
}

// The rotation by pi - d (near_pi) or d about the unit axis a, entry by
// entry from cos(d) and sin(d): R = c I + s Hat(a) + (1 - c) a a^T with
// c = cos(pi - d) = -cos(d), s = sin(pi - d) = sin(d), so that no entry
// carries the rounding of pi - d. Its angle is d or pi - d to rounding.
Mat3<double> RotationBy(double d, bool near_pi, const Vec3<double>& a) {
  const double c = near_pi ? -std::cos(d) : std::cos(d), s = std::sin(d);
  const double one_minus_c = near_pi ? 1.0 + std::cos(d) : 2.0 * std::sin(d / 2) * std::sin(d / 2);
  const Mat3<double> k = Hat(a);
  Mat3<double> r = s * k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) += (i == j ? c : 0.0) + one_minus_c * a[i] * a[j];
  return r;
}

TEST(So3, RotationAngleIsAccurateNearZeroAndNearPi) {
  std::mt19937_64 rng(5);
  for (double d : {1e-12, 1e-9, 1e-6, 1e-3}) {
    for (int i = 0; i < 20; ++i) {
      const Vec3<double> a = RandomUnit(rng);
      // Near 0, to a relative 1e-14: acos((tr R - 1) / 2) reads 0 for d
      // below about 2e-8 and is off by about eps / d above.
      const double small = RotationAngle(RotationBy(d, false, a));
      EXPECT_NEAR(small, d, 1e-14 * d) << "d " << d;
      // Near pi, to 1e-14 absolute (acos reads pi for d below about 2e-8).
      const double large = RotationAngle(RotationBy(d, true, a));
      EXPECT_NEAR(large, M_PI - d, 1e-14) << "d " << d;
    }
  }
  // Elsewhere it is |Log(R)|.
  for (double angle : TestAngles()) {
    const Mat3<double> r = Exp(angle * RandomUnit(rng));
    EXPECT_NEAR(RotationAngle(r), Norm(Log(r)), 1e-12) << "angle " << angle;
  }
}

TEST(So3, ExpInvertsLogOnRandomRotations) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, M_PI);
  for (int i = 0; i < 1000; ++i) {
    const Mat3<double> r = Exp(u(rng) * RandomUnit(rng));
    EXPECT_TRUE(CompareMatrices(ToEigen(Exp(Log(r))), ToEigen(r), 1e-12));
  }
}

TEST(So3, EulerRoundTripAwayFromGimbalLock) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> a(-M_PI + 1e-3, M_PI - 1e-3), pitch(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const double phi = a(rng), theta = pitch(rng), psi = a(rng);
    const Vec3<double> e = EulerFromRotation(RotationFromEuler(phi, theta, psi));
    EXPECT_NEAR(e.x, phi, 1e-12);
    EXPECT_NEAR(e.y, theta, 1e-12);
    EXPECT_NEAR(e.z, psi, 1e-12);
  }
}

TEST(So3, EulerRotationIsZyxProductOfElementaryRotations) {
  const double phi = 0.3, theta = -0.4, psi = 1.2;
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(CompareMatrices(ToEigen(RotationFromEuler(phi, theta, psi)), expected, 1e-15));
}

TEST(So3, EulerRatesMatchFiniteDifferenceOfAngles) {
  // Along R(t) = R0 Exp(t Omega) the Euler angles move at W(eta) Omega.
  const Mat3<double> r0 = RotationFromEuler(0.2, -0.3, 0.7);
  const Vec3<double> omega{0.4, -1.1, 0.8};
  const double h = 1e-6;
  const Vec3<double> ep = EulerFromRotation(r0 * Exp(h * omega));
  const Vec3<double> em = EulerFromRotation(r0 * Exp(-h * omega));
  const Vec3<double> fd = (0.5 / h) * (ep - em);
  const Vec3<double> rates = EulerRatesFromBodyRates(EulerFromRotation(r0), omega);
  EXPECT_TRUE(CompareMatrices(ToEigen(rates), ToEigen(fd), 1e-8));
  const Vec3<double> back = BodyRatesFromEulerRates(EulerFromRotation(r0), rates);
  EXPECT_TRUE(CompareMatrices(ToEigen(back), ToEigen(omega), 1e-14));
}

TEST(So3, ReorthonormalizeRestoresOrthogonality) {
  Mat3<double> r = Exp(Vec3<double>{0.3, -0.2, 1.0});
  r(0, 1) += 1e-6;  // a drift far larger than one RK4 step makes
  const Mat3<double> q = Reorthonormalize(Reorthonormalize(r));
  EXPECT_TRUE(CompareMatrices(ToEigen(q.Transpose() * q), Eigen::Matrix3d::Identity(),
                              4e-15));  // a few ulps of 1
}

TEST(Scalar, WrapToPiKeepsAnglesInRange) {
  for (double a : {0.0, 3.0, 3.2, -3.2, 7.0, -100.0}) {
    const double w = WrapToPi(a);
    EXPECT_LE(std::fabs(w), M_PI + 1e-15);
    EXPECT_NEAR(std::remainder(a - w, 2 * M_PI), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace quadtune
