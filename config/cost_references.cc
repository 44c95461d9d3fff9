#include "quadtune/config/cost_references.h"

#include <cmath>

#include "quadtune/config/run_config.h"
#include "quadtune/core/format.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::config {
namespace {

// One term: `raw` is its value at the initial gains with reference 1 (its
// weights applied), `weight` the grouped weight.
double TermReference(const char* name, double raw, double weight, bool diverged, double fallback,
                     const std::string& fallback_unit, std::vector<std::string>* notes) {
  if (weight == 0.0) {
    // The grouped weight 0 removes the term (without channel weights it is
    // 0 whatever the reference); its reference stays the raw 1.
    notes->push_back(std::string(name) + ": weight 0; reference 1 (raw units)");
    return 1.0;
  }
  std::string why;
  if (diverged)
    why = "the initial gains diverge on the nominal scenario";
  else if (!std::isfinite(raw))
    why = "not finite at the initial gains";
  else if (!(raw > 0.0))
    why = "0 at the initial gains";
  else if (raw / weight <= kRoundOffReferenceFraction * fallback)
    // A start at rest: SLRS is round-off there (7.6e-16 N s), which as a
    // divisor turned every candidate's J into noise times 1e15.
    why = "0 up to round-off at the initial gains (" + FormatDouble(raw / weight) + ", below " +
          FormatDouble(kRoundOffReferenceFraction) + " of the fallback)";
  if (why.empty()) return raw / weight;  // so that the term is `weight` there
  notes->push_back(std::string(name) + ": " + why + "; reference " + FormatDouble(fallback) + " (" +
                   fallback_unit + ")");
  return fallback;
}

}  // namespace

double FallbackSivclReference(const VehicleParams& model) { return model.mass * model.g; }
double FallbackSlrsReference(const VehicleParams& model) { return model.mass * model.g; }

ControllerSpec InitialGainsSpec(const RunConfig& rc) {
  if (!rc.tuning.present || rc.tuning.gains.empty()) return rc.controller;
  // TuningProblem's own start point, so that this is the point a tuning
  // reports as `initial`; the evaluator only satisfies the constructor.
  const CostEvaluator evaluator({rc.scenario}, rc.cost, AggregationOptions{});
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  return problem.SpecFor(problem.InitialPoint());
}

AutoCostReferences ResolveAutoReferences(RunConfig* rc) {
  CostOptions raw = rc->cost;
  raw.sivcl_reference = raw.sst_reference = raw.slrs_reference = 1.0;
  // As CostEvaluator runs it: nothing recorded (the cost needs only the
  // running integrals, and the numbers do not depend on recording).
  SimulationOptions options = rc->scenario.simulation;
  options.record_every = 0;
  const SimulationResult run = SimulateScenario(rc->scenario, InitialGainsSpec(*rc), options);
  CostOptions thesis = raw, itae = raw;
  thesis.kind = CostKind::kThesis;
  itae.kind = CostKind::kItae;
  const CostBreakdown b_thesis = EvaluateCost(run, thesis);
  const CostBreakdown b_itae = EvaluateCost(run, itae);
  const VehicleParams& model = rc->scenario.model;
  AutoCostReferences a;
  a.enabled = true;
  const bool diverged = b_thesis.diverged;
  a.sivcl = TermReference("sivcl", b_thesis.SIVCL, raw.sivcl_weight, diverged,
                          FallbackSivclReference(model), "N s: m g x 1 s", &a.notes);
  a.slrs = TermReference("slrs", b_thesis.SLRS, raw.slrs_weight, diverged,
                         FallbackSlrsReference(model), "N s: m g x 1 s", &a.notes);
  // Notes for the settling term are for the kind in force only.
  std::vector<std::string> other;
  const bool is_itae = raw.kind == CostKind::kItae;
  a.sst_thesis = TermReference("sst", b_thesis.SST, raw.sst_weight, diverged, 1.0, "s, raw",
                               is_itae ? &other : &a.notes);
  a.sst_itae = TermReference("sst", b_itae.SST, raw.sst_weight, diverged, 1.0, "s^2, raw",
                             is_itae ? &a.notes : &other);
  a.sst = is_itae ? a.sst_itae : a.sst_thesis;
  rc->cost.sivcl_reference = a.sivcl;
  rc->cost.sst_reference = a.sst;
  rc->cost.slrs_reference = a.slrs;
  return a;
}

void SetCostKind(RunConfig* rc, CostKind kind) {
  rc->cost.kind = kind;
  if (!rc->auto_references.enabled) return;
  rc->auto_references.sst =
      kind == CostKind::kItae ? rc->auto_references.sst_itae : rc->auto_references.sst_thesis;
  rc->cost.sst_reference = rc->auto_references.sst;
}

}  // namespace quadtune::config
