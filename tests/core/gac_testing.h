// Helpers shared by the GAC tests: the published geometry, seeded uniform
// attitudes, attitudes placed near a cone's edge, and the domain test.
#pragma once

#include <cmath>
#include <random>

#include "quadtune/core/gac_attitude_error.h"
#include "quadtune/core/gac_lyapunov_bound.h"

namespace quadtune::testing {

// The thesis/paper geometry of docs/model.md section 8 (cone axes normalised).
inline GacGeometry PublishedGeometry() {
  GacGeometry g;
  g.G = {0.9, 1.1, 1.0};
  g.alpha = 15.0;
  g.sensor = {1.0, 0.0, 0.0};
  const double deg = M_PI / 180.0;
  const double axes[4][3] = {{0.174, -0.934, -0.034},
                             {0.0, 0.7071, 0.7071},
                             {-0.853, 0.436, -0.286},
                             {-0.122, -0.140, -0.983}};
  const double theta[4] = {40.0, 40.0, 40.0, 20.0};
  for (int i = 0; i < 4; ++i) {
    Vec3<double> v{axes[i][0], axes[i][1], axes[i][2]};
    g.AddCone({(1.0 / Norm(v)) * v, theta[i] * deg});
  }
  return g;
}

// Uniform on SO(3): a normalised Gaussian quaternion.
inline Mat3<double> RandomRotation(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  double q[4];
  double s = 0.0;
  for (double& x : q) {
    x = n(*rng);
    s += x * x;
  }
  s = std::sqrt(s);
  const double w = q[0] / s, x = q[1] / s, y = q[2] / s, z = q[3] / s;
  Mat3<double> r;
  r(0, 0) = 1 - 2 * (y * y + z * z);
  r(0, 1) = 2 * (x * y - w * z);
  r(0, 2) = 2 * (x * z + w * y);
  r(1, 0) = 2 * (x * y + w * z);
  r(1, 1) = 1 - 2 * (x * x + z * z);
  r(1, 2) = 2 * (y * z - w * x);
  r(2, 0) = 2 * (x * z - w * y);
  r(2, 1) = 2 * (y * z + w * x);
  r(2, 2) = 1 - 2 * (x * x + y * y);
  return r;
}

inline Vec3<double> RandomUnitVector(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3<double> v{n(*rng), n(*rng), n(*rng)};
  return (1.0 / Norm(v)) * v;
}

// Rotates R (in the inertial frame) so that the sensor R r makes the angle
// `angle` with the cone axis v: samples the neighbourhood of a cone's edge,
// where the barrier's bounds are tight.
inline Mat3<double> WithSensorAngle(const Mat3<double>& R, const Vec3<double>& r,
                                    const Vec3<double>& v, double angle) {
  const Vec3<double> s = R * r;
  Vec3<double> axis = Cross(v, s);
  const double sin_now = Norm(axis);
  if (sin_now < 1e-9) return R;
  axis = (1.0 / sin_now) * axis;
  const double now = std::atan2(sin_now, Dot(v, s));
  return Exp((angle - now) * axis) * R;
}

// Membership in D = {Psi < psi_bar, x_i < beta_i}.
inline bool InDomain(const GacAttitudeError<double>& e, const GacDomain& d, int num_cones) {
  if (!(e.Psi < d.psi_bar)) return false;
  for (int i = 0; i < num_cones; ++i)
    if (!(e.cos_to_cone[i] < d.beta[i])) return false;
  return true;
}

}  // namespace quadtune::testing
