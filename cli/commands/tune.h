// quadtune tune: minimise a config's cost over its tuning gains. RunTune is
// the command; RunTuning the tuning itself, shared with sweep and compare.
// Both throw ConfigError for bad input (exit 2) and another exception for an
// internal failure (exit 1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/mpi/context.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/linearize.h"
#include "quadtune/core/scenario_set.h"
#include "quadtune/optim/pso.h"
#include "quadtune/optim/result.h"
#include "quadtune/problems/tuning_problem.h"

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

// Every check a tuning makes before it evaluates anything, so that a command
// can run them all before it creates its output folder: the tuning: section,
// --lanes, the optimiser's options against the problem (budget >= one
// generation, the start inside the bounds, ...), ROAC's projection bounds
// around every sampled plant and, given `resume_from`, the checkpoint
// (ValidatePsoState), named `checkpoint_file` in messages. Throws ConfigError.
void ValidateTuning(const config::RunConfig& rc, const TuneArgs& args,
                    const optim::PsoState* resume_from = nullptr,
                    const std::string& checkpoint_file = "checkpoint.json");

// One tuned gain's line of the report: its definition (name, box, scale),
// its value at the start, the best, and the robust best (robustness.h), and
// whether the best presses on a bound ("lower", "upper" or "").
struct TunedGainReport {
  TunedGain gain;
  double initial = 0.0, best = 0.0, robust = 0.0;
  std::string at_bound;
};

// A gain constraint at the best (GAC's Lyapunov bound c): margin = limit -
// value, >= 0 when it holds.
// A constraint at the best point: a gain constraint (value <= limit) or a
// requirement (tuning.requirements; value is the worst over the scenario
// set, NaN when it does not exist). margin > 0 means met, in the value's
// units.
struct ConstraintReport {
  std::string name;
  double value = 0.0, limit = 0.0, margin = 0.0;
  std::optional<Requirement> requirement;  // none for a gain constraint
};

// What a tuning produced, typed. tune writes it (cli/io/tune_report.h:
// result.json, history.csv, gains.csv, gains.md and the terminal summary);
// sweep and compare read it.
struct TuneReport {
  optim::Result result;      // the optimiser's record: best, history, status, counts
  bool interrupted = false;  // a signal stopped the run (status "interrupted")
  std::string scenario_name;
  CostKind cost_kind = CostKind::kThesis;
  // What cost.references: auto resolved to (enabled false: numeric references).
  config::AutoCostReferences cost_references;
  int threads = 1;  // worker threads the optimiser used
  int lanes = 1;    // SIMD lanes per batch of simulations
  std::string instruction_set;
  size_t scenarios = 1;
  Aggregation aggregation = Aggregation::kMean;
  int64_t diverged_candidates = 0;  // on every rank
  // The best of the first generation (the first history entry: PSO's first
  // swarm, random search's first batch, NLopt's start) costs the finished-
  // cost cap or more: every point there was capped or diverged, so the
  // search had no slope to follow (a weight so large that J overflows, a
  // box where nothing flies). result.json "flat_first_generation".
  bool flat_first_generation = false;
  // Natural gain values, in the tuning's gain order.
  Eigen::VectorXd best_natural, initial_natural;
  std::vector<TunedGainReport> gains;
  double initial_cost = 0.0;
  bool initial_feasible = true;
  std::vector<ConstraintReport> constraints;
  // The tuned loop linearised at hover (GAC: at R_d).
  ModalSummary hover_modes;
  // result.json's "robustness" block (robustness.h); null when it was not
  // measured (an interrupted run, no feasible best).
  nlohmann::ordered_json robustness;
  std::string config_source;  // the file the config was read from
  std::string resolved_yaml;  // config.resolved.yaml
  std::string config_sha256;  // of resolved_yaml
};

// The tuning itself, for tune, sweep and compare. `checkpoint_path` (may be
// empty) receives PSO checkpoints; `resume_from` continues a run. `ranks`
// share each batch of simulations: MpiContext::World() for `quadtune tune`
// under mpirun, one rank otherwise (a sweep spreads whole points, compare
// runs on rank 0). On a rank other than the root it serves the root's
// batches and returns an empty report.
TuneReport RunTuning(const config::RunConfig& rc, const TuneArgs& args,
                     const std::filesystem::path& checkpoint_path = {},
                     const std::optional<optim::PsoState>& resume_from = std::nullopt,
                     const MpiContext& ranks = MpiContext::Single());

}  // namespace quadtune::cli
