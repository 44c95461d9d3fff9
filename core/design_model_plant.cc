#include "core/design_model_plant.h"

namespace quadtune {

DesignModelPlant::DesignModelPlant(const VehicleParams& true_params,
                                   const ParameterSchedule& schedule,
                                   const Disturbance& disturbance)
    : params_(true_params), schedule_(schedule), disturbance_(disturbance), drive_(true_params) {
  params_.Validate();
  schedule_.Validate();
}

}  // namespace quadtune
