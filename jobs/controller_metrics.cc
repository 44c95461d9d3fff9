#include "quadtune/jobs/controller_metrics.h"

#include "quadtune/problems/controller_metrics.h"

namespace quadtune::jobs {

StepStatistics MetricsStatistics(const config::RunConfig& rc) {
  return quadtune::MetricsStatistics(rc.scenario, rc.controller);
}

nlohmann::ordered_json RoacMetrics(const config::RunConfig& rc, const RoacSpec& spec,
                                   const SimulationResult& r, const StepStatistics& stats) {
  return MetricsJson(MeasureRoac(rc.scenario, spec, r, stats));
}

nlohmann::ordered_json GacMetrics(const config::RunConfig& rc, const GacSpec& spec,
                                  const SimulationResult& r, const StepStatistics& stats) {
  return MetricsJson(MeasureGac(rc.scenario, spec, r, stats));
}

}  // namespace quadtune::jobs
