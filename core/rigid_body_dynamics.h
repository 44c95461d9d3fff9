// The rigid body's rotational dynamics and the disturbance conversions,
// shared by the plants (QuadrotorPlant, RigidBodyPlant, DesignModelPlant):
//
//   R' = R Hat(Omega)                                                  (1.23)
//   J Omega' = tau - Omega x J Omega [+ tau_gyro] + tau_d              (2.10)
//
// with J = diag(Ixx, Iyy, Izz) this step's true inertia and tau_d the
// disturbance about the body axes: J [d2 d3 d4] when the scenario gives
// accelerations (rad/s^2), [d2 d3 d4] itself when it gives torques (N m).
// Each function does exactly the operations, in the order, that each plant
// did before they shared it: the plants' numbers are unchanged bit for bit.
#pragma once

#include <array>

#include "quadtune/core/disturbance.h"
#include "quadtune/core/linalg.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/scalar.h"
#include "quadtune/core/so3.h"

namespace quadtune {

// The rotation stored row-major at r[0..8].
template <typename T>
Mat3<T> RotationAt(const T* r) {
  Mat3<T> m;
  for (int k = 0; k < 9; ++k) m.m[k] = r[k];
  return m;
}

// R' = R Hat(Omega) (1.23) for the rotation stored row-major at r[0..8],
// written row-major into r_dot[0..8]: row i is
// (R_i1 w_z - R_i2 w_y, R_i2 w_x - R_i0 w_z, R_i0 w_y - R_i1 w_x), each one
// product and one fused multiply-subtract (the product with Hat's zero
// diagonal is not formed, nor is a matrix copied).
template <typename T>
void AttitudeKinematicsAt(const T* r, const Vec3<T>& omega, T* r_dot) {
  for (int i = 0; i < 3; ++i) {
    const T& r0 = r[3 * i];
    const T& r1 = r[3 * i + 1];
    const T& r2 = r[3 * i + 2];
    r_dot[3 * i] = MulAdd(r1, omega.z, -(r2 * omega.y));
    r_dot[3 * i + 1] = MulAdd(r2, omega.x, -(r0 * omega.z));
    r_dot[3 * i + 2] = MulAdd(r0, omega.y, -(r1 * omega.x));
  }
}
template <typename T>
void AttitudeKinematics(const Mat3<T>& r, const Vec3<T>& omega, T* r_dot) {
  AttitudeKinematicsAt(r.m.data(), omega, r_dot);
}

// The rotation at r[0..8] put back on SO(3) after an integration step
// (Reorthonormalize in place).
template <typename T>
void ReorthonormalizeAt(T* r) {
  T out[9];
  ReorthonormalizeRowMajor(r, out);
  for (int k = 0; k < 9; ++k) r[k] = out[k];
}

// The diagonal of this step's inertia J, in the scalar type.
template <typename T>
Vec3<T> InertiaDiagonal(const MassProperties& mass) {
  return {T(mass.inertia[0]), T(mass.inertia[1]), T(mass.inertia[2])};
}

// tau_d from the disturbance value d (d[1..3]; d[0] is translational):
// J [d2 d3 d4] for accelerations, [d2 d3 d4] for torques.
template <typename T>
Vec3<T> DisturbanceTorque(DisturbanceKind kind, const Vec3<T>& inertia,
                          const std::array<double, 4>& d) {
  if (kind == DisturbanceKind::kAcceleration)
    return Vec3<T>{inertia.x * d[1], inertia.y * d[2], inertia.z * d[3]};
  return Vec3<T>{T(d[1]), T(d[2]), T(d[3])};
}

// The other direction, in double: the disturbance value as accelerations
// (m/s^2, rad/s^2) whatever kind it was given in, d1 / m and d2..d4 / J for
// a force and torques. The design model, whose equations take accelerations,
// uses it.
inline std::array<double, 4> DisturbanceAcceleration(DisturbanceKind kind, std::array<double, 4> d,
                                                     const MassProperties& mass) {
  if (kind == DisturbanceKind::kForceTorque) {
    d[0] /= mass.mass;
    for (int k = 0; k < 3; ++k) d[k + 1] /= mass.inertia[k];
  }
  return d;
}

// Omega' of (2.10), written into omega_dot[0..2]: `torque` is the applied
// body torque, `gyroscopic` the rotors' gyroscopic torque (2.20) or nullptr
// where there are no rotors (not a zero vector: -0 + 0 would change a sign
// bit), `disturbance` tau_d (DisturbanceTorque).
template <typename T>
void RotationalDynamics(const Vec3<T>& omega, const Vec3<T>& inertia, const MassProperties& mass,
                        Vec3<T> torque, const Vec3<T>* gyroscopic, const Vec3<T>& disturbance,
                        T* omega_dot) {
  torque -= Cross(omega, CwiseProduct(inertia, omega));
  if (gyroscopic != nullptr) torque += *gyroscopic;
  torque += disturbance;
  // The inertia is this step's constant, shared by every lane: its
  // reciprocal is formed once in double, and a multiply replaces a
  // division (a SIMD division costs several multiplies' throughput).
  for (int i = 0; i < 3; ++i) omega_dot[i] = torque[i] * (1.0 / mass.inertia[i]);
}

}  // namespace quadtune
