#include "quadtune/core/plant_base.h"

namespace quadtune {

PlantBase::PlantBase(const VehicleParams& true_params, const ParameterSchedule& schedule,
                     const Disturbance& disturbance)
    : params_(true_params), schedule_(schedule), disturbance_(disturbance) {
  params_.Validate();
  schedule_.Validate();
}

}  // namespace quadtune
