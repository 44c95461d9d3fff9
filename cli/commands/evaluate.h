// quadtune evaluate: robustness of tuned gains (cli/commands/evaluate.cc).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "config/run_config.h"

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

struct EvaluateOutcome {
  nlohmann::ordered_json json;  // evaluate.json
  std::string csv;              // evaluate.csv: a row per sample and mode
  bool default_distributions = false;
};

// Sets the best.gains of a tune result.json at `path` on `spec`. Throws
// ConfigError "LABEL 'PATH': FIELD ..." naming the missing or mistyped field.
void ApplyGainsFile(const std::string& path, ControllerSpec* spec,
                    const std::string& label = "--gains");

// When the config's scenarios: section samples nothing, a default set is
// used: mass and inertia x U(0.8, 1.2), disturbance phase U(-pi, pi),
// initial angles +- U(5 deg); the output says so.
EvaluateOutcome EvaluateGains(const config::RunConfig& rc, const EvaluateArgs& args);
int RunEvaluate(const EvaluateArgs& args);

}  // namespace quadtune::cli
