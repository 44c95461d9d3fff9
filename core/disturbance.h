// External disturbances d1..d4 acting on the plant (docs/model.md section 5).
//
// d1 acts along inertial z, d2..d4 about the body axes. The thesis's
// disturbances are accelerations (m/s^2 and rad/s^2): the plant adds m d1 to
// the force and J [d2 d3 d4] to the torque. A config may instead give a force
// (N) and torques (N m); `kind` says which.
#pragma once

#include <array>
#include <limits>
#include <string>

#include "quadtune/core/signal.h"

namespace quadtune {

enum class DisturbanceKind { kAcceleration, kForceTorque };
std::string ToString(DisturbanceKind kind);

struct Disturbance {
  DisturbanceKind kind = DisturbanceKind::kAcceleration;
  std::array<Signal, 4> channels;  // d1 (z), d2 (roll), d3 (pitch), d4 (yaw)
  // Active on [start_time, end_time); the thesis applies its disturbance for 7.5 s.
  double start_time = 0.0;
  double end_time = std::numeric_limits<double>::infinity();
  // A constant wind, world frame, m/s, for the whole run (not only the
  // window above). It acts only through the vehicle's drag
  // (VehicleParams::aero): the airspeed is v_a = R^T (v - wind).
  std::array<double, 3> wind = {0.0, 0.0, 0.0};

  // The four values at time t (zero outside the window).
  std::array<double, 4> Evaluate(double t) const;
  bool IsZero() const;
};

}  // namespace quadtune
