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
// RunCompare is the command; RunComparison the comparison itself, which
// returns a typed CompareReport that cli/io/compare_report.h writes and
// prints.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "quadtune/config/compare_spec.h"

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

// One tuning run of an optimiser comparison.
struct OptimizerRun {
  std::string optimizer;
  uint64_t seed = 0;
  double best = NAN;  // the best J; NaN when the run found no feasible point
  double wall_time_s = 0.0;
  double margin = NAN;  // smallest constraint margin at the best (NaN without constraints)
  bool feasible = false;
  std::vector<std::pair<long, double>> history;  // (evaluations, best J so far)
  std::vector<std::string> at_bound;             // "gain=side" for each gain at a bound of its box
};

// One optimiser's line of compare.csv and compare.md, over its runs.
struct OptimizerSummary {
  std::string optimizer;
  int runs = 0;
  // Over the runs' finite best J: median with its bootstrap 95 % interval,
  // min, max (NaN for none).
  double median_J = NAN, ci_low = NAN, ci_high = NAN, min_J = NAN, max_J = NAN;
  int reached_target = 0;                // runs whose history reaches the target
  double median_evals_to_target = NAN;   // over those runs
  double median_wall_time_s = NAN;       // over every run
  double min_constraint_margin = NAN;    // NaN without constraints
  int runs_at_bound = 0;                 // runs with a gain at a bound
  std::vector<std::string> bound_gains;  // the distinct "gain=side" of those runs
};

// What an optimiser comparison produced, typed.
struct OptimizerComparisonReport {
  std::string source;  // the compare file
  long budget = 0;     // evaluations per run
  size_t seeds = 0;    // runs per optimiser
  std::string cost_kind;
  double target_relative = 0.0;
  double best_J = INFINITY;  // the best J of any run
  double target_J = NAN;     // best_J + target_relative * |best_J|
  std::vector<std::string> optimizers;
  std::vector<OptimizerRun> runs;           // optimiser by optimiser, seed by seed
  std::vector<OptimizerSummary> summaries;  // one per optimiser, in their order
  // data_profile.csv and convergence.csv: at each of `evaluations`, per
  // optimiser, the share of its runs that reached the target and the median
  // over its runs of the best J so far (NaN: no run has one).
  std::vector<long> evaluations;
  std::vector<std::vector<double>> reached_share, median_best_J;  // [step][optimizer]
};

// Settling and overshoot measured at every simulation step in the same way
// for every controller, the controller's own cost, and the run time of one
// simulation.
struct ControllerMeasurement {
  double att_settle = NAN, att_over = NAN, alt_settle = NAN, alt_over = NAN;  // s, %
  double J = NAN, SIVCL = NAN, SST = NAN, SLRS = NAN;
  double run_ms = NAN;  // median wall time of one simulation
  bool diverged = false;
};

// The compared controllers' trajectories side by side (thesis Fig. 4.18):
// z and the attitude error angle (deg) per controller against time, at the
// config's recording interval.
struct ControllerOverlay {
  std::vector<double> t;  // the longest trajectory's times
  // Per controller, per row; shorter where its trajectory is shorter (or has
  // no such column: empty).
  std::vector<std::vector<double>> z, attitude_error_deg;
};

// One seed's tuning of a compared controller, measured at its best gains.
struct TunedControllerRun {
  long seed = 0;
  ControllerMeasurement measured;
  double best_J = NAN;                                // the tuning's best J
  std::vector<std::pair<std::string, double>> gains;  // the best gains
  // Gain by gain: "lower", "upper" or "" (not at a bound).
  std::vector<std::pair<std::string, std::string>> at_bound;
};

struct TunedController {
  std::string name;
  std::vector<TunedControllerRun> runs;  // seed by seed (fewer when interrupted)
  size_t best_run = 0;                   // the run with the lowest best_J
};

// A compared controller at its config's own gains.
struct PublishedController {
  std::string name;
  ControllerMeasurement measured;
  std::vector<std::pair<std::string, double>> gains;
};

// What a controller comparison produced, typed.
struct ControllerComparisonReport {
  std::string source;  // the compare file
  long repetitions = 0;
  config::SettlingBand settling;
  config::ComparisonTuning tune;       // tune.present: the controllers were tuned
  std::vector<TunedController> tuned;  // one per controller tuned at least once
  std::vector<PublishedController> published;
  std::vector<std::string> names;  // every compared controller, in the config's order
  // overlay.csv, at the best seed's tuned gains (only when every controller
  // was tuned), and overlay_published.csv, at the configs' gains.
  std::optional<ControllerOverlay> tuned_overlay;
  ControllerOverlay published_overlay;
};

using CompareReport = std::variant<OptimizerComparisonReport, ControllerComparisonReport>;

// Runs the comparison of `spec`: every run's config is loaded and checked,
// then `prepare` makes the output folder (so that a refusal leaves nothing
// behind), given every file the comparison will write there (relative
// paths, for the checks before the work), then the runs run, each writing
// its folder under runs/ as it finishes. An interrupt stops it between runs
// with what was done.
CompareReport RunComparison(
    config::CompareSpec spec, const CompareArgs& args,
    const std::function<std::filesystem::path(const std::vector<std::filesystem::path>&)>& prepare);

// Percentile bootstrap confidence interval of the median of `values`:
// `resamples` resamples drawn from `seed`, the (1 - level)/2 and (1 + level)/2
// quantiles of their medians.
std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& values, int resamples,
                                                  double level, unsigned long seed);

}  // namespace quadtune::cli
