#include "core/design_model_plant.h"

namespace quadtune {

DesignModelPlant::DesignModelPlant(const VehicleParams& true_params,
                                   const ParameterSchedule& schedule,
                                   const Disturbance& disturbance)
    : params_(true_params), schedule_(schedule), disturbance_(disturbance), rotors_(true_params) {
  params_.Validate();
  schedule_.Validate();
}

std::array<double, 4> DesignModelPlant::AsAcceleration(std::array<double, 4> d,
                                                       const MassProperties& mass) const {
  if (disturbance_.kind == DisturbanceKind::kForceTorque) {
    d[0] /= mass.mass;
    for (int k = 0; k < 3; ++k) d[k + 1] /= mass.inertia[k];
  }
  return d;
}

}  // namespace quadtune
