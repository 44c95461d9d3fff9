// Reading the tuning: section of a config.
//
//   tuning:
//     optimizer: pso            # pso | random | ipopt | nlopt:<ALG>
//     seed: 1                   # recorded in every result; never random
//     threads: 0                # 0: every hardware thread
//     max_evaluations: 3000
//     max_iterations: 0         # 0: no limit
//     target_cost: null         # stop once a feasible J <= target is found
//     cost_kind: auto           # auto | thesis | itae; auto: the smooth ITAE
//                               #   surrogate for local methods (ipopt, nlopt:LN_*),
//                               #   the thesis cost otherwise
//     gains:                    # what is searched, in the gains' own units
//       - {name: kp_attitude, lower: 1, upper: 100, scale: log, initial: 16}
//     requirements:             # constraints on the tuned loop (none by default):
//       - {metric: hover.min_damping, min: 0.3}   # a metrics.json key or hover.*;
//       - {metric: overshoot_pct.z, max: 5}       # exactly one of min, max
//     robust: {gain_tolerance, members, samples, sample, seed}
//                               # gain tolerance in the objective (off by
//                               #   default; problems/gain_tolerance.h)
//     pso: {swarm_size, velocity_rule, inertia_start, inertia_end, cognitive, social,
//           topology, ring_neighbours, max_velocity_fraction, boundary,
//           initialization, stall_iterations, stall_relative_tolerance}
//     cmaes: {population, initial_sigma, active, boundary, restarts, tol_fun,
//             tol_x, max_condition}
//     nlopt: {local_algorithm, starts, x_relative_tolerance, f_relative_tolerance,
//             initial_step_fraction, population}
//     ipopt: {starts, finite_difference_relative_step, tolerance, options: {name: value}}
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/problems/gain_tolerance.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::config {

// Workload caps (the `limits:` section of a run config; docs/troubleshooting.md).
// Each stops a typo (a time_step of 1e-9, a swarm of 1e9) from asking for
// hours or gigabytes; a config that really needs more raises the limit:
//
//   limits:
//     max_swarm_size: 10000                 # tuning.pso.swarm_size, tuning.cmaes.population
//     max_steps_per_simulation: 10000000    # simulation.horizon / time_step
//     max_recorded_rows: 1000000            # steps / simulation.record_every
//     max_threads: 1024                     # tuning.threads, every command's --threads
struct WorkloadLimits {
  long max_swarm_size = 10000;
  long max_steps_per_simulation = 10000000;
  long max_recorded_rows = 1000000;
  long max_threads = 1024;
};
// Reads the limits: section (absent: the defaults above).
WorkloadLimits ReadLimits(ConfigMap map);
// The end of a message for a value above a limit: how to raise it.
std::string RaiseLimitHint(const std::string& limit_key, long limit);

// The thread rule, the one place it lives: 0 means every hardware thread
// (optim::ResolveThreadCount), a negative count is refused, and a count
// above limits.max_threads is refused with the hint to raise it.
// tuning.threads reads it; so do counts asked for outside a config
// (evaluate's --threads, the Python module's threads=), named by `label`
// in the message ("--threads -1: must be >= 0 ..."). Throws ConfigError.
int ResolveThreads(const std::string& label, long requested, const WorkloadLimits& limits);

struct TuningConfig {
  optim::OptimizerOptions optimizer;  // seed, budgets, threads, per-method options
  std::string cost_kind = "auto";     // as written
  std::vector<TunedGain> gains;
  std::vector<Requirement> requirements;  // in the config's order
  GainTolerance robust;                   // tuning.robust (off: gain_tolerance 0)
  bool present = false;                   // the config has a tuning: section
};

// `spec` is the config's controller, for checking gain names; `metrics`
// gives what requirements may name (MetricCatalog::Probe of the config's
// scenario), called only when the config lists requirements. Without it a
// config with requirements is refused.
TuningConfig ReadTuning(ConfigMap map, const ControllerSpec& spec,
                        const WorkloadLimits& limits = {},
                        const std::function<MetricCatalog()>& metrics = {});

// The cost a run minimises: the config's choice, or for "auto" the thesis
// cost for population and global methods and the ITAE surrogate for local
// ones (the thesis cost jumps where settling times do).
CostKind ResolveCostKind(const std::string& cost_kind, const std::string& optimizer);

}  // namespace quadtune::config
