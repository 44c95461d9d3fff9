// A compare config (`quadtune compare`): either optimisers on one cost
// (thesis Fig. 4.6, and Moré and Wild's data profiles)
//
//   compare:
//     base: roac_setpoint.yaml     # relative to the compare file
//     optimizers: [pso, "nlopt:LN_COBYLA", "nlopt:GN_DIRECT_L", ipopt, random]
//     seeds: [1, 2, 3, 4, 5]
//     max_evaluations: 600         # the same budget for every optimiser
//     cost_kind: thesis            # one cost for all: thesis | itae
//     target_relative: 0.01        # target J = best J any run found * (1 + this)
//     set: ["simulation.horizon=5"]
//
// or controllers, each on its own config (thesis Table 4.4)
//
//   compare:
//     controllers:
//       - {name: ROAC, config: roac_setpoint.yaml}
//       - {name: GAC, config: gac_setpoint_tune.yaml, gains_from: path/result.json}
//     repetitions: 5               # simulations timed per controller
//     settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
//     set: ["simulation.horizon=10"]   # overrides for every controller
//     tune:                        # optional: tune each controller first
//       seeds: [1, 2, 3, 4, 5]     # the same seeds, budget, optimiser and
//       max_evaluations: 600       # cost kind for all (each config needs a
//       optimizer: pso             # tuning: section with its gains)
//       swarm_size: 20             # 0: each config's own
//       cost_kind: thesis
//
// Exactly one of optimizers: and controllers: is given. What compare writes
// is in cli/commands/compare.h.
#pragma once

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "quadtune/config/run_config.h"

namespace quadtune::config {

// compare: with optimizers:. Each run's config is the base with `set`, then
// its optimiser, seed, budget and cost kind (built by the command).
struct OptimizerComparison {
  std::string base;                             // path of the base tuning config
  std::vector<std::string> optimizers;          // as tuning.optimizer takes them; at least one
  std::vector<double> seeds = {1, 2, 3, 4, 5};  // each >= 0
  long max_evaluations = 600;                   // >= 1
  std::string cost_kind = "thesis";             // thesis | itae
  double target_relative = 0.01;                // >= 0
};

// The band of the settling times compare measures: relative * |step|, at
// least the floor (the thesis cost's band).
struct SettlingBand {
  double relative = 0.02;                   // > 0
  double floor_position = 0.01;             // m, >= 0
  double floor_angle = 0.5 * M_PI / 180.0;  // rad (floor_angle_deg in the config), >= 0
};

// compare.tune: the same tuning for every controller.
struct ComparisonTuning {
  bool present = false;                         // tune: given (else only the configs' gains)
  std::vector<double> seeds = {1, 2, 3, 4, 5};  // each >= 0; at least one when present
  long max_evaluations = 600;                   // >= 1
  std::string optimizer = "pso";
  std::string cost_kind = "thesis";  // thesis | itae
  long swarm_size = 0;               // 0: each config's own
};

// One entry of compare.controllers.
struct ComparedController {
  std::string name;        // required
  std::string config;      // its path (relative to the working folder)
  std::string gains_from;  // a tune result.json whose best gains replace the config's ("": none)
  // The config with compare's set: and --set applied. gains_from is not yet
  // applied: the command does it (it reads result.json).
  RunConfig rc;
};

// compare: with controllers:.
struct ControllerComparison {
  long repetitions = 5;  // in [1, 1000]
  SettlingBand settling;
  ComparisonTuning tune;
  std::vector<ComparedController> controllers;  // at least one
};

struct CompareSpec {
  std::string source;            // the compare file
  std::vector<std::string> set;  // compare's set:, then the command line's --set
  std::variant<OptimizerComparison, ControllerComparison> comparison;
};

// Reads the compare file at `path`; `overrides` (the command line's --set)
// follow the file's set:. Each controller's config is loaded (and must have a
// tuning: section with gains when tune: is given); a gains_from file must be
// readable. Throws ConfigError located at the compare file's key.
CompareSpec LoadCompareSpec(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace quadtune::config
