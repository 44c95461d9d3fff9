// A tuning problem: a controller spec whose named gains are searched inside
// bounds, scored by a CostEvaluator (scenario set, cost, aggregation) and
// constrained by the controller's gain constraints and the user's
// requirements (problems/requirement.h). This is what the optimisers in
// optim/ minimise; they see only the optim::Problem interface.
//
// Constraints, in this order: the gain constraints (GAC's Lyapunov bound),
// then one per requirement in the order given. The gain constraints and the
// hover requirements are measured before any simulation, so a point that
// fails them is never simulated when the optimiser asks to skip infeasible
// points; its cost and run requirements are then not measured and count 0
// in its violation (it is infeasible whatever they are, so it is never the
// answer).
//
// With a gain tolerance (problems/gain_tolerance.h), a candidate's cost is
// the aggregate over its gains and their perturbed copies crossed with the
// scenario set (CostEvaluator::EvaluateGroups); constraints and
// requirements are measured at the candidate's own gains.
//
// Parameters are in the gains' own units; wrap the problem in an
// optim::TransformedProblem to search some of them on a log scale.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/controller_spec.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gain_tolerance.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/requirement.h"

namespace quadtune {

struct TunedGain {
  std::string name;    // as understood by SetGain
  double lower = 0.0;  // in the gain's units
  double upper = 0.0;
  bool log_scale = false;         // search log10(gain) (gains spanning decades)
  std::optional<double> initial;  // a starting point (PSO seeds its swarm with it)
};

class TuningProblem : public optim::Problem {
 public:
  // Throws std::invalid_argument for unknown gain names, empty or inverted
  // bounds, a log-scale gain with lower <= 0, or a requirement on a
  // non-finite limit, on a metric that is not a requirement
  // (NotARequirementBecause) or on hover.* where a scenario's loop is not
  // the one linearised (HoverModelMismatch); CheckError for an invalid
  // gain tolerance.
  TuningProblem(const CostEvaluator& evaluator, ControllerSpec base, std::vector<TunedGain> gains,
                std::vector<Requirement> requirements = {}, GainTolerance gain_tolerance = {});

  int Dimension() const override { return static_cast<int>(gains_.size()); }
  Eigen::VectorXd LowerBounds() const override;
  Eigen::VectorXd UpperBounds() const override;
  std::vector<std::string> ParameterNames() const override;
  int NumConstraints() const override {
    return static_cast<int>(constraints_.size() + requirements_.size());
  }
  std::vector<std::string> ConstraintNames() const override;
  std::vector<std::string> ComponentNames() const override { return {"SIVCL", "SST", "SLRS"}; }
  std::vector<double> EvaluateConstraints(const Eigen::VectorXd& x) const override;
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override;

  // The controller spec for a parameter vector (natural units).
  ControllerSpec SpecFor(const Eigen::VectorXd& x) const;
  // The specs a candidate's cost is aggregated over: its own gains first,
  // then each gain-tolerance member's (one spec without a tolerance).
  std::vector<ControllerSpec> MemberSpecs(const Eigen::VectorXd& x) const;
  const GainTolerance& gain_tolerance() const { return gain_tolerance_; }
  // GainTolerance::RelativeOffsets for this problem's gains.
  const std::vector<Eigen::VectorXd>& gain_offsets() const { return gain_offsets_; }
  // Gain constraint values with their limits, for reports.
  std::vector<GainConstraintValue> ConstraintDetails(const Eigen::VectorXd& x) const;
  // Each requirement's value at x (the worst over the scenario set; nullopt
  // when it does not exist), for reports. Simulates unless every
  // requirement is a hover one.
  std::vector<std::optional<double>> RequirementValues(const Eigen::VectorXd& x) const;
  const std::vector<Requirement>& requirements() const { return requirements_; }
  // A requirement of source kCost on iae, ise or itae: the only cost
  // metrics that need the runs' output-error integrals, which a batch
  // otherwise skips (CostEvaluator::Evaluate's error_integrals).
  bool ReadsErrorIntegrals() const;
  const std::vector<TunedGain>& gains() const { return gains_; }
  const ControllerSpec& base() const { return base_; }
  const CostEvaluator& evaluator() const { return evaluator_; }
  // The starting point: each gain's `initial`, else its value in the base spec
  // clamped into the bounds.
  Eigen::VectorXd InitialPoint() const;
  // How each gain is searched (log10 for a log_scale gain), in gain order:
  // what optim::TransformedProblem takes. The one place the flag becomes a
  // scale.
  std::vector<optim::Scale> SearchScales() const;
  // Simulated candidates whose run diverged in some scenario (all threads;
  // with a gain tolerance, in some scenario at some gain set).
  int64_t diverged_candidates() const { return diverged_.load(); }

 private:
  const CostEvaluator& evaluator_;
  ControllerSpec base_;
  std::vector<TunedGain> gains_;
  // values[r] for each requirement of source kHover.
  void MeasureHover(const ControllerSpec& spec, std::vector<std::optional<double>>* values) const;
  // values[r] for each requirement of source kCost or kRun, from the
  // candidate's cost (kRun simulates each scenario again, observed).
  void MeasureAfterRun(const ControllerSpec& spec, const AggregatedCost& cost,
                       std::vector<std::optional<double>>* values) const;
  bool NeedsRun() const;  // a requirement of source kCost or kRun

  std::vector<GainConstraint> constraints_;
  std::vector<Requirement> requirements_;
  GainTolerance gain_tolerance_;
  std::vector<Eigen::VectorXd> gain_offsets_;
  mutable std::atomic<int64_t> diverged_{0};
};

}  // namespace quadtune
