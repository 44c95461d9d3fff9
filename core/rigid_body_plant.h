// The attitude-only rigid body of the GAC papers (docs/model.md section 8):
//
//   J Omega' + Omega x J Omega = u + tau_d,   R' = R hat(Omega)     (3.46)-(3.47)
//
// with J = diag(Ixx, Iyy, Izz) the true inertia (schedule applied), u the
// commanded body torque clamped to a configured bound (unlimited by default)
// and tau_d the scenario's disturbance about the body axes: J [d2 d3 d4]
// when it is an acceleration (rad/s^2; the thesis's time-varying Delta), or
// [d2 d3 d4] itself when it is a torque (N m; the papers' constant Delta,
// which with W = I is exactly W Delta). d1 (translation) has no meaning here.
//
// It implements the plant interface of core/closed_loop.h. There are no
// rotors: Actuate passes the torques through (clamped), the thrust command
// is ignored (applied u1 = 0), the squared rotor speeds are 0 and
// ActuatorCost() has thrust_coeff 0, so the running cost's SIVCL is zero and
// SLRS measures the commanded torques. Position and velocity are reported
// as zero. State (12 values): R (9, row-major), Omega (3).
#pragma once

#include <array>
#include <limits>

#include "quadtune/core/disturbance.h"
#include "quadtune/core/measurement.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/plant_base.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_dynamics.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/so3.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

struct RigidBodyOptions {
  // |u_k| <= torque_limit[k], N m, about each body axis; infinity = unlimited
  // (the papers' case).
  Vec3<double> torque_limit{std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity()};
  void Validate() const;
};

// params(), schedule(), disturbance() and MassPropertiesAt come from
// PlantBase (core/plant_base.h).
class RigidBodyPlant : public PlantBase {
 public:
  static constexpr int kStateSize = 12;
  static constexpr int kRotation = 0, kBodyRates = 9;

  // Throws std::invalid_argument for invalid parameters, limits, or a
  // non-zero translational disturbance d1.
  RigidBodyPlant(const VehicleParams& true_params, const ParameterSchedule& schedule,
                 const Disturbance& disturbance, const RigidBodyOptions& options = {});

  const RigidBodyOptions& options() const { return options_; }
  bool has_motor_lag() const { return false; }

  // Position and velocity of `ic` are ignored (there are none).
  template <typename T>
  void SetInitialState(const InitialCondition& ic, T* x) const {
    const Mat3<double> r = RotationFromEuler(ic.euler.x, ic.euler.y, ic.euler.z);
    for (int k = 0; k < 9; ++k) x[kRotation + k] = T(r.m[k]);
    for (int i = 0; i < 3; ++i) x[kBodyRates + i] = T(ic.body_rates[i]);
  }

  template <typename T>
  static Mat3<T> Rotation(const T* x) {
    return RotationAt(x + kRotation);
  }

  template <typename T>
  Actuation<T> Actuate(const Wrench<T>& command) const {
    Actuation<T> a;
    Actuate(command, &a);
    return a;
  }
  // The same, written into *out (ActuatesInPlace): an 8-lane Actuation is a
  // kilobyte, which the returning form zero-fills and copies at every stage.
  template <typename T>
  void Actuate(const Wrench<T>& command, Actuation<T>* out) const {
    Actuation<T>& a = *out;
    a.commanded = command;
    for (int i = 0; i < 4; ++i) a.w2_commanded[i] = a.w2_applied[i] = T(0);
    a.applied[0] = T(0);
    for (int k = 0; k < 3; ++k) {
      const double limit = options_.torque_limit[k];
      a.applied[k + 1] = Clamp(command[k + 1], T(-limit), T(limit));
    }
  }

  // x' for the given actuation, with the disturbance's value d at t given
  // (see QuadrotorPlant::Derivative).
  template <typename T>
  void Derivative(double t, const T* x, const Actuation<T>& actuation, const MassProperties& mass,
                  const std::array<double, 4>& d, T* xdot) const {
    const Vec3<T> omega{x[kBodyRates], x[kBodyRates + 1], x[kBodyRates + 2]};
    const Vec3<T> inertia = InertiaDiagonal<T>(mass);
    AttitudeKinematicsAt(x + kRotation, omega, xdot + kRotation);  // (3.47)
    // (3.46), without rotors: no gyroscopic torque.
    RotationalDynamics(omega, inertia, mass,
                       Vec3<T>{actuation.applied[1], actuation.applied[2], actuation.applied[3]},
                       static_cast<const Vec3<T>*>(nullptr),
                       DisturbanceTorque(disturbance().kind, inertia, d), xdot + kBodyRates);
  }

  template <typename T>
  void Project(T* x) const {
    ReorthonormalizeAt(x + kRotation);
  }

  template <typename T>
  Measurement<T> Measure(const T* x, const T& psi_previous, const std::array<T, 4>& held) const {
    Measurement<T> y;
    Measure(x, psi_previous, held, &y);
    return y;
  }
  // The same, written into *out; with_euler = false leaves the Euler angles
  // and rates at 0 (GAC never reads them).
  template <typename T>
  void Measure(const T* x, const T& psi_previous, const std::array<T, 4>&, Measurement<T>* out,
               bool with_euler = true) const {
    Measurement<T>& y = *out;
    y.position = {T(0), T(0), T(0)};
    y.velocity = {T(0), T(0), T(0)};
    for (int k = 0; k < 9; ++k) y.rotation.m[k] = x[kRotation + k];  // no temporary to copy
    y.body_rates = {x[kBodyRates], x[kBodyRates + 1], x[kBodyRates + 2]};
    SetEulerAngles(psi_previous, with_euler, &y);
    y.rotor_speeds = {T(0), T(0), T(0), T(0)};
    y.net_rotor_speed = T(0);
  }

  // Measure(x, psi_previous, ...).euler.z alone, bit for bit (the yaw the
  // simulator holds between steps): one atan2, not a whole measurement.
  template <typename T>
  T UnwrappedYaw(const T* x, const T& psi_previous) const {
    return UnwrappedYawOfRotation(x + kRotation, psi_previous);
  }

  ActuatorCostConstants ActuatorCost() const { return {0.0, 0.0, 0.0}; }
  double TrimThrust(const MassProperties&) const { return 0.0; }
  double InitialRotorSpeed() const { return 0.0; }

 private:
  RigidBodyOptions options_;
};

}  // namespace quadtune
