#include "quadtune/problems/simulate_scenario.h"

#include <stdexcept>
#include <type_traits>

#include "quadtune/core/linearize.h"
#include "quadtune/core/simd.h"
#include "quadtune/core/simulator.h"
#include "quadtune/problems/controller_registry.h"

namespace quadtune {
namespace {

template <int W>
std::vector<SimulationResult> BaselineLanes(const Scenario& scenario,
                                            std::span<const BaselineSpec* const> specs,
                                            const SimulationOptions& options) {
  using T = Lane<W>;
  if (scenario.plant_model != PlantModel::kFull)
    return {SimulateScenario(scenario, *specs[0], options)};  // throws
  for (const BaselineSpec* s : specs) s->gains.Validate();
  const int n = static_cast<int>(specs.size());
  BasicBaselineGains<T> gains;
  gains.kp_z = PackFrom<T>(n, [&](int l) { return specs[l]->gains.kp_z; });
  gains.kd_z = PackFrom<T>(n, [&](int l) { return specs[l]->gains.kd_z; });
  for (int i = 0; i < 3; ++i) {
    gains.kp_attitude[i] = PackFrom<T>(n, [&](int l) { return specs[l]->gains.kp_attitude[i]; });
    gains.kd_attitude[i] = PackFrom<T>(n, [&](int l) { return specs[l]->gains.kd_attitude[i]; });
  }
  const QuadrotorPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
  const BaselineController<T> controller(scenario.model, gains);
  const auto r = SimulateLanes(plant, controller, scenario.references, scenario.initial, options,
                               scenario.measurement, scenario.signal_table.get());
  return std::vector<SimulationResult>(r.begin(), r.begin() + n);
}

}  // namespace

namespace internal {

std::vector<SimulationResult> SimulateBaselineLanes(const Scenario& scenario,
                                                    std::span<const BaselineSpec* const> specs,
                                                    const SimulationOptions& options, int width) {
  return DispatchLaneWidth(width,
                           [&]<int W>() { return BaselineLanes<W>(scenario, specs, options); });
}

}  // namespace internal

bool CanShareLanes(const ControllerSpec& a, const ControllerSpec& b) {
  if (a.index() != b.index()) return false;
  return internal::VisitControllerEntry(a, [&](auto entry, const auto& spec) {
    return entry.ShareLanes(spec, std::get<std::remove_cvref_t<decltype(spec)>>(b));
  });
}

std::vector<SimulationResult> SimulateScenarioLanes(const Scenario& scenario,
                                                    std::span<const ControllerSpec* const> specs,
                                                    const SimulationOptions& options, int width) {
  if (specs.empty() || static_cast<int>(specs.size()) > width)
    throw std::invalid_argument("SimulateScenarioLanes: between 1 and `width` specs");
  for (const ControllerSpec* s : specs)
    if (!CanShareLanes(*specs[0], *s))
      throw std::invalid_argument(
          "SimulateScenarioLanes: the specs differ in more than their gains");
  return internal::VisitControllerEntry(*specs[0], [&](auto entry, const auto& first) {
    using Spec = std::remove_cvref_t<decltype(first)>;
    std::vector<const Spec*> v;
    for (const ControllerSpec* s : specs) v.push_back(&std::get<Spec>(*s));
    return entry.SimulateLanes(scenario, v, options, width);
  });
}

std::string ControllerTypeName(const ControllerSpec& spec) {
  return internal::VisitControllerEntry(
      spec, [](auto entry, const auto&) { return std::string(entry.kName); });
}

Eigen::MatrixXd LinearizeAtHover(const Scenario& scenario_in, const ControllerSpec& controller) {
  Scenario scenario = scenario_in;
  scenario.initial = InitialCondition{};
  scenario.initial.position = {0.0, 0.0, scenario.references[0].Value(0.0)};
  if (const auto* gac = std::get_if<GacSpec>(&controller)) {
    // GAC regulates to R_d: linearise there.
    scenario.initial.euler = EulerFromRotation(gac->settings.geometry.R_d);
  }
  scenario.disturbance = Disturbance{};
  scenario.schedule = ParameterSchedule{};
  scenario.plant = scenario.model;
  return internal::VisitControllerEntry(
      controller, [&](auto entry, const auto& spec) { return entry.Linearize(scenario, spec); });
}

SimulationResult SimulateScenario(const Scenario& scenario, const ControllerSpec& controller,
                                  const SimulationOptions& options, StepObserver* observer) {
  return internal::VisitControllerEntry(controller, [&](auto entry, const auto& spec) {
    return entry.Simulate(scenario, spec, options, observer);
  });
}

namespace internal {

SimulationResult SimulateBaseline(const Scenario& scenario, const BaselineSpec& baseline,
                                  const SimulationOptions& options, StepObserver* observer) {
  if (scenario.plant_model != PlantModel::kFull)
    throw std::invalid_argument(
        "Scenario '" + scenario.name +
        "': the baseline controller runs on the full plant only (plant.model = " +
        ToString(scenario.plant_model) + ")");
  const QuadrotorPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
  const BaselineController<double> c(scenario.model, baseline.gains);
  return Simulate(plant, c, scenario.references, scenario.initial, options, scenario.measurement,
                  observer, scenario.signal_table.get());
}

Eigen::MatrixXd LinearizeBaseline(const Scenario& scenario, const BaselineSpec& spec) {
  const QuadrotorPlant plant(scenario.plant, scenario.schedule, scenario.disturbance);
  const BaselineController<double> c(scenario.model, spec.gains);
  return LinearizeClosedLoop(plant, c, scenario.references, scenario.initial);
}

}  // namespace internal

}  // namespace quadtune
