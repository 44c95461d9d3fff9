// A scenario: everything about one closed-loop simulation except the
// controller. The controller's own nominal model (`model`) may differ from
// the true plant (`plant`), which is how parametric uncertainty enters.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "quadtune/core/disturbance.h"
#include "quadtune/core/measurement_model.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/signal.h"
#include "quadtune/core/signal_table.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/core/vehicle.h"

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
  // Optional: `references` and `disturbance` tabulated once for every run of
  // this scenario (core/signal_table.h; AttachSignalTables). A run uses it
  // only where it matches the references, the disturbance and the time step
  // it simulates, so a table left over after editing those costs speed,
  // never a different result. Shared and immutable: copies of the scenario
  // share it.
  std::shared_ptr<const SignalTable> signal_table;

  // Throws std::invalid_argument if the parts are inconsistent (for example
  // a true mass the rotors cannot hold in hover).
  void Validate() const;
};

// Gives every scenario of `scenarios` a signal table for its references,
// disturbance, time step and horizon (null where nothing is worth
// tabulating), for a caller that simulates each of them many times (the
// cost evaluator). Scenarios with the same signals and time step share one
// table (sampled variants mostly differ in the vehicle only); the largest
// horizon among them sets its length. `max_total_bytes` (default 32 MiB)
// bounds all tables together: past it, scenarios get shorter tables or
// none. Results are the same with and without tables.
void AttachSignalTables(std::vector<Scenario>* scenarios, size_t max_total_bytes = size_t{32} << 20,
                        const SignalTableOptions& options = {});

}  // namespace quadtune
