#include "quadtune/problems/cost_evaluator.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

#include "quadtune/core/simd.h"
#include "quadtune/core/simulator.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune {

CostEvaluator::CostEvaluator(std::vector<Scenario> scenarios, CostOptions cost,
                             AggregationOptions aggregation)
    : scenarios_(std::move(scenarios)),
      cost_(std::move(cost)),
      aggregation_(std::move(aggregation)) {
  if (scenarios_.empty()) throw std::invalid_argument("CostEvaluator: the scenario set is empty");
  aggregation_.Validate(scenarios_.size());
  for (const Scenario& s : scenarios_) s.Validate();
  lanes_ = NativeLaneWidth();
  set_signal_tables(true);
}

void CostEvaluator::set_signal_tables(bool on) {
  if (on)
    AttachSignalTables(&scenarios_);
  else
    for (Scenario& s : scenarios_) s.signal_table = nullptr;
  signal_tables_ = on;
}

void CostEvaluator::set_lanes(int lanes) {
  RequireSupportedLaneWidth(lanes);
  lanes_ = lanes;
}

CostEvaluator CostEvaluator::FromSampling(const Scenario& nominal, const ScenarioSampling& sampling,
                                          CostOptions cost, AggregationOptions aggregation) {
  return CostEvaluator(SampleScenarios(nominal, sampling), std::move(cost), std::move(aggregation));
}

namespace {

// sum_s shares_s * costs_s in set order, as Evaluate aggregates: a
// non-decreasing function of every cost (non-negative shares; max and CVaR
// as sums over the worst), so on lower bounds of the costs it is a lower
// bound of the aggregate.
double Aggregate(const std::vector<double>& costs, const AggregationOptions& aggregation) {
  const std::vector<double> shares = AggregationShares(costs, aggregation);
  double J = 0.0;
  for (size_t s = 0; s < costs.size(); ++s) J += shares[s] * costs[s];
  return J;
}

// The early-stopping state of one Evaluate call: per spec its threshold,
// the latest lower bound of each scenario's cost (exact once the scenario
// has finished), and whether the spec is proven >= its threshold. Work
// items of one spec's scenarios run on any thread in any order; what they
// share is monotone (bounds only grow, `stopped` only turns true), so a
// stale read only makes a bound weaker, never wrong.
class StopState {
 public:
  // Spec i is member i % group_size of candidate i / group_size; a
  // candidate's thresholds, bounds and stop flag cover all its members'
  // scenarios, (member, scenario) in that order.
  StopState(std::span<const double> thresholds, size_t n_scen, size_t group_size,
            const CostOptions& cost, const AggregationOptions& aggregation)
      : thresholds_(thresholds),
        n_scen_(n_scen),
        group_(group_size),
        n_members_(n_scen * group_size),
        cost_(cost),
        aggregation_(aggregation),
        bounds_(thresholds.size() * n_members_),
        stopped_(thresholds.size()),
        updates_(thresholds.size()) {
    for (auto& b : bounds_) b.store(0.0, std::memory_order_relaxed);  // every J >= 0
    for (auto& f : stopped_) f.store(false, std::memory_order_relaxed);
    for (auto& u : updates_) u.store(0, std::memory_order_relaxed);
    // A crossed set of many members: the aggregate of the bounds (a sort
    // for max and CVaR) on every check of every run would cost more than
    // the runs. Beyond 16 members a candidate's running bounds are
    // aggregated on every stride-th check only (finished runs always);
    // that only delays a stop, and whether a candidate is stopped never
    // depends on when it was caught (Evaluate's final test).
    stride_ = std::max<size_t>(1, n_members_ / 16);
    // One scenario: Update's aggregate is 0 + share * b, and the share does
    // not depend on the cost; with share 1 (every rule but a weighted sum
    // with another weight) that is b itself, so b >= threshold is exactly
    // Update's test and the simulator may skip the lanes below it.
    single_unit_share_ = n_members_ == 1 && AggregationShares({0.0}, aggregation)[0] == 1.0;
  }

  bool HasThreshold(size_t spec) const { return thresholds_[spec / group_] < kNoThreshold; }
  bool Stopped(size_t spec) const {
    return stopped_[spec / group_].load(std::memory_order_relaxed);
  }

  // Records scenario s's bound `b` for `spec` (`exact`: a finished run's
  // cost); true when the spec's candidate is proven to cost >= its
  // threshold.
  bool Update(size_t spec, size_t s, double b, bool exact = false) {
    if (Stopped(spec)) return true;
    const size_t c = spec / group_;
    bounds_[c * n_members_ + (spec % group_) * n_scen_ + s].store(b, std::memory_order_relaxed);
    if (!exact && stride_ > 1 && updates_[c].fetch_add(1, std::memory_order_relaxed) % stride_ != 0)
      return false;
    std::vector<double> costs(n_members_);
    for (size_t k = 0; k < n_members_; ++k)
      costs[k] = bounds_[c * n_members_ + k].load(std::memory_order_relaxed);
    double bound = Aggregate(costs, aggregation_);
    if (n_members_ > 1) {
      // Max and CVaR pick their worst members from the bounds, not from the
      // final costs, and sum them in set order: exact arithmetic orders the
      // two sums, rounding might not by a few ulps. This margin, above the
      // n 2^-53 relative error of either sum of n terms (and 1e-12, as before,
      // for every set up to about 2250 members), keeps the bound below the
      // aggregate in floating point.
      bound -= std::max(1e-12, 4.0 * static_cast<double>(n_members_ + 1) * 0x1p-53) * bound;
    }
    if (bound >= thresholds_[c]) {
      stopped_[c].store(true, std::memory_order_relaxed);
      return true;
    }
    return false;
  }
  const CostOptions& cost() const { return cost_; }
  // A bound below this cannot make Update return true (EarlyStopRule::cutoff).
  double Cutoff(size_t spec) const {
    if (!HasThreshold(spec)) return kNoThreshold;
    return single_unit_share_ ? thresholds_[spec / group_]
                              : -std::numeric_limits<double>::infinity();
  }

  static constexpr double kNoThreshold = std::numeric_limits<double>::infinity();

 private:
  std::span<const double> thresholds_;
  size_t n_scen_, group_, n_members_;
  const CostOptions& cost_;
  const AggregationOptions& aggregation_;
  std::vector<std::atomic<double>> bounds_;
  std::vector<std::atomic<bool>> stopped_;
  std::vector<std::atomic<uint32_t>> updates_;
  size_t stride_ = 1;
  bool single_unit_share_ = false;
};

// The simulator's view of StopState for one batch: lane l is spec
// first + l of scenario s; lanes beyond `count` are padding, stopped at once.
class BatchStopRule : public EarlyStopRule {
 public:
  BatchStopRule(StopState* state, size_t first, int count, size_t scenario)
      : state_(state), first_(first), count_(count), scenario_(scenario) {}
  const CostOptions& cost() const override { return state_->cost(); }
  double cutoff(int lane) const override {
    if (lane >= count_) return -std::numeric_limits<double>::infinity();
    return state_->Cutoff(first_ + static_cast<size_t>(lane));
  }
  bool ShouldStop(int lane, double, double bound) override {
    if (lane >= count_) return true;
    const size_t spec = first_ + static_cast<size_t>(lane);
    if (!state_->HasThreshold(spec)) return false;
    const bool stop = state_->Update(spec, scenario_, bound);
    if (stop) stopped_lanes_ |= 1u << lane;
    return stop;
  }
  bool LaneStopped(int lane) const { return (stopped_lanes_ >> lane) & 1u; }

 private:
  StopState* state_;
  size_t first_;
  int count_;
  size_t scenario_;
  uint32_t stopped_lanes_ = 0;
};

}  // namespace

std::vector<LanePack> CutIntoLanePacks(std::span<const ControllerSpec> specs, int lanes) {
  std::vector<LanePack> packs;
  for (size_t i = 0; i < specs.size();) {
    size_t j = i + 1;
    while (j < specs.size() && j - i < static_cast<size_t>(lanes) &&
           CanShareLanes(specs[i], specs[j]))
      ++j;
    packs.push_back({i, j});
    i = j;
  }
  return packs;
}

AggregationOptions CrossedAggregation(const AggregationOptions& aggregation, size_t num_scenarios,
                                      size_t group_size) {
  AggregationOptions crossed = aggregation;
  if (group_size == 1 || aggregation.rule != Aggregation::kWeightedSum) return crossed;
  crossed.weights.clear();
  for (size_t g = 0; g < group_size; ++g)
    for (size_t s = 0; s < num_scenarios; ++s)
      crossed.weights.push_back((aggregation.weights.empty() ? 1.0 : aggregation.weights[s]) /
                                static_cast<double>(group_size));
  return crossed;
}

void CostEvaluator::Evaluate(std::span<const ControllerSpec> specs, std::span<AggregatedCost> out,
                             optim::ThreadPool* pool, std::span<const double> thresholds,
                             bool error_integrals) const {
  EvaluateGroups(specs, 1, out, pool, thresholds, error_integrals);
}

void CostEvaluator::EvaluateGroups(std::span<const ControllerSpec> specs, size_t group_size,
                                   std::span<AggregatedCost> out, optim::ThreadPool* pool,
                                   std::span<const double> thresholds, bool error_integrals) const {
  if (group_size == 0 || specs.size() != out.size() * group_size)
    throw std::invalid_argument("CostEvaluator::Evaluate: size mismatch");
  if (!thresholds.empty() && thresholds.size() != out.size())
    throw std::invalid_argument("CostEvaluator::Evaluate: thresholds size mismatch");
  const size_t n_scen = scenarios_.size();
  const size_t n_members = n_scen * group_size;
  const AggregationOptions aggregation = CrossedAggregation(aggregation_, n_scen, group_size);
  std::vector<CostBreakdown> pair_costs(specs.size() * n_scen);
  const std::vector<LanePack> packs = CutIntoLanePacks(specs, lanes_);
  bool early_stop = false;
  for (double t : thresholds) early_stop = early_stop || t < StopState::kNoThreshold;
  std::optional<StopState> stop;
  if (early_stop) {
    stop.emplace(thresholds, n_scen, group_size, cost_, aggregation);
  }
  AtomicCounts& counts = *counts_;
  // One work item per (pack, scenario); each writes its own slots.
  optim::ParallelFor(pool, static_cast<int64_t>(packs.size() * n_scen), [&](int64_t k) {
    const LanePack& pack = packs[static_cast<size_t>(k) / n_scen];
    const size_t s = static_cast<size_t>(k) % n_scen;
    const Scenario& scenario = scenarios_[s];
    // Tuning runs record nothing: the cost needs only the running integrals.
    SimulationOptions options = scenario.simulation;
    options.record_every = 0;
    options.error_integrals = error_integrals || ReadsErrorIntegrals(cost_);
    const size_t n = pack.end - pack.begin;
    if (stop) {
      bool all_stopped = true;
      for (size_t i = pack.begin; i < pack.end; ++i) all_stopped = all_stopped && stop->Stopped(i);
      if (all_stopped) {
        counts.skipped_runs.fetch_add(static_cast<int64_t>(n), std::memory_order_relaxed);
        return;
      }
    }
    // The exact cost of a finished run is its scenario's best bound.
    auto finished = [&](size_t i, const CostBreakdown& c) {
      if (stop && stop->HasThreshold(i)) stop->Update(i, s, c.J, /*exact=*/true);
    };
    if (n == 1 || options.integrator != IntegratorKind::kRk4) {
      for (size_t i = pack.begin; i < pack.end; ++i) {
        if (stop && stop->Stopped(i)) {
          counts.skipped_runs.fetch_add(1, std::memory_order_relaxed);
          continue;
        }
        BatchStopRule rule(stop ? &*stop : nullptr, i, 1, s);
        const ScopedEarlyStop scope(stop ? &rule : nullptr);
        const SimulationResult r = SimulateScenario(scenario, specs[i], options);
        counts.lane_steps.fetch_add(r.steps, std::memory_order_relaxed);
        counts.pack_steps.fetch_add(r.steps, std::memory_order_relaxed);
        if (rule.LaneStopped(0)) {
          counts.stopped_runs.fetch_add(1, std::memory_order_relaxed);
          continue;
        }
        pair_costs[i * n_scen + s] = EvaluateCost(r, cost_);
        finished(i, pair_costs[i * n_scen + s]);
      }
      return;
    }
    std::vector<const ControllerSpec*> members;
    for (size_t i = pack.begin; i < pack.end; ++i) members.push_back(&specs[i]);
    BatchStopRule rule(stop ? &*stop : nullptr, pack.begin, static_cast<int>(n), s);
    const ScopedEarlyStop scope(stop ? &rule : nullptr);
    const std::vector<SimulationResult> results =
        SimulateScenarioLanes(scenario, members, options, lanes_);
    long longest = 0;
    for (size_t m = 0; m < n; ++m) {
      counts.lane_steps.fetch_add(results[m].steps, std::memory_order_relaxed);
      longest = std::max(longest, results[m].steps);
      if (rule.LaneStopped(static_cast<int>(m))) {
        counts.stopped_runs.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      pair_costs[(pack.begin + m) * n_scen + s] = EvaluateCost(results[m], cost_);
      finished(pack.begin + m, pair_costs[(pack.begin + m) * n_scen + s]);
    }
    counts.pack_steps.fetch_add(longest * lanes_, std::memory_order_relaxed);
  });
  // pair_costs holds spec-major (spec, scenario) pairs, so candidate i's
  // members are its n_members consecutive slots, (member, scenario) order.
  for (size_t i = 0; i < out.size(); ++i) {
    AggregatedCost& a = out[i];
    a = AggregatedCost{};
    if (stop && stop->Stopped(i * group_size)) {
      a.stopped = true;
      continue;
    }
    a.members.assign(pair_costs.begin() + i * n_members, pair_costs.begin() + (i + 1) * n_members);
    std::vector<double> costs;
    for (const CostBreakdown& c : a.members) {
      costs.push_back(c.J);
      a.any_diverged = a.any_diverged || c.diverged;
    }
    a.shares = AggregationShares(costs, aggregation);
    for (size_t s = 0; s < n_members; ++s) {
      const double w = a.shares[s];
      a.J += w * a.members[s].J;
      a.SIVCL += w * a.members[s].SIVCL;
      a.SST += w * a.members[s].SST;
      a.SLRS += w * a.members[s].SLRS;
    }
    // Found >= the threshold only at the end: stopped all the same, so that
    // the record does not depend on whether the bound caught it in time.
    if (stop && a.J >= thresholds[i]) {
      a = AggregatedCost{};
      a.stopped = true;
    }
  }
}

SimulationCounts CostEvaluator::counts() const {
  SimulationCounts c;
  c.lane_steps = counts_->lane_steps.load();
  c.pack_steps = counts_->pack_steps.load();
  c.stopped_runs = counts_->stopped_runs.load();
  c.skipped_runs = counts_->skipped_runs.load();
  return c;
}

void CostEvaluator::ResetCounts() const {
  counts_->lane_steps = 0;
  counts_->pack_steps = 0;
  counts_->stopped_runs = 0;
  counts_->skipped_runs = 0;
}

AggregatedCost CostEvaluator::Evaluate(const ControllerSpec& spec) const {
  AggregatedCost out;
  Evaluate(std::span<const ControllerSpec>(&spec, 1), std::span<AggregatedCost>(&out, 1), nullptr);
  return out;
}

}  // namespace quadtune
