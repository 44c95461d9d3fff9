#include "quadtune/jobs/simulate.h"

#include <span>
#include <variant>

#include "quadtune/config/controller_configs.h"
#include "quadtune/jobs/controller_metrics.h"
#include "quadtune/jobs/metrics_json.h"
#include "quadtune/jobs/version.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune::jobs {
namespace {

// The cost over the whole scenario set (nominal + sampled variants).
nlohmann::ordered_json ScenarioSetMetrics(const config::RunConfig& rc) {
  const CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  // Every hardware thread, within the config's cap (limits.max_threads).
  optim::ThreadPool pool(optim::ResolveThreadCount(0, rc.limits.max_threads));
  AggregatedCost agg;
  evaluator.Evaluate(std::span<const ControllerSpec>(&rc.controller, 1),
                     std::span<AggregatedCost>(&agg, 1), &pool);
  nlohmann::ordered_json j;
  j["members"] = evaluator.scenarios().size();
  j["aggregation"] = ToString(rc.aggregation.rule);
  j["J"] = agg.J;
  j["SIVCL"] = agg.SIVCL;
  j["SST"] = agg.SST;
  j["SLRS"] = agg.SLRS;
  j["any_diverged"] = agg.any_diverged;
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  for (size_t s = 0; s < agg.members.size(); ++s) {
    members.push_back({{"scenario", evaluator.scenarios()[s].name},
                       {"J", agg.members[s].J},
                       {"diverged", agg.members[s].diverged},
                       {"share", agg.shares[s]}});
  }
  j["per_member"] = members;
  return j;
}

}  // namespace

SimulationReport RunSimulation(const config::RunConfig& rc) {
  SimulationReport report;
  // Metrics are sampled at every step, whatever simulation.record_every is.
  StepStatistics stats = MetricsStatistics(rc);
  report.result = SimulateScenario(rc.scenario, rc.controller, rc.scenario.simulation, &stats);
  const SimulationResult& result = report.result;
  nlohmann::ordered_json& metrics = report.metrics;
  metrics["config"] = rc.source;
  metrics["scenario"] = rc.scenario.name;
  metrics["controller"] = ControllerTypeName(rc.controller);
  metrics["integrator"] = ToString(rc.scenario.simulation.integrator);
  metrics["quadtune_version"] = Version();
  metrics.update(SimulationMetrics(result));
  report.cost = EvaluateCost(result, rc.cost);
  metrics.update(CostMetrics(report.cost));
  if (rc.auto_references.enabled)
    metrics["cost_references"] = CostReferencesJson(rc.auto_references);
  if (rc.sampling.samples > 0) metrics["scenario_set"] = ScenarioSetMetrics(rc);
  if (const auto* roac = std::get_if<RoacSpec>(&rc.controller))
    metrics.update(RoacMetrics(rc, *roac, result, stats));
  if (const auto* gac = std::get_if<GacSpec>(&rc.controller))
    metrics.update(GacMetrics(rc, *gac, result, stats));
  report.scenario_name = rc.scenario.name;
  report.controller = ControllerTypeName(rc.controller);
  report.resolved_yaml = config::EmitYaml(rc.resolved);
  return report;
}

}  // namespace quadtune::jobs
