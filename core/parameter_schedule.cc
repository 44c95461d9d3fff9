#include "quadtune/core/parameter_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "quadtune/core/check.h"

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
    const std::string where = Indexed("changes", i);
    CheckNonNegative("ParameterSchedule", where + ".time", c.time);
    if (i > 0)
      CheckGt("ParameterSchedule", where + ".time", c.time, changes[i - 1].time,
              Indexed("changes", i - 1) + ".time");
    CheckPositive("ParameterSchedule", where + ".mass_factor", c.mass_factor);
    for (size_t k = 0; k < c.inertia_factor.size(); ++k)
      CheckPositive("ParameterSchedule", Indexed(where + ".inertia_factor", k),
                    c.inertia_factor[k]);
  }
}

}  // namespace quadtune
