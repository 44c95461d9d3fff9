#include "quadtune/jobs/tune.h"

#include <cmath>
#include <stdexcept>

#include "quadtune/core/simd.h"
#include "quadtune/jobs/batch_problem.h"
#include "quadtune/jobs/checkpoint.h"
#include "quadtune/jobs/digest.h"
#include "quadtune/jobs/robustness.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune::jobs {

void ValidateTuning(const TuningSetup& setup, const TuneOptions& options) {
  if (options.checkpoint_every < 0)
    throw config::ConfigError("checkpoint_every " + std::to_string(options.checkpoint_every) +
                              ": must be >= 0 (0: never)");
  if (!options.resume_from) return;
  const optim::OptimizerOptions& o = setup.options();
  const std::string& file = options.checkpoint_source;
  if (o.optimizer != "pso")
    throw config::ConfigError(file + ": a PSO checkpoint, but tuning.optimizer = " + o.optimizer);
  CheckpointShape shape;
  shape.swarm_size = o.pso.swarm_size;
  shape.lower = setup.search().LowerBounds();
  shape.upper = setup.search().UpperBounds();
  shape.max_velocity_fraction = o.pso.max_velocity_fraction;
  shape.num_constraints = setup.problem().NumConstraints();
  shape.max_evaluations = o.max_evaluations;
  shape.constraint_tolerance = o.constraint_tolerance;
  try {
    ValidatePsoState(*options.resume_from, shape);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(file + ": " + e.what());
  }
}

TuneReport RunTuning(const config::RunConfig& rc, const TuneOptions& options, const Ranks& ranks) {
  const TuningSetup setup(rc, options.setup);
  return RunTuning(setup, options, ranks);
}

TuneReport RunTuning(const TuningSetup& setup, const TuneOptions& args, const Ranks& ranks) {
  ValidateTuning(setup, args);
  const config::RunConfig& rc = setup.config();
  const CostEvaluator& evaluator = setup.evaluator();
  const TuningProblem& problem = setup.problem();
  const optim::TransformedProblem& search = setup.search();
  optim::OptimizerOptions options = setup.options();
  const DistributedBatchProblem distributed(search, ranks);
  if (!ranks.root()) {  // under mpirun: evaluate rank 0's batches, nothing else
    distributed.Serve(options.threads, [&problem] { return problem.diverged_candidates(); });
    return {};
  }

  const Eigen::VectorXd& x0 = setup.start();
  bool interrupted = false;  // by args.interrupt
  options.callback = [&](const optim::Progress& p) {
    if (args.on_progress) args.on_progress(p.evaluations, p.best_cost);
    if (args.interrupt && args.interrupt()) interrupted = true;
    return interrupted || (args.stop && args.stop(p));
  };
  if (args.checkpoint_every > 0 && args.write_checkpoint) {
    options.pso.checkpoint_every = args.checkpoint_every;
    // Each checkpoint names the config it continues (a resume checks).
    CheckpointConfig written_for;
    written_for.resolved_yaml = config::EmitYaml(rc.resolved);
    written_for.sha256 = Sha256Hex(written_for.resolved_yaml);
    written_for.seed = options.seed;
    written_for.optimizer = options.optimizer;
    written_for.max_evaluations = options.max_evaluations;
    options.pso.checkpoint_callback = [write = args.write_checkpoint,
                                       written_for](const optim::PsoState& state) {
      write(CheckpointToJson(state, written_for).dump() + "\n");
    };
  }
  options.pso.resume_from = args.resume_from;
  // Early stopping in PSO only: random search's robustness check ranks
  // every point it evaluated (CandidateOptima), and a stopped point has no
  // cost to rank. PSO's candidates are its personal bests, which stopping
  // never changes.
  options.early_stop = args.early_stop && options.optimizer == "pso";

  TuneReport out;
  // The start on the objective tuned: with a gain tolerance, the crossed
  // aggregate over the start's gain sets, as every J after it.
  if (problem.gain_offsets().size() == 1) {
    out.initial_cost = evaluator.Evaluate(problem.SpecFor(x0)).J;
  } else {
    const std::vector<ControllerSpec> members = problem.MemberSpecs(x0);
    AggregatedCost start;
    evaluator.EvaluateGroups(members, members.size(), std::span<AggregatedCost>(&start, 1),
                             nullptr);
    out.initial_cost = start.J;
  }
  // The recorder keeps every evaluated point for the robustness check (its
  // candidate optima); it changes nothing the optimiser sees.
  RecordingProblem recorder(distributed);
  recorder.set_constraint_tolerance(options.constraint_tolerance);
  if (args.resume_from) recorder.RecordPersonalBests(*args.resume_from);
  out.result = optim::Minimize(recorder, options);
  out.best_natural = search.transform().ToNatural(out.result.best_x);
  out.initial_natural = x0;
  out.interrupted = interrupted;  // latched by the callback, which polled last
  out.scenario_name = rc.scenario.name;
  out.cost_kind = rc.cost.kind;
  out.cost_references = rc.auto_references;
  out.threads = options.threads;
  out.lanes = evaluator.lanes();
  out.instruction_set = InstructionSetName();
  out.scenarios = evaluator.scenarios().size();
  out.aggregation = rc.aggregation.rule;
  out.gain_tolerance = problem.gain_tolerance().gain_tolerance;
  out.gain_members = problem.gain_offsets().size();
  if (out.gain_members > 1 && std::isfinite(out.result.best_cost))
    out.J_own_gains = evaluator.Evaluate(problem.SpecFor(out.best_natural)).J;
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
                                    out.best_natural, out.result.best_cost);
    robust_natural = out.robustness->robust_gains;
  }
  for (int i = 0; i < problem.Dimension(); ++i) {
    const TunedGain& g = problem.gains()[i];
    out.gains.push_back(
        {g, x0[i], out.best_natural[i], robust_natural[i], AtBound(g, out.best_natural[i])});
  }
  return out;
}

}  // namespace quadtune::jobs
