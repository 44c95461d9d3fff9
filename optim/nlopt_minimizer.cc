#include "quadtune/optim/nlopt_minimizer.h"

#include <nlopt.h>

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "quadtune/core/check.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/random.h"
#include "quadtune/optim/run_tracker.h"

namespace quadtune::optim {
namespace {

struct NloptDestroy {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using NloptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDestroy>;

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Derivative-free algorithms compiled into this NLopt. Equality-only
// augmented-Lagrangian variants are left out: the problems have none.
bool Accepted(nlopt_algorithm algorithm) {
  const std::string name = nlopt_algorithm_to_string(algorithm);
  if (std::string(nlopt_algorithm_name(algorithm)).find("NOT COMPILED") != std::string::npos) {
    return false;
  }
  if (EndsWith(name, "_EQ")) return false;
  return StartsWith(name, "GN_") || StartsWith(name, "LN_") || StartsWith(name, "G_MLSL") ||
         name == "AUGLAG";
}

std::optional<nlopt_algorithm> Lookup(const std::string& name) {
  const int code = nlopt_algorithm_from_string(name.c_str());
  if (code < 0 || code >= NLOPT_NUM_ALGORITHMS) return std::nullopt;
  const auto algorithm = static_cast<nlopt_algorithm>(code);
  if (!Accepted(algorithm)) return std::nullopt;
  return algorithm;
}

bool NeedsLocalOptimizer(nlopt_algorithm a) {
  return a == NLOPT_G_MLSL || a == NLOPT_G_MLSL_LDS || a == NLOPT_GN_MLSL ||
         a == NLOPT_GN_MLSL_LDS || a == NLOPT_AUGLAG || a == NLOPT_LN_AUGLAG;
}
bool IsMlsl(nlopt_algorithm a) {
  return a == NLOPT_G_MLSL || a == NLOPT_G_MLSL_LDS || a == NLOPT_GN_MLSL || a == NLOPT_GN_MLSL_LDS;
}
// Algorithms that take inequality constraints themselves.
bool TakesInequalities(nlopt_algorithm a) {
  return a == NLOPT_LN_COBYLA || a == NLOPT_GN_ISRES || a == NLOPT_GN_ORIG_DIRECT ||
         a == NLOPT_GN_ORIG_DIRECT_L || a == NLOPT_AUGLAG || a == NLOPT_LN_AUGLAG;
}

std::string ValidNames() {
  std::ostringstream os;
  bool first = true;
  for (const std::string& name : NloptAlgorithmNames()) {
    os << (first ? "" : ", ") << name;
    first = false;
  }
  return os.str();
}

// Shared with the C callbacks for one start.
struct Context {
  const Problem& problem;
  RunTracker& tracker;
  EvaluateOptions evaluate_options;
  nlopt_opt opt = nullptr;
  std::exception_ptr error;
  std::optional<Status> stop;  // why we forced NLopt to stop, if we did
};

double Objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* c = static_cast<Context*>(data);
  if (c->error || c->stop) {
    nlopt_force_stop(c->opt);
    return HUGE_VAL;
  }
  try {
    const Eigen::VectorXd point = Eigen::Map<const Eigen::VectorXd>(x, n);
    const Evaluation e = c->problem.Evaluate(point, c->evaluate_options);
    c->tracker.Record(point, e);
    // One evaluation is one iteration: target, callback and budgets are
    // checked after every point.
    if (std::optional<Status> stop = c->tracker.EndIteration(1)) {
      c->stop = stop;
      nlopt_force_stop(c->opt);
    }
    return e.status == EvaluationStatus::kOk ? e.cost : HUGE_VAL;
  } catch (...) {
    c->error = std::current_exception();
    nlopt_force_stop(c->opt);
    return HUGE_VAL;
  }
}

void Constraints(unsigned m, double* result, unsigned n, const double* x, double* /*grad*/,
                 void* data) {
  auto* c = static_cast<Context*>(data);
  std::fill(result, result + m, 0.0);
  if (c->error) {
    nlopt_force_stop(c->opt);
    return;
  }
  try {
    const std::vector<double> g =
        c->problem.EvaluateConstraints(Eigen::Map<const Eigen::VectorXd>(x, n));
    if (g.size() != m) {
      throw std::runtime_error("Problem::EvaluateConstraints returned " + std::to_string(g.size()) +
                               " values for " + std::to_string(m) + " constraints");
    }
    std::copy(g.begin(), g.end(), result);
  } catch (...) {
    c->error = std::current_exception();
    nlopt_force_stop(c->opt);
  }
}

Status MapResult(nlopt_result code) {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: return Status::kConverged;
    case NLOPT_STOPVAL_REACHED: return Status::kTargetReached;
    case NLOPT_MAXEVAL_REACHED: return Status::kMaxEvaluations;
    case NLOPT_MAXTIME_REACHED: return Status::kInterrupted;
    case NLOPT_ROUNDOFF_LIMITED: return Status::kStalled;
    case NLOPT_FORCED_STOP: return Status::kInterrupted;
    default: return Status::kFailure;
  }
}

void Check(nlopt_result code, const char* what) {
  if (code < 0) {
    throw std::runtime_error(std::string("NLopt ") + what +
                             " failed: " + nlopt_result_to_string(code));
  }
}

void SetTolerances(nlopt_opt opt, const NloptOptions& options, const Eigen::VectorXd& step) {
  Check(nlopt_set_xtol_rel(opt, options.x_relative_tolerance), "set_xtol_rel");
  Check(nlopt_set_ftol_rel(opt, options.f_relative_tolerance), "set_ftol_rel");
  if (options.initial_step_fraction > 0.0) {
    Check(nlopt_set_initial_step(opt, step.data()), "set_initial_step");
  }
}

}  // namespace

std::vector<std::string> NloptAlgorithmNames() {
  std::vector<std::string> names;
  for (int i = 0; i < NLOPT_NUM_ALGORITHMS; ++i) {
    if (Accepted(static_cast<nlopt_algorithm>(i))) {
      names.push_back(nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(i)));
    }
  }
  return names;
}

void NloptOptions::Validate() const {
  constexpr const char* kStruct = "NloptOptions";
  if (!Lookup(algorithm))
    CheckFail(kStruct, "algorithm", "'" + algorithm + "'", "must be one of " + ValidNames());
  const std::optional<nlopt_algorithm> local = Lookup(local_algorithm);
  if (!local || !StartsWith(local_algorithm, "LN_") || NeedsLocalOptimizer(*local)) {
    CheckFail(kStruct, "local_algorithm", "'" + local_algorithm + "'",
              "must be a derivative-free local algorithm (LN_*) that needs no subsidiary "
              "optimiser");
  }
  CheckGe(kStruct, "starts", starts, 1);
  CheckNonNegative(kStruct, "x_relative_tolerance", x_relative_tolerance);
  CheckNonNegative(kStruct, "f_relative_tolerance", f_relative_tolerance);
  CheckFinite(kStruct, "initial_step_fraction", initial_step_fraction);
  CheckIn(kStruct, "initial_step_fraction", initial_step_fraction, 0.0, 1.0, Ends::kClosed);
  CheckThat(population >= 0, kStruct, "population", population,
            "must be >= 0 (0 = NLopt's default)");
}

void NloptOptions::Validate(int64_t max_evaluations) const {
  Validate();
  if (starts > max_evaluations) {
    CheckFail("NloptOptions", "starts", CheckValueText(starts),
              "more starts than max_evaluations = " + std::to_string(max_evaluations) +
                  " (each start needs at least one evaluation); lower starts or raise "
                  "max_evaluations");
  }
}

void NloptOptions::Validate(int64_t max_evaluations, const Problem& problem) const {
  Validate(max_evaluations);
  // Constraints: natively, else through AUGLAG with the algorithm as its
  // subsidiary. MLSL would need AUGLAG inside each of its local searches,
  // which NLopt cannot express, so it is refused.
  const nlopt_algorithm a = *Lookup(algorithm);
  const int m = problem.NumConstraints();
  if (m > 0 && !TakesInequalities(a) && IsMlsl(a)) {
    throw std::invalid_argument(
        "Invalid NloptOptions::algorithm = '" + algorithm + "': it cannot handle the problem's " +
        std::to_string(m) +
        " inequality constraint(s), neither itself nor as AUGLAG's subsidiary; use LN_COBYLA, "
        "GN_ISRES or a local algorithm (via AUGLAG)");
  }
}

Result MinimizeNlopt(const Problem& problem, const RunOptions& run, const NloptOptions& options,
                     const std::string& optimizer_name) {
  run.Validate(problem);
  options.Validate(run.max_evaluations, problem);
  const std::string name = optimizer_name.empty() ? "nlopt:" + options.algorithm : optimizer_name;
  const nlopt_algorithm algorithm = *Lookup(options.algorithm);
  const nlopt_algorithm local_algorithm = *Lookup(options.local_algorithm);
  const unsigned n = static_cast<unsigned>(problem.Dimension());
  const unsigned m = static_cast<unsigned>(problem.NumConstraints());

  // Constraints: natively, else through AUGLAG with the algorithm as its
  // subsidiary. MLSL would need AUGLAG inside each of its local searches,
  // which NLopt cannot express, so it is refused.
  const bool via_auglag = m > 0 && !TakesInequalities(algorithm);

  const Eigen::VectorXd lower = problem.LowerBounds();
  const Eigen::VectorXd upper = problem.UpperBounds();
  const Eigen::VectorXd step = options.initial_step_fraction * (upper - lower);
  const std::vector<double> constraint_tolerances(m, 0.0);

  ThreadPool pool(run.threads);  // for problems that parallelise inside one point
  RunTracker tracker(problem, run, name);
  std::mt19937_64 rng(*run.seed);
  const std::vector<Eigen::VectorXd> starts =
      DrawStartPoints(rng, run.initial_points, options.starts, lower, upper);

  std::optional<Status> forced;
  Status last = Status::kFailure;
  std::ostringstream log;
  for (int k = 0; k < options.starts && !forced; ++k) {
    const int64_t budget = tracker.RemainingEvaluations() / (options.starts - k);
    if (budget <= 0) break;
    // NLopt's generator is process-global; reseed it per start from ours.
    nlopt_srand(static_cast<unsigned long>(rng()));

    Context context{problem, tracker, {}, nullptr, nullptr, std::nullopt};
    context.evaluate_options.constraint_tolerance = run.constraint_tolerance;
    context.evaluate_options.pool = &pool;

    NloptHandle main(nlopt_create(via_auglag ? NLOPT_AUGLAG : algorithm, n));
    if (!main) throw std::runtime_error("NLopt could not create " + options.algorithm);
    NloptHandle local;
    if (via_auglag || NeedsLocalOptimizer(algorithm)) {
      local.reset(nlopt_create(via_auglag ? algorithm : local_algorithm, n));
      if (!local) throw std::runtime_error("NLopt could not create the local optimiser");
      SetTolerances(local.get(), options, step);
      if (options.population > 0 && via_auglag) {
        Check(nlopt_set_population(local.get(), options.population), "set_population");
      }
      Check(nlopt_set_local_optimizer(main.get(), local.get()), "set_local_optimizer");
    }
    context.opt = main.get();
    Check(nlopt_set_lower_bounds(main.get(), lower.data()), "set_lower_bounds");
    Check(nlopt_set_upper_bounds(main.get(), upper.data()), "set_upper_bounds");
    Check(nlopt_set_min_objective(main.get(), &Objective, &context), "set_min_objective");
    if (m > 0) {
      Check(nlopt_add_inequality_mconstraint(main.get(), m, &Constraints, &context,
                                             constraint_tolerances.data()),
            "add_inequality_mconstraint");
    }
    Check(nlopt_set_maxeval(main.get(), static_cast<int>(std::min<int64_t>(budget, 1 << 30))),
          "set_maxeval");
    SetTolerances(main.get(), options, step);
    if (options.population > 0 && !via_auglag) {
      Check(nlopt_set_population(main.get(), options.population), "set_population");
    }

    Eigen::VectorXd x = starts[k];
    double f = 0.0;
    const nlopt_result code = nlopt_optimize(main.get(), x.data(), &f);
    if (context.error) std::rethrow_exception(context.error);
    forced = context.stop;
    last = forced ? *forced : MapResult(code);
    log << (k ? "; " : "") << "start " << k << ": " << nlopt_result_to_string(code);
  }

  Status status = last;
  std::string message;
  if (forced) {
    message = StopMessage(*forced, tracker);
  } else {
    if (tracker.RemainingEvaluations() <= 0) status = Status::kMaxEvaluations;
    std::ostringstream os;
    os << (via_auglag ? "AUGLAG with " + options.algorithm : options.algorithm) << " ("
       << options.starts << " start(s), " << tracker.evaluations()
       << " evaluations): " << log.str();
    message = os.str();
  }
  return tracker.Finish(status, message);
}

}  // namespace quadtune::optim
