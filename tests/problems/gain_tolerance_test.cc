// Gain tolerance in the objective (problems/gain_tolerance.h): the members
// against hand-built perturbations, exact; a candidate's cost against its
// members simulated one by one and aggregated by hand under every rule;
// bit-identity across threads and lane widths; exact early stopping on the
// crossed aggregate's bound, down to a PSO tuning that ends with the same
// bits with stopping on and off.
#include "quadtune/problems/gain_tolerance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "quadtune/config/run_config.h"
#include "quadtune/core/check.h"
#include "quadtune/core/simd.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"
#include "tests/testing/counting_problem.h"

namespace quadtune {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

config::RunConfig Load(const std::string& name) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name, {});
}

GainTolerance Tolerance(double t, GainTolerance::Members members = GainTolerance::Members::kAuto,
                        int samples = 8) {
  GainTolerance g;
  g.gain_tolerance = t;
  g.members = members;
  g.samples = samples;
  return g;
}

// --- The members -------------------------------------------------------

TEST(GainTolerance, CornersAreTheCandidateThenEverySignVectorInBinaryOrder) {
  const std::vector<Eigen::VectorXd> o = Tolerance(0.01).RelativeOffsets(2);
  ASSERT_EQ(o.size(), 5u);
  const double t = 0.01;
  const std::vector<std::vector<double>> expected = {
      {0.0, 0.0}, {-t, -t}, {t, -t}, {-t, t}, {t, t}};
  for (size_t k = 0; k < o.size(); ++k) {
    ASSERT_EQ(o[k].size(), 2);
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(SameBits(o[k][i], expected[k][i])) << k << " " << i;
  }
  // Three gains: 8 corners, each a distinct sign vector.
  const std::vector<Eigen::VectorXd> o3 = Tolerance(0.02).RelativeOffsets(3);
  ASSERT_EQ(o3.size(), 9u);
  for (size_t a = 1; a < o3.size(); ++a) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(std::fabs(o3[a][i]), 0.02);
    for (size_t b = 1; b < a; ++b) EXPECT_NE(o3[a], o3[b]);
  }
}

TEST(GainTolerance, SamplesAreSeededSignOrUniformVectors) {
  GainTolerance g = Tolerance(0.05, GainTolerance::Members::kSamples, 6);
  g.seed = 3;
  const std::vector<Eigen::VectorXd> a = g.RelativeOffsets(3);
  ASSERT_EQ(a.size(), 7u);
  EXPECT_EQ(a[0], Eigen::VectorXd::Zero(3));
  for (size_t k = 1; k < a.size(); ++k)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(std::fabs(a[k][i]), 0.05);
  EXPECT_EQ(g.RelativeOffsets(3), a);  // the seed fixes them
  g.seed = 4;
  EXPECT_NE(g.RelativeOffsets(3), a);
  g.sample = GainTolerance::Sample::kUniform;
  const std::vector<Eigen::VectorXd> u = g.RelativeOffsets(3);
  ASSERT_EQ(u.size(), 7u);
  for (size_t k = 1; k < u.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::fabs(u[k][i]), 0.05);
      EXPECT_LT(std::fabs(u[k][i]), 0.05 * (1.0 - 1e-12));  // not a corner
    }
}

TEST(GainTolerance, AutoTakesCornersUpToFourGainsAndSamplesBeyond) {
  EXPECT_EQ(Tolerance(0.01).RelativeOffsets(4).size(), 17u);
  EXPECT_EQ(Tolerance(0.01, GainTolerance::Members::kAuto, 5).RelativeOffsets(5).size(), 6u);
  EXPECT_EQ(Tolerance(0.0).RelativeOffsets(3).size(), 1u);  // off: the gains alone
  EXPECT_THROW(Tolerance(0.01, GainTolerance::Members::kCorners).Validate(5), CheckError);
  EXPECT_NO_THROW(Tolerance(0.01, GainTolerance::Members::kCorners).Validate(4));
  EXPECT_THROW(Tolerance(-0.01).Validate(), CheckError);
  EXPECT_THROW(Tolerance(0.5).Validate(), CheckError);
  EXPECT_THROW(Tolerance(0.01, GainTolerance::Members::kSamples, 0).Validate(), CheckError);
}

// --- The objective -----------------------------------------------------

struct Fixture {
  config::RunConfig rc;
  std::vector<Eigen::VectorXd> xs;
};

// roac_setpoint on a 2 s horizon, three candidates around its start.
Fixture RoacFixture() {
  Fixture f{Load("roac_setpoint.yaml"), {}};
  f.rc.scenario.simulation.horizon = 2.0;
  for (double scale : {1.0, 0.6, 1.7}) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(f.rc.tuning.gains.size()));
    for (size_t g = 0; g < f.rc.tuning.gains.size(); ++g)
      x[static_cast<Eigen::Index>(g)] =
          GetGain(f.rc.controller, f.rc.tuning.gains[g].name) * std::pow(scale, 1.0 + 0.3 * g);
    f.xs.push_back(x);
  }
  return f;
}

CostEvaluator SetEvaluator(const config::RunConfig& rc, Aggregation rule) {
  ScenarioSampling sampling;
  sampling.samples = 2;
  sampling.seed = 7;
  sampling.mass_factor = {Distribution::Kind::kUniform, 0.9, 1.1};
  AggregationOptions agg;
  agg.rule = rule;
  agg.cvar_level = 0.6;
  if (rule == Aggregation::kWeightedSum) agg.weights = {0.5, 1.5, 2.0};
  return CostEvaluator::FromSampling(rc.scenario, sampling, rc.cost, agg);
}

TEST(GainToleranceObjective, IsTheAggregateOfEachPerturbedGainSetOnEachScenarioByHand) {
  const Fixture f = RoacFixture();
  const GainTolerance tol = Tolerance(0.01);
  for (Aggregation rule :
       {Aggregation::kMean, Aggregation::kMax, Aggregation::kCvar, Aggregation::kWeightedSum}) {
    SCOPED_TRACE(ToString(rule));
    const CostEvaluator evaluator = SetEvaluator(f.rc, rule);
    const TuningProblem problem(evaluator, f.rc.controller, f.rc.tuning.gains, {}, tol);
    const Eigen::VectorXd& x = f.xs[1];
    const optim::Evaluation e = problem.Evaluate(x);
    // By hand: 1 + 2^3 gain sets, each on the 3 scenarios, (member, scenario) order.
    std::vector<double> costs;
    for (const Eigen::VectorXd& o : tol.RelativeOffsets(3)) {
      ControllerSpec spec = f.rc.controller;
      for (size_t g = 0; g < f.rc.tuning.gains.size(); ++g)
        SetGain(&spec, f.rc.tuning.gains[g].name,
                x[static_cast<Eigen::Index>(g)] * (1.0 + o[static_cast<Eigen::Index>(g)]));
      for (const Scenario& s : evaluator.scenarios())
        costs.push_back(EvaluateCost(SimulateScenario(s, spec), evaluator.cost()).J);
    }
    ASSERT_EQ(costs.size(), 27u);
    double expected = 0.0;
    std::vector<double> sorted = costs;
    std::sort(sorted.rbegin(), sorted.rend());
    switch (rule) {
      case Aggregation::kMean:
        for (double c : costs) expected += c / 27.0;
        break;
      case Aggregation::kMax: expected = sorted[0]; break;
      case Aggregation::kCvar: {
        // ceil((1 - 0.6) 27) = 11 worst, each 1/11.
        for (int k = 0; k < 11; ++k) expected += sorted[k] / 11.0;
        break;
      }
      case Aggregation::kWeightedSum: {
        const double w[3] = {0.5, 1.5, 2.0};
        for (size_t m = 0; m < costs.size(); ++m) expected += w[m % 3] / 9.0 * costs[m];
        break;
      }
    }
    EXPECT_NEAR(e.cost, expected, 1e-13 * expected);
    // The perturbations matter: the candidate alone costs something else.
    const TuningProblem nominal(evaluator, f.rc.controller, f.rc.tuning.gains);
    EXPECT_NE(nominal.Evaluate(x).cost, e.cost);
  }
}

TEST(GainToleranceObjective, ZeroToleranceIsTheNominalObjectiveBitForBit) {
  const Fixture f = RoacFixture();
  const CostEvaluator evaluator = SetEvaluator(f.rc, Aggregation::kCvar);
  const TuningProblem nominal(evaluator, f.rc.controller, f.rc.tuning.gains);
  const TuningProblem off(evaluator, f.rc.controller, f.rc.tuning.gains, {}, Tolerance(0.0));
  std::vector<optim::Evaluation> a(f.xs.size()), b(f.xs.size());
  nominal.EvaluateBatch(f.xs, a, {});
  off.EvaluateBatch(f.xs, b, {});
  for (size_t i = 0; i < f.xs.size(); ++i) {
    EXPECT_TRUE(SameBits(a[i].cost, b[i].cost));
    EXPECT_EQ(a[i].components, b[i].components);
  }
}

TEST(GainToleranceObjective, IsBitIdenticalAtAnyThreadCountAndLaneWidthAndStopsExactly) {
  const Fixture f = RoacFixture();
  CostEvaluator evaluator = SetEvaluator(f.rc, Aggregation::kCvar);
  evaluator.set_lanes(1);
  std::vector<optim::Evaluation> exact(f.xs.size());
  {
    const TuningProblem problem(evaluator, f.rc.controller, f.rc.tuning.gains, {}, Tolerance(0.02));
    problem.EvaluateBatch(f.xs, exact, {});
  }
  std::vector<double> sorted;
  for (const optim::Evaluation& e : exact) sorted.push_back(e.cost);
  std::sort(sorted.begin(), sorted.end());
  for (int mode = 0; mode < 3; ++mode) {
    // No thresholds; the middle cost (some stop, some do not); just above
    // every cost (none may stop).
    std::vector<double> thresholds;
    if (mode == 1) thresholds.assign(f.xs.size(), sorted[1]);
    if (mode == 2)
      for (const optim::Evaluation& e : exact) thresholds.push_back(std::nextafter(e.cost, 1e300));
    for (int lanes : {1, NativeLaneWidth()}) {
      evaluator.set_lanes(lanes);
      const TuningProblem problem(evaluator, f.rc.controller, f.rc.tuning.gains, {},
                                  Tolerance(0.02));
      for (int threads : {1, 2}) {
        SCOPED_TRACE("mode " + std::to_string(mode) + " lanes " + std::to_string(lanes) +
                     " threads " + std::to_string(threads));
        optim::ThreadPool pool(threads);
        optim::EvaluateOptions options;
        options.pool = &pool;
        options.thresholds = thresholds;
        std::vector<optim::Evaluation> out(f.xs.size());
        problem.EvaluateBatch(f.xs, out, options);
        for (size_t i = 0; i < f.xs.size(); ++i) {
          const bool above = !thresholds.empty() && exact[i].cost >= thresholds[i];
          if (above) {
            EXPECT_EQ(out[i].status, optim::EvaluationStatus::kStopped) << i;
          } else {
            EXPECT_EQ(out[i].status, optim::EvaluationStatus::kOk) << i;
            EXPECT_TRUE(SameBits(out[i].cost, exact[i].cost)) << i;
            EXPECT_EQ(out[i].components, exact[i].components) << i;
          }
        }
      }
    }
  }
}

using quadtune::testing::CountingProblem;

TEST(GainToleranceObjective, APsoTuningEndsWithTheSameBitsWithEarlyStoppingOnAndOff) {
  config::RunConfig rc = Load("roac_setpoint.yaml");
  rc.scenario.simulation.horizon = 2.0;
  const CostEvaluator evaluator = SetEvaluator(rc, Aggregation::kCvar);
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains, {}, Tolerance(0.01));
  const optim::TransformedProblem transformed(problem, problem.SearchScales());
  const CountingProblem search(transformed);
  optim::OptimizerOptions o = rc.tuning.optimizer;
  o.seed = 2;
  o.threads = 2;
  o.pso.swarm_size = 6;
  o.max_evaluations = 24;
  o.pso.stall_iterations = 0;
  o.initial_points = {transformed.transform().ToSearch(problem.InitialPoint())};
  o.early_stop = false;
  const optim::Result off = optim::Minimize(search, o);
  EXPECT_EQ(search.stopped, 0);
  o.early_stop = true;
  const optim::Result on = optim::Minimize(search, o);
  EXPECT_GT(search.stopped, 0) << "nothing stopped: the identity would be vacuous";
  EXPECT_EQ(on.best_x, off.best_x);
  EXPECT_TRUE(SameBits(on.best_cost, off.best_cost));
  EXPECT_EQ(on.history, off.history);
  EXPECT_EQ(on.evaluations, off.evaluations);
}

}  // namespace
}  // namespace quadtune
