// The progress of each tuning a job runs, for jobs that run many (sweep,
// compare): the caller shows it (the CLI draws a line per tuning), the job
// tells it when a tuning starts, advances and ends.
#pragma once

#include <cstdint>
#include <functional>

#include "quadtune/config/run_config.h"
#include "quadtune/jobs/tune.h"
#include "quadtune/jobs/tuning_setup.h"

namespace quadtune::jobs {

// Each callback may be empty. They run on the rank, and the thread, that
// runs the tuning.
struct TuningProgress {
  // Before the tuning runs: its setup (the budget is
  // setup.options().max_evaluations).
  std::function<void(const TuningSetup& setup)> begin;
  // After every generation (or batch): TuneOptions::on_progress.
  std::function<void(int64_t evaluations, double best_cost)> update;
  // When the tuning has returned (not when it threw).
  std::function<void()> end;
};

// The tuning of `rc` (a setup built from it and options.setup) with
// `progress` told of it; options.on_progress is replaced by progress.update.
TuneReport RunTuningWithProgress(const config::RunConfig& rc, TuneOptions options,
                                 const TuningProgress& progress);

}  // namespace quadtune::jobs
