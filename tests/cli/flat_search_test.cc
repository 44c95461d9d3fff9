// A tuning whose first generation is all capped costs (every point costs
// the finished-run cap or more: diverged, or a J that overflows to the cap)
// says so: a warning in the summary and in gains.md, and result.json
// "flat_first_generation": true. It used to end at its start in silence.
// Here an envelope tighter than the start's 10 degree tilt makes every
// candidate diverge at its first step.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/commands/tune.h"
#include "cli/io/tune_report.h"

namespace quadtune::cli {
namespace {

jobs::TuneReport ShortTuning(const std::vector<std::string>& extra) {
  std::vector<std::string> o = {"simulation.horizon=0.5", "tuning.max_evaluations=16",
                                "tuning.pso.swarm_size=8", "tuning.threads=1"};
  o.insert(o.end(), extra.begin(), extra.end());
  TuneArgs args;
  args.quiet = true;
  return RunTuningCommand(
      config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml", o),
      args);
}

const char kWarning[] = "warning: every point of the first generation cost 1e+06 or more";

TEST(FlatFirstGeneration, IsFlaggedAndWarnedWhenEveryPointCostsTheCap) {
  const jobs::TuneReport flat = ShortTuning({"simulation.envelope.max_tilt_deg=5"});
  ASSERT_GE(flat.result.history.front().best_cost, kDivergedCostBase);
  EXPECT_TRUE(flat.flat_first_generation);
  const TuneFiles files = RenderTuneReport(flat);
  EXPECT_EQ(files.json["flat_first_generation"], true);
  EXPECT_NE(files.gains_md.find(kWarning), std::string::npos) << files.gains_md;
  std::ostringstream summary;
  PrintTuneSummary(flat, summary);
  EXPECT_NE(summary.str().find(kWarning), std::string::npos) << summary.str();
}

TEST(FlatFirstGeneration, IsNotFlaggedForAnOrdinaryTuning) {
  const jobs::TuneReport ordinary = ShortTuning({});
  EXPECT_FALSE(ordinary.flat_first_generation);
  const TuneFiles files = RenderTuneReport(ordinary);
  EXPECT_EQ(files.json["flat_first_generation"], false);
  std::ostringstream summary;
  PrintTuneSummary(ordinary, summary);
  EXPECT_EQ(summary.str().find(kWarning), std::string::npos) << summary.str();
}

}  // namespace
}  // namespace quadtune::cli
