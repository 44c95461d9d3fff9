// Reading and writing a controller's tunable gains by name, and the
// constraints its gains must satisfy, so that a tuning problem can map a
// parameter vector to a controller spec without knowing the controller.
//
// Gain names per controller:
//   baseline: kp_z, kd_z, kp_attitude, kd_attitude (the attitude gains set
//             all three axes), kp_phi, kp_theta, kp_psi, kd_phi, kd_theta, kd_psi
//   roac:     see problems/roac_gains.cc
//   gac:      see problems/gac_gains.cc
//   pd_so3:   k_R, k_Omega, kp_z, kd_z (problems/pd_so3.cc)
#pragma once

#include <string>
#include <vector>

#include "quadtune/problems/controller_spec.h"

namespace quadtune {

// Throws std::invalid_argument naming the gain and listing the known names.
void SetGain(ControllerSpec* spec, const std::string& name, double value);
double GetGain(const ControllerSpec& spec, const std::string& name);
std::vector<std::string> GainNames(const ControllerSpec& spec);

// One inequality on the gains, g = value - limit <= 0.
struct GainConstraintValue {
  double value = 0.0;
  double limit = 0.0;
  double g() const { return value - limit; }
};
struct GainConstraint {
  std::string name;
  // `model` is the controller's nominal vehicle (GAC's bound needs its inertia).
  GainConstraintValue (*evaluate)(const ControllerSpec&, const VehicleParams& model) = nullptr;
};
// The constraints a controller's gains must satisfy (GAC: the Lyapunov bound
// on c). Cheap: evaluated before deciding to simulate.
std::vector<GainConstraint> GainConstraints(const ControllerSpec& spec);

// Per-controller implementations (one file each).
void SetRoacGain(RoacSpec* spec, const std::string& name, double value);
double GetRoacGain(const RoacSpec& spec, const std::string& name);
std::vector<std::string> RoacGainNames();
void SetGacGain(GacSpec* spec, const std::string& name, double value);
double GetGacGain(const GacSpec& spec, const std::string& name);
std::vector<std::string> GacGainNames();
std::vector<GainConstraint> GacGainConstraints(const GacSpec& spec);

}  // namespace quadtune
