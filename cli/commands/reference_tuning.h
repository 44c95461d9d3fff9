// The reference tuning of `quadtune bench` (configs/roac_setpoint.yaml: 30
// particles x 100 generations, 10 s at 1 kHz), run the way `quadtune tune`
// runs it, timed: the wall time and the part of it spent evaluating costs.
// bench/pagmo_bench.cc runs the very same function beside pagmo2.
#pragma once

#include "config/run_config.h"

namespace quadtune::cli {

struct ReferenceTuningFigures {
  double wall_s = 0.0;        // the optimiser's wall time
  double evaluation_s = 0.0;  // of which inside batch cost evaluation
  double best_J = 0.0;
  long evaluations = 0;
  int threads = 0;
};

// Tunes `rc` with its own optimiser settings (threads 0: every core) on
// SIMD batches of `lanes`. Throws what Minimize throws.
ReferenceTuningFigures RunReferenceTuning(const config::RunConfig& rc, int lanes);

}  // namespace quadtune::cli
