// GAC's settings as a value: gains, geometry (G, alpha, sensor, cones, R_d),
// disturbance model W, the Lyapunov-bound domain, the rigid body's torque
// limit and the altitude loop used inside the full plant (core/gac_controller.h).
#pragma once

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "quadtune/core/check.h"
#include "quadtune/core/gac_controller.h"
#include "quadtune/core/gac_lyapunov_bound.h"
#include "quadtune/core/rigid_body_plant.h"

namespace quadtune {

struct GacSpec {
  GacGains<double> gains;  // k_R, k_Omega, c, k_Delta, kp_z, kd_z, ki_z
  GacSettings settings;    // geometry, W, Delta_bar(0), altitude loop's settings
  // The domain D of the Lyapunov bound (3.84): psi_bar and beta_i. Only
  // reports and the tuner's constraint use it; the control law does not.
  GacDomain domain;
  GacBoundOptions bound_options;
  // Torque bound of the attitude-only rigid body (unlimited by default);
  // inside the full plant the rotor limits apply instead.
  RigidBodyOptions rigid_body;
  // The reparameterisation c = c_fraction * c_max(k_R, k_Omega), c_fraction in
  // (0, 1): when set it replaces gains.c, and the Lyapunov bound becomes a box.
  std::optional<double> c_fraction;

  // The bound for this spec's gains and domain with inertia J.
  GacLyapunovBound LyapunovBound(const Mat3<double>& inertia) const {
    return ComputeGacLyapunovBound(gains.k_R, gains.k_Omega, gains.c, inertia, settings.geometry.G,
                                   settings.geometry.Cones(), settings.geometry.alpha, domain,
                                   bound_options);
  }

  // The gains in force: gains.c, or c_fraction * c_max for the model's inertia.
  GacGains<double> ResolvedGains(const Mat3<double>& inertia) const {
    GacGains<double> g = gains;
    if (c_fraction) {
      GacSpec probe = *this;
      probe.c_fraction.reset();
      g.c = *c_fraction * probe.LyapunovBound(inertia).c_max;
    }
    return g;
  }

  void Validate() const {
    if (c_fraction) CheckIn("GacSpec", "c_fraction", *c_fraction, 0.0, 1.0, Ends::kOpen);
    gains.Validate();
    settings.Validate();
    rigid_body.Validate();
  }
};

}  // namespace quadtune
