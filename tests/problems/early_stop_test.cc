// Exact early stopping: the cost's lower bound never
// exceeds the final J, at any step, on the shipped tuning configs, a
// diverging candidate and scenario sets under every aggregation; PSO and
// random search end with bit-identical results with stopping on and off;
// a stopped record has no cost and stopped_above == its threshold whatever
// the thread count and lane width.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/simd.h"
#include "quadtune/core/simulator.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"
#include "tests/testing/counting_problem.h"
#include "tests/testing/sanitizers.h"

namespace quadtune {
namespace {

// Under the sanitizers (the debug preset, about 100x slower here) the
// slow tests run a lighter version: one PSO seed where the Release suite
// runs three, two aggregations of the four (mean: fixed shares; CVaR: the
// worst members picked from the bounds), the bound on two configs of four
// (ROAC's, with the diverging candidate, and GAC's), the thresholds at two
// threads only. The Release suite keeps the whole coverage.
constexpr bool kLight = quadtune::testing::kAddressSanitizer;

config::RunConfig Load(const std::string& name) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name, {});
}

// Copies of rc's controller with every tuned gain scaled by a factor in
// [lo, hi] (log-uniform, seeded): a swarm's spread, far wider at will.
std::vector<ControllerSpec> Spread(const config::RunConfig& rc, int n, double lo, double hi,
                                   uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < n; ++i) {
    ControllerSpec s = rc.controller;
    for (const TunedGain& g : rc.tuning.gains) {
      const double v =
          std::clamp(GetGain(rc.controller, g.name) * std::exp(u(rng)), g.lower, g.upper);
      SetGain(&s, g.name, v);
    }
    specs.push_back(s);
  }
  // And one far outside the bounds, which diverges.
  ControllerSpec wild = rc.controller;
  for (const TunedGain& g : rc.tuning.gains)
    SetGain(&wild, g.name, GetGain(rc.controller, g.name) * 1e3);
  specs.push_back(wild);
  return specs;
}

// Never stops; records each lane's bound at every step.
class RecordingRule : public EarlyStopRule {
 public:
  explicit RecordingRule(CostOptions cost) : cost_(std::move(cost)) {}
  long check_every() const override { return 1; }
  const CostOptions& cost() const override { return cost_; }
  bool ShouldStop(int lane, double, double bound) override {
    if (static_cast<size_t>(lane) >= bounds.size()) bounds.resize(lane + 1);
    bounds[lane].push_back(bound);
    return false;
  }
  std::vector<std::vector<double>> bounds;

 private:
  CostOptions cost_;
};

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double MaxOf(const std::vector<double>& v) {
  double m = -INFINITY;
  for (double x : v) m = std::max(m, x);
  return m;
}

// Every step's bound <= the final J, on the scalar path and on lanes; and
// at the end of a run that settled, the bound from its final values is J.
// *settled_runs (when given) counts the runs that last check saw.
void CheckBoundsNeverExceedJ(const config::RunConfig& rc, const CostOptions& cost,
                             bool expect_divergence, int* settled_runs = nullptr) {
  SimulationOptions options = rc.scenario.simulation;
  options.record_every = 0;
  const std::vector<ControllerSpec> specs = Spread(rc, 4, 0.05, 20.0, 5);
  int diverged = 0, checked = 0;
  std::vector<std::vector<double>> scalar_bounds;
  for (const ControllerSpec& spec : specs) {
    RecordingRule rule(cost);
    SimulationResult r;
    {
      const ScopedEarlyStop scope(&rule);
      r = SimulateScenario(rc.scenario, spec, options);
    }
    const CostBreakdown c = EvaluateCost(r, cost);
    ASSERT_EQ(rule.bounds.size(), 1u);
    ASSERT_FALSE(rule.bounds[0].empty());
    EXPECT_LE(MaxOf(rule.bounds[0]), c.J) << rc.source;
    scalar_bounds.push_back(rule.bounds[0]);
    // Non-decreasing, as the proof says.
    for (size_t k = 1; k < rule.bounds[0].size(); ++k)
      ASSERT_LE(rule.bounds[0][k - 1], rule.bounds[0][k]) << "step " << k;
    diverged += r.diverged;
    ++checked;
    if (!r.diverged && cost.kind == CostKind::kThesis) {
      bool all_settled = true;
      std::vector<double> st;
      for (const ResponseTracker& t : r.responses) {
        all_settled = all_settled && t.settling().settled();
        st.push_back(t.settling().settling_time());
      }
      if (all_settled) {
        EXPECT_EQ(CostLowerBound(cost, r.integrals.data(), st.data(), static_cast<int>(st.size())),
                  c.J);
        if (settled_runs != nullptr) ++*settled_runs;
      }
    }
  }
  EXPECT_EQ(checked, 5);
  if (expect_divergence) EXPECT_GT(diverged, 0) << "no diverging candidate in " << rc.source;
  // Lanes: the scalar runs' bounds, bit for bit, lane by lane (the bound
  // is evaluated on the batch in place).
  const int width = NativeLaneWidth();
  if (width > 1) {
    std::vector<const ControllerSpec*> members;
    for (int i = 0; i < std::min<int>(width, static_cast<int>(specs.size())); ++i)
      members.push_back(&specs[i]);
    RecordingRule rule(cost);
    std::vector<SimulationResult> rs;
    {
      const ScopedEarlyStop scope(&rule);
      rs = SimulateScenarioLanes(rc.scenario, members, options, width);
    }
    for (size_t m = 0; m < rs.size(); ++m) {
      EXPECT_LE(MaxOf(rule.bounds.at(m)), EvaluateCost(rs[m], cost).J) << "lane " << m;
      ASSERT_EQ(rule.bounds[m].size(), scalar_bounds[m].size()) << "lane " << m;
      for (size_t k = 0; k < scalar_bounds[m].size(); ++k)
        ASSERT_TRUE(SameBits(rule.bounds[m][k], scalar_bounds[m][k]))
            << "lane " << m << " step " << k;
    }
  }
}

// The lane form of the bound is CostLowerBound of each lane's values, bit
// for bit, non-finite integrals, channel weights and both kinds included.
TEST(EarlyStopBound, LaneFormIsTheScalarBoundLaneByLane) {
  const int width = NativeLaneWidth();
  if (width == 1) GTEST_SKIP() << "no SIMD lanes in this build";
  constexpr int kOut = 3, kIntegrals = 8 + 3 * kOut;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DispatchLaneWidth(width, [&]<int W>() {
    using T = Lane<W>;
    for (int trial = 0; trial < 200; ++trial) {
      CostOptions o;
      o.kind = trial % 2 == 0 ? CostKind::kThesis : CostKind::kItae;
      o.sivcl_weight = 3.0 * u(rng);
      o.slrs_weight = 0.1 + u(rng);
      o.sst_weight = 7.0 * u(rng);
      if (trial % 3 == 0) o.sst_channel_weights = {u(rng), 2.0 * u(rng), 0.0};
      if (trial % 5 == 0) o.slrs_channel_weights = {u(rng), u(rng), 5.0 * u(rng), 0.3};
      o.sivcl_reference = 0.1 + u(rng);
      o.sst_reference = 0.5 + u(rng);
      o.slrs_reference = 0.01 + u(rng);
      // Lane-major values: finite ones over many magnitudes, some not finite,
      // some huge (the cap).
      std::vector<std::array<double, kIntegrals + kOut>> v(W);
      for (int l = 0; l < W; ++l)
        for (double& x : v[l]) {
          const double r = u(rng);
          x = r < 0.05 ? INFINITY : r < 0.1 ? NAN : r < 0.15 ? 1e9 : std::exp(30.0 * u(rng) - 15.0);
        }
      std::array<T, kIntegrals> integrals;
      std::array<T, kOut> settling;
      std::array<double, W> lanes;
      for (int i = 0; i < kIntegrals + kOut; ++i) {
        for (int l = 0; l < W; ++l) lanes[l] = v[l][i];
        (i < kIntegrals ? integrals[i] : settling[i - kIntegrals]) = PackLanes<T>(lanes.data());
      }
      const T b = CostLowerBoundLanes<T>(o, integrals.data(), settling.data(), kOut);
      for (int l = 0; l < W; ++l) {
        const double expected = CostLowerBound(o, v[l].data(), v[l].data() + kIntegrals, kOut);
        ASSERT_TRUE(SameBits(LaneValue(b, l), expected))
            << "trial " << trial << " lane " << l << ": " << LaneValue(b, l) << " vs " << expected;
      }
    }
  });
}

// At the end of a run that finished and settled, the bound is the cost:
// CostLowerBound of the final integrals and settling times equals
// EvaluateCost's J bit for bit, for any weights and any reference values
// (the shipped configs mostly divide by 1, which would hide a bound that
// divided differently).
TEST(EarlyStopBound, AtTheEndOfASettledRunIsTheCostBitForBitForAnyReferences) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<std::string> outputs = {"z", "phi", "theta", "psi"};
  using Layout = RunningCostLayout<4>;
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    CostOptions o;
    o.kind = CostKind::kThesis;
    o.sivcl_weight = 3.0 * u(rng);
    o.slrs_weight = 0.1 + u(rng);
    o.sst_weight = 7.0 * u(rng);
    if (trial % 3 == 0) o.sst_channel_weights = {u(rng), 2.0 * u(rng), 0.0, 0.5};
    if (trial % 5 == 0) o.slrs_channel_weights = {u(rng), u(rng), 5.0 * u(rng), 0.3};
    // Over many magnitudes, as `cost.references: auto` finds them (nano_tune:
    // 4.9e-5 N s, 15.8 s, 1.38 N s).
    o.sivcl_reference = std::exp(16.0 * u(rng) - 12.0);
    o.sst_reference = std::exp(8.0 * u(rng) - 4.0);
    o.slrs_reference = std::exp(8.0 * u(rng) - 4.0);
    SimulationResult r;
    r.horizon = r.final_time = 10.0;
    r.steps = 10000;
    r.output_names = outputs;
    r.integral_names = Layout::Names(outputs);
    r.integrals.resize(Layout::kSize);
    for (double& v : r.integrals) v = std::exp(20.0 * u(rng) - 12.0);
    std::vector<double> settling;
    for (size_t j = 0; j < outputs.size(); ++j) {
      ResponseTracker t(1.0, SettlingBand{});
      const double exit = 0.01 + 9.0 * u(rng);
      t.Add(0.0, 0.0);
      t.Add(exit, 0.5);  // outside the band until here
      t.Add(exit + 0.001, 1.0);
      t.Add(10.0, 1.0);
      ASSERT_TRUE(t.settling().settled());
      settling.push_back(t.settling().settling_time());
      r.responses.push_back(t);
    }
    const CostBreakdown c = EvaluateCost(r, o);
    const double bound = CostLowerBound(o, r.integrals.data(), settling.data(), 4);
    ASSERT_TRUE(SameBits(bound, c.J)) << "trial " << trial << ": " << bound << " vs " << c.J;
    ++compared;
  }
  EXPECT_EQ(compared, 300);
}

TEST(EarlyStopBound, NeverExceedsTheFinalCostOnTheShippedTuningConfigs) {
  const std::vector<const char*> names =
      kLight ? std::vector<const char*>{"roac_setpoint.yaml", "gac_setpoint_tune.yaml"}
             : std::vector<const char*>{"roac_setpoint.yaml", "gac_setpoint_tune.yaml",
                                        // GAC with z regulated: two outputs' settling terms.
                                        "gac_setpoint_altitude_tune.yaml", "baseline_tune.yaml",
                                        "pd_so3_setpoint_tune.yaml",
                                        // Normalised terms (cost.references: auto): the
                                        // bound's divisions are not by 1 there.
                                        "nano_tune.yaml"};
  for (const char* name : names) {
    config::RunConfig rc = Load(name);
    rc.scenario.simulation.horizon = std::min(rc.scenario.simulation.horizon, 4.0);
    // Its own ki_z is 0 (no integral state), its box's > 0: from a base with
    // the integral on, every spread candidate (the wild one too) has it, and
    // they share one batch.
    if (std::string(name) == "gac_setpoint_altitude_tune.yaml")
      SetGain(&rc.controller, "ki_z", 1.0);
    int settled = 0;
    CheckBoundsNeverExceedJ(rc, rc.cost, std::string(name) == "roac_setpoint.yaml", &settled);
    // nano_tune's J is normalised: its end-of-run equality is the check
    // that catches a bound whose divisions differ from EvaluateCost's.
    if (std::string(name) == "nano_tune.yaml") EXPECT_GT(settled, 0) << name;
    CostOptions itae = rc.cost;
    itae.kind = CostKind::kItae;
    CheckBoundsNeverExceedJ(rc, itae, false);
  }
}

std::vector<Aggregation> Aggregations() {
  if (kLight) return {Aggregation::kMean, Aggregation::kCvar};
  return {Aggregation::kMean, Aggregation::kMax, Aggregation::kCvar, Aggregation::kWeightedSum};
}

// A scenario set of the nominal plus three sampled variants.
CostEvaluator SetEvaluator(const config::RunConfig& rc, Aggregation rule) {
  ScenarioSampling sampling;
  sampling.samples = 3;
  sampling.seed = 7;
  sampling.mass_factor = {Distribution::Kind::kUniform, 0.9, 1.1};
  AggregationOptions agg;
  agg.rule = rule;
  agg.cvar_level = 0.5;
  if (rule == Aggregation::kWeightedSum) agg.weights = {0.5, 1.5, 0.25, 2.0};
  return CostEvaluator::FromSampling(rc.scenario, sampling, rc.cost, agg);
}

// Thresholds around each spec's exact cost: just above it (must run to the
// end and give J bit for bit), at it and below it (must stop).
TEST(EarlyStopBound, ScenarioSetsStopExactlyAtTheirCostUnderEveryAggregation) {
  config::RunConfig rc = Load("roac_setpoint.yaml");
  rc.scenario.simulation.horizon = 3.0;
  const std::vector<ControllerSpec> specs = Spread(rc, 6, 0.05, 20.0, 9);
  for (Aggregation rule : Aggregations()) {
    const CostEvaluator evaluator = SetEvaluator(rc, rule);
    std::vector<AggregatedCost> exact(specs.size());
    evaluator.Evaluate(specs, exact, nullptr);
    bool any_diverged = false;
    for (const AggregatedCost& a : exact) any_diverged = any_diverged || a.any_diverged;
    EXPECT_TRUE(any_diverged) << ToString(rule);
    for (int mode = 0; mode < 3; ++mode) {
      std::vector<double> thresholds;
      for (const AggregatedCost& a : exact)
        thresholds.push_back(mode == 0   ? std::nextafter(a.J, INFINITY)
                             : mode == 1 ? a.J
                                         : 0.5 * a.J);
      for (int threads : kLight ? std::vector<int>{2} : std::vector<int>{1, 2}) {
        optim::ThreadPool pool(threads);
        std::vector<AggregatedCost> out(specs.size());
        evaluator.Evaluate(specs, out, &pool, thresholds);
        for (size_t i = 0; i < specs.size(); ++i) {
          SCOPED_TRACE(ToString(rule) + " mode " + std::to_string(mode) + " spec " +
                       std::to_string(i));
          EXPECT_EQ(out[i].stopped, mode != 0);
          if (mode == 0) EXPECT_TRUE(SameBits(out[i].J, exact[i].J));
        }
      }
    }
  }
}

// --- Records -------------------------------------------------------------

TEST(EarlyStopRecord, StoppedHasNoCostAndTheThresholdAtAnyThreadCountAndLaneWidth) {
  config::RunConfig rc = Load("roac_setpoint.yaml");
  rc.scenario.simulation.horizon = 3.0;
  const std::vector<ControllerSpec> specs = Spread(rc, 7, 0.3, 3.0, 13);
  std::vector<Eigen::VectorXd> xs;
  for (const ControllerSpec& s : specs) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(rc.tuning.gains.size()));
    for (size_t g = 0; g < rc.tuning.gains.size(); ++g)
      x[static_cast<Eigen::Index>(g)] = GetGain(s, rc.tuning.gains[g].name);
    xs.push_back(x);
  }
  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  std::vector<optim::Evaluation> exact(xs.size());
  {
    const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
    problem.EvaluateBatch(xs, exact, {});
  }
  // Thresholds: the median cost, so that some stop and some do not.
  std::vector<double> costs;
  for (const auto& e : exact) costs.push_back(e.cost);
  std::sort(costs.begin(), costs.end());
  const std::vector<double> thresholds(xs.size(), costs[costs.size() / 2]);
  std::vector<std::vector<optim::Evaluation>> runs;
  for (int lanes : {1, NativeLaneWidth()}) {
    evaluator.set_lanes(lanes);
    const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
    for (int threads : {1, 2}) {
      optim::ThreadPool pool(threads);
      optim::EvaluateOptions options;
      options.pool = &pool;
      options.thresholds = thresholds;
      std::vector<optim::Evaluation> out(xs.size());
      problem.EvaluateBatch(xs, out, options);
      runs.push_back(out);
    }
  }
  int stopped = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    const bool above = exact[i].cost >= thresholds[i];
    for (const auto& run : runs) {
      const optim::Evaluation& e = run[i];
      if (above) {
        EXPECT_EQ(e.status, optim::EvaluationStatus::kStopped) << i;
        EXPECT_EQ(e.cost, INFINITY);
        EXPECT_TRUE(e.components.empty());
        EXPECT_TRUE(SameBits(e.stopped_above, thresholds[i]));
      } else {
        EXPECT_EQ(e.status, optim::EvaluationStatus::kOk) << i;
        EXPECT_TRUE(SameBits(e.cost, exact[i].cost));
        EXPECT_EQ(e.components, exact[i].components);
      }
      EXPECT_EQ(e.constraints, exact[i].constraints);
    }
    stopped += above;
  }
  EXPECT_GT(stopped, 0);
  EXPECT_LT(stopped, static_cast<int>(xs.size()));
  EXPECT_EQ(optim::ToString(optim::EvaluationStatus::kStopped), "stopped");
}

// --- Identity of the optimisers' results ---------------------------------

using quadtune::testing::CountingProblem;

struct Run {
  optim::Result result;
  int stopped = 0;
};

Run Tune(const config::RunConfig& rc, const CostEvaluator& evaluator, optim::OptimizerOptions o) {
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : rc.tuning.gains)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  const CountingProblem counting(search);
  o.initial_points = {search.transform().ToSearch(problem.InitialPoint())};
  Run r;
  r.result = optim::Minimize(counting, o);
  r.stopped = counting.stopped;
  return r;
}

void ExpectIdentical(const config::RunConfig& rc, const CostEvaluator& evaluator,
                     const std::string& optimizer, uint64_t seed) {
  optim::OptimizerOptions o = rc.tuning.optimizer;
  o.optimizer = optimizer;
  o.seed = seed;
  o.threads = 2;
  o.pso.swarm_size = 8;
  o.random.batch_size = 8;
  o.max_evaluations = 48;
  o.max_iterations = 0;
  o.pso.stall_iterations = 0;
  o.early_stop = false;
  const Run off = Tune(rc, evaluator, o);
  o.early_stop = true;
  const Run on = Tune(rc, evaluator, o);
  SCOPED_TRACE(rc.source + " " + optimizer + " seed " + std::to_string(seed));
  EXPECT_EQ(off.stopped, 0);
  EXPECT_GT(on.stopped, 0) << "nothing stopped: the identity would be vacuous";
  EXPECT_EQ(on.result.best_x, off.result.best_x);
  EXPECT_TRUE(SameBits(on.result.best_cost, off.result.best_cost));
  EXPECT_EQ(on.result.best_components, off.result.best_components);
  EXPECT_EQ(on.result.history, off.result.history);
  EXPECT_EQ(on.result.evaluations, off.result.evaluations);
  EXPECT_EQ(on.result.status, off.result.status);
}

class EarlyStopIdentity : public ::testing::TestWithParam<const char*> {};

TEST_P(EarlyStopIdentity, PsoAndRandomSearchEndBitIdenticalWithStoppingOnAndOff) {
  config::RunConfig rc = Load(GetParam());
  rc.scenario.simulation.horizon = std::min(rc.scenario.simulation.horizon, 5.0);
  const CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  const std::vector<uint64_t> seeds =
      kLight ? std::vector<uint64_t>{1} : std::vector<uint64_t>{1, 2, 3};
  for (uint64_t seed : seeds) ExpectIdentical(rc, evaluator, "pso", seed);
  ExpectIdentical(rc, evaluator, "random", 4);
}

INSTANTIATE_TEST_SUITE_P(ShippedConfigs, EarlyStopIdentity,
                         ::testing::Values("roac_setpoint.yaml", "gac_setpoint_tune.yaml",
                                           "gac_setpoint_altitude_tune.yaml", "baseline_tune.yaml",
                                           "pd_so3_setpoint_tune.yaml", "nano_tune.yaml"));

TEST(EarlyStopIdentity, HoldsOnScenarioSetsUnderEveryAggregation) {
  config::RunConfig rc = Load("roac_setpoint.yaml");
  rc.scenario.simulation.horizon = 2.0;
  for (Aggregation rule : Aggregations()) ExpectIdentical(rc, SetEvaluator(rc, rule), "pso", 5);
}

}  // namespace
}  // namespace quadtune
