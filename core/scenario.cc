#include "quadtune/core/scenario.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {

void AttachSignalTables(std::vector<Scenario>* scenarios, size_t max_total_bytes,
                        const SignalTableOptions& options) {
  std::vector<Scenario>& set = *scenarios;
  for (Scenario& s : set) s.signal_table = nullptr;
  size_t left = max_total_bytes;
  for (size_t i = 0; i < set.size(); ++i) {
    if (set[i].signal_table != nullptr) continue;  // shares an earlier one's
    const double dt = set[i].simulation.time_step;
    // The scenarios that can share this one's table, and their longest horizon.
    auto same = [&](const Scenario& o) {
      return SameSignalBits(o.simulation.time_step, dt) &&
             SameSignals(o.references, o.disturbance, set[i].references, set[i].disturbance);
    };
    long num_steps = 0;
    for (size_t j = i; j < set.size(); ++j)
      if (same(set[j])) num_steps = std::max(num_steps, set[j].simulation.NumSteps());
    SignalTableOptions o = options;
    o.max_bytes = std::min(o.max_bytes, left);
    std::shared_ptr<const SignalTable> table =
        SignalTable::Build(set[i].references, set[i].disturbance, dt, num_steps, o);
    if (table == nullptr) continue;
    left -= table->bytes();
    for (size_t j = i; j < set.size(); ++j)
      if (same(set[j])) set[j].signal_table = table;
  }
}

std::string ToString(PlantModel model) {
  switch (model) {
    case PlantModel::kFull: return "full";
    case PlantModel::kDesign: return "design";
    case PlantModel::kRigidBody: return "rigid_body";
  }
  return "?";
}

void Scenario::Validate() const {
  model.Validate();
  plant.Validate();
  schedule.Validate();
  simulation.Validate();
  measurement.Validate();
  // Hover at the largest true mass must be inside the rotor limits.
  const double heaviest = plant.mass * schedule.MaxMassFactor();
  const double w_hover = std::sqrt(heaviest * plant.g / (4.0 * plant.thrust_coeff));
  if (w_hover >= plant.w_max) {
    CheckFail("Scenario", "plant.w_max", CheckValueText(plant.w_max),
              "too low to hover: the heaviest true mass " + CheckValueText(heaviest) +
                  " kg needs a hover rotor speed of " + CheckValueText(w_hover) +
                  " rad/s, above w_max = " + CheckValueText(plant.w_max));
  }
}

}  // namespace quadtune
