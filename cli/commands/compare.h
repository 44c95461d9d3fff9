// quadtune compare: two comparisons on one cost.
//
// Optimisers (thesis Fig. 4.6, and Moré and Wild's data profiles):
//   compare:
//     base: roac_setpoint.yaml
//     optimizers: [pso, "nlopt:LN_COBYLA", "nlopt:GN_DIRECT_L", ipopt, random]
//     seeds: [1, 2, 3, 4, 5]
//     max_evaluations: 600        # the same budget for every optimiser
//     cost_kind: thesis           # one cost for all (default: the base's own)
//     target_relative: 0.01       # target J = best J any run found * (1 + this)
//     set: ["simulation.horizon=5"]
// writes compare.csv / compare.md (per optimiser: median, min, max best J
// with a bootstrap 95 % confidence interval of the median, evaluations to
// reach the target, wall time, constraint margin), data_profile.csv and
// runs/<optimizer>-seed<k>/ with each run's files.
//
// Controllers (thesis Table 4.4):
//   compare:
//     controllers:
//       - {name: ROAC, config: roac_setpoint.yaml}
//       - {name: GAC, config: gac_setpoint_tune.yaml, gains_from: path/result.json}
//     repetitions: 5              # simulations timed per controller
//     settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
//     set: ["simulation.horizon=10"]   # overrides for every controller
//     tune:                       # optional: tune each controller first
//       seeds: [1, 2, 3, 4, 5]    # the same seeds, budget, optimiser and
//       max_evaluations: 600      # cost kind for all (each config needs a
//       optimizer: pso            # tuning: section with its gains)
//       swarm_size: 20
//       cost_kind: thesis
// writes controllers.csv (block tuned/published, controller, seed, settling
// time and overshoot of the attitude and the altitude measured on the
// trajectory, J, SIVCL, SST, SLRS, run time per simulation, gains,
// at_bound), controllers.md (tuned: median [min, max] over the seeds;
// published: the configs' own gains), overlay.csv / overlay_published.csv
// (z and the attitude error angle against time per controller, at the best
// seed's tuned gains / the configs' gains) and runs/<name>-seed<k>/.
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
};
int RunCompare(const CompareArgs& args);

// Percentile bootstrap confidence interval of the median of `values`:
// `resamples` resamples drawn from `seed`, the (1 - level)/2 and (1 + level)/2
// quantiles of their medians.
std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& values, int resamples,
                                                  double level, unsigned long seed);

}  // namespace quadtune::cli
