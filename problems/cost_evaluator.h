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
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/cost.h"
#include "core/scenario.h"
#include "core/scenario_set.h"
#include "optim/parallel_for.h"
#include "problems/controller_spec.h"

namespace quadtune {

// The cost of one controller spec over the whole scenario set.
struct AggregatedCost {
  double J = 0.0, SIVCL = 0.0, SST = 0.0, SLRS = 0.0;
  bool any_diverged = false;
  std::vector<CostBreakdown> members;  // one per scenario, in set order
  std::vector<double> shares;          // each member's share in the aggregate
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

  // out[i] for specs[i]; pool may be null (runs inline).
  void Evaluate(std::span<const ControllerSpec> specs, std::span<AggregatedCost> out,
                optim::ThreadPool* pool) const;
  AggregatedCost Evaluate(const ControllerSpec& spec) const;

 private:
  std::vector<Scenario> scenarios_;
  CostOptions cost_;
  AggregationOptions aggregation_;
  int lanes_ = 1;
};

// --- The batched simulation behind Evaluate (one file per controller) -----

// True when a and b may share one batch: the same controller type with the
// same settings, differing at most in the gains that lanes carry.
bool CanShareLanes(const ControllerSpec& a, const ControllerSpec& b);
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
