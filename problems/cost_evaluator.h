// The cost engine behind every optimiser: a scenario set, a cost and an
// aggregation rule, evaluated for a batch of controller specs at once.
//
// Evaluate() spreads the (spec, scenario) pairs over a thread pool, writes
// each simulation's cost into a pre-sized slot by index and aggregates in a
// fixed order afterwards, so the result is bit-identical for any thread
// count. Scenarios are sampled once, up front (common random numbers).
//
// SIMD lanes: consecutive specs that differ only in their gains (a swarm's
// particles) are packed into one batch per scenario and simulated together
// (core/simd.h, SimulateLanes); the last pack is padded with copies of its
// last spec. Every lane equals the scalar run bit for bit, so the result
// does not depend on the lane width either. CVODE scenarios run one lane.
//
// Exact early stopping: given a threshold per spec, a simulation stops as
// soon as a lower bound on the spec's aggregated cost (core/cost.h
// CostLowerBound per scenario, combined over the set as the aggregation
// allows) reaches it. The spec is then reported as stopped, and so is every
// spec whose exact cost turns out >= its threshold: whether a spec is
// stopped depends on its cost alone, never on when (or whether) the bound
// caught it, so the result stays bit-identical at any thread count and lane
// width.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "quadtune/core/cost.h"
#include "quadtune/core/scenario.h"
#include "quadtune/core/scenario_set.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune {

// The cost of one controller spec over the whole scenario set.
struct AggregatedCost {
  double J = 0.0, SIVCL = 0.0, SST = 0.0, SLRS = 0.0;
  bool any_diverged = false;
  // One per scenario, in set order (EvaluateGroups: per (member, scenario)).
  std::vector<CostBreakdown> members;
  std::vector<double> shares;  // each member's share in the aggregate
  // J >= the spec's threshold (Evaluate with thresholds): every other field
  // is then left at its default (the run may have been cut short).
  bool stopped = false;
};

// Integration work done by a CostEvaluator, for the early-stopping figures.
struct SimulationCounts {
  int64_t lane_steps = 0;  // RK4 steps of the specs' own runs (padding excluded)
  // Steps the machine did: per batch, its longest lane's steps times the
  // lane width (a scalar run: its steps). pack_steps - lane_steps is what
  // padding, diverged and stopped lanes cost by keeping a batch alive.
  int64_t pack_steps = 0;
  int64_t stopped_runs = 0;  // (spec, scenario) runs cut short by the bound
  int64_t skipped_runs = 0;  // runs never started: their spec was already stopped
};

class CostEvaluator {
 public:
  // Throws std::invalid_argument for an empty set or invalid options.
  CostEvaluator(std::vector<Scenario> scenarios, CostOptions cost, AggregationOptions aggregation);
  // The nominal scenario plus the variants `sampling` draws.
  static CostEvaluator FromSampling(const Scenario& nominal, const ScenarioSampling& sampling,
                                    CostOptions cost, AggregationOptions aggregation);

  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const CostOptions& cost() const { return cost_; }
  const AggregationOptions& aggregation() const { return aggregation_; }

  // SIMD lanes per batch: 1 runs the scalar path; default the widest this
  // build supports (core/simd.h). Throws std::invalid_argument for a width
  // the build does not support.
  void set_lanes(int lanes);
  int lanes() const { return lanes_; }

  // Whether the scenarios' references and disturbances are tabulated once
  // (core/scenario.h AttachSignalTables) rather than evaluated in every
  // simulation; default true. The results are the same bits either way.
  void set_signal_tables(bool on);
  bool signal_tables() const { return signal_tables_; }

  // out[i] for specs[i]; pool may be null (runs inline). `thresholds`,
  // empty or one per spec (+inf: none), turns on early stopping: out[i] is
  // stopped when its cost is >= thresholds[i]. `error_integrals` false lets
  // the runs skip the output-error integrals where the cost does not read
  // them (SimulationOptions::error_integrals; an ITAE cost keeps them): the
  // members' iae, ise and itae are then 0, and everything else, J included,
  // is the same bits.
  void Evaluate(std::span<const ControllerSpec> specs, std::span<AggregatedCost> out,
                optim::ThreadPool* pool, std::span<const double> thresholds = {},
                bool error_integrals = true) const;
  AggregatedCost Evaluate(const ControllerSpec& spec) const;
  // Candidates of `group_size` members each: out[i] aggregates specs
  // [i g, (i + 1) g) over the scenario set as one crossed set of g x N
  // (member, scenario) runs, under CrossedAggregation (problems/
  // gain_tolerance.h: one candidate's gains and their perturbed copies).
  // thresholds are one per candidate, and early stopping is exact on the
  // bound of the crossed aggregate. The members' runs are packed on the
  // lanes across members and candidates alike. out[i].members and .shares
  // are in (member, scenario) order, member 0's scenarios first. Evaluate
  // is EvaluateGroups with group_size 1.
  void EvaluateGroups(std::span<const ControllerSpec> specs, size_t group_size,
                      std::span<AggregatedCost> out, optim::ThreadPool* pool,
                      std::span<const double> thresholds = {}, bool error_integrals = true) const;

  // Work done by Evaluate so far (all threads); ResetCounts zeroes it.
  SimulationCounts counts() const;
  void ResetCounts() const;

 private:
  std::vector<Scenario> scenarios_;
  CostOptions cost_;
  AggregationOptions aggregation_;
  int lanes_ = 1;
  bool signal_tables_ = true;
  struct AtomicCounts {
    std::atomic<int64_t> lane_steps{0}, pack_steps{0}, stopped_runs{0}, skipped_runs{0};
  };
  // Shared so that the evaluator stays copyable; counts are bookkeeping,
  // not part of its value.
  std::shared_ptr<AtomicCounts> counts_ = std::make_shared<AtomicCounts>();
};

// The aggregation over `group_size` members crossed with `num_scenarios`
// scenarios, (member, scenario) order: mean, max and CVaR over all of
// them; a weighted sum gives each (member, scenario) its scenario's weight
// divided by group_size (the weighted sum of the members' means). Group
// size 1 returns `aggregation` as it is.
AggregationOptions CrossedAggregation(const AggregationOptions& aggregation, size_t num_scenarios,
                                      size_t group_size);

// --- The batched simulation behind Evaluate (one file per controller) -----

// True when a and b may share one batch: the same controller type with the
// same settings, differing at most in the gains that lanes carry.
bool CanShareLanes(const ControllerSpec& a, const ControllerSpec& b);
// The packs CostEvaluator::Evaluate simulates specs in: runs of consecutive
// specs that CanShareLanes with the run's first, at most `lanes` each, as
// half-open index ranges [begin, end) in order. A pack of one runs the
// scalar path.
struct LanePack {
  size_t begin = 0, end = 0;
};
std::vector<LanePack> CutIntoLanePacks(std::span<const ControllerSpec> specs, int lanes);
// Simulates `scenario` once for each of specs (1 <= size <= width, all
// CanShareLanes with specs[0]) on one batch of `width` lanes (a supported
// width > 1), padding the rest with the last spec. Result i equals
// SimulateScenario(scenario, *specs[i], options) bit for bit. Throws
// std::invalid_argument as SimulateScenario does, and for CVODE or a
// recorded trajectory.
std::vector<SimulationResult> SimulateScenarioLanes(const Scenario& scenario,
                                                    std::span<const ControllerSpec* const> specs,
                                                    const SimulationOptions& options, int width);

namespace internal {
bool RoacSpecsShareLanes(const RoacSpec& a, const RoacSpec& b);
bool GacSpecsShareLanes(const GacSpec& a, const GacSpec& b);
std::vector<SimulationResult> SimulateRoacLanes(const Scenario& scenario,
                                                std::span<const RoacSpec* const> specs,
                                                const SimulationOptions& options, int width);
std::vector<SimulationResult> SimulateGacLanes(const Scenario& scenario,
                                               std::span<const GacSpec* const> specs,
                                               const SimulationOptions& options, int width);
std::vector<SimulationResult> SimulateBaselineLanes(const Scenario& scenario,
                                                    std::span<const BaselineSpec* const> specs,
                                                    const SimulationOptions& options, int width);
}  // namespace internal

}  // namespace quadtune
