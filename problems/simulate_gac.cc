// GAC on the attitude-only rigid body (the papers' plant) or inside the full
// quadrotor plant (thrust from the altitude loop, rotor limits apply).
#include <stdexcept>

#include "quadtune/core/gac_controller.h"
#include "quadtune/core/linearize.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/simd.h"
#include "quadtune/core/simulator.h"
#include "quadtune/problems/closed_loop_runs.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune {
namespace {

// Calls f.template operator()<kIntegral, kRegulates>() with the form of
// GacController that `spec` needs inside the full plant: the altitude
// integral state only where ki_z > 0 (so that ki_z = 0 leaves the joint state
// and every result as they are without it), z as an output only where
// asked for.
template <class F>
decltype(auto) DispatchGacForm(const GacSpec& spec, F&& f) {
  const bool integral = spec.gains.ki_z > 0.0;
  const bool regulates = spec.settings.altitude.regulate_z;
  if (integral) {
    if (regulates) return f.template operator()<true, true>();
    return f.template operator()<true, false>();
  }
  if (regulates) return f.template operator()<false, true>();
  return f.template operator()<false, false>();
}

template <int W>
std::vector<SimulationResult> GacLanes(const Scenario& scenario,
                                       std::span<const GacSpec* const> specs,
                                       const SimulationOptions& options) {
  using T = Lane<W>;
  const Mat3<double> inertia = DiagonalInertia(scenario.model);
  std::vector<GacGains<double>> resolved;
  for (const GacSpec* s : specs) {
    s->Validate();
    resolved.push_back(s->ResolvedGains(inertia));
    resolved.back().Validate();
  }
  const int n = static_cast<int>(specs.size());
  GacGains<T> gains;
  gains.k_R = PackFrom<T>(n, [&](int l) { return resolved[l].k_R; });
  gains.k_Omega = PackFrom<T>(n, [&](int l) { return resolved[l].k_Omega; });
  gains.c = PackFrom<T>(n, [&](int l) { return resolved[l].c; });
  gains.k_Delta = PackFrom<T>(n, [&](int l) { return resolved[l].k_Delta; });
  gains.kp_z = PackFrom<T>(n, [&](int l) { return resolved[l].kp_z; });
  gains.kd_z = PackFrom<T>(n, [&](int l) { return resolved[l].kd_z; });
  gains.ki_z = PackFrom<T>(n, [&](int l) { return resolved[l].ki_z; });
  GacSettings settings = specs[0]->settings;
  auto run = [&]<bool kIntegral, bool kRegulates>(const auto& plant) {
    const GacController<T, kIntegral, kRegulates> controller(scenario.model, gains, settings);
    const auto r = SimulateLanes(plant, controller, scenario.references, scenario.initial, options,
                                 scenario.measurement, scenario.signal_table.get());
    return std::vector<SimulationResult>(r.begin(), r.begin() + n);
  };
  switch (scenario.plant_model) {
    case PlantModel::kRigidBody:
      settings.thrust_from_altitude_loop = false;
      return run.template operator()<false, false>(RigidBodyPlant(
          scenario.plant, scenario.schedule, scenario.disturbance, specs[0]->rigid_body));
    case PlantModel::kFull: {
      settings.thrust_from_altitude_loop = true;
      const QuadrotorPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
      // The lanes of a batch share the controller's form (GacSpecsShareLanes).
      return DispatchGacForm(*specs[0], [&]<bool kIntegral, bool kRegulates>() {
        return run.template operator()<kIntegral, kRegulates>(plant);
      });
    }
    case PlantModel::kDesign: break;
  }
  return {SimulateGac(scenario, *specs[0], options)};  // throws the scalar path's message
}

bool SameVec(const Vec3<double>& a, const Vec3<double>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

}  // namespace

namespace internal {

bool GacSpecsShareLanes(const GacSpec& a, const GacSpec& b) {
  // Everything SimulateGac reads apart from the gains (c_fraction, the
  // domain and the bound options only change the resolved gains).
  const GacSettings &sa = a.settings, &sb = b.settings;
  const GacGeometry &ga = sa.geometry, &gb = sb.geometry;
  if (!(SameVec(ga.G, gb.G) && ga.alpha == gb.alpha && SameVec(ga.sensor, gb.sensor) &&
        ga.num_cones == gb.num_cones && ga.R_d.m == gb.R_d.m))
    return false;
  for (int i = 0; i < ga.num_cones; ++i)
    if (!(SameVec(ga.cones[i].v, gb.cones[i].v) && ga.cones[i].theta == gb.cones[i].theta))
      return false;
  // The altitude gains go lane by lane, but the controller's form (with or
  // without the integral state, z regulated or not) is one per batch.
  return sa.W.m == sb.W.m && SameVec(sa.initial_estimate, sb.initial_estimate) &&
         sa.altitude.tilt_guard == sb.altitude.tilt_guard &&
         sa.altitude.integral_limit == sb.altitude.integral_limit &&
         sa.altitude.regulate_z == sb.altitude.regulate_z &&
         (a.gains.ki_z > 0.0) == (b.gains.ki_z > 0.0) &&
         SameVec(a.rigid_body.torque_limit, b.rigid_body.torque_limit);
}

std::vector<SimulationResult> SimulateGacLanes(const Scenario& scenario,
                                               std::span<const GacSpec* const> specs,
                                               const SimulationOptions& options, int width) {
  return DispatchLaneWidth(width, [&]<int W>() { return GacLanes<W>(scenario, specs, options); });
}

}  // namespace internal

Mat3<double> DiagonalInertia(const VehicleParams& p) {
  Mat3<double> j;
  j(0, 0) = p.Ixx;
  j(1, 1) = p.Iyy;
  j(2, 2) = p.Izz;
  return j;
}

namespace {

// Builds GAC and its plant for `scenario` and returns f(plant, controller).
template <class F>
auto WithGacLoop(const Scenario& scenario, const GacSpec& spec, F&& f) {
  spec.Validate();
  GacSettings settings = spec.settings;
  const Mat3<double> inertia = DiagonalInertia(scenario.model);
  const GacGains<double> gains = spec.ResolvedGains(inertia);
  switch (scenario.plant_model) {
    case PlantModel::kRigidBody: {
      settings.thrust_from_altitude_loop = false;
      const RigidBodyPlant plant(scenario.plant, scenario.schedule, scenario.disturbance,
                                 spec.rigid_body);
      const GacController<double> controller(scenario.model, gains, settings);
      return f(plant, controller);
    }
    case PlantModel::kFull: {
      settings.thrust_from_altitude_loop = true;
      const QuadrotorPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
      return DispatchGacForm(spec, [&]<bool kIntegral, bool kRegulates>() {
        const GacController<double, kIntegral, kRegulates> controller(scenario.model, gains,
                                                                      settings);
        return f(plant, controller);
      });
    }
    case PlantModel::kDesign: break;
  }
  throw std::invalid_argument("Scenario '" + scenario.name +
                              "': the gac controller runs on plant.model rigid_body or full, not " +
                              ToString(scenario.plant_model) +
                              " (the design model has Euler-angle torques)");
}

}  // namespace

SimulationResult SimulateGac(const Scenario& scenario, const GacSpec& spec,
                             const SimulationOptions& options, StepObserver* observer) {
  return internal::SimulateClosedLoop(scenario, options, observer,
                                      [&](auto&& f) { return WithGacLoop(scenario, spec, f); });
}

Eigen::MatrixXd LinearizeGac(const Scenario& scenario, const GacSpec& spec) {
  return internal::LinearizeScenarioLoop(scenario,
                                         [&](auto&& f) { return WithGacLoop(scenario, spec, f); });
}

}  // namespace quadtune
