#include "quadtune/core/disturbance.h"

namespace quadtune {

std::string ToString(DisturbanceKind kind) {
  return kind == DisturbanceKind::kAcceleration ? "acceleration" : "force_torque";
}

std::array<double, 4> Disturbance::Evaluate(double t) const {
  std::array<double, 4> d{};
  if (t < start_time || t >= end_time) return d;
  for (int i = 0; i < 4; ++i) d[i] = channels[i].Value(t);
  return d;
}

bool Disturbance::IsZero() const {
  for (const Signal& s : channels)
    if (!s.IsZero()) return false;
  return true;
}

}  // namespace quadtune
