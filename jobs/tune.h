// The tuning job: minimise a config's cost over its tuning gains, and
// report the optimum with what a control engineer checks before trusting
// it (the gains at their bounds, the constraints' margins, the hover modes,
// the robustness of the optimum). The CLI's `tune`, `sweep` and `compare`,
// the Python module's tune() and a C++ user call RunTuning.
//
// Throws config::ConfigError for a config or option that cannot run
// (nothing was evaluated), another exception for an internal failure.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/linearize.h"
#include "quadtune/core/scenario_set.h"
#include "quadtune/jobs/ranks.h"
#include "quadtune/jobs/robustness.h"
#include "quadtune/jobs/tuning_setup.h"
#include "quadtune/optim/pso.h"
#include "quadtune/optim/result.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::jobs {

struct TuneOptions {
  // How the config becomes a tuning (lanes), for RunTuning(rc, ...); a
  // caller that built its TuningSetup already set these there.
  TuningSetupOptions setup;
  // Exact early stopping in PSO (optim::RunOptions::early_stop). Results
  // are the same either way; off only to measure what it saves.
  bool early_stop = true;
  // PSO hands a checkpoint to write_checkpoint every K generations (0:
  // never). The text is checkpoint.json's (jobs/checkpoint.h): the swarm
  // and the config it continues.
  int checkpoint_every = 0;
  std::function<void(const std::string& checkpoint_json)> write_checkpoint;
  // Continue a run from its checkpoint (a PSO state read back with
  // PsoStateFromJson); `checkpoint_source` names it in messages.
  std::optional<optim::PsoState> resume_from;
  std::string checkpoint_source = "checkpoint.json";
  // After every generation (or batch): evaluations so far and the best J.
  std::function<void(int64_t evaluations, double best_cost)> on_progress;
  // True stops the run (tests, sweeps): status as the optimiser reports it.
  std::function<bool(const optim::Progress&)> stop;
  // True stops the run as an interrupt: status "interrupted", no
  // robustness check (the CLI's signals, the Python module's SIGINT).
  std::function<bool()> interrupt;
};

// One tuned gain's line of the report: its definition (name, box, scale),
// its value at the start, the best, and the flattest candidate (robustness.h), and
// whether the best presses on a bound ("lower", "upper" or "").
struct TunedGainReport {
  TunedGain gain;
  double initial = 0.0, best = 0.0, robust = 0.0;
  std::string at_bound;
};

// A constraint at the best point: a gain constraint (value <= limit, GAC's
// Lyapunov bound c) or a requirement (tuning.requirements; value is the
// worst over the scenario set, NaN when it does not exist). margin =
// limit - value for a gain constraint; > 0 means met, in the value's units.
struct ConstraintReport {
  std::string name;
  double value = 0.0, limit = 0.0, margin = 0.0;
  std::optional<Requirement> requirement;  // none for a gain constraint
};

// What a tuning produced, typed. The CLI writes it (result.json through
// TuneResultJson, history.csv, gains.csv, gains.md and the terminal
// summary); sweep and compare read it.
struct TuneReport {
  optim::Result result;      // the optimiser's record: best, history, status, counts
  bool interrupted = false;  // TuneOptions::interrupt stopped the run
  std::string scenario_name;
  CostKind cost_kind = CostKind::kThesis;
  // What cost.references: auto resolved to (enabled false: numeric references).
  config::AutoCostReferences cost_references;
  int threads = 1;  // worker threads the optimiser used
  int lanes = 1;    // SIMD lanes per batch of simulations
  std::string instruction_set;
  size_t scenarios = 1;
  Aggregation aggregation = Aggregation::kMean;
  // tuning.robust: the relative gain tolerance (0: off), the gain sets each
  // candidate was scored on (its own first), and the best's aggregate over
  // the scenario set at its own gains alone (NaN when off or infeasible).
  double gain_tolerance = 0.0;
  size_t gain_members = 1;
  double J_own_gains = NAN;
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
  // The optimum's robustness (robustness.h); none when it was not measured
  // (an interrupted run, no feasible best).
  std::optional<Robustness> robustness;
  std::string config_source;  // the file the config was read from
  std::string resolved_yaml;  // config.resolved.yaml
  std::string config_sha256;  // of resolved_yaml
};

// The checks of `options` that need the problem, made before anything is
// evaluated, so that a caller can run them all before it creates its output
// folder (the setup's own were made when it was built): a checkpoint to
// resume from against the problem (ValidatePsoState). Throws
// config::ConfigError.
void ValidateTuning(const TuningSetup& setup, const TuneOptions& options);

// The tuning itself, of a setup built once (options.setup is not read).
// `ranks` share each batch of simulations (the CLI's MPI world under
// mpirun; SingleRank() otherwise). On a rank other than the root it serves
// the root's batches and returns an empty report.
TuneReport RunTuning(const TuningSetup& setup, const TuneOptions& options = {},
                     const Ranks& ranks = SingleRank());
// As above, building the setup from `rc` and options.setup.
TuneReport RunTuning(const config::RunConfig& rc, const TuneOptions& options = {},
                     const Ranks& ranks = SingleRank());

}  // namespace quadtune::jobs
