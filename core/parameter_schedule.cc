#include "core/parameter_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace quadtune {

MassProperties ParameterSchedule::At(const VehicleParams& nominal, double t) const {
  ParameterChange active;  // all factors 1
  for (const ParameterChange& c : changes) {
    if (t >= c.time) active = c;
  }
  return {nominal.mass * active.mass_factor,
          {nominal.Ixx * active.inertia_factor[0], nominal.Iyy * active.inertia_factor[1],
           nominal.Izz * active.inertia_factor[2]}};
}

double ParameterSchedule::MaxMassFactor() const {
  double f = 1.0;
  for (const ParameterChange& c : changes) f = std::max(f, c.mass_factor);
  return f;
}

void ParameterSchedule::Validate() const {
  for (size_t i = 0; i < changes.size(); ++i) {
    const ParameterChange& c = changes[i];
    const std::string where = "Invalid ParameterSchedule::changes[" + std::to_string(i) + "]";
    if (!std::isfinite(c.time) || c.time < 0.0)
      throw std::invalid_argument(where + ".time: must be >= 0");
    if (i > 0 && !(c.time > changes[i - 1].time))
      throw std::invalid_argument(where + ".time: times must increase");
    if (!(c.mass_factor > 0.0) || !std::isfinite(c.mass_factor))
      throw std::invalid_argument(where + ".mass_factor: must be > 0");
    for (double f : c.inertia_factor)
      if (!(f > 0.0) || !std::isfinite(f))
        throw std::invalid_argument(where + ".inertia_factor: must be > 0");
  }
}

}  // namespace quadtune
