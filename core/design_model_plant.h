// The design model of docs/model.md section 4: the thesis's simplified altitude
// and attitude dynamics (3.2) integrated directly, as a plant that fits the
// closed loop beside QuadrotorPlant (the interface at the top of
// core/closed_loop.h).
//
// State (12 values): [z z' phi phi' theta theta' psi psi'] (indices 0..7)
// and the rotor speeds w1..w4 (8..11, used only with a motor lag).
//
//   z''     = -g + c_phi c_theta u1 / m + d1                           (3.2)
//   phi''   = (theta' psi' (Iyy - Izz) - Jr theta' Omega_r + u2) / Ixx + d2
//   theta'' = (psi' phi' (Izz - Ixx) + Jr phi' Omega_r + u3) / Iyy + d3
//   psi''   = (phi' theta' (Ixx - Iyy) + u4) / Izz + d4
//
// The body torques u2..u4 act directly on the Euler angles (the model's
// simplification: W(phi, theta) = I for the dynamics), and there is no
// horizontal motion. Thrust and torques come from the same RotorModel as in
// the full plant (allocation, saturation of w_i^2, mixer), so rotor limits
// apply exactly as there; a large w_max makes them inactive. Omega_r is
// sum_i s_i w_i of the applied speeds of this evaluation (ideal motor) or of
// the motor state (lag). With a motor lag the yaw reaction -Jr Omega_r' of
// the full plant is left out, as (3.2) leaves it out.
//
// This is the model ROAC was derived on: the exact tests of docs/model.md section
// 3 (the analytic altitude error, the observer's exponential decay, the
// Lyapunov function) hold on it to integration accuracy.
#pragma once

#include <array>
#include <cmath>

#include "quadtune/core/disturbance.h"
#include "quadtune/core/measurement.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/plant_base.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_dynamics.h"
#include "quadtune/core/rotor_drive.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/so3.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// params(), schedule(), disturbance(), MassPropertiesAt, rotors(),
// has_motor_lag(), Actuate, ActuatorCost, TrimThrust and InitialRotorSpeed
// come from RotorPlantBase (core/plant_base.h).
class DesignModelPlant : public RotorPlantBase {
 public:
  static constexpr int kStateSize = 12;
  static constexpr int kZ = 0, kPhi = 2, kTheta = 4, kPsi = 6, kRotors = 8;

  // `true_params` are the plant's nominal physical parameters (before the
  // schedule's multipliers). Throws std::invalid_argument if they are invalid.
  DesignModelPlant(const VehicleParams& true_params, const ParameterSchedule& schedule,
                   const Disturbance& disturbance);

  // Starts from the same physical state as QuadrotorPlant would: z and z'
  // from the position and velocity, the Euler angles as given and their rates
  // W(phi, theta) Omega from the body rates (2.8). x and y play no part.
  template <typename T>
  void SetInitialState(const InitialCondition& ic, T* x) const {
    const Vec3<double> rates = EulerRatesFromBodyRates(ic.euler, ic.body_rates);
    x[kZ] = T(ic.position.z);
    x[kZ + 1] = T(ic.velocity.z);
    for (int k = 0; k < 3; ++k) {
      x[kPhi + 2 * k] = T(ic.euler[k]);
      x[kPhi + 2 * k + 1] = T(rates[k]);
    }
    for (int i = 0; i < 4; ++i) x[kRotors + i] = T(InitialRotorSpeed());
  }

  // x' of (3.2) for the given actuation at time t, with the true mass and
  // inertia `mass` of this step and the disturbance's value at t given (see
  // QuadrotorPlant::Derivative).
  template <typename T>
  void Derivative(double t, const T* x, const Actuation<T>& actuation, const MassProperties& mass,
                  const std::array<double, 4>& disturbance_value, T* xdot) const {
    const std::array<double, 4> d = AsAcceleration(disturbance_value, mass);
    // (3.2) leaves out the yaw reaction -Jr Omega_r': rotor.omega_r_dot is unused.
    const RotorOutput<T> rotor = drive().Drive(x + kRotors, actuation, xdot + kRotors);
    const Wrench<T>& u = rotor.u;
    const T& omega_r = rotor.omega_r;
    const double ixx = mass.inertia[0], iyy = mass.inertia[1], izz = mass.inertia[2];
    const double jr = params().Jr;
    const T phi = x[kPhi], theta = x[kTheta];
    const T p = x[kPhi + 1], q = x[kTheta + 1], r = x[kPsi + 1];
    xdot[kZ] = x[kZ + 1];
    xdot[kZ + 1] = Cos(phi) * Cos(theta) * u[0] * (1.0 / mass.mass) + (d[0] - params().g);
    xdot[kPhi] = p;
    xdot[kPhi + 1] =
        MulAdd(MulAdd(q * r, iyy - izz, NegMulAdd(jr * q, omega_r, u[1])), 1.0 / ixx, T(d[1]));
    xdot[kTheta] = q;
    xdot[kTheta + 1] =
        MulAdd(MulAdd(r * p, izz - ixx, MulAdd(jr * p, omega_r, u[2])), 1.0 / iyy, T(d[2]));
    xdot[kPsi] = r;
    xdot[kPsi + 1] = MulAdd(MulAdd(p * q, ixx - iyy, u[3]), 1.0 / izz, T(d[3]));
  }

  // Nothing to keep on a manifold.
  template <typename T>
  void Project(T*) const {}

  // The identity measurement, in the form the controllers read: R from the
  // Euler angles, body rates W^-1 eta'. psi is a state, so it is continuous
  // already; `psi_previous` is not needed.
  template <typename T>
  Measurement<T> Measure(const T* x, const T&, const std::array<T, 4>& held_rotor_speeds) const {
    Measurement<T> y;
    y.position = {T(0), T(0), x[kZ]};
    y.velocity = {T(0), T(0), x[kZ + 1]};
    y.euler = {x[kPhi], x[kTheta], x[kPsi]};
    y.euler_rates = {x[kPhi + 1], x[kTheta + 1], x[kPsi + 1]};
    y.rotation = RotationFromEuler(y.euler.x, y.euler.y, y.euler.z);
    y.body_rates = BodyRatesFromEulerRates(y.euler, y.euler_rates);
    drive().MeasuredSpeeds(x + kRotors, held_rotor_speeds, &y.rotor_speeds, &y.net_rotor_speed);
    return y;
  }

  // The disturbance at t as accelerations (m/s^2, rad/s^2), whatever kind
  // the scenario gave it in.
  std::array<double, 4> AccelerationDisturbance(double t, const MassProperties& mass) const {
    return AsAcceleration(disturbance().Evaluate(t), mass);
  }
  // A value of the disturbance, converted to accelerations.
  std::array<double, 4> AsAcceleration(const std::array<double, 4>& d,
                                       const MassProperties& mass) const {
    return DisturbanceAcceleration(disturbance().kind, d, mass);
  }
};

}  // namespace quadtune
