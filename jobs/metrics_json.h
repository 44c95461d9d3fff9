// metrics.json of `quadtune simulate`: what one run did, as JSON. The values
// are computed in problems/ (problems/run_metrics.h, typed, without JSON);
// these functions write them.
#pragma once

#include <nlohmann/json.hpp>

#include "quadtune/config/cost_references.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/problems/run_metrics.h"
#include "quadtune/problems/step_statistics.h"

namespace quadtune::jobs {

// problems/step_statistics.h: what the controller sections read of a run.
using quadtune::StepStatistics;

// `metrics` as JSON, in its order: a record is an object, a list an array,
// an integer an integer, and a number that does not exist (NaN, infinite)
// null (JsonNumber). Never NaN.
nlohmann::ordered_json MetricsJson(const RunMetrics& metrics);

// Keys: diverged, divergence_time_s, divergence_reason, steps, final_time_s,
// horizon_s, rhs_evaluations, wall_time_s, peak_rotor_speed, integrals (map),
// settling_time_s, overshoot_pct, rise_time_s, settled (maps by output name).
// Never NaN: a quantity that does not exist is null. MeasureSimulation.
nlohmann::ordered_json SimulationMetrics(const SimulationResult& result);

// J, SIVCL, SST, SLRS, cost_kind, and by output name: settling_time_s (as
// charged: T + penalty when unsettled), settled, overshoot_pct, rise_time_s,
// iae, ise, itae; sivcl_per_rotor, slrs_per_input, peak_rotor_speed,
// saturation_fraction. MeasureCost.
nlohmann::ordered_json CostMetrics(const CostBreakdown& cost);

// What cost.references: auto resolved to (config.resolved.yaml says `auto`):
// sivcl, sst, slrs and the notes on terms that did not take their value at
// the initial gains. metrics.json and result.json write it under
// cost_references, only when auto is in force.
nlohmann::ordered_json CostReferencesJson(const config::AutoCostReferences& references);

}  // namespace quadtune::jobs
