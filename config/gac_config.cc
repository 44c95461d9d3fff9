// Reading the 'gac' controller section, and its extra metrics.
//
// controller.gac:
//   k_R, k_Omega, c (> 0), k_Delta (>= 0; 0 = no adaptation)
//   G: [g1, g2, g3] (distinct, > 0), alpha (> 0), sensor: r (body, normalised as read)
//   constraints: [{v: [..] (inertial, normalised as read), theta_deg: (0, 90]}]
//   desired_attitude: exactly one of {euler_deg | euler: [phi, theta, psi] (ZYX)},
//                     {axis: [..], angle_deg | angle}, {matrix: 9 numbers, row-major}
//                     (absent: R_d = I)
//   W: 9 numbers, row-major (absent: identity); initial_estimate: Delta_bar(0)
//   domain: {psi_bar: (0, h1), beta_margin_deg: number or one per cone
//            (beta_i = cos(theta_i + margin_i)) | beta: one per cone in
//            (-1, cos theta_i), include_positivity_limit: bool}
//   torque_limit: N m, number or 3 numbers (rigid_body only; absent: unlimited)
//   altitude: {kp_z, kd_z (> 0), ki_z (>= 0; 0 = no integral state),
//              integral_limit (m/s^2, > 0), tilt_guard (0, 1], regulate_z: bool}
//             (full plant only)
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/internal/validate_at.h"
#include "quadtune/core/format.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune::config {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Reads a 3-vector and normalises it; a zero vector is an error, a norm off
// by more than 1e-3 a warning on stderr (the thesis's first cone axis has
// norm 0.951).
Vec3<double> ReadUnitVector(ConfigMap& m, const std::string& key, const std::vector<double>& def) {
  const bool given = m.Has(key);
  std::vector<double> v = m.Numbers(key, def, 3);
  double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  double scale = 1.0;  // the norm of the vector as given is norm * scale
  if (!std::isfinite(norm)) {
    // The squares overflow (entries near 1e155 and up): scale first. Only
    // here, so that ordinary axes keep their exact normalisation.
    const double big = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    for (double& x : v) x /= big;
    norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    scale = big;
  }
  if (!(norm > 1e-12)) m.Fail(key, "must not be the zero vector");
  if (given && std::abs(norm * scale - 1.0) > 1e-3) {
    std::ostringstream os;
    os << m.location().ToString() << ": warning: " << m.KeyPath(key) << " has norm " << norm * scale
       << "; normalised to [" << v[0] / norm << ", " << v[1] / norm << ", " << v[2] / norm << "]\n";
    std::cerr << os.str();
  }
  return {v[0] / norm, v[1] / norm, v[2] / norm};
}

Mat3<double> ReadMatrix(ConfigMap& m, const std::string& key, const Mat3<double>& def) {
  const std::vector<double> v = m.Numbers(key, {def.m.begin(), def.m.end()}, 9);
  Mat3<double> r;
  for (int k = 0; k < 9; ++k) r.m[k] = v[k];
  return r;
}

Mat3<double> ReadDesiredAttitude(ConfigMap m) {
  int given = 0;
  for (const char* k : {"euler_deg", "euler", "axis", "matrix"}) given += m.Has(k) ? 1 : 0;
  if (given > 1)
    m.Fail("matrix", "give one of euler_deg, euler, axis (with angle_deg or angle) or matrix");
  Mat3<double> r = Mat3<double>::Identity();
  if (m.Has("euler_deg") || m.Has("euler")) {
    const bool deg = m.Has("euler_deg");
    const std::vector<double> e = m.Numbers(deg ? "euler_deg" : "euler", {0, 0, 0}, 3);
    const double s = deg ? kDeg : 1.0;
    r = RotationFromEuler(e[0] * s, e[1] * s, e[2] * s);
  } else if (m.Has("axis")) {
    const Vec3<double> axis = ReadUnitVector(m, "axis", {0, 0, 1});
    if (m.Has("angle_deg") == m.Has("angle"))
      m.Fail("axis", "needs exactly one of angle_deg or angle");
    const double angle =
        m.Has("angle_deg") ? m.Number("angle_deg", 0.0) * kDeg : m.Number("angle", 0.0);
    r = Exp(angle * axis);
  } else if (m.Has("matrix")) {
    r = ReadMatrix(m, "matrix", r);
    const double orthogonality = FrobeniusNorm(r.Transpose() * r - Mat3<double>::Identity());
    const double det = Dot(r.Column(0), Cross(r.Column(1), r.Column(2)));
    if (!(orthogonality < 1e-6) || !(det > 0.0))
      m.Fail("matrix", "must be a rotation matrix (R^T R = I to 1e-6, det R = +1), row-major");
    r = Reorthonormalize(r);  // to round-off
  }
  for (const char* k : {"euler_deg", "euler", "axis", "angle_deg", "angle", "matrix"}) m.Ignore(k);
  m.Finish();
  return r;
}

}  // namespace

GacSpec ReadGacSpec(ConfigMap map, const Scenario& scenario) {
  GacSpec spec;
  GacGains<double>& g = spec.gains;
  // The ranges of the gains, G, alpha, the altitude gains and torque_limit are
  // GacSpec::Validate's, placed at these keys.
  std::vector<FieldKey> keys =
      FieldKeys(&map, {"k_R", "k_Omega", "c", "k_Delta", "G", "alpha", "W", "torque_limit"});
  g.k_R = map.Number("k_R", g.k_R);
  g.k_Omega = map.Number("k_Omega", g.k_Omega);
  g.c = map.Number("c", g.c);
  g.k_Delta = map.Number("k_Delta", g.k_Delta);

  GacGeometry& geo = spec.settings.geometry;
  const std::vector<double> gv = map.Numbers("G", {geo.G.x, geo.G.y, geo.G.z}, 3);
  geo.G = {gv[0], gv[1], gv[2]};
  geo.alpha = map.Number("alpha", geo.alpha);
  geo.sensor = ReadUnitVector(map, "sensor", {1, 0, 0});
  // G and alpha now (psi_bar's range below depends on G); the cones and R_d
  // still hold valid defaults.
  ValidateAt(map, keys, [&geo] { geo.Validate(); });
  std::vector<ConfigMap> cones = map.MapList("constraints");
  if (static_cast<int>(cones.size()) > kMaxGacCones)
    map.Fail("constraints", "at most " + std::to_string(kMaxGacCones) + " cones");
  for (ConfigMap& c : cones) {
    GacCone cone;
    if (!c.Has("v")) c.Fail("v", "is required");
    cone.v = ReadUnitVector(c, "v", {1, 0, 0});
    cone.theta = c.RequiredNumber("theta_deg", {0.0, 90.0, false, true}) * kDeg;
    c.Finish();
    geo.AddCone(cone);
  }
  geo.R_d = ReadDesiredAttitude(map.Map("desired_attitude"));
  for (int i = 0; i < geo.num_cones; ++i) {
    const GacCone& cone = geo.cones[i];
    const Vec3<double> u = geo.R_d.Transpose() * cone.v;
    if (!(Dot(geo.sensor, u) < std::cos(cone.theta)))
      map.Fail("desired_attitude", "puts the sensor inside constraint " + std::to_string(i + 1) +
                                       " (the desired attitude must be feasible)");
  }

  spec.settings.W = ReadMatrix(map, "W", Mat3<double>::Identity());
  const std::vector<double> d0 = map.Numbers("initial_estimate", {0, 0, 0}, 3);
  spec.settings.initial_estimate = {d0[0], d0[1], d0[2]};

  // The bound's domain. h1 = min(g_i + g_j) limits psi_bar.
  const double h1 = std::min({geo.G.x + geo.G.y, geo.G.y + geo.G.z, geo.G.z + geo.G.x});
  ConfigMap dom = map.Map("domain");
  spec.domain.psi_bar = dom.Number("psi_bar", 0.9 * h1, {0.0, h1, false, false});
  if (dom.Has("beta") && dom.Has("beta_margin_deg"))
    dom.Fail("beta", "give either beta or beta_margin_deg, not both");
  if (dom.Has("beta")) {
    dom.Ignore("beta_margin_deg");
    spec.domain.beta = dom.Numbers("beta", {}, static_cast<size_t>(geo.num_cones));
    if (geo.num_cones == 0 && !spec.domain.beta.empty())
      dom.Fail("beta", "must be empty without constraints");
    for (int i = 0; i < geo.num_cones; ++i) {
      const double cos_theta = std::cos(geo.cones[i].theta);
      if (!(spec.domain.beta[i] > -1.0 && spec.domain.beta[i] < cos_theta))
        dom.Fail("beta", "beta[" + std::to_string(i) + "] must be in (-1, cos theta_" +
                             std::to_string(i + 1) + " = " + FormatDouble(cos_theta) + ")");
    }
  } else {
    dom.Ignore("beta");
    std::vector<double> margins_deg;
    if (geo.num_cones > 0) {
      double max_theta_deg = 0.0;
      for (int i = 0; i < geo.num_cones; ++i)
        max_theta_deg = std::max(max_theta_deg, geo.cones[i].theta / kDeg);
      margins_deg = dom.NumberOrNumbers("beta_margin_deg", std::vector<double>(geo.num_cones, 1.0),
                                        static_cast<size_t>(geo.num_cones),
                                        {0.0, 180.0 - max_theta_deg, false, false});
    } else {
      dom.Ignore("beta_margin_deg");
    }
    std::vector<double> margins_rad;
    for (double m : margins_deg) margins_rad.push_back(m * kDeg);
    spec.domain = GacDomain::FromMargins(spec.domain.psi_bar, geo.Cones(), margins_rad);
  }
  spec.bound_options.include_positivity_limit =
      dom.Bool("include_positivity_limit", spec.bound_options.include_positivity_limit);
  dom.Finish();

  const bool rigid = scenario.plant_model == PlantModel::kRigidBody;
  if (map.Has("torque_limit") && !rigid)
    map.Fail("torque_limit",
             "applies to plant.model = rigid_body only (the full plant has rotor limits)");
  const double inf = std::numeric_limits<double>::infinity();
  if (map.Has("torque_limit")) {
    const std::vector<double> lim = map.NumberOrNumbers("torque_limit", {inf, inf, inf}, 3);
    spec.rigid_body.torque_limit = {lim[0], lim[1], lim[2]};
  } else {
    map.Ignore("torque_limit");
  }

  ConfigMap alt = map.Map("altitude");
  const std::initializer_list<const char*> altitude_keys = {
      "kp_z", "kd_z", "ki_z", "integral_limit", "tilt_guard", "regulate_z"};
  if (rigid && std::any_of(altitude_keys.begin(), altitude_keys.end(),
                           [&alt](const char* k) { return alt.Has(k); }))
    map.Fail("altitude", "applies to plant.model = full only (the rigid body has no thrust)");
  GacAltitudeLoop& a = spec.settings.altitude;
  g.kp_z = alt.Number("kp_z", g.kp_z);
  g.kd_z = alt.Number("kd_z", g.kd_z);
  g.ki_z = alt.Number("ki_z", g.ki_z);
  a.integral_limit = alt.Number("integral_limit", a.integral_limit);
  a.tilt_guard = alt.Number("tilt_guard", a.tilt_guard);
  a.regulate_z = alt.Bool("regulate_z", a.regulate_z);
  keys = Concat({keys, FieldKeys(&alt, {"kp_z", "kd_z", "ki_z", "integral_limit", "tilt_guard"})});
  alt.Finish();
  // The rigid body has no altitude loop: its resolved form leaves the section
  // out, or it would be refused by the rule above (config_tree.h).
  if (rigid) map.Drop("altitude");
  map.Finish();

  if (rigid && !scenario.disturbance.channels[0].IsZero())
    throw ConfigError(scenario.name +
                      ": disturbance.d1 must be zero on plant.model = rigid_body (no translation)");
  ValidateAt(map, keys, [&spec] { spec.Validate(); });
  return spec;
}

}  // namespace quadtune::config
