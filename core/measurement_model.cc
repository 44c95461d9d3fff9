#include "quadtune/core/measurement_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "quadtune/core/check.h"

namespace quadtune {

void MeasurementNoise::Validate() const {
  const std::pair<const char*, double> stds[] = {{"position_std", position_std},
                                                 {"velocity_std", velocity_std},
                                                 {"attitude_std", attitude_std},
                                                 {"body_rate_std", body_rate_std}};
  for (const auto& [name, v] : stds) {
    CheckNonNegative("MeasurementNoise", name, v);
  }
  CheckIn("MeasurementNoise", "delay_steps", delay_steps, 0, 100000, Ends::kClosed);
}

}  // namespace quadtune
