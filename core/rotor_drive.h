// The rotors as the plants with rotors (QuadrotorPlant, DesignModelPlant)
// drive them: allocation and saturation through the mixer (RotorModel), then
// either an ideal motor or a first-order motor lag,
//
//   w' = (sqrt(w2_applied) - w) / tau_m                  (motor lag)
//
// With an ideal motor the thrust and torques are the mixer of the applied
// (clipped) squared speeds of this very evaluation and Omega_r comes from
// them; with a lag they come from the motor state w. One implementation, so
// that the plants cannot drift apart in how a motor responds.
#pragma once

#include <array>
#include <cmath>

#include "quadtune/core/rotors.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/scalar.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// What the rotors deliver at one evaluation.
template <typename T>
struct RotorOutput {
  Wrench<T> u;    // thrust and body torques
  T omega_r;      // net rotor speed Omega_r = sum_i s_i w_i
  T omega_r_dot;  // its rate (0 for an ideal motor: no motor state)
};

class RotorDrive {
 public:
  // Throws std::invalid_argument for invalid parameters (RotorModel).
  explicit RotorDrive(const VehicleParams& params)
      : rotors_(params),
        spin_(params.spin),
        motor_time_constant_(params.motor_time_constant),
        thrust_coeff_(params.thrust_coeff),
        g_(params.g) {}

  const RotorModel& rotors() const { return rotors_; }
  bool has_motor_lag() const { return motor_time_constant_ > 0.0; }

  // Allocation of the commanded thrust and torques to rotor speeds, and
  // saturation.
  template <typename T>
  Actuation<T> Actuate(const Wrench<T>& command) const {
    return rotors_.Apply(command);
  }
  template <typename T>
  void Actuate(const Wrench<T>& command, Actuation<T>* out) const {
    rotors_.Apply(command, out);
  }

  // The wrench and Omega_r for `actuation`, with w the four motor states
  // and w_dot their rates (written; 0 for an ideal motor).
  template <typename T>
  RotorOutput<T> Drive(const T* w, const Actuation<T>& actuation, T* w_dot) const {
    RotorOutput<T> out;
    out.omega_r_dot = T(0);
    if (has_motor_lag()) {
      RotorSquares<T> w2;
      out.omega_r = T(0);
      const double inv_tau = 1.0 / motor_time_constant_;
      for (int i = 0; i < 4; ++i) {
        const T wi = w[i];
        w2[i] = wi * wi;
        const T wi_dot = (Sqrt(actuation.w2_applied[i]) - wi) * inv_tau;
        w_dot[i] = wi_dot;
        out.omega_r += spin_[i] * wi;
        out.omega_r_dot += spin_[i] * wi_dot;
      }
      out.u = rotors_.Mix(w2);
    } else {
      out.u = actuation.applied;
      out.omega_r = T(0);
      for (int i = 0; i < 4; ++i) {
        out.omega_r += spin_[i] * Sqrt(actuation.w2_applied[i]);
        w_dot[i] = T(0);
      }
    }
    return out;
  }

  // The rotor speeds a controller may read (Measurement::rotor_speeds): the
  // motor state with a lag, else the speeds held from the previous step; and
  // their net speed Omega_r.
  template <typename T>
  void MeasuredSpeeds(const T* w, const std::array<T, 4>& held, std::array<T, 4>* speeds,
                      T* net) const {
    *net = T(0);
    for (int i = 0; i < 4; ++i) {
      (*speeds)[i] = has_motor_lag() ? w[i] : held[i];
      *net += spin_[i] * (*speeds)[i];
    }
  }

  ActuatorCostConstants ActuatorCost() const {
    return {thrust_coeff_, rotors_.w2_min(), rotors_.w2_max()};
  }
  // The speed at which four rotors carry `mass` (kg) in hover.
  double HoverSpeed(double mass) const { return std::sqrt(mass * g_ / (4.0 * thrust_coeff_)); }

 private:
  RotorModel rotors_;
  std::array<double, 4> spin_;
  double motor_time_constant_;
  double thrust_coeff_;
  double g_;
};

}  // namespace quadtune
