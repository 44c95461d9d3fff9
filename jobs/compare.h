// The compare job: two comparisons on one cost, read from a compare config
// (config/compare_spec.h: optimizers: or controllers:).
//
// Optimisers (thesis Fig. 4.6, and Moré and Wild's data profiles): per
// optimiser, the median, min and max best J over the seeds with a bootstrap
// 95 % confidence interval of the median, evaluations to reach the target,
// wall time and constraint margin; the share of runs at the target and the
// median best J against evaluations.
//
// Controllers (thesis Table 4.4): each controller tuned per seed (when the
// config asks) and at its config's own gains, measured on the trajectory
// (settling time and overshoot of the attitude and the altitude, J, SIVCL,
// SST, SLRS, run time per simulation), and the trajectories side by side.
//
// RunComparison returns a typed CompareReport; the caller makes the folder
// (CompareOptions::prepare) and writes each tuning's run folder as it
// finishes (write_run), so that an interrupted comparison keeps its runs.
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
#include "quadtune/jobs/tune.h"
#include "quadtune/jobs/tuning_progress.h"

namespace quadtune::jobs {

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

// threads, lanes, early stopping, the interrupt (the running tuning stops,
// status "interrupted", no further one starts, and the report holds what
// was done) and each tuning's progress: ManyTuningsOptions.
struct CompareOptions : ManyTuningsOptions {
  // Optional: a tuning starts, of the optimiser (or the controller) `name`
  // with `seed`.
  std::function<void(const std::string& name, double seed)> on_run_started;
  // Makes the output folder and returns it. Called once every run's config
  // has been loaded and checked, so that a refusal leaves nothing behind,
  // with every file the comparison will write there (CompareFileNames,
  // relative to the folder) for the checks before the work. Null: no
  // folder (write_run gets folders relative to the working folder).
  std::function<std::filesystem::path(const std::vector<std::filesystem::path>& files)> prepare;
  // A tuning finished: write its run folder (prepare's folder /
  // runs/NAME-seedN) now. An optimiser comparison's runs keep history.csv
  // and result.json, a controller comparison's gains.csv too.
  std::function<void(const std::filesystem::path& folder, const TuneReport& report)> write_run;
};

// The comparison's own files (either kind's) and, for each of `runs` (run
// folders, relative), a tuning's history.csv, gains.csv and result.json.
std::vector<std::filesystem::path> CompareFileNames(const std::vector<std::filesystem::path>& runs);

// Runs the comparison of `spec`: every run's config is loaded and checked,
// then options.prepare makes the output folder, then the runs run, each
// handed to options.write_run as it finishes. Throws ConfigError for a
// refusal (two runs that would share a folder, a tuning that cannot run).
CompareReport RunComparison(config::CompareSpec spec, const CompareOptions& options);

// Percentile bootstrap confidence interval of the median of `values`:
// `resamples` resamples drawn from `seed`, the (1 - level)/2 and (1 + level)/2
// quantiles of their medians.
std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& values, int resamples,
                                                  double level, unsigned long seed);

}  // namespace quadtune::jobs
