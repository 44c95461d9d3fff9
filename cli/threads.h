// A thread count asked for outside a config (evaluate's --threads, the Python
// module's threads=), read by the rule of tuning.threads
// (optim::ResolveThreadCount: 0 = every hardware thread, a negative count
// refused) and the same cap, the config's limits.max_threads.
#pragma once

#include <stdexcept>
#include <string>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/optim/parallel_for.h"

namespace quadtune::cli {

// `label` names the input in the message ("--threads -1: must be >= 0 ...").
// Throws ConfigError.
inline int ResolveThreads(const std::string& label, long requested,
                          const config::WorkloadLimits& limits) {
  // Above the cap: the config's own wording, which says how to raise it.
  if (requested > limits.max_threads)
    throw config::ConfigError(label + ": " +
                              config::RaiseLimitHint("max_threads", limits.max_threads));
  try {
    return optim::ResolveThreadCount(requested, limits.max_threads);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(label + ": " + e.what());
  }
}

}  // namespace quadtune::cli
