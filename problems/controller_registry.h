// The one place the problems layer learns what each ControllerSpec
// alternative is: a ControllerEntry<Spec> per controller, each delegating to
// that controller's own files. SimulateScenario, SimulateScenarioLanes,
// CanShareLanes, LinearizeAtHover, ControllerTypeName and the gain functions
// of problems/gains.h visit the variant through it, so that a new controller
// adds its spec to the variant (problems/controller_spec.h) and one entry
// here, and touches none of them (docs/extending.md).
//
// An entry has:
//   static constexpr const char* kName;   // controller.type in a config
//   static SimulationResult Simulate(const Scenario&, const Spec&, const SimulationOptions&,
//                                    StepObserver*);
//   static std::vector<SimulationResult> SimulateLanes(const Scenario&,
//       std::span<const Spec* const>, const SimulationOptions&, int width);
//   static bool ShareLanes(const Spec&, const Spec&);  // may share one batch
//   static Eigen::MatrixXd Linearize(const Scenario&, const Spec&);
//   static void SetGain(Spec*, const std::string&, double);
//   static double GetGain(const Spec&, const std::string&);
//   static std::vector<std::string> GainNames();
//   static std::vector<GainConstraint> GainConstraints(const Spec&);
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "problems/controller_spec.h"
#include "problems/cost_evaluator.h"
#include "problems/gains.h"
#include "problems/simulate_controllers.h"

namespace quadtune::internal {

// The baseline's own functions (simulate_scenario.cc, gains.cc).
SimulationResult SimulateBaseline(const Scenario& scenario, const BaselineSpec& spec,
                                  const SimulationOptions& options, StepObserver* observer);
Eigen::MatrixXd LinearizeBaseline(const Scenario& scenario, const BaselineSpec& spec);
void SetBaselineGain(BaselineSpec* spec, const std::string& name, double value);
double GetBaselineGain(const BaselineSpec& spec, const std::string& name);
std::vector<std::string> BaselineGainNames();

template <class Spec>
struct ControllerEntry;

template <>
struct ControllerEntry<BaselineSpec> {
  static constexpr const char* kName = "baseline";
  static SimulationResult Simulate(const Scenario& s, const BaselineSpec& spec,
                                   const SimulationOptions& o, StepObserver* observer) {
    return SimulateBaseline(s, spec, o, observer);
  }
  static std::vector<SimulationResult> SimulateLanes(const Scenario& s,
                                                     std::span<const BaselineSpec* const> specs,
                                                     const SimulationOptions& o, int width) {
    return SimulateBaselineLanes(s, specs, o, width);
  }
  static bool ShareLanes(const BaselineSpec&, const BaselineSpec&) {
    return true;  // the baseline has nothing but gains
  }
  static Eigen::MatrixXd Linearize(const Scenario& s, const BaselineSpec& spec) {
    return LinearizeBaseline(s, spec);
  }
  static void SetGain(BaselineSpec* spec, const std::string& name, double value) {
    SetBaselineGain(spec, name, value);
  }
  static double GetGain(const BaselineSpec& spec, const std::string& name) {
    return GetBaselineGain(spec, name);
  }
  static std::vector<std::string> GainNames() { return BaselineGainNames(); }
  static std::vector<GainConstraint> GainConstraints(const BaselineSpec&) { return {}; }
};

template <>
struct ControllerEntry<RoacSpec> {
  static constexpr const char* kName = "roac";
  static SimulationResult Simulate(const Scenario& s, const RoacSpec& spec,
                                   const SimulationOptions& o, StepObserver* observer) {
    return SimulateRoac(s, spec, o, observer);
  }
  static std::vector<SimulationResult> SimulateLanes(const Scenario& s,
                                                     std::span<const RoacSpec* const> specs,
                                                     const SimulationOptions& o, int width) {
    return SimulateRoacLanes(s, specs, o, width);
  }
  static bool ShareLanes(const RoacSpec& a, const RoacSpec& b) { return RoacSpecsShareLanes(a, b); }
  static Eigen::MatrixXd Linearize(const Scenario& s, const RoacSpec& spec) {
    return LinearizeRoac(s, spec);
  }
  static void SetGain(RoacSpec* spec, const std::string& name, double value) {
    SetRoacGain(spec, name, value);
  }
  static double GetGain(const RoacSpec& spec, const std::string& name) {
    return GetRoacGain(spec, name);
  }
  static std::vector<std::string> GainNames() { return RoacGainNames(); }
  static std::vector<GainConstraint> GainConstraints(const RoacSpec&) { return {}; }
};

template <>
struct ControllerEntry<GacSpec> {
  static constexpr const char* kName = "gac";
  static SimulationResult Simulate(const Scenario& s, const GacSpec& spec,
                                   const SimulationOptions& o, StepObserver* observer) {
    return SimulateGac(s, spec, o, observer);
  }
  static std::vector<SimulationResult> SimulateLanes(const Scenario& s,
                                                     std::span<const GacSpec* const> specs,
                                                     const SimulationOptions& o, int width) {
    return SimulateGacLanes(s, specs, o, width);
  }
  static bool ShareLanes(const GacSpec& a, const GacSpec& b) { return GacSpecsShareLanes(a, b); }
  static Eigen::MatrixXd Linearize(const Scenario& s, const GacSpec& spec) {
    return LinearizeGac(s, spec);
  }
  static void SetGain(GacSpec* spec, const std::string& name, double value) {
    SetGacGain(spec, name, value);
  }
  static double GetGain(const GacSpec& spec, const std::string& name) {
    return GetGacGain(spec, name);
  }
  static std::vector<std::string> GainNames() { return GacGainNames(); }
  // The Lyapunov bound on c (problems/gac_gains.cc).
  static std::vector<GainConstraint> GainConstraints(const GacSpec& spec) {
    return GacGainConstraints(spec);
  }
};

template <>
struct ControllerEntry<PdSo3Spec> {
  static constexpr const char* kName = "pd_so3";
  static SimulationResult Simulate(const Scenario& s, const PdSo3Spec& spec,
                                   const SimulationOptions& o, StepObserver* observer) {
    return SimulatePdSo3(s, spec, o, observer);
  }
  static std::vector<SimulationResult> SimulateLanes(const Scenario& s,
                                                     std::span<const PdSo3Spec* const> specs,
                                                     const SimulationOptions& o, int width) {
    return SimulatePdSo3Lanes(s, specs, o, width);
  }
  static bool ShareLanes(const PdSo3Spec& a, const PdSo3Spec& b) {
    return PdSo3SpecsShareLanes(a, b);
  }
  static Eigen::MatrixXd Linearize(const Scenario& s, const PdSo3Spec& spec) {
    return LinearizePdSo3(s, spec);
  }
  static void SetGain(PdSo3Spec* spec, const std::string& name, double value) {
    SetPdSo3Gain(spec, name, value);
  }
  static double GetGain(const PdSo3Spec& spec, const std::string& name) {
    return GetPdSo3Gain(spec, name);
  }
  static std::vector<std::string> GainNames() { return PdSo3GainNames(); }
  static std::vector<GainConstraint> GainConstraints(const PdSo3Spec&) { return {}; }
};

// f(entry, spec) for the alternative `spec` holds, with `entry` a
// ControllerEntry<Spec> value (empty: its members are static).
template <class Variant, class F>
decltype(auto) VisitControllerEntry(Variant&& spec, F&& f) {
  return std::visit(
      [&](auto& s) -> decltype(auto) {
        return f(ControllerEntry<std::remove_cvref_t<decltype(s)>>{}, s);
      },
      std::forward<Variant>(spec));
}

}  // namespace quadtune::internal
