// The PD-on-SO(3) controller's settings as a value (core/pd_so3_controller.h
// has the mathematics; config/pd_config.cc reads this from
// `controller.pd_so3`), and every entry point the problems layer has for it,
// declared in one place: the worked example of docs/extending.md.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "quadtune/core/pd_so3_controller.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/scenario.h"
#include "quadtune/core/simulation_options.h"

namespace quadtune {

class StepObserver;  // core/simulator.h

struct PdSo3Spec {
  PdSo3Gains<double> gains;  // k_R, k_Omega, kp_z, kd_z
  // Torque bound of the attitude-only rigid body (unlimited by default);
  // inside the full plant the rotor limits apply instead.
  RigidBodyOptions rigid_body;

  void Validate() const {
    gains.Validate();
    rigid_body.Validate();
  }
};

// On plant.model full (thrust from the altitude loop) or rigid_body (the
// torques alone); the design model, whose torques act on the Euler angles,
// is refused with std::invalid_argument.
SimulationResult SimulatePdSo3(const Scenario& scenario, const PdSo3Spec& spec,
                               const SimulationOptions& options, StepObserver* observer = nullptr);
Eigen::MatrixXd LinearizePdSo3(const Scenario& scenario, const PdSo3Spec& spec);

// Gain names: k_R, k_Omega, kp_z, kd_z.
void SetPdSo3Gain(PdSo3Spec* spec, const std::string& name, double value);
double GetPdSo3Gain(const PdSo3Spec& spec, const std::string& name);
std::vector<std::string> PdSo3GainNames();

namespace internal {
bool PdSo3SpecsShareLanes(const PdSo3Spec& a, const PdSo3Spec& b);
std::vector<SimulationResult> SimulatePdSo3Lanes(const Scenario& scenario,
                                                 std::span<const PdSo3Spec* const> specs,
                                                 const SimulationOptions& options, int width);
}  // namespace internal

}  // namespace quadtune
