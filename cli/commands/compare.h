// quadtune compare: two comparisons on one cost, read from a compare config
// (config/compare_spec.h: optimizers: or controllers:).
//
// Optimisers (thesis Fig. 4.6, and Moré and Wild's data profiles): writes
// compare.csv / compare.md (per optimiser: median, min, max best J with a
// bootstrap 95 % confidence interval of the median, evaluations to reach the
// target, wall time, constraint margin), data_profile.csv, convergence.csv
// and runs/<optimizer>-seed<k>/ with each run's files.
//
// Controllers (thesis Table 4.4): writes controllers.csv (block
// tuned/published, controller, seed, settling time and overshoot of the
// attitude and the altitude measured on the trajectory, J, SIVCL, SST, SLRS,
// run time per simulation, gains, at_bound), controllers.md (tuned: median
// [min, max] over the seeds; published: the configs' own gains), overlay.csv /
// overlay_published.csv (z and the attitude error angle against time per
// controller, at the best seed's tuned gains / the configs' gains) and
// runs/<name>-seed<k>/.
//
// RunCompare is the command: flags, the folder (and each run's folder as it
// finishes), progress and the terminal. The comparison itself is
// jobs::RunComparison (jobs/compare.h), whose typed CompareReport
// cli/io/compare_report.h writes and prints.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace quadtune::cli {

struct CompareArgs {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  std::optional<int> threads;
  std::optional<int> lanes;  // SIMD lanes per batch of simulations (default: the widest; 1: scalar)
  bool force = false;
  bool quiet = false;
  // PSO's exact early stopping (--no-early-stop: off); results are the same.
  bool early_stop = true;
};
int RunCompare(const CompareArgs& args);

}  // namespace quadtune::cli
