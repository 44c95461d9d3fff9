// quadtune tune: minimise a config's cost over its tuning gains. RunTune is
// the command; RunTuning the tuning itself, shared with sweep and compare.
// Both throw ConfigError for bad input (exit 2) and another exception for an
// internal failure (exit 1).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "optim/pso.h"
#include "optim/result.h"

namespace quadtune::cli {

struct TuneArgs {
  std::string config;  // empty with `resume` set
  std::string out;
  std::vector<std::string> overrides;
  std::string optimizer;
  std::optional<uint64_t> seed;
  std::optional<int> threads;
  std::optional<long> max_evals;
  // SIMD lanes per batch of simulations (1: the scalar path; unset: the
  // widest the build supports). Results do not depend on it.
  std::optional<int> lanes;
  bool force = false;
  bool quiet = false;
  // PSO writes DIR/checkpoint.json every K generations (0: never).
  int checkpoint_every = 0;
  // Continue the run in DIR from its checkpoint.json and config.resolved.yaml.
  std::string resume;
  // Not a flag: lets tests (and sweeps) stop a run early; true stops it.
  std::function<bool(const optim::Progress&)> stop;
};
int RunTune(const TuneArgs& args);

// Every check a tuning makes before it evaluates anything, so that a command
// can run them all before it creates its output folder: the tuning: section,
// --lanes, the optimiser's options against the problem (budget >= one
// generation, the start inside the bounds, ...), ROAC's projection bounds
// around every sampled plant and, given `resume_from`, the checkpoint
// (ValidatePsoState), named `checkpoint_file` in messages. Throws ConfigError.
void ValidateTuning(const config::RunConfig& rc, const TuneArgs& args,
                    const optim::PsoState* resume_from = nullptr,
                    const std::string& checkpoint_file = "checkpoint.json");

// What a tuning run produced (the files' contents), for tune, sweep, compare.
struct TuneOutcome {
  optim::Result result;
  Eigen::VectorXd best_natural, initial_natural;
  double initial_cost = 0.0;
  nlohmann::ordered_json json;  // result.json
  std::string history_csv, gains_csv, gains_md, resolved_yaml;
  bool interrupted = false;
};
// `checkpoint_path` (may be empty) receives PSO checkpoints; `resume_from`
// continues a run. outcome.interrupted is set when a signal stopped it.
TuneOutcome RunTuning(const config::RunConfig& rc, const TuneArgs& args,
                      const std::filesystem::path& checkpoint_path = {},
                      const std::optional<optim::PsoState>& resume_from = std::nullopt);

}  // namespace quadtune::cli
