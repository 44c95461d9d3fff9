// quadtune sweep: every point of a sweep config (config/sweep_spec.h: a base
// tuning config and axes of values for any config key) is one tuning run.
// Writes DIR/table.{csv,md,json} (a row per point, then aggregates over the
// seed axis) and DIR/points/NNN/ with each run's own files.
//
// RunSweep is the command: flags, the folder (reading back the points an
// earlier run finished, writing each point as it finishes), progress and
// the terminal. The sweep itself is jobs::RunSweepPoints (jobs/sweep.h),
// whose typed SweepReport cli/io/sweep_report.h writes and prints.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace quadtune::cli {

struct SweepArgs {
  std::string config;
  std::string out;
  std::string resume;                  // DIR of an earlier sweep to finish
  std::vector<std::string> overrides;  // applied to every point's config
  std::optional<int> threads;
  std::optional<int> lanes;  // SIMD lanes per batch of simulations (default: the widest; 1: scalar)
  bool force = false;
  bool quiet = false;
  // PSO's exact early stopping (--no-early-stop: off); results are the same.
  bool early_stop = true;
};
int RunSweep(const SweepArgs& args);

}  // namespace quadtune::cli
