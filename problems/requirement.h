// Requirements on a tuned closed loop: bounds on scalars a run reports, such
// as "no mode at hover below damping 0.3" or "at most 5 % overshoot in z",
// which a TuningProblem turns into inequality constraints g <= 0.
//
// A requirement's metric is a dotted key of the run's metrics
// (metrics.json: "overshoot_pct.z", "saturation_fraction",
// "lyapunov.margin") or of the closed loop linearised at hover
// ("hover.min_damping", "hover.slowest_real_part", "hover.unstable_modes").
// Over a scenario set a requirement holds on its worst scenario.
//
// A requirement bounds only what a run determines: a pure function of the
// config and the seed, so that a seed tunes to the same gains every time
// (NotARequirementBecause: wall_time_s is refused). The hover.* keys are the
// continuous closed loop linearised at hover, without measurement delay:
// for a scenario whose loop is not that one (a delay line, a sampled
// controller) they are refused (HoverModelMismatch).
//
// Where a metric comes from decides what it costs per candidate:
//   kHover: one linearisation per scenario, before any simulation (cheap
//           next to a run: a candidate that fails it is never simulated by
//           the optimisers that skip infeasible points);
//   kCost:  the cost's own breakdown (free: the cost simulation gives it);
//   kRun:   the simulation's and the controller's sections, which need a
//           scalar run per scenario with every step observed.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/core/cost.h"
#include "quadtune/core/linearize.h"
#include "quadtune/core/scenario.h"
#include "quadtune/problems/controller_spec.h"
#include "quadtune/problems/run_metrics.h"

namespace quadtune {

struct Requirement {
  enum class Bound { kMin, kMax };  // metric >= limit, metric <= limit
  enum class Source { kHover, kCost, kRun };

  std::string metric;  // a dotted key (see above)
  Bound bound = Bound::kMax;
  double limit = 0.0;
  Source source = Source::kRun;  // where the metric is read (MetricSource)

  // "hover.min_damping >= 0.3": the constraint's name in results.
  std::string Name() const;

  // The normalised constraint value, <= 0 exactly when the requirement is
  // met: (value - limit) / scale for a max, (limit - value) / scale for a
  // min, scale = |limit| (1 when the limit is 0), so that Deb's rules and
  // penalty methods weigh a 10 % miss of one requirement like a 10 % miss of
  // another whatever their units. A value that does not exist (nullopt: a
  // settling time that never came, a run that diverged before the metric
  // could be measured) counts as kUnmeasurableViolation.
  double Constraint(std::optional<double> value) const;
  // How far inside the bound `value` lies, in the metric's units: positive
  // when met (limit - value for a max, value - limit for a min).
  double Margin(double value) const;
  // The worse of two values for this bound (the larger for a max).
  std::optional<double> Worse(std::optional<double> a, std::optional<double> b) const;
};

// The violation charged when a metric has no value: large next to any
// normalised miss, so an optimiser leaves such points first.
inline constexpr double kUnmeasurableViolation = 1e3;

// The hover record of a linearisation, as the requirements read it (under
// the key "hover"): min_damping (over every mode with |lambda| above the
// marginal tolerance, so an undamped or unstable oscillation counts, with
// damping <= 0), slowest_real_part (the largest real part of those modes:
// the slowest decay rate, or > 0 when a mode is unstable) and
// unstable_modes.
RunMetrics HoverMetrics(const ModalSummary& modes);

// The closed loop linearised at hover for `scenario` (its own vehicle), as
// HoverMetrics reads it: the continuous controller on undelayed states.
ModalSummary HoverModes(const Scenario& scenario, const ControllerSpec& controller);

// Why the linearisation HoverModes computes is not `scenario`'s closed loop,
// or "" when it is. Measurement delay (measurement.delay_steps > 0) and a
// sampled controller (simulation.control.mode: sampled) each add dynamics
// the linearisation leaves out: gains it calls stable may diverge in the
// run (a delay of 100 steps), so a hover.* requirement would count as met
// for them.
std::string HoverModelMismatch(const Scenario& scenario);

// Why `key`, a metric a run reports, cannot be bounded by a requirement, or
// "" when it can. A requirement must be a pure function of the config and
// the seed; wall_time_s (the run's wall-clock time) is not: it differs from
// run to run and machine to machine, so the same seed would tune to
// different gains, and a run that diverges early is the fastest of all.
std::string NotARequirementBecause(std::string_view key);

// The numbers of one run that metrics.json holds, as one record: the
// simulation's section, then the cost's (MeasureCost of `cost` applied to
// the run, replacing the keys both have, as metrics.json does), then the
// controller's. `options` replaces scenario.simulation.
RunMetrics MeasureRun(const Scenario& scenario, const ControllerSpec& controller,
                      const CostOptions& cost, const SimulationOptions& options);

// The dotted key of every number, integer or null leaf of `metrics` (the
// values a requirement may bound), in record order; `prefix` is prepended.
std::vector<std::string> MetricKeys(const RunMetrics& metrics, const std::string& prefix = "");

// What a config's requirements may name for this scenario and controller: the
// keys of a short probe run (two steps, or a sampled controller's period and
// one: the keys do not depend on the horizon), each with the source it is
// read from, and the hover keys.
struct MetricCatalog {
  std::vector<std::string> keys;
  std::vector<Requirement::Source> sources;  // one per key
  // HoverModelMismatch of the probed scenario ("" when hover.* describe it);
  // a reader may add what else it knows (a scenario set's delayed variants).
  std::string hover_mismatch;

  static MetricCatalog Probe(const Scenario& scenario, const ControllerSpec& controller,
                             const CostOptions& cost);
  // The key's source, or nullopt for a key the catalog does not hold.
  std::optional<Requirement::Source> SourceOf(std::string_view key) const;
};

}  // namespace quadtune
