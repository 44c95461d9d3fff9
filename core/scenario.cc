#include "core/scenario.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/check.h"

namespace quadtune {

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
