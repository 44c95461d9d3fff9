// `tune --no-early-stop` against the default: the same files, timings and
// the diverged count aside.
#include <gtest/gtest.h>

#include <vector>

#include "cli/commands/tune.h"
#include "cli/io/tune_report.h"
#include "tests/testing/sanitizers.h"

namespace quadtune::cli {
namespace {

config::RunConfig Short(const std::string& name) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name,
                               {"simulation.horizon=3", "tuning.max_evaluations=48",
                                "tuning.pso.swarm_size=8", "tuning.threads=2"});
}

TEST(TuneEarlyStop, NoEarlyStopWritesTheSameResults) {
  // Under the sanitizers (the debug preset, about 30x slower) one config;
  // the Release suite runs both.
  std::vector<const char*> names = {"roac_setpoint.yaml", "baseline_tune.yaml"};
  if (testing::kAddressSanitizer) names.resize(1);
  for (const char* name : names) {
    SCOPED_TRACE(name);
    TuneArgs on, off;
    on.quiet = off.quiet = true;
    off.early_stop = false;
    const TuneFiles a = RenderTuneReport(RunTuningCommand(Short(name), on));
    const TuneFiles b = RenderTuneReport(RunTuningCommand(Short(name), off));
    EXPECT_EQ(a.history_csv, b.history_csv);
    EXPECT_EQ(a.gains_csv, b.gains_csv);
    EXPECT_EQ(a.json["best"], b.json["best"]);
    EXPECT_EQ(a.json["evaluations"], b.json["evaluations"]);
    EXPECT_EQ(a.json["status"], b.json["status"]);
    nlohmann::ordered_json ra = a.json.value("robustness", nlohmann::ordered_json());
    nlohmann::ordered_json rb = b.json.value("robustness", nlohmann::ordered_json());
    ASSERT_TRUE(ra.is_object());  // the check ran
    ra.erase("wall_time_s");
    rb.erase("wall_time_s");
    EXPECT_EQ(ra, rb);
  }
}

}  // namespace
}  // namespace quadtune::cli
