// How the cost of a tuning grows (`quadtune bench --scaling`): one small
// PSO tuning, re-run in a fresh child process per point while one factor at
// a time moves away from a base point (horizon, swarm size at a fixed
// number of generations, scenarios per candidate, threads). Each point
// records the wall time, the CPU time, the simulated steps and the child's
// own peak RSS; each factor gets the log-log exponent of each
// (bench/loglog_fit.h).
// Nothing here writes a file.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/loglog_fit.h"
#include "quadtune/config/run_config.h"

namespace quadtune::bench {

struct ScalingOptions {
  std::vector<double> horizons_s = {5.0, 10.0, 20.0, 40.0};  // factor "horizon"
  std::vector<int> swarm_sizes = {10, 20, 40, 80, 120};      // factor "swarm_size"
  std::vector<int> scenario_counts = {1, 4, 16, 64};         // factor "scenarios"
  std::vector<int> thread_counts = {1, 2};                   // factor "threads"
  // The base point: every factor but the one that varies stays here.
  double base_horizon_s = 10.0;
  int base_swarm_size = 30;
  int base_scenarios = 1;
  int base_threads = 2;
  // PSO generations of every point: the budget is swarm size x this, so
  // that the swarm factor changes the evaluations and nothing else.
  int generations = 10;
  // Fresh children per point; the fastest is kept (the machine may be
  // shared, and interference only ever adds time).
  int repetitions = 2;
  int lanes = 1;  // SIMD lanes of the cost evaluation

  // Throws std::invalid_argument naming the field, as
  // "Invalid ScalingOptions::generations = 0: must be > 0".
  void Validate() const;
};

struct ScalingPoint {
  std::string factor;  // horizon, swarm_size, scenarios, threads
  double value = 0.0;  // of that factor
  double horizon_s = 0.0;
  int swarm_size = 0, scenarios = 0, threads = 0;
  long evaluations = 0;
  // evaluations x scenarios x horizon / time step: the steps a run takes
  // when no candidate diverges (a diverged simulation stops sooner).
  double steps = 0.0;
  double wall_s = 0.0;  // the optimiser's wall time, fastest repetition
  // The child's CPU time (user + system, every thread), least repetition:
  // what the work costs whatever else the machine runs, where wall time
  // also holds the waits for a busy core.
  double cpu_s = 0.0;
  double peak_rss_mib = 0.0;  // the child's own peak RSS, largest repetition
  double best_J = 0.0;
};

struct ScalingFit {
  std::string factor;
  LogLogFit time;    // wall_s against the factor's value
  LogLogFit cpu;     // cpu_s against the factor's value
  LogLogFit memory;  // peak_rss_mib against the factor's value
};

struct ScalingStudy {
  std::vector<ScalingPoint> points;  // factor by factor, in the options' order
  std::vector<ScalingFit> fits;      // one per factor with two or more points
  // The peak RSS of a child that does nothing: what every point inherits
  // from this process by fork.
  double fork_rss_mib = 0.0;
};

// Measures `rc` (a PSO tuning config; its own budget, swarm and threads are
// replaced by the options'). `progress`, if set, sees each point as it is
// measured. Throws std::invalid_argument for invalid options and
// std::runtime_error when a child fails.
ScalingStudy MeasureScaling(const config::RunConfig& rc, const ScalingOptions& options,
                            const std::function<void(const ScalingPoint&)>& progress = {});

}  // namespace quadtune::bench
