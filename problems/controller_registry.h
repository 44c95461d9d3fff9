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

#include "quadtune/problems/controller_spec.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune::internal {

// The baseline's own functions (simulate_scenario.cc, gains.cc).
SimulationResult SimulateBaseline(const Scenario& scenario, const BaselineSpec& spec,
                                  const SimulationOptions& options, StepObserver* observer);
Eigen::MatrixXd LinearizeBaseline(const Scenario& scenario, const BaselineSpec& spec);
void SetBaselineGain(BaselineSpec* spec, const std::string& name, double value);
double GetBaselineGain(const BaselineSpec& spec, const std::string& name);
std::vector<std::string> BaselineGainNames();

// The baseline shares every batch (it has nothing but gains); only GAC
// constrains its gains.
inline bool BaselineSpecsShareLanes(const BaselineSpec&, const BaselineSpec&) { return true; }
template <class Spec>
std::vector<GainConstraint> NoGainConstraints(const Spec&) {
  return {};
}

// An entry's members, forwarding to the controller's own functions: an
// entry names them once, in order.
template <class Spec,
          SimulationResult (*kSimulate)(const Scenario&, const Spec&, const SimulationOptions&,
                                        StepObserver*),
          std::vector<SimulationResult> (*kSimulateLanes)(
              const Scenario&, std::span<const Spec* const>, const SimulationOptions&, int),
          bool (*kShareLanes)(const Spec&, const Spec&),
          Eigen::MatrixXd (*kLinearize)(const Scenario&, const Spec&),
          void (*kSetGain)(Spec*, const std::string&, double),
          double (*kGetGain)(const Spec&, const std::string&),
          std::vector<std::string> (*kGainNames)(),
          std::vector<GainConstraint> (*kGainConstraints)(const Spec&)>
struct ControllerFunctions {
  static SimulationResult Simulate(const Scenario& s, const Spec& spec, const SimulationOptions& o,
                                   StepObserver* observer) {
    return kSimulate(s, spec, o, observer);
  }
  static std::vector<SimulationResult> SimulateLanes(const Scenario& s,
                                                     std::span<const Spec* const> specs,
                                                     const SimulationOptions& o, int width) {
    return kSimulateLanes(s, specs, o, width);
  }
  static bool ShareLanes(const Spec& a, const Spec& b) { return kShareLanes(a, b); }
  static Eigen::MatrixXd Linearize(const Scenario& s, const Spec& spec) {
    return kLinearize(s, spec);
  }
  static void SetGain(Spec* spec, const std::string& name, double value) {
    kSetGain(spec, name, value);
  }
  static double GetGain(const Spec& spec, const std::string& name) { return kGetGain(spec, name); }
  static std::vector<std::string> GainNames() { return kGainNames(); }
  static std::vector<GainConstraint> GainConstraints(const Spec& spec) {
    return kGainConstraints(spec);
  }
};

template <class Spec>
struct ControllerEntry;

template <>
struct ControllerEntry<BaselineSpec>
    : ControllerFunctions<BaselineSpec, SimulateBaseline, SimulateBaselineLanes,
                          BaselineSpecsShareLanes, LinearizeBaseline, SetBaselineGain,
                          GetBaselineGain, BaselineGainNames, NoGainConstraints<BaselineSpec>> {
  static constexpr const char* kName = "baseline";
};

template <>
struct ControllerEntry<RoacSpec>
    : ControllerFunctions<RoacSpec, SimulateRoac, SimulateRoacLanes, RoacSpecsShareLanes,
                          LinearizeRoac, SetRoacGain, GetRoacGain, RoacGainNames,
                          NoGainConstraints<RoacSpec>> {
  static constexpr const char* kName = "roac";
};

// GAC's gains are constrained by the Lyapunov bound on c (problems/gac_gains.cc).
template <>
struct ControllerEntry<GacSpec>
    : ControllerFunctions<GacSpec, SimulateGac, SimulateGacLanes, GacSpecsShareLanes, LinearizeGac,
                          SetGacGain, GetGacGain, GacGainNames, GacGainConstraints> {
  static constexpr const char* kName = "gac";
};

template <>
struct ControllerEntry<PdSo3Spec>
    : ControllerFunctions<PdSo3Spec, SimulatePdSo3, SimulatePdSo3Lanes, PdSo3SpecsShareLanes,
                          LinearizePdSo3, SetPdSo3Gain, GetPdSo3Gain, PdSo3GainNames,
                          NoGainConstraints<PdSo3Spec>> {
  static constexpr const char* kName = "pd_so3";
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
