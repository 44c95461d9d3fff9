// quadtune evaluate: tuned gains on held-out scenarios; the evaluation
// itself is jobs::EvaluateGains (jobs/evaluate.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/jobs/evaluate.h"

namespace quadtune::cli {

struct EvaluateArgs {
  std::string config;
  std::string gains;  // a tune result.json (empty: the config's own gains)
  int samples = 20;
  std::optional<uint64_t> seed;  // default: the config's scenarios.seed + 1000003 (held out)
  double cvar_level = 0.8;
  double gain_tolerance = 0.0;
  std::string out;
  std::vector<std::string> overrides;
  std::optional<int> threads;
  bool force = false;
};

// The flags' options of the evaluation job (named by their flags in messages).
jobs::EvaluateOptions EvaluateOptionsFor(const EvaluateArgs& args);

int RunEvaluate(const EvaluateArgs& args);

}  // namespace quadtune::cli
