// quadtune tune: minimise a config's cost over its tuning gains.
#include "cli/commands/tune.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/commands/robustness.h"
#include "cli/interrupt.h"
#include "cli/io/checkpoint.h"
#include "cli/io/digest.h"
#include "cli/io/output.h"
#include "cli/io/progress.h"
#include "cli/io/tune_report.h"
#include "cli/mpi/batch_problem.h"
#include "cli/mpi/context.h"
#include "cli/version.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/linearize.h"
#include "quadtune/core/simd.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/roac_spec.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::cli {

void ValidateTuning(const config::RunConfig& rc, const TuneArgs& args,
                    const optim::PsoState* resume_from, const std::string& checkpoint_file) {
  const std::string& src = rc.source;
  if (!rc.tuning.present || rc.tuning.gains.empty())
    throw config::ConfigError(src + ": no tuning: section with gains to tune");
  if (args.checkpoint_every < 0)
    throw config::ConfigError("--checkpoint-every " + std::to_string(args.checkpoint_every) +
                              ": must be >= 0 (0: never)");
  if (args.lanes && !IsSupportedLaneWidth(*args.lanes)) {
    std::string supported;
    for (int w : SupportedLaneWidths())
      supported += (supported.empty() ? "" : ", ") + std::to_string(w);
    throw config::ConfigError("--lanes " + std::to_string(*args.lanes) + ": this build supports " +
                              supported);
  }
  optim::OptimizerOptions options = rc.tuning.optimizer;
  options.threads = optim::ResolveThreadCount(options.threads, rc.limits.max_threads);
  try {
    // The budget rules that depend on the dimension too (a swarm larger than
    // the budget, Ipopt's starts * (2 n + 1), NLopt's starts).
    options.Validate(static_cast<int>(rc.tuning.gains.size()));
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(src + ": tuning: " + e.what());
  }
  // What the optimisers check only once they start, which is after the
  // output folder is made and the start is evaluated.
  std::ostringstream why;
  try {
    const CostEvaluator evaluator =
        CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
    if (const auto* roac = std::get_if<RoacSpec>(&rc.controller))
      for (const Scenario& s : evaluator.scenarios()) CheckRoacBoundsContainTruth(s, *roac);
    const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains, rc.tuning.requirements);
    std::vector<optim::Scale> scales;
    for (const TunedGain& g : rc.tuning.gains)
      scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
    const optim::TransformedProblem search(problem, scales);
    options.initial_points = {search.transform().ToSearch(problem.InitialPoint())};
    options.RunOptions::Validate(search);
    const int64_t budget = options.max_evaluations;
    if (options.optimizer.rfind("nlopt:", 0) == 0 &&
        options.optimizer.find("MLSL") != std::string::npos && problem.NumConstraints() > 0)
      why << "tuning.optimizer = " << options.optimizer << ": MLSL cannot handle the "
          << problem.NumConstraints()
          << " constraint(s) (gain constraints and requirements); use nlopt:LN_COBYLA, "
             "nlopt:GN_ISRES or pso";
    if (resume_from && options.optimizer != "pso")
      throw config::ConfigError(checkpoint_file +
                                ": a PSO checkpoint, but tuning.optimizer = " + options.optimizer);
    if (resume_from) {
      CheckpointShape shape;
      shape.swarm_size = options.pso.swarm_size;
      shape.lower = search.LowerBounds();
      shape.upper = search.UpperBounds();
      shape.max_velocity_fraction = options.pso.max_velocity_fraction;
      shape.num_constraints = problem.NumConstraints();
      shape.max_evaluations = budget;
      shape.constraint_tolerance = options.constraint_tolerance;
      try {
        ValidatePsoState(*resume_from, shape);
      } catch (const std::invalid_argument& e) {
        throw config::ConfigError(checkpoint_file + ": " + e.what());
      }
    }
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(src + ": " + e.what());
  }
  if (!why.str().empty()) throw config::ConfigError(src + ": " + why.str());
}

TuneReport RunTuning(const config::RunConfig& rc_in, const TuneArgs& args,
                     const std::filesystem::path& checkpoint_path,
                     const std::optional<optim::PsoState>& resume_from, const MpiContext& ranks) {
  config::RunConfig rc = rc_in;
  ValidateTuning(rc, args, resume_from ? &*resume_from : nullptr, checkpoint_path.string());
  optim::OptimizerOptions options = rc.tuning.optimizer;
  options.threads = optim::ResolveThreadCount(options.threads, rc.limits.max_threads);
  config::SetCostKind(&rc, config::ResolveCostKind(rc.tuning.cost_kind, options.optimizer));
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(rc.source + ": tuning: " + e.what());
  }

  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  if (args.lanes) evaluator.set_lanes(*args.lanes);  // default: the widest SIMD register
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains, rc.tuning.requirements);
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : rc.tuning.gains)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  const DistributedBatchProblem distributed(search, ranks);
  if (!ranks.root()) {  // under mpirun: evaluate rank 0's batches, nothing else
    distributed.Serve(options.threads, [&problem] { return problem.diverged_candidates(); });
    return {};
  }

  const Eigen::VectorXd x0 = problem.InitialPoint();
  options.initial_points = {search.transform().ToSearch(x0)};
  Progress progress(args.quiet, options.max_evaluations, "tune");
  bool interrupted = false;  // by args.interrupt
  options.callback = [&](const optim::Progress& p) {
    progress.Update(p.evaluations, p.best_cost);
    if (args.interrupt && args.interrupt()) interrupted = true;
    return InterruptRequested() || interrupted || (args.stop && args.stop(p));
  };
  if (args.checkpoint_every > 0 && !checkpoint_path.empty()) {
    options.pso.checkpoint_every = args.checkpoint_every;
    // Each checkpoint names the config it continues (tune --resume checks).
    CheckpointConfig written_for;
    written_for.resolved_yaml = config::EmitYaml(rc.resolved);
    written_for.sha256 = Sha256Hex(written_for.resolved_yaml);
    written_for.seed = options.seed;
    written_for.optimizer = options.optimizer;
    written_for.max_evaluations = options.max_evaluations;
    options.pso.checkpoint_callback = [checkpoint_path, written_for](const optim::PsoState& state) {
      WriteFileAtomic(checkpoint_path, CheckpointToJson(state, written_for).dump() + "\n");
    };
  }
  options.pso.resume_from = resume_from;
  // Early stopping in PSO only: random search's robustness check ranks
  // every point it evaluated (CandidateOptima), and a stopped point has no
  // cost to rank. PSO's candidates are its personal bests, which stopping
  // never changes.
  options.early_stop = args.early_stop && options.optimizer == "pso";

  TuneReport out;
  out.initial_cost = evaluator.Evaluate(problem.SpecFor(x0)).J;
  // The recorder keeps every evaluated point for the robustness check (its
  // candidate optima); it changes nothing the optimiser sees.
  RecordingProblem recorder(distributed);
  recorder.set_constraint_tolerance(options.constraint_tolerance);
  if (resume_from) recorder.RecordPersonalBests(*resume_from);
  out.result = optim::Minimize(recorder, options);
  progress.Finish();
  out.best_natural = search.transform().ToNatural(out.result.best_x);
  out.initial_natural = x0;
  out.interrupted = InterruptRequested() || interrupted;
  out.scenario_name = rc.scenario.name;
  out.cost_kind = rc.cost.kind;
  out.cost_references = rc.auto_references;
  out.threads = options.threads;
  out.lanes = evaluator.lanes();
  out.instruction_set = InstructionSetName();
  out.scenarios = evaluator.scenarios().size();
  out.aggregation = rc.aggregation.rule;
  out.initial_feasible =
      optim::TotalViolation(problem.EvaluateConstraints(x0)) <= options.constraint_tolerance;
  const std::vector<GainConstraintValue> details = problem.ConstraintDetails(out.best_natural);
  const std::vector<std::string> names = problem.ConstraintNames();
  for (size_t i = 0; i < details.size(); ++i)
    out.constraints.push_back(
        {names[i], details[i].value, details[i].limit, details[i].limit - details[i].value});
  const std::vector<std::optional<double>> values = problem.RequirementValues(out.best_natural);
  for (size_t r = 0; r < values.size(); ++r) {
    const Requirement& q = problem.requirements()[r];
    const double v = values[r].value_or(NAN);
    out.constraints.push_back({q.Name(), v, q.limit, q.Margin(v), q});
  }
  // The tuned loop linearised at hover (GAC: at R_d): what a control
  // engineer checks before trusting a gain set.
  out.hover_modes =
      SummarizeModes(LinearizeAtHover(rc.scenario, problem.SpecFor(out.best_natural)));
  out.diverged_candidates = problem.diverged_candidates() + distributed.RemoteCount();
  // +inf (nothing feasible yet) is the infeasible case, reported as such.
  const std::vector<optim::HistoryEntry>& history = out.result.history;
  out.flat_first_generation = !history.empty() && std::isfinite(history.front().best_cost) &&
                              history.front().best_cost >= kFinishedCostCap;
  out.config_source = rc.source;
  out.resolved_yaml = config::EmitYaml(rc.resolved);
  out.config_sha256 = Sha256Hex(out.resolved_yaml);
  Eigen::VectorXd robust_natural = out.best_natural;
  if (out.result.feasible && std::isfinite(out.result.best_cost) && !out.interrupted) {
    out.robustness = TuneRobustness(problem, search.transform(), recorder, options,
                                    out.best_natural, out.result.best_cost, &robust_natural);
  }
  for (int i = 0; i < problem.Dimension(); ++i) {
    const TunedGain& g = problem.gains()[i];
    out.gains.push_back(
        {g, x0[i], out.best_natural[i], robust_natural[i], AtBound(g, out.best_natural[i])});
  }
  return out;
}

int RunTune(const TuneArgs& args) {
  // Under mpirun every rank loads the same config; rank 0 runs the optimiser
  // and writes, the others evaluate slices of its batches (docs/scaling.md).
  const MpiContext& mpi = MpiContext::World();
  std::vector<std::string> overrides = args.overrides;
  if (!args.optimizer.empty()) overrides.push_back("tuning.optimizer=" + args.optimizer);
  if (args.seed) overrides.push_back("tuning.seed=" + std::to_string(*args.seed));
  if (args.threads) overrides.push_back("tuning.threads=" + std::to_string(*args.threads));
  if (args.max_evals)
    overrides.push_back("tuning.max_evaluations=" + std::to_string(*args.max_evals));
  std::filesystem::path dir;
  // The folder's claim (one writer per folder) and what this run made of it;
  // under mpirun only rank 0 writes, so only rank 0 claims.
  OutputDir out;
  std::optional<optim::PsoState> resume_from;
  config::RunConfig rc;
  if (!args.resume.empty()) {
    // The run's own resolved config and checkpoint, so it carries on exactly.
    dir = args.resume;
    const std::filesystem::path checkpoint = dir / "checkpoint.json";
    const std::filesystem::path resolved = dir / "config.resolved.yaml";
    if (!std::filesystem::exists(checkpoint))
      throw config::ConfigError("--resume '" + args.resume +
                                "': no checkpoint.json there (run tune with --checkpoint-every)");
    // Claimed before anything is read: the checkpoint then cannot change
    // under this run, and a folder it cannot write is refused before the work.
    if (mpi.root()) {
      out.lock = ClaimOutputDir(dir, "tune", "--resume");
      CheckOutputNames(dir, TuneFileNames(), "--resume");
    }
    rc = config::LoadRunConfig(resolved.string(), overrides);
    std::ifstream in(checkpoint);
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      resume_from = PsoStateFromJson(j);
      // The config the checkpoint was written for, before its shape is
      // checked: a changed config is named as such, not as a bad swarm.
      CheckCheckpointConfig(CheckpointConfigFromJson(j), config::EmitYaml(rc.resolved),
                            checkpoint.string(), resolved.string());
    } catch (const config::ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw config::ConfigError(checkpoint.string() + ": " + e.what());
    }
    ValidateTuning(rc, args, &*resume_from, checkpoint.string());
  } else {
    rc = config::LoadRunConfig(args.config, overrides);
    ValidateTuning(rc, args);  // every refusal before the folder exists
  }
  if (args.resume.empty() && mpi.root()) {
    out = PrepareOutputDir(args.out, args.force, "tune", TuneFileNames());
    dir = out.path;
    try {
      // A used folder (--force) keeps no result.json or checkpoint.json of
      // an earlier run: result.json marks this run's complete folder, and a
      // resume must find this run's checkpoint or none.
      for (const char* stale : {"result.json", "checkpoint.json"})
        std::filesystem::remove(dir / stale);
      // Written first, so that an interrupted run can be resumed from it.
      WriteFileAtomic(dir / "config.resolved.yaml", config::EmitYaml(rc.resolved));
    } catch (...) {
      DiscardOutputDir(out);  // a folder with nothing to resume from
      throw;
    }
  }
  InstallInterruptHandlers();
  TuneReport report;
  try {
    report = RunTuning(rc, args, dir / "checkpoint.json", resume_from, mpi);
  } catch (const config::ConfigError&) {
    // A refusal (exit 2) that only the run could find: leave nothing behind.
    DiscardOutputDir(out);
    throw;
  } catch (const std::invalid_argument&) {
    DiscardOutputDir(out);
    throw;
  }
  if (!mpi.root()) return 0;  // it evaluated rank 0's batches; rank 0 reports
  WriteTuneFiles(dir, RenderTuneReport(report));
  PrintTuneSummary(report, std::cout);
  std::cout << "\nresults in " << dir.string() << "/\n";
  if (report.interrupted) {
    std::cout << "interrupted: the best so far is in result.json"
              << (args.checkpoint_every > 0
                      ? "; continue with: quadtune tune --resume " + dir.string()
                      : "")
              << "\n";
    return InterruptExitCode();
  }
  return 0;
}

}  // namespace quadtune::cli
