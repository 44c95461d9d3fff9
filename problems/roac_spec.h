// ROAC's settings as a value: gains, projection bounds, observer, metrics
// window (core/roac_controller.h has the mathematics; config/roac_config.cc
// reads this from `controller.roac`; docs/roac.md describes every key).
#pragma once

#include <array>

#include "quadtune/core/roac_controller.h"
#include "quadtune/core/scenario.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

struct RoacSpec {
  // Lambda, Gamma1, K_D, Gamma2 (diagonal). The config reader sets Gamma2 to
  // 0 when the observer is on and the adaptive D_hat is not asked for
  // (docs/model.md: the NDO's compensation duplicates it), and Gamma1 to 0 when
  // parameter adaptation is switched off.
  RoacGains<double> gains;
  // Projection bounds of a_hat as multiples of the controller's nominal
  // [m Ixx Iyy Izz] (they must contain the true values throughout the run),
  // and the bound on |D_hat_i| in N, N m, N m, N m.
  Vec4<double> lower_factor = {0.25, 0.25, 0.25, 0.25};
  Vec4<double> upper_factor = {5.0, 5.0, 5.0, 5.0};
  Vec4<double> d_max = RoacBounds{}.d_max;
  // Observer (gains placed from poles by the reader), anti-windup and tilt
  // guard; `initial_rates` and the absolute bounds are filled in from the
  // scenario by Options().
  RoacObserverOptions observer;
  bool anti_windup = true;
  double min_tilt_cosine = 0.2;
  // controller.roac.adaptation.normalised: Gamma1 on relative parameter
  // errors (RoacOptions::normalised_adaptation).
  bool normalised_adaptation = false;
  // Time window [start, end] (s) of the tracking metrics; end <= start means
  // "the second half of the horizon".
  double metrics_start = 0.0;
  double metrics_end = -1.0;

  // The absolute projection bounds for a controller whose nominal model is `model`.
  RoacBounds Bounds(const VehicleParams& model) const {
    RoacBounds b;
    const Vec4<double> a = {model.mass, model.Ixx, model.Iyy, model.Izz};
    for (int i = 0; i < 4; ++i) {
      b.a_min[i] = lower_factor[i] * a[i];
      b.a_max[i] = upper_factor[i] * a[i];
    }
    b.d_max = d_max;
    return b;
  }
};

// Throws std::invalid_argument naming the parameter, its value and the time
// if a true mass or inertia of `scenario` (at t = 0 or at any change of its
// schedule) lies outside the bounds `spec` gives around scenario.model: the
// projection's guarantee needs the truth inside.
void CheckRoacBoundsContainTruth(const Scenario& scenario, const RoacSpec& spec);

}  // namespace quadtune
