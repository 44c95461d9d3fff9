#include "cli/commands/simulate.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "cli/io/output.h"
#include "quadtune/config/controller_configs.h"
#include "quadtune/config/run_config.h"
#include "quadtune/jobs/controller_metrics.h"
#include "quadtune/jobs/metrics_json.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/version.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/requirement.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune::cli {

void WriteSimulationFiles(const std::filesystem::path& dir, const jobs::SimulationReport& report) {
  WriteFileAtomic(dir / "config.resolved.yaml", report.resolved_yaml);
  WriteFileAtomic(dir / "trajectory.csv", TrajectoryCsv(report.result.trajectory));
  WriteFileAtomic(dir / "metrics.json",
                  report.metrics.dump(2) + "\n");  // last: the folder is complete
}

void PrintSimulationSummary(const jobs::SimulationReport& report, std::ostream& os) {
  const SimulationResult& result = report.result;
  const CostBreakdown& cost = report.cost;
  os << "simulated '" << report.scenario_name << "' with " << report.controller << ": "
     << result.steps << " steps to t = " << result.final_time << " s in "
     << result.wall_time_s * 1e3 << " ms"
     << (result.diverged ? " (DIVERGED: " + result.divergence_reason + ")" : "") << "\n";
  os << "  J = " << jobs::Significant(cost.J) << " (" << ToString(cost.kind) << " cost: SIVCL "
     << jobs::Significant(cost.SIVCL) << ", SST " << jobs::Significant(cost.SST) << ", SLRS "
     << jobs::Significant(cost.SLRS) << ")\n";
  for (size_t k = 0; k < result.output_names.size(); ++k) {
    const auto& t = result.responses[k];
    os << "  " << result.output_names[k] << ": settling "
       << (t.settling().settled() ? jobs::Significant(t.settling().settling_time()) + " s"
                                  : "never")
       << ", overshoot " << jobs::Significant(t.overshoot_percent()) << " %\n";
  }
}

void PrintHoverModes(const ModalSummary& modes, const std::string& mismatch, std::ostream& os) {
  os << "  closed loop at hover: slowest mode " << jobs::Significant(modes.slowest.real())
     << " (damping " << jobs::Significant(modes.slowest_damping) << "), min damping "
     << jobs::Significant(HoverMetrics(modes).Number("hover.min_damping").value_or(NAN)) << ", "
     << modes.unstable_modes << " unstable modes";
  if (!mismatch.empty()) os << " (not this run's loop: " << mismatch << ")";
  os << "\n";
}

int RunSimulate(const SimulateArgs& args) {
  const config::RunConfig rc = config::LoadRunConfig(args.config, args.overrides);
  // --out is checked before the work and made after it, so that neither an
  // unusable folder nor a refusal found while simulating costs a run or
  // leaves a folder behind.
  const std::vector<std::filesystem::path> files = {"config.resolved.yaml", "trajectory.csv",
                                                    "metrics.json"};
  CheckOutputDir(ResolveOutputDir(args.out, "simulate"), args.force, files);
  const jobs::SimulationReport report = jobs::RunSimulation(rc);
  const OutputDir out = PrepareOutputDir(args.out, args.force, "simulate", files);
  const std::filesystem::path& dir = out.path;
  // A used folder (--force) keeps no earlier metrics.json: written last, it
  // marks this run's complete folder.
  std::filesystem::remove(dir / "metrics.json");
  WriteSimulationFiles(dir, report);
  PrintSimulationSummary(report, std::cout);
  PrintHoverModes(HoverModes(rc.scenario, rc.controller), HoverModelMismatch(rc.scenario),
                  std::cout);
  std::cout << "results in " << dir.string() << "/\n";
  return 0;
}

}  // namespace quadtune::cli
