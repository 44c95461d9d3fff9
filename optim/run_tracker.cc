#include "quadtune/optim/run_tracker.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"
#include "quadtune/optim/problem.h"

namespace quadtune::optim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double CostOrInf(const Evaluation& e) { return e.status == EvaluationStatus::kOk ? e.cost : kInf; }
}  // namespace

bool DebBetter(const Evaluation& a, const Evaluation& b, double tolerance) {
  if (b.status == EvaluationStatus::kNotEvaluated)
    return a.status != EvaluationStatus::kNotEvaluated;
  if (a.status == EvaluationStatus::kNotEvaluated) return false;
  const double va = TotalViolation(a.constraints);
  const double vb = TotalViolation(b.constraints);
  const bool fa = va <= tolerance;
  const bool fb = vb <= tolerance;
  if (fa != fb) return fa;
  if (!fa) return va < vb;
  return CostOrInf(a) < CostOrInf(b);
}

void RunOptions::Validate() const {
  constexpr const char* kStruct = "RunOptions";
  if (!seed.has_value())
    CheckFail(kStruct, "seed", "unset", "must be set explicitly (no random default)");
  CheckGt(kStruct, "max_evaluations", max_evaluations, int64_t{0});
  CheckThat(max_iterations >= 0, kStruct, "max_iterations", max_iterations,
            "must be >= 0 (0 = no limit)");
  CheckGe(kStruct, "threads", threads, 1);
  CheckThat(!std::isnan(target_cost), kStruct, "target_cost", target_cost,
            "must be a number (-inf disables it)");
  CheckNonNegative(kStruct, "constraint_tolerance", constraint_tolerance);
}

void RunOptions::Validate(const Problem& problem) const {
  Validate();
  ValidateProblem(problem);
  const Eigen::VectorXd lower = problem.LowerBounds();
  const Eigen::VectorXd upper = problem.UpperBounds();
  for (size_t k = 0; k < initial_points.size(); ++k) {
    const Eigen::VectorXd& x = initial_points[k];
    if (x.size() != problem.Dimension()) {
      CheckFail("RunOptions", Indexed("initial_points", k), "",
                "size " + std::to_string(x.size()) + " differs from the problem dimension " +
                    std::to_string(problem.Dimension()));
    }
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if (!(x[i] >= lower[i] && x[i] <= upper[i]))
        CheckFail("RunOptions", Indexed("initial_points", k) + "[" + std::to_string(i) + "]",
                  CheckValueText(x[i]),
                  "must lie within the bounds [" + CheckValueText(lower[i]) + ", " +
                      CheckValueText(upper[i]) + "]");
    }
  }
}

RunTracker::RunTracker(const Problem& problem, const RunOptions& options, std::string optimizer)
    : problem_(problem),
      options_(options),
      optimizer_(std::move(optimizer)),
      start_(std::chrono::steady_clock::now()) {}

bool RunTracker::Record(const Eigen::VectorXd& x, const Evaluation& evaluation) {
  ++evaluations_;
  // A stopped point costs at least its threshold, which a best already
  // seen meets: it is never the best (and its cost is unknown).
  if (evaluation.status == EvaluationStatus::kStopped) return false;
  if (!has_best_ || DebBetter(evaluation, best_, options_.constraint_tolerance)) {
    best_x_ = x;
    best_ = evaluation;
    has_best_ = true;
    return true;
  }
  return false;
}

bool RunTracker::BestFeasible() const {
  return has_best_ && TotalViolation(best_.constraints) <= options_.constraint_tolerance;
}

double RunTracker::BestFeasibleCost() const { return BestFeasible() ? CostOrInf(best_) : kInf; }

bool RunTracker::TargetReached() const {
  return BestFeasible() && best_.status == EvaluationStatus::kOk &&
         best_.cost <= options_.target_cost;
}

std::optional<Status> RunTracker::EndIteration(int64_t next_batch_size) {
  ++iterations_;
  history_.push_back({evaluations_, iterations_, BestFeasibleCost()});
  if (TargetReached()) return Status::kTargetReached;
  if (options_.callback &&
      options_.callback(Progress{evaluations_, iterations_, BestFeasibleCost(), BestFeasible()})) {
    return Status::kStoppedByCallback;
  }
  if (options_.max_iterations > 0 && iterations_ >= options_.max_iterations) {
    return Status::kMaxIterations;
  }
  if (RemainingEvaluations() < std::max<int64_t>(next_batch_size, 1)) {
    return Status::kMaxEvaluations;
  }
  return std::nullopt;
}

void RunTracker::Restore(Eigen::VectorXd best_x, Evaluation best, std::vector<HistoryEntry> history,
                         int64_t evaluations, int64_t iterations) {
  best_x_ = std::move(best_x);
  best_ = std::move(best);
  has_best_ = best_.status != EvaluationStatus::kNotEvaluated;
  history_ = std::move(history);
  evaluations_ = evaluations;
  iterations_ = iterations;
}

Result RunTracker::Finish(Status status, std::string message) const {
  Result result;
  result.optimizer = optimizer_;
  result.seed = options_.seed.value_or(0);
  result.best_x = best_x_;
  result.best_cost = CostOrInf(best_);
  result.best_components = best_.components;
  result.best_constraints = best_.constraints;
  result.feasible = BestFeasible();
  result.history = history_;
  result.evaluations = evaluations_;
  result.iterations = iterations_;
  result.wall_time_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const bool budget_like = status == Status::kConverged || status == Status::kMaxEvaluations ||
                           status == Status::kMaxIterations || status == Status::kStalled;
  if (budget_like && !result.feasible && problem_.NumConstraints() > 0) {
    std::ostringstream os;
    os << "no feasible point found (best total violation " << TotalViolation(best_.constraints)
       << " > tolerance " << options_.constraint_tolerance << "); stopped: " << message;
    status = Status::kInfeasible;
    message = os.str();
  }
  result.status = status;
  result.message = std::move(message);
  return result;
}

std::string StopMessage(Status status, const RunTracker& tracker) {
  std::ostringstream os;
  const RunOptions& o = tracker.options();
  switch (status) {
    case Status::kTargetReached:
      os << "target cost " << o.target_cost << " reached: best cost " << tracker.BestFeasibleCost()
         << " after " << tracker.evaluations() << " evaluations";
      break;
    case Status::kStoppedByCallback:
      os << "progress callback asked to stop after " << tracker.evaluations() << " evaluations, "
         << tracker.iterations() << " iterations";
      break;
    case Status::kMaxIterations:
      os << "iteration budget of " << o.max_iterations << " spent";
      break;
    case Status::kMaxEvaluations:
      os << "evaluation budget of " << o.max_evaluations << " spent (" << tracker.evaluations()
         << " used)";
      break;
    default: os << ToString(status);
  }
  return os.str();
}

}  // namespace quadtune::optim
