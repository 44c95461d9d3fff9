// The quadrotor "validation model" of docs/model.md section 4: a full 6-DOF rigid
// body with R in SO(3), rotor thrust and drag through the mixer, rotor-speed
// saturation (upstream, in RotorModel), the gyroscopic torque of the rotors,
// an optional first-order motor lag, disturbances and parameter schedules.
//
// State (22 values): p (3), v (3), R (9, row-major), Omega (3), w (4).
//   p' = v
//   m v' = R e3 u1 - m g e3 + m [0 0 d1] [+ R F_aero]   (2.22)
//   R' = R Hat(Omega)                                  (1.23)
//   J Omega' = -Omega x J Omega + tau + tau_gyro + J [d2 d3 d4] [+ M_aero]  (2.10)
//   tau_gyro = -Omega x (Jr Omega_r e3) - Jr Omega_r' e3          (2.20)
//   w' = (sqrt(w2_applied) - w) / tau_m   (motor lag; w' = 0 for an ideal motor)
// With an ideal motor the thrust and torques are the mixer of the applied
// (clipped) squared speeds of this very evaluation, and Omega_r comes from
// them; with a lag they come from the motor state w. F_aero and M_aero are
// the drag of core/aerodynamics.h (vehicle.aero), off by default: then the
// equations, and their floating-point operations, are as without it.
//
// The object is immutable; every method is const and templated on the scalar
// so that one plant serves every thread and every SIMD lane.
#pragma once

#include <array>

#include "quadtune/core/aerodynamics.h"
#include "quadtune/core/disturbance.h"
#include "quadtune/core/measurement.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/plant_base.h"
#include "quadtune/core/rigid_body_dynamics.h"
#include "quadtune/core/rotor_drive.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/so3.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// Where the plant starts. Angles in radians.
struct InitialCondition {
  Vec3<double> position{};
  Vec3<double> velocity{};
  Vec3<double> euler{};       // phi, theta, psi
  Vec3<double> body_rates{};  // p, q, r
};

// params(), schedule(), disturbance(), MassPropertiesAt, rotors(),
// has_motor_lag(), Actuate, ActuatorCost, TrimThrust and InitialRotorSpeed
// come from RotorPlantBase (core/plant_base.h).
class QuadrotorPlant : public RotorPlantBase {
 public:
  static constexpr int kStateSize = 22;
  static constexpr int kPosition = 0, kVelocity = 3, kRotation = 6, kBodyRates = 15, kRotors = 18;

  // `true_params` are the plant's nominal physical parameters (before the
  // schedule's multipliers). Throws std::invalid_argument if they are invalid.
  QuadrotorPlant(const VehicleParams& true_params, const ParameterSchedule& schedule,
                 const Disturbance& disturbance);

  template <typename T>
  void SetInitialState(const InitialCondition& ic, T* x) const {
    for (int i = 0; i < 3; ++i) {
      x[kPosition + i] = T(ic.position[i]);
      x[kVelocity + i] = T(ic.velocity[i]);
      x[kBodyRates + i] = T(ic.body_rates[i]);
    }
    const Mat3<double> r = RotationFromEuler(ic.euler.x, ic.euler.y, ic.euler.z);
    for (int k = 0; k < 9; ++k) x[kRotation + k] = T(r.m[k]);
    for (int i = 0; i < 4; ++i) x[kRotors + i] = T(InitialRotorSpeed());
  }

  template <typename T>
  static Mat3<T> Rotation(const T* x) {
    return RotationAt(x + kRotation);
  }

  // x' for the given actuation at time t. `mass` holds the true mass and
  // inertia for this step (the simulator samples the schedule once a step so
  // that a change never falls between the stages of one RK4 step), `d` the
  // disturbance's value at t, disturbance().Evaluate(t) (the closed loop
  // evaluates it once for the stages that share t; PlantDerivative in
  // core/concepts.h evaluates it for other callers).
  template <typename T>
  void Derivative(double t, const T* x, const Actuation<T>& actuation, const MassProperties& mass,
                  const std::array<double, 4>& d, T* xdot) const {
    const T* r = x + kRotation;  // R, row-major: read in place
    const Vec3<T> omega{x[kBodyRates], x[kBodyRates + 1], x[kBodyRates + 2]};
    const Vec3<T> inertia = InertiaDiagonal<T>(mass);

    // Thrust, torques and net rotor speed from the applied speeds (ideal) or
    // from the motor state (lag).
    const RotorOutput<T> rotor = drive().Drive(x + kRotors, actuation, xdot + kRotors);
    const Wrench<T>& u = rotor.u;
    const T& omega_r = rotor.omega_r;

    // Translation (2.22).
    const double force_scale =
        disturbance().kind == DisturbanceKind::kAcceleration ? 1.0 : 1.0 / mass.mass;
    const T thrust_per_mass = u[0] * (1.0 / mass.mass);
    for (int i = 0; i < 3; ++i) {
      xdot[kPosition + i] = x[kVelocity + i];
      xdot[kVelocity + i] = r[3 * i + 2] * thrust_per_mass;
    }
    xdot[kVelocity + 2] += T(-params().g + d[0] * force_scale);

    // Attitude kinematics (1.23).
    AttitudeKinematicsAt(r, omega, xdot + kRotation);

    // Rotational dynamics (2.10) with the gyroscopic torque (2.20).
    const T jr = T(params().Jr);
    const Vec3<T> gyroscopic{-jr * omega_r * omega.y, jr * omega_r * omega.x,
                             -jr * rotor.omega_r_dot};
    Vec3<T> torque{u[1], u[2], u[3]};
    if (aero_.enabled()) {
      // The drag of core/aerodynamics.h: its body force, rotated to the
      // world, on the translation; its moment with the rotor torques.
      std::array<T, 4> w;
      for (int i = 0; i < 4; ++i)
        w[i] = has_motor_lag() ? x[kRotors + i] : Sqrt(actuation.w2_applied[i]);
      const Vec3<T> v{x[kVelocity], x[kVelocity + 1], x[kVelocity + 2]};
      const AeroWrench<T> drag = aero_.Wrench(r, v, disturbance().wind, omega, w);
      for (int i = 0; i < 3; ++i)
        xdot[kVelocity + i] +=
            (r[3 * i] * drag.force.x + r[3 * i + 1] * drag.force.y + r[3 * i + 2] * drag.force.z) *
            (1.0 / mass.mass);
      torque += drag.moment;
    }
    RotationalDynamics(omega, inertia, mass, torque, &gyroscopic,
                       DisturbanceTorque(disturbance().kind, inertia, d), xdot + kBodyRates);
  }

  const AeroModel& aero() const { return aero_; }

  // Keeps R on SO(3) after an integration step.
  template <typename T>
  void Project(T* x) const {
    ReorthonormalizeAt(x + kRotation);
  }

  // The identity measurement. `psi_previous` is the unwrapped yaw of the last
  // step; `held_rotor_speeds` the previous step's applied speeds (ideal motor).
  template <typename T>
  Measurement<T> Measure(const T* x, const T& psi_previous,
                         const std::array<T, 4>& held_rotor_speeds) const {
    Measurement<T> y;
    Measure(x, psi_previous, held_rotor_speeds, &y);
    return y;
  }
  // The same, written into *out (every field): no temporary to copy.
  // with_euler = false leaves the Euler angles and their rates at 0, for a
  // controller that never reads them (their trigonometry is most of this).
  template <typename T>
  void Measure(const T* x, const T& psi_previous, const std::array<T, 4>& held_rotor_speeds,
               Measurement<T>* out, bool with_euler = true) const {
    Measurement<T>& y = *out;
    y.position = {x[kPosition], x[kPosition + 1], x[kPosition + 2]};
    y.velocity = {x[kVelocity], x[kVelocity + 1], x[kVelocity + 2]};
    for (int k = 0; k < 9; ++k) y.rotation.m[k] = x[kRotation + k];  // no temporary to copy
    y.body_rates = {x[kBodyRates], x[kBodyRates + 1], x[kBodyRates + 2]};
    SetEulerAngles(psi_previous, with_euler, &y);
    drive().MeasuredSpeeds(x + kRotors, held_rotor_speeds, &y.rotor_speeds, &y.net_rotor_speed);
  }

  // Measure(x, psi_previous, ...).euler.z alone, bit for bit (the yaw the
  // simulator holds between steps): one atan2, not a whole measurement.
  template <typename T>
  T UnwrappedYaw(const T* x, const T& psi_previous) const {
    return UnwrappedYawOfRotation(x + kRotation, psi_previous);
  }

  // Actuate written into *out (ActuatesInPlace), beside RotorPlantBase's
  // returning form.
  using RotorPlantBase::Actuate;
  template <typename T>
  void Actuate(const Wrench<T>& command, Actuation<T>* out) const {
    drive().Actuate(command, out);
  }

 private:
  AeroModel aero_;
};

}  // namespace quadtune
