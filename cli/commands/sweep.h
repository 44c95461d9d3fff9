// quadtune sweep: every point of a sweep config (config/sweep_spec.h: a base
// tuning config and axes of values for any config key) is one tuning run.
// Writes DIR/table.{csv,md,json} (a row per point, then aggregates over the
// seed axis) and DIR/points/NNN/ with each run's own files.
//
// RunSweep is the command; RunSweepPoints the sweep itself, which returns a
// typed SweepReport that cli/io/sweep_report.h writes and prints.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/mpi/context.h"
#include "quadtune/config/sweep_spec.h"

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

// One finished point of a sweep, as its result.json records it: a point
// finished by an earlier run of the sweep (--resume) is read back from its
// file, so every point is reported from the same record.
struct SweepPointReport {
  int point = 0;                  // the point's index in the sweep
  std::vector<std::string> axes;  // its value on each axis, as the config writes it
  std::string optimizer;
  uint64_t seed = 0;
  // The best gains, in the tuning's order; NaN where there is none.
  std::vector<std::pair<std::string, double>> gains;
  // result.json's best.at_bound, gain by gain: "lower", "upper" or "" (not
  // at a bound); nullopt when the file has no such block.
  std::optional<std::vector<std::pair<std::string, std::string>>> at_bound;
  // The best cost and its terms; NaN where there is none (no feasible point).
  double J = NAN, SIVCL = NAN, SST = NAN, SLRS = NAN;
  int64_t evaluations = 0;
  double wall_time_s = 0.0;
  std::string status;
};

// The spread of one quantity over a group's runs (the finite values only).
struct SweepStatistics {
  double median = 0.0, min = 0.0, max = 0.0;
  double std = 0.0;  // sample standard deviation; 0 for one run
};

// The runs that differ only in their seed: `group` names the point's value
// on every other axis, then its optimiser, " / " between them.
struct SweepAggregate {
  std::string group;
  size_t runs = 0;
  // J, then each gain of SweepReport::gains; nullopt where no run of the
  // group has a finite value.
  std::vector<std::pair<std::string, std::optional<SweepStatistics>>> quantities;
};

// What a sweep produced, typed: the finished points in index order and the
// aggregates over the seed axis. cli/io/sweep_report.h writes table.csv,
// table.md and table.json and the terminal summary from it.
struct SweepReport {
  std::string source;                    // the sweep file
  std::string base;                      // its base config
  std::vector<std::string> axis_labels;  // one per axis, the tables' column names
  std::vector<std::string> gains;        // every gain of any point, in first-seen order
  std::vector<SweepPointReport> points;  // finished points only
  std::vector<SweepAggregate> aggregates;
  size_t num_points = 0;     // points in the sweep, finished or not
  bool interrupted = false;  // a signal stopped the sweep before every point ran
};

// A point's row from its result.json (a tune folder's, cli/io/tune_report.h).
SweepPointReport SweepPointFromResult(const config::SweepSpec& sweep, size_t index,
                                      const nlohmann::ordered_json& result);

// The report of `points` (finished, in index order): the gain names and the
// aggregates over the seed axis (the axis whose key is tuning.seed).
SweepReport MakeSweepReport(const config::SweepSpec& sweep, std::vector<SweepPointReport> points);

// Runs every point of `sweep` that `dir` does not hold finished (its
// points/NNN/result.json), writing each point's files there as it finishes,
// and returns the report of all finished points. Under mpirun (`mpi`) rank 0
// hands out the points and writes; the other ranks run points and return an
// empty report. Throws ConfigError for a refusal only a run could find.
SweepReport RunSweepPoints(const config::SweepSpec& sweep, const SweepArgs& args,
                           const std::filesystem::path& dir, const MpiContext& mpi);

}  // namespace quadtune::cli
