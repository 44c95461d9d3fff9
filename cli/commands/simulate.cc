#include "cli/commands/simulate.h"

#include <algorithm>
#include <iostream>
#include <thread>

#include "cli/io/controller_metrics.h"
#include "cli/io/metrics_json.h"
#include "cli/io/numbers.h"
#include "cli/io/output.h"
#include "cli/version.h"
#include "quadtune/config/controller_configs.h"
#include "quadtune/config/run_config.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune::cli {
namespace {

// The cost over the whole scenario set (nominal + sampled variants).
nlohmann::ordered_json ScenarioSetMetrics(const config::RunConfig& rc) {
  const CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  optim::ThreadPool pool(optim::DefaultThreadCount());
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
  metrics["quadtune_version"] = kVersion;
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

void WriteSimulationFiles(const std::filesystem::path& dir, const SimulationReport& report) {
  WriteFileAtomic(dir / "config.resolved.yaml", report.resolved_yaml);
  WriteFileAtomic(dir / "trajectory.csv", TrajectoryCsv(report.result.trajectory));
  WriteFileAtomic(dir / "metrics.json",
                  report.metrics.dump(2) + "\n");  // last: the folder is complete
}

void PrintSimulationSummary(const SimulationReport& report, std::ostream& os) {
  const SimulationResult& result = report.result;
  const CostBreakdown& cost = report.cost;
  os << "simulated '" << report.scenario_name << "' with " << report.controller << ": "
     << result.steps << " steps to t = " << result.final_time << " s in "
     << result.wall_time_s * 1e3 << " ms"
     << (result.diverged ? " (DIVERGED: " + result.divergence_reason + ")" : "") << "\n";
  os << "  J = " << Significant(cost.J) << " (" << ToString(cost.kind) << " cost: SIVCL "
     << Significant(cost.SIVCL) << ", SST " << Significant(cost.SST) << ", SLRS "
     << Significant(cost.SLRS) << ")\n";
  for (size_t k = 0; k < result.output_names.size(); ++k) {
    const auto& t = result.responses[k];
    os << "  " << result.output_names[k] << ": settling "
       << (t.settling().settled() ? Significant(t.settling().settling_time()) + " s" : "never")
       << ", overshoot " << Significant(t.overshoot_percent()) << " %\n";
  }
}

int RunSimulate(const SimulateArgs& args) {
  const config::RunConfig rc = config::LoadRunConfig(args.config, args.overrides);
  // --out is checked before the work and made after it, so that neither an
  // unusable folder nor a refusal found while simulating costs a run or
  // leaves a folder behind.
  const std::vector<std::filesystem::path> files = {"config.resolved.yaml", "trajectory.csv",
                                                    "metrics.json"};
  CheckOutputDir(ResolveOutputDir(args.out, "simulate"), args.force, files);
  const SimulationReport report = RunSimulation(rc);
  const OutputDir out = PrepareOutputDir(args.out, args.force, "simulate", files);
  const std::filesystem::path& dir = out.path;
  // A used folder (--force) keeps no earlier metrics.json: written last, it
  // marks this run's complete folder.
  std::filesystem::remove(dir / "metrics.json");
  WriteSimulationFiles(dir, report);
  PrintSimulationSummary(report, std::cout);
  std::cout << "results in " << dir.string() << "/\n";
  return 0;
}

}  // namespace quadtune::cli
