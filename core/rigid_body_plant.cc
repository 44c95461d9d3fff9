#include "quadtune/core/rigid_body_plant.h"

#include <stdexcept>
#include <string>

#include "quadtune/core/check.h"

namespace quadtune {

void RigidBodyOptions::Validate() const {
  for (int k = 0; k < 3; ++k)
    CheckThat(torque_limit[k] > 0.0, "RigidBodyOptions", Indexed("torque_limit", k),
              torque_limit[k], "must be > 0 (infinity: unlimited)");
}

RigidBodyPlant::RigidBodyPlant(const VehicleParams& true_params, const ParameterSchedule& schedule,
                               const Disturbance& disturbance, const RigidBodyOptions& options)
    : PlantBase(true_params, schedule, disturbance), options_(options) {
  options_.Validate();
  if (!this->disturbance().channels[0].IsZero())
    throw std::invalid_argument(
        "Invalid RigidBodyPlant disturbance d1: must be zero (the attitude-only rigid body has no "
        "translation)");
}

}  // namespace quadtune
