// GAC's tunable gains by name, and its Lyapunov constraint.
//
//   k_R, k_Omega, c, k_Delta   the gains of (3.94)-(3.95)
//   kp_z, kd_z, ki_z           the altitude loop's (full plant only; ki_z > 0
//                              switches its integral state on)
//   c_fraction                 c = c_fraction * c_max(k_R, k_Omega), in (0, 1):
//                              the bound as a box (no constraint needed)
// The constraint `lyapunov_c` is c - c_max(k_R, k_Omega) <= 0 with the
// corrected bound of docs/model.md section 8 (core/gac_lyapunov_bound.h), computed
// by the same function the reports use.
#include <stdexcept>

#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune {
namespace {

GainConstraintValue LyapunovConstraint(const ControllerSpec& spec, const VehicleParams& model) {
  const GacSpec& g = std::get<GacSpec>(spec);
  const Mat3<double> inertia = DiagonalInertia(model);
  GacSpec resolved = g;
  resolved.gains = g.ResolvedGains(inertia);
  resolved.c_fraction.reset();
  const GacLyapunovBound bound = resolved.LyapunovBound(inertia);
  return {resolved.gains.c, bound.c_max};
}

[[noreturn]] void Unknown(const std::string& name) {
  std::string list;
  for (const auto& k : GacGainNames()) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown gac gain '" + name + "'; known gains: " + list);
}

}  // namespace

std::vector<std::string> GacGainNames() {
  return {"k_R", "k_Omega", "c", "k_Delta", "c_fraction", "kp_z", "kd_z", "ki_z"};
}

void SetGacGain(GacSpec* spec, const std::string& name, double value) {
  if (name == "k_R")
    spec->gains.k_R = value;
  else if (name == "k_Omega")
    spec->gains.k_Omega = value;
  else if (name == "c")
    spec->gains.c = value;
  else if (name == "k_Delta")
    spec->gains.k_Delta = value;
  else if (name == "c_fraction")
    spec->c_fraction = value;
  else if (name == "kp_z")
    spec->gains.kp_z = value;
  else if (name == "kd_z")
    spec->gains.kd_z = value;
  else if (name == "ki_z")
    spec->gains.ki_z = value;
  else
    Unknown(name);
}

double GetGacGain(const GacSpec& spec, const std::string& name) {
  if (name == "k_R") return spec.gains.k_R;
  if (name == "k_Omega") return spec.gains.k_Omega;
  if (name == "c") return spec.gains.c;
  if (name == "k_Delta") return spec.gains.k_Delta;
  if (name == "c_fraction") return spec.c_fraction.value_or(0.5);
  if (name == "kp_z") return spec.gains.kp_z;
  if (name == "kd_z") return spec.gains.kd_z;
  if (name == "ki_z") return spec.gains.ki_z;
  Unknown(name);
}

std::vector<GainConstraint> GacGainConstraints(const GacSpec&) {
  return {{"lyapunov_c", &LyapunovConstraint}};
}

}  // namespace quadtune
