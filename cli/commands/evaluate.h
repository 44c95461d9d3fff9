// quadtune evaluate: robustness of tuned gains (cli/commands/evaluate.cc).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"

namespace quadtune::cli {

struct EvaluateArgs {
  std::string config;
  std::string gains;  // a tune result.json (empty: the config's own gains)
  int samples = 20;
  std::optional<uint64_t> seed;  // default: the config's scenarios.seed + 1000003 (held out)
  double cvar_level = 0.8;
  std::string out;
  std::vector<std::string> overrides;
  std::optional<int> threads;
  bool force = false;
};

// One control mode's costs on the held-out scenarios.
struct EvaluateModeReport {
  std::string mode;  // "continuous" or "sampled"
  double mean_J = 0.0, worst_J = 0.0, cvar_J = 0.0;
  int diverged = 0;
  double control_rate_hz = 0.0;  // the sampled mode's controller rate
  std::vector<double> costs;     // J per sample, in sample order
  std::vector<bool> sample_diverged;
};

// What `evaluate` measured, typed: written as evaluate.json and evaluate.csv
// by cli/io/evaluate_report.h, returned as a dict by quadtune.evaluate.
struct EvaluateReport {
  std::string config_source;
  std::string gains_from;  // the --gains file ("" for the config's own gains)
  int samples = 0;
  uint64_t seed = 0;
  CostKind cost_kind = CostKind::kThesis;
  bool default_distributions = false;
  double cvar_level = 0.8;
  std::vector<EvaluateModeReport> modes;  // continuous, then sampled
};

// Sets the best.gains of a tune result.json at `path` on `spec`. Throws
// ConfigError "LABEL 'PATH': FIELD ..." naming the missing or mistyped field.
void ApplyGainsFile(const std::string& path, ControllerSpec* spec,
                    const std::string& label = "--gains");

// The checks of args against rc that evaluate makes before any work
// (--samples, --cvar-level, --threads and the workload caps, the gains file).
// Throws ConfigError.
void ValidateEvaluate(const config::RunConfig& rc, const EvaluateArgs& args);

// When the config's scenarios: section samples nothing, a default set is
// used: mass and inertia x U(0.8, 1.2), disturbance phase U(-pi, pi),
// initial angles +- U(5 deg); the output says so. Validates first.
EvaluateReport EvaluateGains(const config::RunConfig& rc, const EvaluateArgs& args);
int RunEvaluate(const EvaluateArgs& args);

}  // namespace quadtune::cli
