// What a controller reads: the plant's state as measured, never the plant's
// state itself. The default measurement model is the identity; the cost
// engine's scenario sets add seeded noise and delay on top of it.
#pragma once

#include <array>

#include "quadtune/core/linalg.h"
#include "quadtune/core/signal.h"
#include "quadtune/core/so3.h"

namespace quadtune {

template <typename T>
struct Measurement {
  Vec3<T> position;     // inertial, z up, m
  Vec3<T> velocity;     // inertial, m/s
  Mat3<T> rotation;     // body to inertial
  Vec3<T> body_rates;   // Omega = [p q r], rad/s
  Vec3<T> euler;        // ZYX (phi, theta, psi), rad; psi unwrapped along the run
  Vec3<T> euler_rates;  // (phi', theta', psi') = W(phi, theta) Omega, (2.8)
  // Rotor speeds the controller may use (ROAC's gyroscopic term): the motor
  // state with a motor lag; with an ideal motor, the speeds applied over the
  // previous step (an ideal motor has no state, and using the current command
  // would make an algebraic loop).
  std::array<T, 4> rotor_speeds{};
  T net_rotor_speed{};  // Omega_r = sum_i s_i w_i
};

// Fills y's Euler angles (psi unwrapped against psi_previous) and their
// rates from y.rotation and y.body_rates; with with_euler = false leaves
// them at 0, for a run where nothing reads them (their trigonometry is most
// of a measurement's cost).
template <typename T>
void SetEulerAngles(const T& psi_previous, bool with_euler, Measurement<T>* y) {
  if (with_euler) {
    y->euler = EulerFromRotation(y->rotation);
    y->euler.z = psi_previous + WrapToPi(y->euler.z - psi_previous);
    y->euler_rates = EulerRatesFromRotation(y->rotation, y->body_rates);
  } else {
    y->euler = {T(0), T(0), T(0)};
    y->euler_rates = {T(0), T(0), T(0)};
  }
}

// SetEulerAngles' yaw alone, from a row-major rotation matrix r[0..8]:
// atan2(R10, R00) unwrapped against psi_previous, the same operations, so
// the same bits.
template <typename T>
T UnwrappedYawOfRotation(const T* r, const T& psi_previous) {
  const T yaw = Atan2(r[3], r[0]);  // as EulerFromRotation
  return psi_previous + WrapToPi(yaw - psi_previous);
}

// References for the four regulated outputs z, phi, theta, psi, sampled at
// one time (shared by every lane).
struct ReferenceSample {
  std::array<SignalSample, 4> channel;  // z, phi, theta, psi
};

}  // namespace quadtune
