#include "quadtune/problems/requirement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadtune/core/format.h"
#include "quadtune/problems/controller_metrics.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune {

std::string Requirement::Name() const {
  return metric + (bound == Bound::kMin ? " >= " : " <= ") + FormatDouble(limit);
}

double Requirement::Constraint(std::optional<double> value) const {
  if (!value || !std::isfinite(*value)) return kUnmeasurableViolation;
  const double scale = limit != 0.0 ? std::fabs(limit) : 1.0;
  return (bound == Bound::kMax ? *value - limit : limit - *value) / scale;
}

double Requirement::Margin(double value) const {
  return bound == Bound::kMax ? limit - value : value - limit;
}

std::optional<double> Requirement::Worse(std::optional<double> a, std::optional<double> b) const {
  // A value that does not exist is the worst of all.
  if (!a || !b) return std::nullopt;
  return bound == Bound::kMax ? std::max(*a, *b) : std::min(*a, *b);
}

RunMetrics HoverMetrics(const ModalSummary& modes) {
  // SummarizeModes' marginal tolerance: the integrators of horizontal
  // position, the adaptive estimates and the rotation's redundant
  // directions sit at |lambda| ~ 1e-11 and below, far under it.
  constexpr double kMarginal = 1e-3;
  double min_damping = std::numeric_limits<double>::infinity();
  double slowest = -std::numeric_limits<double>::infinity();
  for (const std::complex<double>& l : modes.eigenvalues) {
    if (std::abs(l) <= kMarginal) continue;
    min_damping = std::min(min_damping, -l.real() / std::abs(l));
    slowest = std::max(slowest, l.real());
  }
  RunMetrics hover = RunMetrics::Record();
  hover.Set("min_damping", RunMetrics::OfNumber(min_damping));
  hover.Set("slowest_real_part", RunMetrics::OfNumber(slowest));
  hover.Set("unstable_modes", RunMetrics::OfInteger(modes.unstable_modes));
  RunMetrics m = RunMetrics::Record();
  m.Set("hover", std::move(hover));
  return m;
}

ModalSummary HoverModes(const Scenario& scenario, const ControllerSpec& controller) {
  return SummarizeModes(LinearizeAtHover(scenario, controller));
}

std::string HoverModelMismatch(const Scenario& scenario) {
  if (scenario.measurement.delay_steps > 0)
    return "the controller reads states delayed by measurement.delay_steps = " +
           std::to_string(scenario.measurement.delay_steps) +
           " steps, a delay the linearisation at hover leaves out";
  if (scenario.simulation.control_mode == ControlMode::kSampled)
    return "the controller is sampled (simulation.control.mode: sampled, a zero-order hold), "
           "which the continuous linearisation at hover leaves out";
  return "";
}

std::string NotARequirementBecause(std::string_view key) {
  // Every other key of MeasureSimulation, MeasureCost and ControllerMetrics
  // is computed from the run's own numbers (a step count, rhs_evaluations
  // included, is the integrator's deterministic work).
  if (key == "wall_time_s")
    return "the run's wall-clock time is not a result of the config and the seed: it varies "
           "from run to run and machine to machine (the same seed would tune differently, and a "
           "run that diverges early is the fastest); a requirement bounds what a run determines";
  return "";
}

RunMetrics MeasureRun(const Scenario& scenario, const ControllerSpec& controller,
                      const CostOptions& cost, const SimulationOptions& options) {
  // Every step observed, so that each value is a property of the run
  // whatever options.record_every is (as for `simulate`).
  StepStatistics stats = MetricsStatistics(scenario, controller);
  const SimulationResult result = SimulateScenario(scenario, controller, options, &stats);
  RunMetrics m = MeasureSimulation(result);
  m.Update(MeasureCost(EvaluateCost(result, cost)));
  m.Update(ControllerMetrics(scenario, controller, result, stats));
  return m;
}

std::vector<std::string> MetricKeys(const RunMetrics& metrics, const std::string& prefix) {
  std::vector<std::string> keys;
  using Kind = RunMetrics::Kind;
  for (size_t i = 0; i < metrics.size(); ++i) {
    const std::string key =
        prefix + (metrics.kind() == Kind::kList ? std::to_string(i) : metrics.key(i));
    const RunMetrics& v = metrics.value(i);
    if (v.kind() == Kind::kList || v.kind() == Kind::kRecord) {
      for (std::string& k : MetricKeys(v, key + ".")) keys.push_back(std::move(k));
    } else if (v.kind() == Kind::kNumber || v.kind() == Kind::kInteger || v.kind() == Kind::kNull) {
      keys.push_back(key);
    }
  }
  return keys;
}

MetricCatalog MetricCatalog::Probe(const Scenario& scenario, const ControllerSpec& controller,
                                   const CostOptions& cost) {
  SimulationOptions probe = scenario.simulation;
  // Two steps, or for a sampled controller one step past its first period
  // (SimulationOptions refuses a period as long as the run).
  const long steps =
      probe.control_mode == ControlMode::kSampled ? probe.StepsPerControlSample() + 1 : 2;
  probe.horizon = static_cast<double>(steps) * probe.time_step;
  probe.record_every = 0;
  StepStatistics stats = MetricsStatistics(scenario, controller);
  const SimulationResult result = SimulateScenario(scenario, controller, probe, &stats);
  const RunMetrics cost_section = MeasureCost(EvaluateCost(result, cost));
  const RunMetrics controller_section = ControllerMetrics(scenario, controller, result, stats);
  RunMetrics all = MeasureSimulation(result);
  all.Update(cost_section);
  all.Update(controller_section);
  MetricCatalog catalog;
  for (std::string& key : MetricKeys(all)) {
    // metrics.json's precedence: a later section's key replaces an
    // earlier one's, so a key the cost and the controller both hold is the
    // controller's.
    const bool from_cost =
        cost_section.Find(key) != nullptr && controller_section.Find(key) == nullptr;
    catalog.sources.push_back(from_cost ? Requirement::Source::kCost : Requirement::Source::kRun);
    catalog.keys.push_back(std::move(key));
  }
  ModalSummary none;
  for (std::string& key : MetricKeys(HoverMetrics(none))) {
    catalog.keys.push_back(std::move(key));
    catalog.sources.push_back(Requirement::Source::kHover);
  }
  catalog.hover_mismatch = HoverModelMismatch(scenario);
  return catalog;
}

std::optional<Requirement::Source> MetricCatalog::SourceOf(std::string_view key) const {
  for (size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return sources[i];
  return std::nullopt;
}

}  // namespace quadtune
