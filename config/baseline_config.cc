// Reading the 'baseline' controller section (core/baseline_controller.h):
//
// controller.baseline:
//   kp_z, kd_z: the altitude PD gains
//   kp_attitude, kd_attitude: the attitude PD gains, a number or 3 numbers
//                             (phi, theta, psi)
#include <vector>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/internal/validate_at.h"

namespace quadtune::config {

BaselineSpec ReadBaselineSpec(ConfigMap g, const Scenario&) {
  BaselineSpec spec;
  BaselineGains& b = spec.gains;
  // The ranges are BaselineGains::Validate's.
  b.kp_z = g.Number("kp_z", b.kp_z);
  b.kd_z = g.Number("kd_z", b.kd_z);
  const std::vector<double> kp =
      g.NumberOrNumbers("kp_attitude", {b.kp_attitude.begin(), b.kp_attitude.end()}, 3);
  const std::vector<double> kd =
      g.NumberOrNumbers("kd_attitude", {b.kd_attitude.begin(), b.kd_attitude.end()}, 3);
  for (int i = 0; i < 3; ++i) b.kp_attitude[i] = kp[i], b.kd_attitude[i] = kd[i];
  ValidateAt(g, FieldKeys(&g, {"kp_z", "kd_z", "kp_attitude", "kd_attitude"}),
             [&b] { b.Validate(); });
  g.Finish();
  return spec;
}

}  // namespace quadtune::config
