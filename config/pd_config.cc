// Reading the 'pd_so3' controller section (core/pd_so3_controller.h):
//
// controller.pd_so3:
//   k_R, k_Omega (> 0): attitude gains, K_R = k_R J and K_Omega = k_Omega J
//   kp_z, kd_z (> 0): the altitude loop (plant.model = full only)
//   torque_limit: N m, number or 3 numbers (rigid_body only; absent: unlimited)
#include <limits>
#include <vector>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/internal/validate_at.h"

namespace quadtune::config {

PdSo3Spec ReadPdSo3Spec(ConfigMap map, const Scenario& scenario) {
  PdSo3Spec spec;
  PdSo3Gains<double>& g = spec.gains;
  // The ranges are PdSo3Spec::Validate's, placed at these keys.
  const std::vector<FieldKey> keys =
      FieldKeys(&map, {"k_R", "k_Omega", "kp_z", "kd_z", "torque_limit"});
  g.k_R = map.Number("k_R", g.k_R);
  g.k_Omega = map.Number("k_Omega", g.k_Omega);

  // The rigid body has no thrust: the altitude gains would mean nothing there.
  const bool rigid = scenario.plant_model == PlantModel::kRigidBody;
  for (const char* key : {"kp_z", "kd_z"}) {
    if (rigid && map.Has(key))
      map.Fail(key, "applies to plant.model = full only (the rigid body has no thrust)");
  }
  if (rigid) {
    map.Ignore("kp_z");
    map.Ignore("kd_z");
  } else {
    g.kp_z = map.Number("kp_z", g.kp_z);
    g.kd_z = map.Number("kd_z", g.kd_z);
  }

  if (map.Has("torque_limit") && !rigid)
    map.Fail("torque_limit",
             "applies to plant.model = rigid_body only (the full plant has rotor limits)");
  if (map.Has("torque_limit")) {
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<double> lim = map.NumberOrNumbers("torque_limit", {inf, inf, inf}, 3);
    spec.rigid_body.torque_limit = {lim[0], lim[1], lim[2]};
  } else {
    map.Ignore("torque_limit");
  }
  map.Finish();
  ValidateAt(map, keys, [&spec] { spec.Validate(); });
  return spec;
}

}  // namespace quadtune::config
