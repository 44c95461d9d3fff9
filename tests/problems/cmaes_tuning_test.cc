// CMA-ES on a real tuning: the same seed gives the same result bit for bit
// at one and two threads and at one SIMD lane and the native width (the
// evaluator is lane-width independent, and CMA-ES draws and updates on the
// calling thread).
#include <gtest/gtest.h>

#include <cstring>

#include "quadtune/config/run_config.h"
#include "quadtune/core/simd.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

optim::Result Tune(const config::RunConfig& rc, int lanes, int threads) {
  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  evaluator.set_lanes(lanes);
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : rc.tuning.gains)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  optim::OptimizerOptions o = rc.tuning.optimizer;
  o.optimizer = "cmaes";
  o.seed = 3;
  o.threads = threads;
  o.max_evaluations = 60;
  o.max_iterations = 0;
  o.cmaes.population = 10;
  o.initial_points = {search.transform().ToSearch(problem.InitialPoint())};
  return optim::Minimize(search, o);
}

TEST(CmaesTuning, SameSeedGivesBitIdenticalResultsAtAnyThreadCountAndLaneWidth) {
  config::RunConfig rc =
      config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml", {});
  rc.scenario.simulation.horizon = 3.0;
  const optim::Result reference = Tune(rc, 1, 1);
  ASSERT_EQ(reference.evaluations, 60);
  ASSERT_EQ(reference.history.size(), 6u);
  for (int lanes : {1, NativeLaneWidth()}) {
    for (int threads : {1, 2}) {
      if (lanes == 1 && threads == 1) continue;
      SCOPED_TRACE("lanes " + std::to_string(lanes) + " threads " + std::to_string(threads));
      const optim::Result r = Tune(rc, lanes, threads);
      EXPECT_EQ(r.best_x, reference.best_x);
      EXPECT_TRUE(SameBits(r.best_cost, reference.best_cost));
      EXPECT_EQ(r.best_components, reference.best_components);
      EXPECT_EQ(r.history, reference.history);
      EXPECT_EQ(r.evaluations, reference.evaluations);
    }
  }
  // The run moved: CMA-ES improved on its first generation.
  EXPECT_LT(reference.history.back().best_cost, reference.history.front().best_cost);
}

}  // namespace
}  // namespace quadtune
