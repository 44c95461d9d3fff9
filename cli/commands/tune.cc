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
#include "cli/io/output.h"
#include "cli/io/progress.h"
#include "cli/io/sha256.h"
#include "cli/mpi/batch_problem.h"
#include "cli/mpi/context.h"
#include "cli/version.h"
#include "config/run_config.h"
#include "core/linearize.h"
#include "core/simd.h"
#include "optim/transform.h"
#include "problems/roac_spec.h"
#include "problems/simulate_scenario.h"
#include "problems/tuning_problem.h"

namespace quadtune::cli {
namespace {

nlohmann::ordered_json GainsJson(const TuningProblem& p, const Eigen::VectorXd& x) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (int i = 0; i < p.Dimension(); ++i) g[p.gains()[i].name] = x[i];
  return g;
}

// A cost for result.json: null when there is none (no feasible point, a
// diverged start), never a number that could be taken for a cost.
nlohmann::ordered_json Finite(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr;
}

// A cost as text for gains.md and the summary line.
std::string CostText(const nlohmann::ordered_json& v) {
  return v.is_number() ? FormatDouble(v.get<double>()) : "n/a";
}

// The ranks that share each batch of RunTuning: the whole world for `quadtune
// tune` (set by RunTune), this rank alone otherwise (a sweep under mpirun
// spreads whole points instead, compare runs on rank 0).
thread_local const MpiContext* batch_ranks = nullptr;

}  // namespace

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
  if (options.threads == 0)
    options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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
    const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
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
          << " gain constraint(s); use nlopt:LN_COBYLA, nlopt:GN_ISRES or pso";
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

TuneOutcome RunTuning(const config::RunConfig& rc_in, const TuneArgs& args,
                      const std::filesystem::path& checkpoint_path,
                      const std::optional<optim::PsoState>& resume_from) {
  config::RunConfig rc = rc_in;
  ValidateTuning(rc, args, resume_from ? &*resume_from : nullptr, checkpoint_path.string());
  optim::OptimizerOptions options = rc.tuning.optimizer;
  if (options.threads == 0)
    options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  rc.cost.kind = config::ResolveCostKind(rc.tuning.cost_kind, options.optimizer);
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(rc.source + ": tuning: " + e.what());
  }

  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  if (args.lanes) evaluator.set_lanes(*args.lanes);  // default: the widest SIMD register
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : rc.tuning.gains)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  const MpiContext& ranks = batch_ranks ? *batch_ranks : MpiContext::Single();
  const DistributedBatchProblem distributed(search, ranks);
  if (!ranks.root()) {  // under mpirun: evaluate rank 0's batches, nothing else
    distributed.Serve(options.threads, [&problem] { return problem.diverged_candidates(); });
    return {};
  }

  const Eigen::VectorXd x0 = problem.InitialPoint();
  options.initial_points = {search.transform().ToSearch(x0)};
  Progress progress(args.quiet, options.max_evaluations, "tune");
  options.callback = [&](const optim::Progress& p) {
    progress.Update(p.evaluations, p.best_cost);
    return InterruptRequested() || (args.stop && args.stop(p));
  };
  if (args.checkpoint_every > 0 && !checkpoint_path.empty()) {
    options.pso.checkpoint_every = args.checkpoint_every;
    options.pso.checkpoint_callback = [checkpoint_path](const optim::PsoState& state) {
      WriteFileAtomic(checkpoint_path, PsoStateToJson(state).dump() + "\n");
    };
  }
  options.pso.resume_from = resume_from;

  TuneOutcome out;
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

  nlohmann::ordered_json j;
  j["optimizer"] = out.result.optimizer;
  j["seed"] = out.result.seed;
  j["threads"] = options.threads;
  j["evaluations"] = out.result.evaluations;
  j["iterations"] = out.result.iterations;
  j["wall_time_s"] = out.result.wall_time_seconds;
  out.interrupted = InterruptRequested();
  j["status"] = out.interrupted ? std::string("interrupted") : optim::ToString(out.result.status);
  j["message"] = out.result.message;
  j["cost_kind"] = ToString(rc.cost.kind);
  j["feasible"] = out.result.feasible;
  nlohmann::ordered_json best;
  best["gains"] = GainsJson(problem, out.best_natural);
  best["J"] = Finite(out.result.best_cost);
  const std::vector<double>& comp = out.result.best_components;
  best["SIVCL"] = comp.size() == 3 ? Finite(comp[0]) : nullptr;
  best["SST"] = comp.size() == 3 ? Finite(comp[1]) : nullptr;
  best["SLRS"] = comp.size() == 3 ? Finite(comp[2]) : nullptr;
  best["at_bound"] = AtBoundJson(problem.gains(), out.best_natural);
  j["best"] = best;
  const std::vector<double> g0 = problem.EvaluateConstraints(x0);
  const bool initial_feasible = optim::TotalViolation(g0) <= options.constraint_tolerance;
  j["initial"] = {{"gains", GainsJson(problem, x0)},
                  {"J", Finite(out.initial_cost)},
                  {"feasible", initial_feasible}};
  nlohmann::ordered_json constraints = nlohmann::ordered_json::array();
  const std::vector<GainConstraintValue> details = problem.ConstraintDetails(out.best_natural);
  const std::vector<std::string> names = problem.ConstraintNames();
  for (size_t i = 0; i < details.size(); ++i) {
    constraints.push_back({{"name", names[i]},
                           {"value", details[i].value},
                           {"limit", details[i].limit},
                           {"margin", details[i].limit - details[i].value}});
  }
  j["constraints"] = constraints;
  // The tuned loop linearised at hover (GAC: at R_d): what a control
  // engineer checks before trusting a gain set.
  const ModalSummary modes =
      SummarizeModes(LinearizeAtHover(rc.scenario, problem.SpecFor(out.best_natural)));
  nlohmann::ordered_json eig = nlohmann::ordered_json::array();
  for (const auto& l : modes.eigenvalues) eig.push_back({l.real(), l.imag()});
  j["linearization"] = {
      {"at", "hover at the z reference, level (GAC: R_d), no disturbance, nominal parameters"},
      {"slowest_mode", {{"re", modes.slowest.real()}, {"im", modes.slowest.imag()}}},
      {"slowest_damping", modes.slowest_damping},
      {"slowest_time_constant_s", modes.slowest_time_constant_s},
      {"unstable_modes", modes.unstable_modes},
      {"marginal_modes", modes.marginal_modes},
      {"eigenvalues", eig}};
  j["scenarios"] = evaluator.scenarios().size();
  j["aggregation"] = ToString(rc.aggregation.rule);
  j["diverged_candidates"] = problem.diverged_candidates() + distributed.RemoteCount();
  j["instruction_set"] = InstructionSetName();
  j["lanes"] = evaluator.lanes();
  j["config"] = rc.source;
  const std::string resolved = config::EmitYaml(rc.resolved);
  j["config_sha256"] = Sha256Hex(resolved);
  j["quadtune_version"] = kVersion;
  Eigen::VectorXd robust_natural = out.best_natural;
  if (out.result.feasible && std::isfinite(out.result.best_cost) && !out.interrupted) {
    j["robustness"] = TuneRobustness(problem, search.transform(), recorder, options,
                                     out.best_natural, out.result.best_cost, &robust_natural);
  }
  out.json = j;

  std::ostringstream history;
  history << "evaluations,best_J,iteration\n";
  for (const optim::HistoryEntry& h : out.result.history)
    history << h.evaluations << "," << (std::isfinite(h.best_cost) ? FormatDouble(h.best_cost) : "")
            << "," << h.iteration << "\n";
  out.history_csv = history.str();

  std::ostringstream gains;
  gains << "gain,value,initial,lower,upper,scale,at_bound,robust_value\n";
  for (int i = 0; i < problem.Dimension(); ++i) {
    const TunedGain& g = problem.gains()[i];
    gains << g.name << "," << FormatDouble(out.best_natural[i]) << "," << FormatDouble(x0[i]) << ","
          << FormatDouble(g.lower) << "," << FormatDouble(g.upper) << ","
          << (g.log_scale ? "log" : "linear") << "," << AtBound(g, out.best_natural[i]) << ","
          << FormatDouble(robust_natural[i]) << "\n";
  }
  out.gains_csv = gains.str();
  std::ostringstream md;
  md << "# Tuned gains: " << rc.scenario.name
     << "\n\n| gain | tuned | start | lower | upper | scale |\n|---|---|---|---|---|---|\n";
  for (int i = 0; i < problem.Dimension(); ++i) {
    const TunedGain& g = problem.gains()[i];
    md << "| " << g.name << " | " << FormatDouble(out.best_natural[i]) << " | "
       << FormatDouble(x0[i]) << " | " << FormatDouble(g.lower) << " | " << FormatDouble(g.upper)
       << " | " << (g.log_scale ? "log" : "linear") << " |\n";
  }
  md << "\nJ = " << CostText(Finite(out.result.best_cost)) << " (" << ToString(rc.cost.kind)
     << " cost), " << out.result.evaluations << " evaluations, " << out.result.optimizer
     << ", seed " << out.result.seed << ".\n\n"
     << "Closed loop linearised at hover: slowest decaying mode "
     << FormatDouble(modes.slowest.real()) << (modes.slowest.imag() >= 0 ? " + " : " - ")
     << FormatDouble(std::fabs(modes.slowest.imag())) << "i (damping "
     << FormatDouble(modes.slowest_damping) << ", time constant "
     << FormatDouble(modes.slowest_time_constant_s) << " s); " << modes.unstable_modes
     << " unstable and " << modes.marginal_modes
     << " marginal modes (integrators: horizontal position, adaptive estimates, the rotation's "
        "redundant directions).\n";
  for (size_t i = 0; i < details.size(); ++i)
    md << "\nConstraint " << names[i] << ": value " << FormatDouble(details[i].value) << ", limit "
       << FormatDouble(details[i].limit) << ", margin "
       << FormatDouble(details[i].limit - details[i].value) << ".\n";
  md << TuneReportMarkdown(j);
  out.gains_md = md.str();
  out.resolved_yaml = resolved;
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
  std::optional<optim::PsoState> resume_from;
  config::RunConfig rc;
  if (!args.resume.empty()) {
    // The run's own resolved config and checkpoint, so it carries on exactly.
    dir = args.resume;
    const std::filesystem::path checkpoint = dir / "checkpoint.json";
    if (!std::filesystem::exists(checkpoint))
      throw config::ConfigError("--resume '" + args.resume +
                                "': no checkpoint.json there (run tune with --checkpoint-every)");
    rc = config::LoadRunConfig((dir / "config.resolved.yaml").string(), overrides);
    std::ifstream in(checkpoint);
    try {
      resume_from = PsoStateFromJson(nlohmann::json::parse(in));
    } catch (const std::exception& e) {
      throw config::ConfigError(checkpoint.string() + ": " + e.what());
    }
    ValidateTuning(rc, args, &*resume_from, checkpoint.string());
  } else {
    rc = config::LoadRunConfig(args.config, overrides);
    ValidateTuning(rc, args);  // every refusal before the folder exists
  }
  std::filesystem::path created;  // what PrepareOutputDir made, to undo on a late refusal
  if (args.resume.empty() && mpi.root()) {
    dir = PrepareOutputDir(args.out, args.force, "tune", &created);
    // Written first, so that an interrupted run can be resumed from it.
    WriteFileAtomic(dir / "config.resolved.yaml", config::EmitYaml(rc.resolved));
  }
  InstallInterruptHandlers();
  batch_ranks = &mpi;
  TuneOutcome out;
  try {
    out = RunTuning(rc, args, dir / "checkpoint.json", resume_from);
  } catch (const config::ConfigError&) {
    // A refusal (exit 2) that only the run could find: leave nothing behind.
    batch_ranks = nullptr;
    DiscardOutputDir(created);
    throw;
  } catch (const std::invalid_argument&) {
    batch_ranks = nullptr;
    DiscardOutputDir(created);
    throw;
  }
  batch_ranks = nullptr;
  if (!mpi.root()) return 0;  // it evaluated rank 0's batches; rank 0 reports
  WriteFileAtomic(dir / "result.json", out.json.dump(2) + "\n");
  WriteFileAtomic(dir / "history.csv", out.history_csv);
  WriteFileAtomic(dir / "gains.csv", out.gains_csv);
  WriteFileAtomic(dir / "gains.md", out.gains_md);

  const auto& j = out.json;
  std::cout << "tuned '" << rc.scenario.name << "' with " << j["optimizer"].get<std::string>()
            << " (seed " << j["seed"] << ", " << j["threads"] << " threads, "
            << j["cost_kind"].get<std::string>() << " cost): " << j["status"].get<std::string>()
            << " after " << j["evaluations"] << " evaluations in " << std::fixed
            << std::setprecision(2) << j["wall_time_s"].get<double>() << " s\n";
  std::cout << std::defaultfloat << "  J: " << CostText(j["initial"]["J"])
            << (j["initial"]["feasible"].get<bool>() ? " (start) -> " : " (start, infeasible) -> ")
            << CostText(j["best"]["J"]) << " (SIVCL " << CostText(j["best"]["SIVCL"]) << ", SST "
            << CostText(j["best"]["SST"]) << ", SLRS " << CostText(j["best"]["SLRS"]) << ")\n\n";
  std::cout << "  gain            tuned         start\n" << std::setprecision(6);
  for (const auto& [name, value] : j["best"]["gains"].items()) {
    std::cout << "  " << std::left << std::setw(14) << name << "  " << std::setw(12)
              << value.get<double>() << "  " << j["initial"]["gains"][name].get<double>() << "\n";
  }
  std::cout << "  closed loop at hover: slowest mode "
            << FormatDouble(j["linearization"]["slowest_mode"]["re"].get<double>()) << " (damping "
            << FormatDouble(j["linearization"]["slowest_damping"].get<double>()) << "), "
            << j["linearization"]["unstable_modes"] << " unstable modes\n";
  for (const auto& c : j["constraints"])
    std::cout << "  constraint " << c["name"].get<std::string>() << ": margin "
              << FormatDouble(c["margin"].get<double>()) << "\n";
  PrintTuneReport(j, std::cout);
  std::cout << std::right << "\nresults in " << dir.string() << "/\n";
  if (out.interrupted) {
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
