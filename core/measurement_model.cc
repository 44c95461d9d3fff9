#include "core/measurement_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace quadtune {

void MeasurementNoise::Validate() const {
  const std::pair<const char*, double> stds[] = {{"position_std", position_std},
                                                 {"velocity_std", velocity_std},
                                                 {"attitude_std", attitude_std},
                                                 {"body_rate_std", body_rate_std}};
  for (const auto& [name, v] : stds) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("Invalid MeasurementNoise::") + name + " = " +
                                  std::to_string(v) + ": must be >= 0");
  }
  if (delay_steps < 0 || delay_steps > 100000)
    throw std::invalid_argument("Invalid MeasurementNoise::delay_steps = " +
                                std::to_string(delay_steps) + ": must be in [0, 100000]");
}

}  // namespace quadtune
