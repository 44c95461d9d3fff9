// The compare job (jobs/compare.h) through its callbacks: the folder is
// made once every run is checked, each run is handed to write_run as it
// finishes in its own folder, and an interrupt stops the comparison
// between runs with what was done.
#include "quadtune/jobs/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace quadtune::jobs {
namespace {

namespace fs = std::filesystem;

// tests/data/compare_tiny.yaml: pso, random and COBYLA, seeds 1 and 2, 12
// evaluations each.
config::CompareSpec Tiny() {
  return config::LoadCompareSpec(std::string(QUADTUNE_SOURCE_DIR) + "/tests/data/compare_tiny.yaml",
                                 {});
}

// Every call of the callbacks, in order, as text.
struct Calls {
  std::vector<std::string> log;
  std::vector<fs::path> prepared;
  std::vector<double> best;  // each written run's best J
};

CompareOptions Recording(Calls* calls) {
  CompareOptions o;
  o.on_run_started = [calls](const std::string& name, double seed) {
    calls->log.push_back("start " + name + " " + std::to_string(static_cast<long>(seed)));
  };
  o.prepare = [calls](const std::vector<fs::path>& files) {
    calls->log.push_back("prepare");
    calls->prepared = files;
    return fs::path("DIR");
  };
  o.write_run = [calls](const fs::path& folder, const TuneReport& report) {
    calls->log.push_back("write " + folder.string());
    calls->best.push_back(report.result.feasible ? report.result.best_cost : NAN);
  };
  return o;
}

TEST(CompareJob, PreparesTheFolderOnceThenWritesEachRunAsItFinishes) {
  Calls calls;
  const CompareReport report = RunComparison(Tiny(), Recording(&calls));
  const std::vector<std::string> expected = {"prepare",
                                             "start pso 1",
                                             "write DIR/runs/pso-seed1",
                                             "start pso 2",
                                             "write DIR/runs/pso-seed2",
                                             "start random 1",
                                             "write DIR/runs/random-seed1",
                                             "start random 2",
                                             "write DIR/runs/random-seed2",
                                             "start nlopt:LN_COBYLA 1",
                                             "write DIR/runs/nlopt_LN_COBYLA-seed1",
                                             "start nlopt:LN_COBYLA 2",
                                             "write DIR/runs/nlopt_LN_COBYLA-seed2"};
  EXPECT_EQ(calls.log, expected);
  // The checks before the work see every run's files.
  EXPECT_EQ(calls.prepared,
            CompareFileNames({"runs/pso-seed1", "runs/pso-seed2", "runs/random-seed1",
                              "runs/random-seed2", "runs/nlopt_LN_COBYLA-seed1",
                              "runs/nlopt_LN_COBYLA-seed2"}));
  // The report's runs are the runs written, in the same order.
  const auto& r = std::get<OptimizerComparisonReport>(report);
  ASSERT_EQ(r.runs.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    if (std::isnan(calls.best[k]))
      EXPECT_TRUE(std::isnan(r.runs[k].best)) << k;
    else
      EXPECT_EQ(r.runs[k].best, calls.best[k]) << k;
  }
}

TEST(CompareJob, AnInterruptStopsBetweenRunsWithTheFinishedOnes) {
  Calls calls;
  CompareOptions options = Recording(&calls);
  options.interrupt = [&calls] { return calls.best.size() >= 1; };
  const CompareReport report = RunComparison(Tiny(), options);
  const auto& r = std::get<OptimizerComparisonReport>(report);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].optimizer, "pso");
  EXPECT_EQ(calls.log,
            (std::vector<std::string>{"prepare", "start pso 1", "write DIR/runs/pso-seed1"}));
  // One run per optimiser line at most: the others ran none.
  ASSERT_EQ(r.summaries.size(), 3u);
  EXPECT_EQ(r.summaries[0].runs, 1);
  EXPECT_EQ(r.summaries[1].runs, 0);
}

}  // namespace
}  // namespace quadtune::jobs
