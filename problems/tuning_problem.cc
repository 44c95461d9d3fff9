#include "quadtune/problems/tuning_problem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace quadtune {

TuningProblem::TuningProblem(const CostEvaluator& evaluator, ControllerSpec base,
                             std::vector<TunedGain> gains, std::vector<Requirement> requirements,
                             GainTolerance gain_tolerance)
    : evaluator_(evaluator),
      base_(std::move(base)),
      gains_(std::move(gains)),
      requirements_(std::move(requirements)),
      gain_tolerance_(gain_tolerance) {
  if (gains_.empty()) throw std::invalid_argument("TuningProblem: no gains to tune");
  gain_tolerance_.Validate(Dimension());
  gain_offsets_ = gain_tolerance_.RelativeOffsets(Dimension());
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
  for (const Requirement& r : requirements_) {
    const std::string where = "TuningProblem requirement '" + r.metric + "'";
    if (!std::isfinite(r.limit)) throw std::invalid_argument(where + ": the limit must be finite");
    if (const std::string why = NotARequirementBecause(r.metric); !why.empty())
      throw std::invalid_argument(where + ": " + why);
    if (r.source != Requirement::Source::kHover) continue;
    // Every scenario's loop, not only the front one the linearisation reads:
    // a scenario set's variants may carry a measurement delay of their own.
    for (const Scenario& s : evaluator_.scenarios())
      if (const std::string why = HoverModelMismatch(s); !why.empty())
        throw std::invalid_argument(where + ": scenario '" + s.name + "': " + why);
  }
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
  for (const Requirement& r : requirements_) n.push_back(r.Name());
  return n;
}

ControllerSpec TuningProblem::SpecFor(const Eigen::VectorXd& x) const {
  ControllerSpec spec = base_;
  for (int i = 0; i < Dimension(); ++i) SetGain(&spec, gains_[i].name, x[i]);
  return spec;
}

std::vector<ControllerSpec> TuningProblem::MemberSpecs(const Eigen::VectorXd& x) const {
  std::vector<ControllerSpec> specs;
  specs.reserve(gain_offsets_.size());
  for (const Eigen::VectorXd& offset : gain_offsets_) {
    // Member 0 is x itself, bit for bit (x (1 + 0) == x).
    ControllerSpec spec = base_;
    for (int i = 0; i < Dimension(); ++i) SetGain(&spec, gains_[i].name, x[i] * (1.0 + offset[i]));
    specs.push_back(std::move(spec));
  }
  return specs;
}

std::vector<GainConstraintValue> TuningProblem::ConstraintDetails(const Eigen::VectorXd& x) const {
  const ControllerSpec spec = SpecFor(x);
  std::vector<GainConstraintValue> v;
  const VehicleParams& model = evaluator_.scenarios().front().model;
  for (const GainConstraint& c : constraints_) v.push_back(c.evaluate(spec, model));
  return v;
}

std::vector<double> TuningProblem::EvaluateConstraints(const Eigen::VectorXd& x) const {
  // With requirements on the run, its constraints are those of a whole
  // evaluation (the simulation included).
  if (NeedsRun()) return Evaluate(x).constraints;
  std::vector<double> g;
  for (const GainConstraintValue& c : ConstraintDetails(x)) g.push_back(c.g());
  std::vector<std::optional<double>> values(requirements_.size());
  MeasureHover(SpecFor(x), &values);
  for (size_t r = 0; r < requirements_.size(); ++r)
    g.push_back(requirements_[r].Constraint(values[r]));
  return g;
}

std::vector<std::optional<double>> TuningProblem::RequirementValues(
    const Eigen::VectorXd& x) const {
  const ControllerSpec spec = SpecFor(x);
  std::vector<std::optional<double>> values(requirements_.size());
  MeasureHover(spec, &values);
  if (NeedsRun()) MeasureAfterRun(spec, evaluator_.Evaluate(spec), &values);
  return values;
}

bool TuningProblem::NeedsRun() const {
  return std::any_of(requirements_.begin(), requirements_.end(),
                     [](const Requirement& r) { return r.source != Requirement::Source::kHover; });
}

bool TuningProblem::ReadsErrorIntegrals() const {
  return std::any_of(requirements_.begin(), requirements_.end(), [](const Requirement& r) {
    if (r.source != Requirement::Source::kCost) return false;
    const std::string_view head = std::string_view(r.metric).substr(0, r.metric.find('.'));
    return head == "iae" || head == "ise" || head == "itae";
  });
}

void TuningProblem::MeasureHover(const ControllerSpec& spec,
                                 std::vector<std::optional<double>>* values) const {
  bool any = false;
  for (const Requirement& r : requirements_) any |= r.source == Requirement::Source::kHover;
  if (!any) return;
  // The linearisation is on the controller's model (the one result.json
  // reports), which a scenario set shares: once per candidate.
  const RunMetrics hover = HoverMetrics(HoverModes(evaluator_.scenarios().front(), spec));
  for (size_t r = 0; r < requirements_.size(); ++r)
    if (requirements_[r].source == Requirement::Source::kHover)
      (*values)[r] = hover.Number(requirements_[r].metric);
}

void TuningProblem::MeasureAfterRun(const ControllerSpec& spec, const AggregatedCost& cost,
                                    std::vector<std::optional<double>>* values) const {
  const std::vector<Scenario>& scenarios = evaluator_.scenarios();
  for (size_t s = 0; s < scenarios.size(); ++s) {
    RunMetrics cost_metrics, run_metrics;
    bool have_cost = false, have_run = false;
    for (size_t r = 0; r < requirements_.size(); ++r) {
      const Requirement& req = requirements_[r];
      if (req.source == Requirement::Source::kHover) continue;
      RunMetrics* from = nullptr;
      if (req.source == Requirement::Source::kCost) {
        if (!have_cost) cost_metrics = MeasureCost(cost.members[s]), have_cost = true;
        from = &cost_metrics;
      } else {
        if (!have_run) {
          run_metrics = MeasureRun(scenarios[s], spec, evaluator_.cost(), scenarios[s].simulation);
          have_run = true;
        }
        from = &run_metrics;
      }
      const std::optional<double> v = from->Number(req.metric);
      (*values)[r] = s == 0 ? v : req.Worse((*values)[r], v);
    }
  }
}

std::vector<optim::Scale> TuningProblem::SearchScales() const {
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : gains_)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  return scales;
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
  if (!options.thresholds.empty() && options.thresholds.size() != xs.size())
    throw std::invalid_argument("TuningProblem::EvaluateBatch: thresholds size mismatch");
  // Cheap constraints first (the gains', then the hover requirements'); only
  // the points that need a cost are simulated.
  const size_t first_requirement = constraints_.size();
  std::vector<std::vector<std::optional<double>>> values(
      xs.size(), std::vector<std::optional<double>>(requirements_.size()));
  const auto hover = [&](int64_t i) { MeasureHover(SpecFor(xs[i]), &values[i]); };
  if (options.pool != nullptr)
    options.pool->ParallelFor(static_cast<int64_t>(xs.size()), hover);
  else
    for (size_t i = 0; i < xs.size(); ++i) hover(static_cast<int64_t>(i));
  std::vector<ControllerSpec> specs;
  std::vector<size_t> simulated;
  std::vector<double> thresholds;
  for (size_t i = 0; i < xs.size(); ++i) {
    optim::Evaluation& e = out[i];
    e = optim::Evaluation{};
    for (const GainConstraintValue& c : ConstraintDetails(xs[i])) e.constraints.push_back(c.g());
    for (size_t r = 0; r < requirements_.size(); ++r)
      e.constraints.push_back(requirements_[r].source == Requirement::Source::kHover
                                  ? requirements_[r].Constraint(values[i][r])
                                  : 0.0);
    if (options.skip_cost_when_infeasible &&
        optim::TotalViolation(e.constraints) > options.constraint_tolerance) {
      e.status = optim::EvaluationStatus::kSkippedInfeasible;
      continue;
    }
    for (ControllerSpec& member : MemberSpecs(xs[i])) specs.push_back(std::move(member));
    simulated.push_back(i);
    if (!options.thresholds.empty()) thresholds.push_back(options.thresholds[i]);
  }
  const size_t group = gain_offsets_.size();
  std::vector<AggregatedCost> costs(simulated.size());
  // The optimiser reads J and its terms, and the requirements their own
  // metrics: the output-error integrals only where a requirement names them.
  evaluator_.EvaluateGroups(specs, group, costs, options.pool, thresholds, ReadsErrorIntegrals());
  if (NeedsRun()) {
    // A stopped candidate (early stopping) has no run to read: it cannot
    // beat the feasible personal best that stopped it, whatever its
    // requirements, so they stay unmeasured. Requirements read the
    // candidate's own gains: member 0, whose scenarios come first.
    const auto measure = [&](int64_t k) {
      if (!costs[k].stopped) MeasureAfterRun(specs[k * group], costs[k], &values[simulated[k]]);
    };
    if (options.pool != nullptr)
      options.pool->ParallelFor(static_cast<int64_t>(simulated.size()), measure);
    else
      for (size_t k = 0; k < simulated.size(); ++k) measure(static_cast<int64_t>(k));
    for (size_t k = 0; k < simulated.size(); ++k)
      for (size_t r = 0; r < requirements_.size(); ++r)
        if (requirements_[r].source != Requirement::Source::kHover && !costs[k].stopped)
          out[simulated[k]].constraints[first_requirement + r] =
              requirements_[r].Constraint(values[simulated[k]][r]);
  }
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
