#include <sstream>
#include <stdexcept>

#include "quadtune/core/design_model_plant.h"
#include "quadtune/core/linearize.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/roac_controller.h"
#include "quadtune/core/simd.h"
#include "quadtune/core/simulator.h"
#include "quadtune/core/so3.h"
#include "quadtune/problems/closed_loop_runs.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune {
namespace {

// The controller's options for this scenario: absolute bounds from the
// nominal model, and the initial rates that make chi_hat(0) = 0.
RoacOptions OptionsFor(const Scenario& scenario, const RoacSpec& spec) {
  RoacOptions o;
  o.bounds = spec.Bounds(scenario.model);
  o.observer = spec.observer;
  o.anti_windup = spec.anti_windup;
  o.min_tilt_cosine = spec.min_tilt_cosine;
  o.normalised_adaptation = spec.normalised_adaptation;
  const Vec3<double> rates =
      EulerRatesFromBodyRates(scenario.initial.euler, scenario.initial.body_rates);
  o.initial_rates = {scenario.initial.velocity.z, rates.x, rates.y, rates.z};
  return o;
}

template <int W>
std::vector<SimulationResult> RoacLanes(const Scenario& scenario,
                                        std::span<const RoacSpec* const> specs,
                                        const SimulationOptions& options) {
  using T = Lane<W>;
  const RoacOptions roac_options = OptionsFor(scenario, *specs[0]);
  CheckRoacBoundsContainTruth(scenario, *specs[0]);
  for (const RoacSpec* s : specs) s->gains.Validate();
  const int n = static_cast<int>(specs.size());
  RoacGains<T> gains;
  for (int i = 0; i < 4; ++i) {
    gains.lambda[i] = PackFrom<T>(n, [&](int l) { return specs[l]->gains.lambda[i]; });
    gains.gamma1[i] = PackFrom<T>(n, [&](int l) { return specs[l]->gains.gamma1[i]; });
    gains.k_d[i] = PackFrom<T>(n, [&](int l) { return specs[l]->gains.k_d[i]; });
    gains.gamma2[i] = PackFrom<T>(n, [&](int l) { return specs[l]->gains.gamma2[i]; });
  }
  const RoacController<T> controller(scenario.model, gains, roac_options);
  auto run = [&](const auto& plant) {
    const auto r = SimulateLanes(plant, controller, scenario.references, scenario.initial, options,
                                 scenario.measurement, scenario.signal_table.get());
    return std::vector<SimulationResult>(r.begin(), r.begin() + n);
  };
  switch (scenario.plant_model) {
    case PlantModel::kFull:
      return run(QuadrotorPlant(scenario.plant, scenario.schedule, scenario.disturbance));
    case PlantModel::kDesign:
      return run(DesignModelPlant(scenario.plant, scenario.schedule, scenario.disturbance));
    case PlantModel::kRigidBody: break;
  }
  return {SimulateRoac(scenario, *specs[0], options)};  // throws the scalar path's message
}

}  // namespace

namespace internal {

bool RoacSpecsShareLanes(const RoacSpec& a, const RoacSpec& b) {
  // Everything SimulateRoac reads apart from the gains.
  const RoacObserverOptions &oa = a.observer, &ob = b.observer;
  return a.lower_factor == b.lower_factor && a.upper_factor == b.upper_factor &&
         a.d_max == b.d_max && oa.enabled == ob.enabled && oa.frequency == ob.frequency &&
         oa.l1 == ob.l1 && oa.l2 == ob.l2 && oa.use_estimates == ob.use_estimates &&
         a.anti_windup == b.anti_windup && a.min_tilt_cosine == b.min_tilt_cosine &&
         a.normalised_adaptation == b.normalised_adaptation;
}

std::vector<SimulationResult> SimulateRoacLanes(const Scenario& scenario,
                                                std::span<const RoacSpec* const> specs,
                                                const SimulationOptions& options, int width) {
  return DispatchLaneWidth(width, [&]<int W>() { return RoacLanes<W>(scenario, specs, options); });
}

}  // namespace internal

void CheckRoacBoundsContainTruth(const Scenario& scenario, const RoacSpec& spec) {
  const RoacBounds bounds = spec.Bounds(scenario.model);
  std::vector<double> times = {0.0};
  for (const ParameterChange& c : scenario.schedule.changes) times.push_back(c.time);
  static const char* kNames[4] = {"m", "Ixx", "Iyy", "Izz"};
  for (double t : times) {
    const MassProperties mp = scenario.schedule.At(scenario.plant, t);
    const Vec4<double> a = {mp.mass, mp.inertia[0], mp.inertia[1], mp.inertia[2]};
    for (int i = 0; i < 4; ++i) {
      if (!(a[i] >= bounds.a_min[i] && a[i] <= bounds.a_max[i])) {
        std::ostringstream os;
        os << "Scenario '" << scenario.name << "': the true " << kNames[i] << " = " << a[i]
           << " at t = " << t << " s lies outside ROAC's projection bounds [" << bounds.a_min[i]
           << ", " << bounds.a_max[i] << "]";
        throw std::invalid_argument(os.str());
      }
    }
  }
}

namespace {

// Builds ROAC and its plant for `scenario` and returns f(plant, controller).
template <class F>
auto WithRoacLoop(const Scenario& scenario, const RoacSpec& spec, F&& f) {
  const RoacOptions roac_options = OptionsFor(scenario, spec);
  CheckRoacBoundsContainTruth(scenario, spec);
  const RoacController<double> controller(scenario.model, spec.gains, roac_options);
  switch (scenario.plant_model) {
    case PlantModel::kFull: {
      const QuadrotorPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
      return f(plant, controller);
    }
    case PlantModel::kDesign: {
      const DesignModelPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
      return f(plant, controller);
    }
    case PlantModel::kRigidBody: break;
  }
  throw std::invalid_argument(
      "Scenario '" + scenario.name +
      "': ROAC controls altitude and attitude, so it runs on the full or the design "
      "plant, not on plant.model = " +
      ToString(scenario.plant_model));
}

}  // namespace

SimulationResult SimulateRoac(const Scenario& scenario, const RoacSpec& spec,
                              const SimulationOptions& options, StepObserver* observer) {
  return internal::SimulateClosedLoop(scenario, options, observer,
                                      [&](auto&& f) { return WithRoacLoop(scenario, spec, f); });
}

Eigen::MatrixXd LinearizeRoac(const Scenario& scenario, const RoacSpec& spec) {
  return internal::LinearizeScenarioLoop(scenario,
                                         [&](auto&& f) { return WithRoacLoop(scenario, spec, f); });
}

}  // namespace quadtune
