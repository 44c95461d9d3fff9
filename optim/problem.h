// The interface every optimiser sees: a box-bounded minimisation problem
//
//   minimise  f(x)   subject to   lower <= x <= upper,   g_j(x) <= 0,
//
// in the optimiser's *search* coordinates, evaluated a batch at a time.
// Also FunctionProblem, an adaptor from plain std::functions for tests and
// benchmarks. Nothing here knows what the parameters mean.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "quadtune/optim/parallel_for.h"

namespace quadtune::optim {

// What became of one point of a batch.
enum class EvaluationStatus {
  kNotEvaluated,       // nothing was computed (default of a fresh Evaluation)
  kOk,                 // cost, components and constraints are all valid
  kSkippedInfeasible,  // constraints valid, cost skipped: point is infeasible
  kDiverged,           // the evaluation ran but its cost is not finite; cost = +inf
  // Early stopping: the cost is >= the threshold the optimiser passed
  // (EvaluateOptions::thresholds), proven by a bound or found at the end;
  // cost = +inf and components empty, constraints filled.
  kStopped,
};
std::string ToString(EvaluationStatus status);

// One point's outcome. Constraint values are filled whenever status is kOk,
// kSkippedInfeasible or kDiverged.
struct Evaluation {
  EvaluationStatus status = EvaluationStatus::kNotEvaluated;
  // Total cost f(x); +inf unless status == kOk.
  double cost = std::numeric_limits<double>::infinity();
  // Named parts of the cost (Problem::ComponentNames order); empty when the
  // problem has none or the cost was not computed.
  std::vector<double> components;
  // g_j(x), j < NumConstraints(); the point is feasible when every g_j <= 0.
  std::vector<double> constraints;
  // The threshold that stopped it, when status == kStopped (0 otherwise):
  // the threshold, not the bound at the stop, so that the record does not
  // depend on when the stop happened.
  double stopped_above = 0.0;

  bool evaluated() const { return status == EvaluationStatus::kOk; }
};

// Sum_j max(0, g_j): the total constraint violation used by Deb's rules.
double TotalViolation(std::span<const double> constraints);

// How a batch should be evaluated.
struct EvaluateOptions {
  // When true, a point whose TotalViolation exceeds constraint_tolerance gets
  // status kSkippedInfeasible and its (expensive) cost is never computed.
  // Optimisers that rank infeasible points by violation alone (PSO with
  // Deb's rules) ask for this; those that need f everywhere do not.
  bool skip_cost_when_infeasible = false;
  // Violation at or below which a point counts as feasible.
  double constraint_tolerance = 0.0;
  // Where the batch may run in parallel; null runs it on the caller. Owned by
  // the optimiser run, which makes one per run.
  ThreadPool* pool = nullptr;
  // Early stopping: empty (none), or one threshold per point of the batch
  // (+inf: none for that point). A problem may stop computing a point's cost
  // once it is proven >= its threshold and report kStopped; it must report
  // kStopped for a point exactly when its cost is >= a finite threshold, so
  // that the outcome does not depend on when the proof came. A problem may
  // also ignore thresholds. Optimisers pass only thresholds whose points
  // cannot change their decisions (PSO: a feasible personal best).
  std::span<const double> thresholds;
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual int Dimension() const = 0;
  // Box bounds in search coordinates; finite, lower <= upper elementwise.
  virtual Eigen::VectorXd LowerBounds() const = 0;
  virtual Eigen::VectorXd UpperBounds() const = 0;
  // One name per parameter; defaults to x0, x1, ...
  virtual std::vector<std::string> ParameterNames() const;

  // Inequality constraints g_j(x) <= 0; none by default.
  virtual int NumConstraints() const { return 0; }
  // One name per constraint; defaults to g0, g1, ...
  virtual std::vector<std::string> ConstraintNames() const;
  // Names of Evaluation::components; none by default.
  virtual std::vector<std::string> ComponentNames() const { return {}; }

  // The constraints alone, assumed cheap next to the cost. Default: none.
  virtual std::vector<double> EvaluateConstraints(const Eigen::VectorXd& x) const;

  // Fills out[i] for xs[i], i < xs.size() == out.size(). Must write by index
  // only, so results are identical whatever options.pool is. Must be safe to
  // call from one thread while the problem is shared read-only.
  virtual void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                             const EvaluateOptions& options) const = 0;

  // A batch of one, for convenience.
  Evaluation Evaluate(const Eigen::VectorXd& x, const EvaluateOptions& options = {}) const;
};

// A Problem that wraps another and forwards everything except EvaluateBatch:
// the base of wrappers that change only how a batch is evaluated (timing it,
// spreading it over MPI ranks).
class ForwardingProblem : public Problem {
 public:
  explicit ForwardingProblem(const Problem& inner) : inner_(inner) {}
  int Dimension() const override { return inner_.Dimension(); }
  Eigen::VectorXd LowerBounds() const override { return inner_.LowerBounds(); }
  Eigen::VectorXd UpperBounds() const override { return inner_.UpperBounds(); }
  std::vector<std::string> ParameterNames() const override { return inner_.ParameterNames(); }
  int NumConstraints() const override { return inner_.NumConstraints(); }
  std::vector<std::string> ConstraintNames() const override { return inner_.ConstraintNames(); }
  std::vector<std::string> ComponentNames() const override { return inner_.ComponentNames(); }
  std::vector<double> EvaluateConstraints(const Eigen::VectorXd& x) const override {
    return inner_.EvaluateConstraints(x);
  }
  const Problem& inner() const { return inner_; }

 protected:
  const Problem& inner_;
};

// The rule a search interval [lower, upper] breaks, or "" when it is one:
// both ends finite, lower <= upper, and the interval widened by its width on
// either side still finite (max(|lower|, |upper|) + (upper - lower) below
// DBL_MAX, about 1.8e308). The optimisers move by up to the width (a PSO
// velocity, a reflection at a bound, a Latin hypercube stratum, a start
// drawn in the box): past that, a candidate became inf or NaN, which the
// objective was handed and a result could return.
std::string SearchIntervalRule(double lower, double upper);

// Throws std::invalid_argument naming the problem's first inconsistency:
// non-positive dimension, bound vectors of the wrong size, bounds that are
// no search interval (SearchIntervalRule), name lists of the wrong length.
void ValidateProblem(const Problem& problem);

// A Problem built from functions: f(x) and any number of g_j(x) <= 0.
// The batch runs in parallel on options.pool, so the functions must be safe
// to call concurrently. A non-finite f gives status kDiverged.
class FunctionProblem : public Problem {
 public:
  using Function = std::function<double(const Eigen::VectorXd&)>;

  // Throws std::invalid_argument if the bounds differ in size, are empty,
  // no search interval (SearchIntervalRule, naming the index), or cost is
  // empty.
  FunctionProblem(Eigen::VectorXd lower, Eigen::VectorXd upper, Function cost);

  // Adds g(x) <= 0 under `name`; returns *this for chaining.
  FunctionProblem& AddConstraint(std::string name, Function constraint);
  // Throws std::invalid_argument when names.size() != Dimension().
  FunctionProblem& SetParameterNames(std::vector<std::string> names);

  int Dimension() const override { return static_cast<int>(lower_.size()); }
  Eigen::VectorXd LowerBounds() const override { return lower_; }
  Eigen::VectorXd UpperBounds() const override { return upper_; }
  std::vector<std::string> ParameterNames() const override;
  int NumConstraints() const override { return static_cast<int>(constraints_.size()); }
  std::vector<std::string> ConstraintNames() const override { return constraint_names_; }
  std::vector<double> EvaluateConstraints(const Eigen::VectorXd& x) const override;
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                     const EvaluateOptions& options) const override;

  // How many times f has been called so far (all threads), for tests that
  // check an optimiser's evaluation accounting or cost skipping.
  int64_t CostCalls() const { return cost_calls_.value.load(); }

 private:
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  Function cost_;
  std::vector<Function> constraints_;
  std::vector<std::string> constraint_names_;
  std::vector<std::string> parameter_names_;
  // An atomic that copies its value, so FunctionProblem stays copyable.
  struct Counter {
    std::atomic<int64_t> value{0};
    Counter() = default;
    Counter(const Counter& other) : value(other.value.load()) {}
    Counter& operator=(const Counter& other) {
      value = other.value.load();
      return *this;
    }
  };
  mutable Counter cost_calls_;
};

}  // namespace quadtune::optim
