#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/commands/tune.h"
#include "cli/io/tune_report.h"
#include "tests/testing/files.h"
#include "tests/testing/matchers.h"

namespace quadtune::cli {
namespace {

using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

namespace fs = std::filesystem;

// A short version of configs/baseline_tune.yaml: 1 s horizon, 36 evaluations
// (three generations of 12), enough to beat the starting gains by a factor
// of ~2.7 (J 3.25 against 8.72) with a stable linearisation.
config::RunConfig ShortTuning(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> o = {"simulation.horizon=1", "tuning.max_evaluations=36",
                                "tuning.pso.swarm_size=12"};
  o.insert(o.end(), extra.begin(), extra.end());
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml", o);
}

TEST(TuneCommand, ShortTuningEndsBelowTheStartingCost) {
  TuneArgs args;
  args.quiet = true;
  const jobs::TuneReport report = RunTuningCommand(ShortTuning(), args);
  const TuneFiles out = RenderTuneReport(report);
  EXPECT_LT(report.result.best_cost, report.initial_cost);
  EXPECT_LE(report.result.evaluations, 36);
  const auto& j = out.json;
  for (const char* key : {"optimizer", "seed", "threads", "evaluations", "wall_time_s", "status",
                          "message", "best", "constraints", "config_sha256", "quadtune_version",
                          "cost_kind", "instruction_set", "lanes"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"gains", "J", "SIVCL", "SST", "SLRS"})
    EXPECT_TRUE(j["best"].contains(key)) << key;
  // J = SIVCL + SST + SLRS for a finished best point.
  EXPECT_NEAR(j["best"]["J"].get<double>(),
              j["best"]["SIVCL"].get<double>() + j["best"]["SST"].get<double>() +
                  j["best"]["SLRS"].get<double>(),
              1e-12 * j["best"]["J"].get<double>());
  EXPECT_EQ(j["config_sha256"].get<std::string>().size(), 64u);
  // The tuned PD loop linearised at hover: every mode decays or is one of the
  // marginal integrators (horizontal position, rotation entries, rotors).
  EXPECT_EQ(j["linearization"]["unstable_modes"], 0);
  EXPECT_LT(j["linearization"]["slowest_mode"]["re"].get<double>(), 0.0);
  EXPECT_NE(out.gains_md.find("| kp_z |"), std::string::npos);
  EXPECT_EQ(out.history_csv.rfind("evaluations,best_J,iteration\n", 0), 0u);
}

TEST(TuneCommand, TheSameSeedGivesTheSameHistoryAtOneAndTwoThreads) {
  TuneArgs args;
  args.quiet = true;
  // Three generations of 4: each generation's batch is split over the two
  // threads, which is what could change the history. A small swarm also keeps
  // the robustness check after each run small (32 simulations a candidate,
  // one candidate a particle: cli/commands/robustness.h).
  auto tuning = [](const std::string& extra) {
    return ShortTuning({"tuning.max_evaluations=12", "tuning.pso.swarm_size=4", extra});
  };
  const TuneFiles one = RenderTuneReport(RunTuningCommand(tuning("tuning.threads=1"), args));
  const TuneFiles two = RenderTuneReport(RunTuningCommand(tuning("tuning.threads=2"), args));
  EXPECT_EQ(one.history_csv, two.history_csv);
  EXPECT_EQ(one.gains_csv, two.gains_csv);
  const TuneFiles other = RenderTuneReport(RunTuningCommand(tuning("tuning.seed=2"), args));
  EXPECT_NE(other.history_csv, one.history_csv);
}

TEST(TuneCommand, WritesItsFilesAndRejectsUnknownGains) {
  const fs::path dir = fs::temp_directory_path() / ("quadtune_tune_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  TuneArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml";
  args.overrides = {"simulation.horizon=1", "tuning.max_evaluations=24",
                    "tuning.pso.swarm_size=12"};
  args.out = dir.string();
  args.quiet = true;
  ASSERT_EQ(RunTune(args), 0);
  for (const char* f : {"result.json", "history.csv", "gains.csv", "config.resolved.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_EQ(
      ReadFile(dir / "gains.csv")
          .rfind("gain,value,initial,lower,upper,scale,at_bound,flattest_candidate_value\nkp_z,",
                 0),
      0u);
  fs::remove_all(dir);
  EXPECT_THROW_MESSAGE(
      ShortTuning({"tuning.gains=[{name: kp_zz, lower: 1, upper: 2}]"}),
      "tuning\\.gains\\[0\\]\\.name = kp_zz: is not a gain of this controller; known gains: kp_z");
  EXPECT_THROW_MESSAGE(ShortTuning({"tuning.gains=[{name: kp_z, lower: 3, upper: 2}]"}),
                       "tuning\\.gains\\[0\\]\\.upper = 2: must be > lower");
}

}  // namespace
}  // namespace quadtune::cli

namespace quadtune::cli {
namespace {

TEST(TuneCommand, ShortRoacTuningBeatsTheThesisStartingGains) {
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(
      std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml",
      {"simulation.horizon=2", "tuning.max_evaluations=24", "tuning.pso.swarm_size=12"});
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  const TuneFiles out = RenderTuneReport(report);
  // Table 4.2's first-row gains start the swarm; PSO must find lower (two
  // generations find J 9.13 against the start's 16.5).
  EXPECT_LT(report.result.best_cost, report.initial_cost);
}

TEST(TuneCommand, ShortGacTuningKeepsANonNegativeLyapunovMargin) {
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(
      std::string(QUADTUNE_SOURCE_DIR) + "/configs/gac_tune.yaml",
      {"simulation.horizon=2", "tuning.max_evaluations=32", "tuning.pso.swarm_size=16"});
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  const TuneFiles out = RenderTuneReport(report);
  ASSERT_TRUE(report.result.feasible);
  ASSERT_EQ(out.json["constraints"].size(), 1u);
  EXPECT_EQ(out.json["constraints"][0]["name"], "lyapunov_c");
  EXPECT_GE(out.json["constraints"][0]["margin"].get<double>(), 0.0);
  // The published start c = 1 violates c_max = 0.68 (docs/model.md): infeasible.
  EXPECT_FALSE(out.json["initial"]["feasible"].get<bool>());
}

}  // namespace
}  // namespace quadtune::cli

namespace quadtune::cli {
namespace {

class EveryOptimizer : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(EveryOptimizer, TunesTheShippedConfigsWithinItsBudget) {
  const auto& [config, optimizer] = GetParam();
  TuneArgs args;
  args.quiet = true;
  // Short: what is checked is the budget and the report, not the optimum. The
  // robustness check after the run (up to 10 candidates, 32 simulations each)
  // costs more than the 20 evaluations; the 0.5 s horizon halves both.
  const config::RunConfig rc =
      config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + config,
                            {"simulation.horizon=0.5", "tuning.max_evaluations=20",
                             "tuning.pso.swarm_size=5", "tuning.optimizer=" + optimizer});
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  const TuneFiles out = RenderTuneReport(report);
  EXPECT_LE(report.result.evaluations, 20);
  EXPECT_TRUE(std::isfinite(report.result.best_cost));
  EXPECT_EQ(out.json["optimizer"], optimizer);
  // Local methods minimise the smooth surrogate by default, the others the
  // thesis cost; the result says which.
  const bool local = optimizer == "ipopt" || optimizer.rfind("nlopt:LN_", 0) == 0;
  EXPECT_EQ(out.json["cost_kind"], local ? "itae" : "thesis");
}

INSTANTIATE_TEST_SUITE_P(
    ShippedConfigs, EveryOptimizer,
    ::testing::Combine(::testing::Values("roac_setpoint.yaml", "gac_tune.yaml"),
                       ::testing::Values("pso", "cmaes", "random", "nlopt:LN_COBYLA",
                                         "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX", "nlopt:GN_DIRECT_L",
                                         "nlopt:GN_ISRES", "ipopt")),
    [](const auto& info) {
      std::string name = std::get<0>(info.param).substr(0, 4) + "_" + std::get<1>(info.param);
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

}  // namespace
}  // namespace quadtune::cli
