#include "quadtune/core/rotors.h"

namespace quadtune {

RotorModel::RotorModel(const VehicleParams& params)
    : b_(params.thrust_coeff),
      l_(params.arm_length),
      d_(params.drag_coeff),
      w2_min_(params.w_min * params.w_min),
      w2_max_(params.w_max * params.w_max) {
  params.Validate();
}

}  // namespace quadtune
