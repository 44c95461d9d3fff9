// bench/stop_limit.h: the replay of a tuning under other stop rules. Its
// truth is the engine itself: replayed under today's bound, every candidate
// must end at the step the tuning's own run ended it, so the replay's step
// counts equal the evaluator's counts of the same tuning exactly.
#include "bench/stop_limit.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "bench/harness.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/simd.h"

namespace quadtune::bench {
namespace {

TEST(StopLimitWalls, LockStepPacksGoToTheThreadFreeFirst) {
  // Packs whose longest lanes are 10, 7 and 5 steps.
  const std::vector<long> packs = {10, 7, 5};
  EXPECT_EQ(LockStepWall(packs, 1), 22);
  EXPECT_EQ(LockStepWall(packs, 2), 12);  // 10 | 7 + 5
  EXPECT_EQ(LockStepWall(packs, 3), 10);
  EXPECT_EQ(LockStepWall(std::vector<long>{}, 2), 0);
}

TEST(StopLimitWalls, RefillGivesEachFreeLaneTheNextCandidate) {
  const std::vector<long> steps = {10, 3, 7, 2, 5};
  // Two lanes: 10 | 3, then 7 at 3 (-> 10), 2 at 10 (-> 12), 5 at 10 (-> 15).
  EXPECT_EQ(RefillWall(steps, 2, 1), 15);
  EXPECT_EQ(RefillWall(steps, 1, 2), 15);  // the same two workers
  EXPECT_EQ(RefillWall(steps, 1, 1), 27);  // one lane: the sum
  EXPECT_EQ(RefillWall(steps, 8, 1), 10);  // a lane each: the longest
}

struct Case {
  std::string config;
  int lanes;  // 0: the widest
  friend void PrintTo(const Case& c, std::ostream* os) {
    *os << c.config << " at " << (c.lanes == 0 ? "the widest" : std::to_string(c.lanes))
        << " lanes";
  }
};

class StopLimitReplay : public ::testing::TestWithParam<Case> {};

TEST_P(StopLimitReplay, TodaysBoundReproducesTheTuningsOwnCountsAndOraclesOnlySave) {
  const Case& c = GetParam();
  const config::RunConfig rc =
      config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + c.config,
                            {"simulation.horizon=2.0", "tuning.max_evaluations=120"});
  const int lanes = c.lanes > 0 ? c.lanes : NativeLaneWidth();
  const StopLimitFigures f = MeasureStopLimit(rc, lanes, 2);
  ASSERT_EQ(f.rules.size(), 6u);
  EXPECT_EQ(f.batches, 4);  // 30 particles x 4 generations
  EXPECT_GT(f.candidates, 0);
  EXPECT_GT(f.candidates_at_or_above, 0);
  EXPECT_LE(f.candidates_at_or_above, f.candidates);

  const StopRuleSteps& none = f.rules[0];
  const StopRuleSteps& bound = f.rules[1];
  EXPECT_EQ(bound.rule, "bound");
  // The engine's own counts, step for step.
  EXPECT_EQ(bound.candidate_steps, f.measured_lane_steps);
  EXPECT_EQ(bound.pack_steps, f.measured_pack_steps);
  // Stopping saved something, and no rule ends a candidate later than none.
  EXPECT_LT(bound.candidate_steps, none.candidate_steps);
  for (const StopRuleSteps& r : f.rules) {
    EXPECT_LE(r.candidate_steps, none.candidate_steps) << r.rule;
    EXPECT_LE(r.wall_lockstep, none.wall_lockstep) << r.rule;
  }
  // An oracle knows more than the bound, and the clairvoyant rule all.
  for (size_t i = 2; i < 5; ++i) {
    EXPECT_LE(f.rules[i].candidate_steps, bound.candidate_steps) << f.rules[i].rule;
    EXPECT_LE(f.rules[5].candidate_steps, f.rules[i].candidate_steps) << f.rules[i].rule;
  }
  // Without stopping every candidate runs its horizon (2000 steps) unless
  // it diverges, and the replay's "none" is what the same tuning with
  // --no-early-stop counts (its results, and so its batches, are the same).
  EXPECT_LE(none.candidate_steps, 120L * 2000);
  const ReferenceTuningFigures full = RunReferenceTuning(rc, lanes, /*early_stop=*/false);
  EXPECT_EQ(none.candidate_steps, full.lane_steps);
  EXPECT_EQ(none.pack_steps, full.pack_steps);
  EXPECT_EQ(f.best_J, full.best_J);
}

// With SIVCL and SST weighted 0 the bound is SLRS so far: knowing the final
// SIVCL or SST adds nothing (the same end steps as the bound, exactly), and
// knowing the final SLRS stops more. A rule reading the wrong term fails.
TEST(StopLimitReplay, EachOracleAddsItsOwnTerm) {
  const config::RunConfig rc =
      config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml",
                            {"simulation.horizon=2.0", "tuning.max_evaluations=120",
                             "cost.weights.sivcl=0", "cost.weights.sst=0"});
  const StopLimitFigures f = MeasureStopLimit(rc, NativeLaneWidth(), 2);
  ASSERT_EQ(f.rules.size(), 6u);
  const StopRuleSteps& bound = f.rules[1];
  EXPECT_EQ(bound.candidate_steps, f.measured_lane_steps);
  EXPECT_EQ(f.rules[2].rule, "bound+final_sivcl");
  EXPECT_EQ(f.rules[2].candidate_steps, bound.candidate_steps);
  EXPECT_EQ(f.rules[3].rule, "bound+final_sst");
  EXPECT_EQ(f.rules[3].candidate_steps, bound.candidate_steps);
  EXPECT_EQ(f.rules[4].rule, "bound+final_slrs");
  EXPECT_LT(f.rules[4].candidate_steps, bound.candidate_steps);
}

TEST(StopLimitReplay, RefusesWhatItCannotReplay) {
  const std::string dir = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";
  const std::vector<std::string> short_run = {"simulation.horizon=0.5",
                                              "tuning.max_evaluations=60"};
  auto with = [&](std::string extra) {
    std::vector<std::string> o = short_run;
    o.push_back(std::move(extra));
    return o;
  };
  EXPECT_THROW(
      MeasureStopLimit(
          config::LoadRunConfig(dir + "roac_setpoint.yaml", with("tuning.optimizer=random")), 1, 1),
      std::invalid_argument);
  EXPECT_THROW(MeasureStopLimit(config::LoadRunConfig(dir + "roac_setpoint.yaml",
                                                      with("simulation.integrator=cvode")),
                                1, 1),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Configs, StopLimitReplay,
                         ::testing::Values(Case{"roac_setpoint.yaml", 0},
                                           Case{"roac_setpoint.yaml", 1},
                                           Case{"nano_tune.yaml", 0}),
                         [](const auto& info) {
                           std::string n = info.param.config.substr(0, info.param.config.find('.'));
                           return n + (info.param.lanes == 1 ? "_scalar" : "_lanes");
                         });

}  // namespace
}  // namespace quadtune::bench
