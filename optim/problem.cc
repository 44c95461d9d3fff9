#include "quadtune/optim/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace quadtune::optim {
namespace {

std::vector<std::string> NumberedNames(const std::string& prefix, int count) {
  std::vector<std::string> names;
  names.reserve(count);
  for (int i = 0; i < count; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

void CheckBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                 const std::string& owner) {
  if (lower.size() == 0) {
    throw std::invalid_argument("Invalid " + owner + " dimension = 0: must be > 0");
  }
  if (lower.size() != upper.size()) {
    std::ostringstream os;
    os << "Invalid " << owner << " bounds: lower has " << lower.size() << " entries, upper has "
       << upper.size();
    throw std::invalid_argument(os.str());
  }
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (const std::string rule = SearchIntervalRule(lower[i], upper[i]); !rule.empty()) {
      std::ostringstream os;
      os << "Invalid " << owner << " bounds[" << i << "] = [" << lower[i] << ", " << upper[i]
         << "]: " << rule;
      throw std::invalid_argument(os.str());
    }
  }
}

}  // namespace

std::string SearchIntervalRule(double lower, double upper) {
  if (!std::isfinite(lower) || !std::isfinite(upper) || lower > upper)
    return "must be finite with lower <= upper";
  const double width = upper - lower;
  if (!std::isfinite(std::max(std::fabs(lower), std::fabs(upper)) + width))
    return "the interval widened by its width on either side must stay finite (max(|lower|, "
           "|upper|) + (upper - lower) below 1.8e308): an optimiser moves by up to the width";
  return "";
}

std::string ToString(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::kNotEvaluated: return "not_evaluated";
    case EvaluationStatus::kOk: return "ok";
    case EvaluationStatus::kSkippedInfeasible: return "skipped_infeasible";
    case EvaluationStatus::kDiverged: return "diverged";
    case EvaluationStatus::kStopped: return "stopped";
  }
  return "unknown";
}

double TotalViolation(std::span<const double> constraints) {
  double violation = 0.0;
  for (double g : constraints) {
    // A NaN constraint counts as infinitely violated, never as satisfied.
    if (std::isnan(g)) return std::numeric_limits<double>::infinity();
    if (g > 0.0) violation += g;
  }
  return violation;
}

std::vector<std::string> Problem::ParameterNames() const { return NumberedNames("x", Dimension()); }

std::vector<std::string> Problem::ConstraintNames() const {
  return NumberedNames("g", NumConstraints());
}

std::vector<double> Problem::EvaluateConstraints(const Eigen::VectorXd&) const { return {}; }

Evaluation Problem::Evaluate(const Eigen::VectorXd& x, const EvaluateOptions& options) const {
  Evaluation out;
  EvaluateBatch(std::span<const Eigen::VectorXd>(&x, 1), std::span<Evaluation>(&out, 1), options);
  return out;
}

void ValidateProblem(const Problem& problem) {
  const int n = problem.Dimension();
  if (n <= 0) {
    throw std::invalid_argument("Invalid Problem::Dimension() = " + std::to_string(n) +
                                ": must be > 0");
  }
  const Eigen::VectorXd lower = problem.LowerBounds();
  const Eigen::VectorXd upper = problem.UpperBounds();
  if (lower.size() != n || upper.size() != n) {
    std::ostringstream os;
    os << "Invalid Problem bounds: sizes " << lower.size() << " and " << upper.size()
       << " differ from Dimension() = " << n;
    throw std::invalid_argument(os.str());
  }
  CheckBounds(lower, upper, "Problem");
  if (problem.ParameterNames().size() != static_cast<size_t>(n)) {
    throw std::invalid_argument(
        "Invalid Problem::ParameterNames(): " + std::to_string(problem.ParameterNames().size()) +
        " names for dimension " + std::to_string(n));
  }
  const int m = problem.NumConstraints();
  if (m < 0 || problem.ConstraintNames().size() != static_cast<size_t>(m)) {
    throw std::invalid_argument(
        "Invalid Problem::ConstraintNames(): " + std::to_string(problem.ConstraintNames().size()) +
        " names for " + std::to_string(m) + " constraints");
  }
}

FunctionProblem::FunctionProblem(Eigen::VectorXd lower, Eigen::VectorXd upper, Function cost)
    : lower_(std::move(lower)), upper_(std::move(upper)), cost_(std::move(cost)) {
  CheckBounds(lower_, upper_, "FunctionProblem");
  if (!cost_) throw std::invalid_argument("Invalid FunctionProblem cost: must be a callable");
}

FunctionProblem& FunctionProblem::AddConstraint(std::string name, Function constraint) {
  if (!constraint) {
    throw std::invalid_argument("Invalid FunctionProblem constraint '" + name +
                                "': must be a callable");
  }
  constraints_.push_back(std::move(constraint));
  constraint_names_.push_back(std::move(name));
  return *this;
}

FunctionProblem& FunctionProblem::SetParameterNames(std::vector<std::string> names) {
  if (names.size() != static_cast<size_t>(Dimension())) {
    throw std::invalid_argument(
        "Invalid FunctionProblem parameter names: " + std::to_string(names.size()) +
        " names for dimension " + std::to_string(Dimension()));
  }
  parameter_names_ = std::move(names);
  return *this;
}

std::vector<std::string> FunctionProblem::ParameterNames() const {
  return parameter_names_.empty() ? Problem::ParameterNames() : parameter_names_;
}

std::vector<double> FunctionProblem::EvaluateConstraints(const Eigen::VectorXd& x) const {
  std::vector<double> g(constraints_.size());
  for (size_t j = 0; j < constraints_.size(); ++j) g[j] = constraints_[j](x);
  return g;
}

void FunctionProblem::EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                                    const EvaluateOptions& options) const {
  if (xs.size() != out.size()) {
    throw std::invalid_argument("FunctionProblem::EvaluateBatch: " + std::to_string(xs.size()) +
                                " points but " + std::to_string(out.size()) + " outputs");
  }
  ParallelFor(options.pool, static_cast<int64_t>(xs.size()), [&](int64_t i) {
    Evaluation& e = out[i];
    e = Evaluation{};
    e.constraints = EvaluateConstraints(xs[i]);
    if (options.skip_cost_when_infeasible &&
        TotalViolation(e.constraints) > options.constraint_tolerance) {
      e.status = EvaluationStatus::kSkippedInfeasible;
      return;
    }
    cost_calls_.value.fetch_add(1, std::memory_order_relaxed);
    const double f = cost_(xs[i]);
    if (std::isfinite(f)) {
      e.cost = f;
      e.status = EvaluationStatus::kOk;
    } else {
      e.status = EvaluationStatus::kDiverged;
    }
  });
}

}  // namespace quadtune::optim
