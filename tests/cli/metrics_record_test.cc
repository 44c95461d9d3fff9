// Every metric in metrics.json is a property of the run,
// not of how it was recorded. `quadtune simulate` at simulation.record_every
// 1, 10 and 0 (nothing recorded) must write the same metrics.json, apart
// from the wall time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/commands/simulate.h"
#include "tests/testing/files.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json SimulateMetrics(const std::string& config, int record_every) {
  const fs::path dir = testing::FreshDir("metrics_record");
  SimulateArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + config;
  args.out = dir.string();
  args.force = true;
  args.overrides = {"simulation.record_every=" + std::to_string(record_every)};
  EXPECT_EQ(RunSimulate(args), 0) << config;
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(testing::ReadFile(dir / "metrics.json"));
  fs::remove_all(dir);
  m.erase("wall_time_s");
  return m;
}

class MetricsRecordTest : public ::testing::TestWithParam<const char*> {};

TEST_P(MetricsRecordTest, MetricsJsonIsTheSameAtRecordEvery1And10And0) {
  const std::string config = GetParam();
  const nlohmann::ordered_json every1 = SimulateMetrics(config, 1);
  const nlohmann::ordered_json every10 = SimulateMetrics(config, 10);
  const nlohmann::ordered_json none = SimulateMetrics(config, 0);
  // The whole JSON, every key and every number bit for bit.
  EXPECT_EQ(every1, every10) << nlohmann::ordered_json::diff(every1, every10).dump(1);
  EXPECT_EQ(every1, none) << nlohmann::ordered_json::diff(every1, none).dump(1);
}

INSTANTIATE_TEST_SUITE_P(Configs, MetricsRecordTest,
                         ::testing::Values("roac_ndo.yaml", "roac_setpoint.yaml",
                                           "gac_published.yaml", "hover.yaml"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace quadtune::cli
