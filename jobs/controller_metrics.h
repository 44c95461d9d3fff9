// The controller-specific keys of metrics.json, for `quadtune simulate` and
// `evaluate`: the run config's view of problems/controller_metrics.h, which
// computes them, written as JSON.
#pragma once

#include <nlohmann/json.hpp>

#include "quadtune/config/run_config.h"
#include "quadtune/jobs/metrics_json.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune::jobs {

// What RoacMetrics and GacMetrics read of a run, sampled at every step:
// pass it to SimulateScenario as its observer. It keeps references to rc,
// which must outlive it. problems' MetricsStatistics of rc's scenario and
// controller.
StepStatistics MetricsStatistics(const config::RunConfig& rc);

// Controller-specific keys for metrics.json (merged at top level), from the
// run's result and its `stats` (MetricsStatistics(rc), observed during the
// run): properties of the run, whatever simulation.record_every is.
// MeasureRoac and MeasureGac of rc's scenario.
nlohmann::ordered_json RoacMetrics(const config::RunConfig& rc, const RoacSpec& spec,
                                   const SimulationResult& r, const StepStatistics& stats);
nlohmann::ordered_json GacMetrics(const config::RunConfig& rc, const GacSpec& spec,
                                  const SimulationResult& r, const StepStatistics& stats);

}  // namespace quadtune::jobs
