// The progress of each tuning a job runs, for jobs that run many (sweep,
// compare): the caller shows it (the CLI draws a line per tuning), the job
// tells it when a tuning starts, advances and ends.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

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

// What a job that runs many tunings (sweep, compare) gives each of them.
struct ManyTuningsOptions {
  // tuning.threads of every tuning; unset: each config's own.
  std::optional<int> threads;
  // SIMD lanes per batch of simulations (unset: the widest the build
  // supports), named `lanes_label` in messages. Results do not depend on it.
  std::optional<int> lanes;
  std::string lanes_label = "lanes";
  // PSO's exact early stopping (TuneOptions::early_stop); results are the
  // same either way.
  bool early_stop = true;
  // True stops the job as an interrupt (each job says what it keeps).
  std::function<bool()> interrupt;
  // Each tuning's progress.
  TuningProgress progress;

  // One tuning's TuneOptions: lanes, early stopping and the interrupt.
  TuneOptions EachTuning() const;
};

// The tuning of `rc` (a setup built from it and options.setup) with
// `progress` told of it; options.on_progress is replaced by progress.update.
TuneReport RunTuningWithProgress(const config::RunConfig& rc, TuneOptions options,
                                 const TuningProgress& progress);

}  // namespace quadtune::jobs
