// The sweep job: every point of a sweep config (config/sweep_spec.h: a base
// tuning config and axes of values for any config key) is one tuning run.
// RunSweepPoints runs the points (over ranks, through the work queue) and
// returns a typed SweepReport: a row per finished point, then the aggregates
// over the seed axis. The caller owns the folder: it reads back the points
// an earlier run finished, and writes each point's files as it finishes
// (SweepOptions::render_point, write_point), so that an interrupted sweep
// keeps its points.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quadtune/config/sweep_spec.h"
#include "quadtune/jobs/ranks.h"
#include "quadtune/jobs/tune.h"
#include "quadtune/jobs/tuning_progress.h"

namespace quadtune::jobs {

// One finished point of a sweep, as its result.json records it: a point
// finished by an earlier run of the sweep (resumed) is read back from its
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
// aggregates over the seed axis. The CLI writes table.csv, table.md and
// table.json and the terminal summary from it (cli/io/sweep_report.h).
struct SweepReport {
  std::string source;                    // the sweep file
  std::string base;                      // its base config
  std::vector<std::string> axis_labels;  // one per axis, the tables' column names
  std::vector<std::string> gains;        // every gain of any point, in first-seen order
  std::vector<SweepPointReport> points;  // finished points only
  std::vector<SweepAggregate> aggregates;
  size_t num_points = 0;     // points in the sweep, finished or not
  bool interrupted = false;  // SweepOptions::interrupt stopped the sweep before every point ran
};

// A finished point's files as the caller renders them (for a tune folder:
// history.csv, gains.csv, config.resolved.yaml, result.json), name and
// contents, in the order to write them. They travel from the rank that ran
// the point to rank 0, which writes them.
using SweepPointFiles = std::vector<std::pair<std::string, std::string>>;

// threads (of every point, config::LoadSweepPoint), lanes, early stopping,
// the interrupt (the running tunings stop, status "interrupted", and no
// further point is handed out) and each tuning's progress, on the rank that
// runs it: ManyTuningsOptions.
struct SweepOptions : ManyTuningsOptions {
  // Rank 0: result.json of the points an earlier run of the sweep finished,
  // by point index; null (or past the end) where there is none. A point
  // whose status is "interrupted" runs again.
  std::vector<nlohmann::ordered_json> finished;
  // Rank 0, optional: point `index` is handed to rank `rank` (with one
  // rank, it runs next).
  std::function<void(size_t index, int rank)> on_point_started;
  // On the rank that ran point `index`: its files (empty when null).
  std::function<SweepPointFiles(size_t index, const TuneReport& report)> render_point;
  // Rank 0: point `index` finished; write its files (render_point's) now,
  // so that an interrupted sweep keeps it.
  std::function<void(size_t index, const SweepPointFiles& files)> write_point;
};

// A point's row from its result.json (jobs/tune_result.h).
SweepPointReport SweepPointFromResult(const config::SweepSpec& sweep, size_t index,
                                      const nlohmann::ordered_json& result);

// The report of `points` (finished, in index order): the gain names and the
// aggregates over the seed axis (the axis whose key is tuning.seed).
SweepReport MakeSweepReport(const config::SweepSpec& sweep, std::vector<SweepPointReport> points);

// Every point's tuning checks (budget, lanes, ...), made before anything
// runs or is written: a refusal of point 7 must not leave six points behind.
// Throws ConfigError "sweep point N: ...".
void CheckSweep(const config::SweepSpec& sweep, const SweepOptions& options);

// Runs every point of `sweep` that options.finished does not hold finished,
// handing each finished point to options.write_point, and returns the
// report of all finished points. Over several `ranks` rank 0 hands out the
// points and writes; the other ranks run points and return an empty report.
// Throws ConfigError for a refusal only a run could find.
SweepReport RunSweepPoints(const config::SweepSpec& sweep, const SweepOptions& options,
                           const Ranks& ranks = SingleRank());

}  // namespace quadtune::jobs
