#include "problems/tuning_problem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadtune {

TuningProblem::TuningProblem(const CostEvaluator& evaluator, ControllerSpec base,
                             std::vector<TunedGain> gains)
    : evaluator_(evaluator), base_(std::move(base)), gains_(std::move(gains)) {
  if (gains_.empty()) throw std::invalid_argument("TuningProblem: no gains to tune");
  for (size_t i = 0; i < gains_.size(); ++i) {
    const TunedGain& g = gains_[i];
    const std::string where = "TuningProblem gain '" + g.name + "'";
    GetGain(base_, g.name);  // throws for an unknown name, listing the known ones
    for (size_t j = 0; j < i; ++j)
      if (gains_[j].name == g.name) throw std::invalid_argument(where + ": listed twice");
    if (!std::isfinite(g.lower) || !std::isfinite(g.upper) || !(g.lower < g.upper))
      throw std::invalid_argument(where + ": lower bound must be finite and below the upper bound");
    if (g.log_scale && !(g.lower > 0.0))
      throw std::invalid_argument(where + ": a log-scale gain needs lower > 0");
    if (g.initial && !(*g.initial >= g.lower && *g.initial <= g.upper))
      throw std::invalid_argument(where + ": initial value lies outside [lower, upper]");
  }
  constraints_ = GainConstraints(base_);
}

Eigen::VectorXd TuningProblem::LowerBounds() const {
  Eigen::VectorXd v(Dimension());
  for (int i = 0; i < Dimension(); ++i) v[i] = gains_[i].lower;
  return v;
}

Eigen::VectorXd TuningProblem::UpperBounds() const {
  Eigen::VectorXd v(Dimension());
  for (int i = 0; i < Dimension(); ++i) v[i] = gains_[i].upper;
  return v;
}

std::vector<std::string> TuningProblem::ParameterNames() const {
  std::vector<std::string> n;
  for (const TunedGain& g : gains_) n.push_back(g.name);
  return n;
}

std::vector<std::string> TuningProblem::ConstraintNames() const {
  std::vector<std::string> n;
  for (const GainConstraint& c : constraints_) n.push_back(c.name);
  return n;
}

ControllerSpec TuningProblem::SpecFor(const Eigen::VectorXd& x) const {
  ControllerSpec spec = base_;
  for (int i = 0; i < Dimension(); ++i) SetGain(&spec, gains_[i].name, x[i]);
  return spec;
}

std::vector<GainConstraintValue> TuningProblem::ConstraintDetails(const Eigen::VectorXd& x) const {
  const ControllerSpec spec = SpecFor(x);
  std::vector<GainConstraintValue> v;
  const VehicleParams& model = evaluator_.scenarios().front().model;
  for (const GainConstraint& c : constraints_) v.push_back(c.evaluate(spec, model));
  return v;
}

std::vector<double> TuningProblem::EvaluateConstraints(const Eigen::VectorXd& x) const {
  std::vector<double> g;
  for (const GainConstraintValue& c : ConstraintDetails(x)) g.push_back(c.g());
  return g;
}

Eigen::VectorXd TuningProblem::InitialPoint() const {
  Eigen::VectorXd x(Dimension());
  for (int i = 0; i < Dimension(); ++i) {
    const TunedGain& g = gains_[i];
    x[i] = g.initial ? *g.initial : std::clamp(GetGain(base_, g.name), g.lower, g.upper);
  }
  return x;
}

void TuningProblem::EvaluateBatch(std::span<const Eigen::VectorXd> xs,
                                  std::span<optim::Evaluation> out,
                                  const optim::EvaluateOptions& options) const {
  if (xs.size() != out.size())
    throw std::invalid_argument("TuningProblem::EvaluateBatch: size mismatch");
  // Cheap constraints first; only the points that need a cost are simulated.
  if (!options.thresholds.empty() && options.thresholds.size() != xs.size())
    throw std::invalid_argument("TuningProblem::EvaluateBatch: thresholds size mismatch");
  std::vector<ControllerSpec> specs;
  std::vector<size_t> simulated;
  std::vector<double> thresholds;
  for (size_t i = 0; i < xs.size(); ++i) {
    optim::Evaluation& e = out[i];
    e = optim::Evaluation{};
    e.constraints = EvaluateConstraints(xs[i]);
    if (options.skip_cost_when_infeasible &&
        optim::TotalViolation(e.constraints) > options.constraint_tolerance) {
      e.status = optim::EvaluationStatus::kSkippedInfeasible;
      continue;
    }
    specs.push_back(SpecFor(xs[i]));
    simulated.push_back(i);
    if (!options.thresholds.empty()) thresholds.push_back(options.thresholds[i]);
  }
  std::vector<AggregatedCost> costs(specs.size());
  evaluator_.Evaluate(specs, costs, options.pool, thresholds);
  for (size_t k = 0; k < simulated.size(); ++k) {
    optim::Evaluation& e = out[simulated[k]];
    const AggregatedCost& c = costs[k];
    if (c.stopped) {  // cost >= the threshold (early stopping)
      e.status = optim::EvaluationStatus::kStopped;
      e.stopped_above = thresholds[k];
      continue;
    }
    // A diverged run keeps its finite ranking cost (core/cost.h): optimisers
    // see a large number, never NaN or infinity.
    e.status = optim::EvaluationStatus::kOk;
    e.cost = c.J;
    e.components = {c.SIVCL, c.SST, c.SLRS};
    if (c.any_diverged) diverged_.fetch_add(1);
  }
}

}  // namespace quadtune
