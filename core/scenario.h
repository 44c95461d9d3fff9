// A scenario: everything about one closed-loop simulation except the
// controller. The controller's own nominal model (`model`) may differ from
// the true plant (`plant`), which is how parametric uncertainty enters.
#pragma once

#include <array>
#include <string>

#include "core/disturbance.h"
#include "core/measurement_model.h"
#include "core/parameter_schedule.h"
#include "core/quadrotor_plant.h"
#include "core/signal.h"
#include "core/simulation_options.h"
#include "core/vehicle.h"

namespace quadtune {

// Which plant integrates the scenario.
enum class PlantModel {
  kFull,       // the 6-DOF validation model (docs/model.md section 4), the default
  kDesign,     // the thesis's simplified model (3.2), for exact controller tests (ROAC)
  kRigidBody,  // attitude-only rigid body on SO(3), as in the GAC papers
};
std::string ToString(PlantModel model);

struct Scenario {
  std::string name;
  VehicleParams model;  // what the controller believes
  VehicleParams plant;  // the true vehicle (nominal values before the schedule)
  PlantModel plant_model = PlantModel::kFull;
  ParameterSchedule schedule;  // changes of the true mass and inertia over time
  Disturbance disturbance;
  InitialCondition initial;
  std::array<Signal, 4> references;  // z (m), phi, theta, psi (rad)
  SimulationOptions simulation;
  MeasurementNoise measurement;  // identity unless noise or delay is configured

  // Throws std::invalid_argument if the parts are inconsistent (for example
  // a true mass the rotors cannot hold in hover).
  void Validate() const;
};

}  // namespace quadtune
