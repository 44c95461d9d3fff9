// The measurement model between plant and controller: identity by default;
// optionally seeded sensor noise and a measurement delay, drawn per step.
//
// Over step k the controller sees the true measurement corrected by an
// offset held for the step:
//   position, velocity, body rates:  y + (y(t_{k-d}) - y(t_k)) + noise_k
//   attitude:                        R * (R(t_k)^T R(t_{k-d})) * Exp(noise_k)
// so with d = 0 and no noise it is exactly the identity, and with a delay it
// is the state of d steps before, moved on by the motion within the step.
// Euler angles and Euler rates are recomputed from the corrected R and body
// rates. The noise sequence comes from the scenario's own seed, so every
// candidate gain set sees the same noise (common random numbers).
#pragma once

#include <cstdint>

#include "quadtune/core/measurement.h"
#include "quadtune/core/so3.h"

namespace quadtune {

struct MeasurementNoise {
  double position_std = 0.0;   // m, each axis
  double velocity_std = 0.0;   // m/s, each axis
  double attitude_std = 0.0;   // rad, each axis of a rotation-vector perturbation
  double body_rate_std = 0.0;  // rad/s, each axis
  int delay_steps = 0;         // whole integration steps
  uint64_t seed = 1;

  bool IsIdentity() const {
    return position_std == 0.0 && velocity_std == 0.0 && attitude_std == 0.0 &&
           body_rate_std == 0.0 && delay_steps == 0;
  }
  void Validate() const;
};

template <typename T>
struct MeasurementOffset {
  bool active = false;
  Vec3<T> position, velocity, body_rates;
  Mat3<T> rotation = Mat3<T>::Identity();
};

template <typename T>
Measurement<T> ApplyOffset(const Measurement<T>& truth, const MeasurementOffset<T>& offset) {
  Measurement<T> y = truth;
  y.position += offset.position;
  y.velocity += offset.velocity;
  y.body_rates += offset.body_rates;
  y.rotation = truth.rotation * offset.rotation;
  const Vec3<T> euler = EulerFromRotation(y.rotation);
  y.euler = {euler.x, euler.y, truth.euler.z + WrapToPi(euler.z - truth.euler.z)};
  y.euler_rates = EulerRatesFromRotation(y.rotation, y.body_rates);
  return y;
}

}  // namespace quadtune
