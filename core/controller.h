// Helpers shared by the controllers. What the simulator expects of a
// controller is the concept Controller in core/concepts.h (with its optional
// forms EvaluatesInPlace, ProjectsState and ReadsEulerAngles there too);
// docs/extending.md walks through adding one.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "quadtune/core/measurement.h"

namespace quadtune {

// The regulated outputs shared by the Euler-angle controllers: z and the
// three ZYX angles, against the z, phi, theta, psi references.
inline std::vector<std::string> AltitudeAttitudeOutputNames() {
  return {"z", "phi", "theta", "psi"};
}

template <typename T>
std::array<T, 4> AltitudeAttitudeOutputs(const Measurement<T>& y) {
  return {y.position.z, y.euler.x, y.euler.y, y.euler.z};
}

inline std::array<double, 4> AltitudeAttitudeReferences(const ReferenceSample& r) {
  return {r.channel[0].value, r.channel[1].value, r.channel[2].value, r.channel[3].value};
}

}  // namespace quadtune
