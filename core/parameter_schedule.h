// Piecewise-constant changes of the plant's true mass and inertia (thesis
// section 4.2.1: "increased every 10 s by 100 %"), and constant mismatch
// between the true plant and the controller's nominal model (section 4.2.3).
//
// Each change gives multipliers of the *nominal* values that hold from its
// time on, so "+100 % every 10 s" is written 2, 3, 4, ... (additive, not
// compounding). Before the first change the multipliers are 1.
#pragma once

#include <array>
#include <vector>

#include "quadtune/core/vehicle.h"

namespace quadtune {

// The true mass and inertia in force at some instant.
struct MassProperties {
  double mass = 0.0;
  std::array<double, 3> inertia{};  // Ixx, Iyy, Izz
};

struct ParameterChange {
  double time = 0.0;
  double mass_factor = 1.0;
  std::array<double, 3> inertia_factor = {1.0, 1.0, 1.0};
};

struct ParameterSchedule {
  std::vector<ParameterChange> changes;  // sorted by time (Validate checks)

  MassProperties At(const VehicleParams& nominal, double t) const;
  // The largest mass factor reached, for checking that hover stays possible.
  double MaxMassFactor() const;
  void Validate() const;
};

}  // namespace quadtune
