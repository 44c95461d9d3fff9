// Google Benchmark: closed-loop steps per second on the scalar path and per
// SIMD lane, and cost evaluations per second of configs/roac_setpoint.yaml
// at 1 and 2 threads. `quadtune bench` reports the same figures as ratios in
// one run; this program is for profiling one of them at a time:
//   ./build/bench/simulation_bench --benchmark_filter=Roac
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/simd.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune {
namespace {

const config::RunConfig& Config(const std::string& name) {
  static std::vector<std::pair<std::string, config::RunConfig>> cache;
  for (const auto& [n, rc] : cache)
    if (n == name) return rc;
  // 2 s horizons: long enough for a steady per-step cost, short enough to repeat.
  cache.emplace_back(
      name, config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name,
                                  {"simulation.horizon=2.0", "simulation.record_every=0"}));
  // As a tuning runs it: with the signals tabulated once (core/signal_table.h).
  std::vector<Scenario> one = {cache.back().second.scenario};
  AttachSignalTables(&one);
  cache.back().second.scenario = one[0];
  return cache.back().second;
}

std::vector<ControllerSpec> Specs(const config::RunConfig& rc, int n) {
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < n; ++i) {
    ControllerSpec s = rc.controller;
    for (const TunedGain& g : rc.tuning.gains)
      SetGain(&s, g.name, GetGain(rc.controller, g.name) * (1.0 + 0.01 * i));
    specs.push_back(s);
  }
  return specs;
}

// range(0) = lanes (1: the scalar path); range(1) = 1 to integrate the
// output errors, 0 (the default) to skip them where the cost does not read
// them, as a tuning does. Reports steps per second per lane.
void Steps(benchmark::State& state, const char* config) {
  const config::RunConfig& rc = Config(config);
  const int lanes = static_cast<int>(state.range(0));
  SimulationOptions options = rc.scenario.simulation;
  options.error_integrals = state.range(1) != 0 || ReadsErrorIntegrals(rc.cost);
  if (!IsSupportedLaneWidth(lanes)) {
    state.SkipWithError("lane width not supported by this build");
    return;
  }
  const std::vector<ControllerSpec> specs = Specs(rc, lanes);
  std::vector<const ControllerSpec*> pack;
  for (const ControllerSpec& s : specs) pack.push_back(&s);
  double steps = 0.0;
  for (auto _ : state) {
    if (lanes == 1) {
      steps += static_cast<double>(SimulateScenario(rc.scenario, specs[0], options).steps);
    } else {
      for (const SimulationResult& r : SimulateScenarioLanes(rc.scenario, pack, options, lanes))
        steps += static_cast<double>(r.steps);
    }
  }
  state.counters["lane_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}
void RoacSteps(benchmark::State& state) { Steps(state, "roac_setpoint.yaml"); }
void GacSteps(benchmark::State& state) { Steps(state, "gac_tune.yaml"); }
BENCHMARK(RoacSteps)
    ->ArgsProduct({{1, 2, 4, 8}, {0, 1}})
    ->ArgNames({"lanes", "error_integrals"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(GacSteps)
    ->ArgsProduct({{1, 2, 4, 8}, {0, 1}})
    ->ArgNames({"lanes", "error_integrals"})
    ->Unit(benchmark::kMillisecond);

// A 30-particle batch; range(0) = threads. Reports evaluations per second.
void RoacCostEvaluations(benchmark::State& state) {
  const config::RunConfig& rc = Config("roac_setpoint.yaml");
  const CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  const std::vector<ControllerSpec> specs = Specs(rc, 30);
  std::vector<AggregatedCost> out(specs.size());
  optim::ThreadPool pool(static_cast<int>(state.range(0)));
  double evaluations = 0.0;
  for (auto _ : state) {
    evaluator.Evaluate(specs, out, &pool);
    evaluations += static_cast<double>(specs.size());
  }
  state.counters["evals_per_s"] = benchmark::Counter(evaluations, benchmark::Counter::kIsRate);
}
BENCHMARK(RoacCostEvaluations)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace quadtune

BENCHMARK_MAIN();
