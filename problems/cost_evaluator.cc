#include "problems/cost_evaluator.h"

#include <stdexcept>

#include "core/simd.h"
#include "problems/simulate_scenario.h"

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
}

void CostEvaluator::set_lanes(int lanes) {
  if (!IsSupportedLaneWidth(lanes))
    DispatchLaneWidth(lanes, [&]<int W>() {});  // throws, naming the widths
  lanes_ = lanes;
}

CostEvaluator CostEvaluator::FromSampling(const Scenario& nominal, const ScenarioSampling& sampling,
                                          CostOptions cost, AggregationOptions aggregation) {
  return CostEvaluator(SampleScenarios(nominal, sampling), std::move(cost), std::move(aggregation));
}

void CostEvaluator::Evaluate(std::span<const ControllerSpec> specs, std::span<AggregatedCost> out,
                             optim::ThreadPool* pool) const {
  if (specs.size() != out.size())
    throw std::invalid_argument("CostEvaluator::Evaluate: size mismatch");
  const size_t n_scen = scenarios_.size();
  std::vector<CostBreakdown> pair_costs(specs.size() * n_scen);
  // Packs of consecutive specs that may share a batch (at most lanes_ each).
  struct Pack {
    size_t begin, end;
  };
  std::vector<Pack> packs;
  for (size_t i = 0; i < specs.size();) {
    size_t j = i + 1;
    while (j < specs.size() && j - i < static_cast<size_t>(lanes_) &&
           CanShareLanes(specs[i], specs[j]))
      ++j;
    packs.push_back({i, j});
    i = j;
  }
  // One work item per (pack, scenario); each writes its own slots.
  optim::ParallelFor(pool, static_cast<int64_t>(packs.size() * n_scen), [&](int64_t k) {
    const Pack& pack = packs[static_cast<size_t>(k) / n_scen];
    const size_t s = static_cast<size_t>(k) % n_scen;
    const Scenario& scenario = scenarios_[s];
    // Tuning runs record nothing: the cost needs only the running integrals.
    SimulationOptions options = scenario.simulation;
    options.record_every = 0;
    const size_t n = pack.end - pack.begin;
    if (n == 1 || options.integrator != IntegratorKind::kRk4) {
      for (size_t i = pack.begin; i < pack.end; ++i)
        pair_costs[i * n_scen + s] =
            EvaluateCost(SimulateScenario(scenario, specs[i], options), cost_);
      return;
    }
    std::vector<const ControllerSpec*> members;
    for (size_t i = pack.begin; i < pack.end; ++i) members.push_back(&specs[i]);
    const std::vector<SimulationResult> results =
        SimulateScenarioLanes(scenario, members, options, lanes_);
    for (size_t m = 0; m < n; ++m)
      pair_costs[(pack.begin + m) * n_scen + s] = EvaluateCost(results[m], cost_);
  });
  for (size_t i = 0; i < specs.size(); ++i) {
    AggregatedCost& a = out[i];
    a = AggregatedCost{};
    a.members.assign(pair_costs.begin() + i * n_scen, pair_costs.begin() + (i + 1) * n_scen);
    std::vector<double> costs;
    for (const CostBreakdown& c : a.members) {
      costs.push_back(c.J);
      a.any_diverged = a.any_diverged || c.diverged;
    }
    a.shares = AggregationShares(costs, aggregation_);
    for (size_t s = 0; s < n_scen; ++s) {
      const double w = a.shares[s];
      a.J += w * a.members[s].J;
      a.SIVCL += w * a.members[s].SIVCL;
      a.SST += w * a.members[s].SST;
      a.SLRS += w * a.members[s].SLRS;
    }
  }
}

AggregatedCost CostEvaluator::Evaluate(const ControllerSpec& spec) const {
  AggregatedCost out;
  Evaluate(std::span<const ControllerSpec>(&spec, 1), std::span<AggregatedCost>(&out, 1), nullptr);
  return out;
}

}  // namespace quadtune
