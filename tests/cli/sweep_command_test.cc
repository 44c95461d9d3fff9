#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands/evaluate.h"
#include "cli/commands/sweep.h"
#include "quadtune/config/run_config.h"
#include "quadtune/problems/cost_evaluator.h"
#include "tests/testing/files.h"
#include "tests/testing/matchers.h"

namespace quadtune::cli {
namespace {

using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

namespace fs = std::filesystem;

// The CSV without its wall_time_s column: wall times differ between any two runs.
std::string WithoutWallTime(const std::string& csv) {
  std::stringstream in(csv), out;
  std::string line;
  int column = -1;
  while (std::getline(in, line)) {
    // Split on commas outside double quotes (axis values hold commas).
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += c;
    }
    if (column < 0)
      column =
          static_cast<int>(std::find(cells.begin(), cells.end(), "wall_time_s") - cells.begin());
    for (size_t i = 0; i < cells.size(); ++i)
      if (static_cast<int>(i) != column) out << cells[i] << ",";
    out << "\n";
  }
  return out.str();
}

TEST(SweepCommand, SmallSweepWritesTablesWithARowPerPointAndSeedAggregates) {
  const fs::path dir = FreshDir("sweep");
  SweepArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/tests/data/sweep_tiny.yaml";
  args.out = dir.string();
  args.quiet = true;
  ASSERT_EQ(RunSweep(args), 0);
  for (const char* f : {"table.csv", "table.md", "table.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const nlohmann::json t = nlohmann::json::parse(ReadFile(dir / "table.json"));
  ASSERT_EQ(t["rows"].size(), 4u);  // 2 weight sets x 2 seeds
  ASSERT_EQ(t["aggregates"].size(), 2u);
  // The aggregate of a weight set is the statistics of its two seeds' rows.
  const double j0 = t["rows"][0]["J"], j1 = t["rows"][1]["J"];
  EXPECT_DOUBLE_EQ(t["aggregates"][0]["J"]["median"].get<double>(), 0.5 * (j0 + j1));
  EXPECT_DOUBLE_EQ(t["aggregates"][0]["J"]["min"].get<double>(), std::min(j0, j1));
  EXPECT_NEAR(t["aggregates"][0]["J"]["std"].get<double>(), std::fabs(j0 - j1) / std::sqrt(2.0),
              1e-12);
  EXPECT_EQ(t["aggregates"][0]["runs"], 2);
  // Doubling the SIVCL weight doubles that term for the same gains (same
  // seed): point 0's best gains, costed under point 2's resolved config
  // (weights 2, 1, 1), give twice point 0's SIVCL and the same SST and SLRS.
  // A factor of 2 scales a double exactly, so the equality is exact.
  EXPECT_EQ(t["rows"][0]["seed"], t["rows"][2]["seed"]);
  EXPECT_EQ(t["rows"][0]["axes"][1], t["rows"][2]["axes"][1]);
  {
    config::RunConfig doubled =
        config::LoadRunConfig((dir / "points" / "002" / "config.resolved.yaml").string(), {});
    ASSERT_EQ(doubled.cost.sivcl_weight, 2.0);
    jobs::ApplyGainsFile((dir / "points" / "000" / "result.json").string(), &doubled.controller);
    const AggregatedCost c = CostEvaluator::FromSampling(doubled.scenario, doubled.sampling,
                                                         doubled.cost, doubled.aggregation)
                                 .Evaluate(doubled.controller);
    EXPECT_EQ(c.SIVCL, 2.0 * t["rows"][0]["SIVCL"].get<double>());
    EXPECT_EQ(c.SST, t["rows"][0]["SST"].get<double>());
    EXPECT_EQ(c.SLRS, t["rows"][0]["SLRS"].get<double>());
    EXPECT_GT(c.SIVCL, 0.0);  // a zero term would double trivially
  }
  const std::string csv = ReadFile(dir / "table.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 4 rows
  for (int p = 0; p < 4; ++p)
    EXPECT_TRUE(fs::exists(dir / "points" / ("00" + std::to_string(p)) / "result.json"));

  // Resume: remove the last two points as if the sweep had died there.
  const fs::path partial = FreshDir("sweep_partial");
  fs::copy(dir, partial, fs::copy_options::recursive);
  fs::remove_all(partial / "points" / "002");
  fs::remove_all(partial / "points" / "003");
  fs::remove(partial / "table.csv");
  SweepArgs resume;
  resume.resume = partial.string();
  resume.quiet = true;
  ASSERT_EQ(RunSweep(resume), 0);
  EXPECT_EQ(WithoutWallTime(ReadFile(partial / "table.csv")), WithoutWallTime(csv));
  fs::remove_all(dir);
  fs::remove_all(partial);
}

// --force writes a new sweep into a used folder: the points already there
// came from another config and must be run again, not reused.
TEST(SweepCommand, ANewSweepWithForceRunsEveryPointAgain) {
  const fs::path dir = FreshDir("sweep_force");
  SweepArgs first;
  first.config = std::string(QUADTUNE_SOURCE_DIR) + "/tests/data/sweep_tiny.yaml";
  first.out = dir.string();
  first.quiet = true;
  ASSERT_EQ(RunSweep(first), 0);
  const nlohmann::json before = nlohmann::json::parse(ReadFile(dir / "table.json"));
  SweepArgs second = first;
  second.force = true;
  const long evaluations = 2 * before["rows"][0]["evaluations"].get<long>();  // whole generations
  second.overrides = {"tuning.max_evaluations=" + std::to_string(evaluations)};
  ASSERT_EQ(RunSweep(second), 0);
  const nlohmann::json after = nlohmann::json::parse(ReadFile(dir / "table.json"));
  ASSERT_EQ(after["rows"].size(), before["rows"].size());
  for (const auto& row : after["rows"]) EXPECT_EQ(row["evaluations"].get<long>(), evaluations);
  fs::remove_all(dir);
}

// The sweep file's own refusals are tests/config/sweep_spec_test.cc.

}  // namespace
}  // namespace quadtune::cli
