#include "quadtune/core/design_model_plant.h"

namespace quadtune {

DesignModelPlant::DesignModelPlant(const VehicleParams& true_params,
                                   const ParameterSchedule& schedule,
                                   const Disturbance& disturbance)
    : RotorPlantBase(true_params, schedule, disturbance) {}

}  // namespace quadtune
