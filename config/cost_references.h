// `cost.references: auto`: each cost term divided by its own value at the
// config's initial gains on the nominal scenario, so that J(initial) is the
// sum of the grouped weights a + b + c and Table 4.2's weights trade relative
// improvements on any vehicle (docs/model.md, "Normalisation").
//
// Resolved once, by the run-config reader (LoadRunConfig and the other
// readers in config/run_config.h), so that every consumer (simulate, tune,
// sweep, compare, evaluate, the Python module) sees plain numbers in
// RunConfig::cost and needs no change. The resolved config keeps
// `references: auto`, so a re-loaded config.resolved.yaml resolves the same
// way to the same numbers.
#pragma once

#include <string>
#include <vector>

#include "quadtune/core/cost.h"
#include "quadtune/core/scenario.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune::config {

struct RunConfig;

// What `auto` resolved to, for reports. Absent (enabled false) for a config
// with numeric references.
struct AutoCostReferences {
  bool enabled = false;
  // The references in force for cost.kind (copied into RunConfig::cost).
  double sivcl = 1.0;  // N s
  double sst = 1.0;    // s (thesis) or s^2 (itae)
  double slrs = 1.0;   // N s
  // The settling-term reference for each kind: `tune` may switch a config
  // from the thesis cost to the ITAE surrogate (tuning.cost_kind: auto with
  // a local optimiser); SetCostKind picks the matching one.
  double sst_thesis = 1.0;
  double sst_itae = 1.0;
  // One line per term that did not take its value at the initial gains, and
  // why (zero, not finite, a diverged start, a zero weight), with the value
  // it took instead. Empty when every term was measured.
  std::vector<std::string> notes;
};

// The fallback for a term that is 0 (up to round-off: below
// kRoundOffReferenceFraction of the fallback) or not finite at the initial gains (or a
// start that diverges): SIVCL and SLRS take m g x 1 s, the nominal hover
// thrust held for one second (N s: a unit the vehicle sets, where the raw 1
// N s would weigh a 27 g and a 650 g quadrotor's violations alike); SST keeps
// its raw unit 1 (s, or s^2 for the surrogate), which no vehicle scales.
double FallbackSivclReference(const VehicleParams& model);
double FallbackSlrsReference(const VehicleParams& model);

// A term at most this fraction of its fallback counts as 0 at the initial
// gains, and takes the fallback: it is round-off, not a measure of the
// start (a start at rest has SLRS ~ 1e-15 N s). Round-off in a run's
// integrals is about the machine epsilon times the horizon in seconds
// times the term's scale (2e-15 for 10 s); any motion gives terms many
// decades above 1e-9 of m g x 1 s (or of 1 s for SST).
inline constexpr double kRoundOffReferenceFraction = 1e-9;

// The controller at the config's initial gains: for a config with a tuning:
// section the tuning's start point (TuningProblem::InitialPoint, the point
// result.json reports as `initial`), else the controller as configured.
ControllerSpec InitialGainsSpec(const RunConfig& rc);

// Computes the references for `rc` (its cost with references 1, at
// InitialGainsSpec, on rc.scenario) and writes them into rc->cost.
// Throws std::invalid_argument as SimulateScenario does.
AutoCostReferences ResolveAutoReferences(RunConfig* rc);

// Sets rc->cost.kind and, for a config with `references: auto`, the settling
// term's reference for that kind. Use it instead of assigning cost.kind.
void SetCostKind(RunConfig* rc, CostKind kind);

}  // namespace quadtune::config
