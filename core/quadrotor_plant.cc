#include "quadtune/core/quadrotor_plant.h"

namespace quadtune {

QuadrotorPlant::QuadrotorPlant(const VehicleParams& true_params, const ParameterSchedule& schedule,
                               const Disturbance& disturbance)
    : RotorPlantBase(true_params, schedule, disturbance), aero_(true_params) {}

}  // namespace quadtune
