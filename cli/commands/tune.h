// quadtune tune: minimise a config's cost over its tuning gains. RunTune is
// the command: flags, the output folder, checkpoints and the terminal; the
// tuning itself is jobs::RunTuning (jobs/tune.h), shared with sweep and
// compare. Throws ConfigError for bad input (exit 2) and another exception
// for an internal failure (exit 1).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/jobs/tune.h"
#include "quadtune/optim/result.h"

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
  // Exact early stopping in PSO (optim::RunOptions::early_stop); false:
  // --no-early-stop. Results are the same either way.
  bool early_stop = true;
  // PSO writes DIR/checkpoint.json every K generations (0: never).
  int checkpoint_every = 0;
  // Continue the run in DIR from its checkpoint.json and config.resolved.yaml.
  std::string resume;
  // Not a flag: lets tests (and sweeps) stop a run early; true stops it.
  std::function<bool(const optim::Progress&)> stop;
  // Not a flag: a source of interrupts besides the process's signals (the
  // Python module polls Python's own SIGINT handling with it). True stops
  // the run as a signal would: status "interrupted", no robustness check.
  std::function<bool()> interrupt;
};
int RunTune(const TuneArgs& args);

// The flags' share of a tuning's options: lanes (named "--lanes" in
// messages), early stopping, and the interrupts (the process's signals and
// args.interrupt). The caller adds checkpoints and progress.
jobs::TuneOptions TuneOptionsFor(const TuneArgs& args);

// The tuning of `rc` with the flags' options (TuneOptionsFor) and its
// progress line unless args.quiet, without a folder: for tests that tune
// in-process.
jobs::TuneReport RunTuningCommand(const config::RunConfig& rc, const TuneArgs& args);

// The config the flags ask for: the config file (or the resolved config of
// --resume) with --set, then --optimizer, --seed, --threads and --max-evals
// as overrides, in that order.
std::vector<std::string> TuneOverrides(const TuneArgs& args);

}  // namespace quadtune::cli
