// Per-controller config readers and metrics, one file each
// (roac_config.cc, gac_config.cc), called by run_config.cc and by
// `quadtune simulate`.
#pragma once

#include <nlohmann/json.hpp>

#include "cli/config_tree.h"
#include "cli/metrics_json.h"
#include "cli/run_config.h"
#include "core/scenario.h"
#include "problems/controller_spec.h"

namespace quadtune::cli {

// `map` is the controller's own section (controller.roac / controller.gac).
RoacSpec ReadRoacSpec(ConfigMap map, const Scenario& scenario);
GacSpec ReadGacSpec(ConfigMap map, const Scenario& scenario);

// What RoacMetrics and GacMetrics read of a run, sampled at every step:
// pass it to SimulateScenario as its observer. It keeps references to rc,
// which must outlive it.
StepStatistics MetricsStatistics(const RunConfig& rc);

// Controller-specific keys for metrics.json (merged at top level), from the
// run's result and its `stats` (MetricsStatistics(rc), observed during the
// run): properties of the run, whatever simulation.record_every is.
nlohmann::ordered_json RoacMetrics(const RunConfig& rc, const RoacSpec& spec,
                                   const SimulationResult& r, const StepStatistics& stats);
nlohmann::ordered_json GacMetrics(const RunConfig& rc, const GacSpec& spec,
                                  const SimulationResult& r, const StepStatistics& stats);

// The regulated output names each controller reports (for settling bands).
std::vector<std::string> ControllerOutputNames(const ControllerSpec& spec);

}  // namespace quadtune::cli
