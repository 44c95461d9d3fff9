// The compare reader (config/compare_spec.h): the two kinds of comparison,
// their defaults, and located refusals.
#include "quadtune/config/compare_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "tests/testing/files.h"
#include "tests/testing/matchers.h"

namespace quadtune::config {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;

const std::string kConfigs = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";

// A compare file `name` in `dir` whose compare: section is `body`.
std::string WriteCompare(const fs::path& dir, const std::string& name, const std::string& body) {
  return quadtune::testing::WriteSection(dir, name, "compare", body);
}

TEST(CompareSpec, OptimizersWithTheirDefaults) {
  const fs::path dir = FreshDir("compare_spec_optimizers");
  fs::create_directories(dir);
  fs::copy_file(kConfigs + "baseline_tune.yaml", dir / "base.yaml");
  fs::copy_file(kConfigs + "hover.yaml", dir / "hover.yaml");  // what base.yaml extends
  const std::string path = WriteCompare(dir, "c.yaml",
                                        "  base: base.yaml\n"
                                        "  optimizers: [pso, \"nlopt:LN_COBYLA\"]\n"
                                        "  set: [\"simulation.horizon=2\"]\n");
  const CompareSpec spec = LoadCompareSpec(path, {"simulation.time_step=0.002"});
  EXPECT_EQ(spec.source, path);
  EXPECT_EQ(spec.set,
            (std::vector<std::string>{"simulation.horizon=2", "simulation.time_step=0.002"}));
  ASSERT_TRUE(std::holds_alternative<OptimizerComparison>(spec.comparison));
  const OptimizerComparison& c = std::get<OptimizerComparison>(spec.comparison);
  EXPECT_EQ(fs::path(c.base), dir / "base.yaml");  // relative to the compare file
  EXPECT_EQ(c.optimizers, (std::vector<std::string>{"pso", "nlopt:LN_COBYLA"}));
  // The documented defaults (compare_spec.h).
  EXPECT_EQ(c.seeds, (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_EQ(c.max_evaluations, 600);
  EXPECT_EQ(c.cost_kind, "thesis");
  EXPECT_EQ(c.target_relative, 0.01);
  fs::remove_all(dir);
}

TEST(CompareSpec, OptimizersAsGiven) {
  const fs::path dir = FreshDir("compare_spec_optimizers_given");
  const std::string path = WriteCompare(dir, "c.yaml",
                                        "  base: " + kConfigs +
                                            "baseline_tune.yaml\n"
                                            "  optimizers: [random]\n"
                                            "  seeds: [3, 8]\n"
                                            "  max_evaluations: 50\n"
                                            "  cost_kind: itae\n"
                                            "  target_relative: 0.25\n");
  const OptimizerComparison c = std::get<OptimizerComparison>(LoadCompareSpec(path, {}).comparison);
  EXPECT_EQ(c.seeds, (std::vector<double>{3, 8}));
  EXPECT_EQ(c.max_evaluations, 50);
  EXPECT_EQ(c.cost_kind, "itae");
  EXPECT_EQ(c.target_relative, 0.25);
  fs::remove_all(dir);
}

TEST(CompareSpec, ControllersLoadTheirConfigsWithTheSetApplied) {
  const fs::path dir = FreshDir("compare_spec_controllers");
  const std::string path =
      WriteCompare(dir, "c.yaml",
                   "  repetitions: 2\n"
                   "  settling: {relative: 0.05, floor_position: 0.02, floor_angle_deg: 2}\n"
                   "  set: [\"simulation.horizon=2\"]\n"
                   "  tune: {seeds: [4], max_evaluations: 30, optimizer: random, swarm_size: 7}\n"
                   "  controllers:\n"
                   "    - {name: ROAC, config: " +
                       kConfigs + "roac_setpoint.yaml}\n    - {name: GAC, config: " + kConfigs +
                       "gac_setpoint_tune.yaml}\n");
  const CompareSpec spec = LoadCompareSpec(path, {"simulation.horizon=3"});
  ASSERT_TRUE(std::holds_alternative<ControllerComparison>(spec.comparison));
  const ControllerComparison& c = std::get<ControllerComparison>(spec.comparison);
  EXPECT_EQ(c.repetitions, 2);
  EXPECT_EQ(c.settling.relative, 0.05);
  EXPECT_EQ(c.settling.floor_position, 0.02);
  EXPECT_EQ(c.settling.floor_angle, 2 * M_PI / 180.0);
  EXPECT_TRUE(c.tune.present);
  EXPECT_EQ(c.tune.seeds, (std::vector<double>{4}));
  EXPECT_EQ(c.tune.max_evaluations, 30);
  EXPECT_EQ(c.tune.optimizer, "random");
  EXPECT_EQ(c.tune.cost_kind, "thesis");
  EXPECT_EQ(c.tune.swarm_size, 7);
  ASSERT_EQ(c.controllers.size(), 2u);
  EXPECT_EQ(c.controllers[0].name, "ROAC");
  EXPECT_EQ(c.controllers[1].config, kConfigs + "gac_setpoint_tune.yaml");
  EXPECT_EQ(c.controllers[1].gains_from, "");
  // compare's set:, then --set, on every controller's config.
  for (const ComparedController& x : c.controllers)
    EXPECT_EQ(x.rc.scenario.simulation.horizon, 3.0) << x.name;
  EXPECT_EQ(c.controllers[0].rc.scenario.simulation.time_step,
            LoadRunConfig(kConfigs + "roac_setpoint.yaml", {}).scenario.simulation.time_step);
  fs::remove_all(dir);
}

TEST(CompareSpec, ControllersWithoutTuneUseTheDefaults) {
  const fs::path dir = FreshDir("compare_spec_controllers_defaults");
  const std::string path = WriteCompare(
      dir, "c.yaml", "  controllers:\n    - {name: H, config: " + kConfigs + "hover.yaml}\n");
  const ControllerComparison c =
      std::get<ControllerComparison>(LoadCompareSpec(path, {}).comparison);
  EXPECT_EQ(c.repetitions, 5);
  EXPECT_EQ(c.settling.relative, 0.02);
  EXPECT_EQ(c.settling.floor_position, 0.01);
  EXPECT_EQ(c.settling.floor_angle, 0.5 * M_PI / 180.0);
  EXPECT_FALSE(c.tune.present);  // a config without a tuning: section is fine then
  fs::remove_all(dir);
}

TEST(CompareSpec, BadCompareConfigsAreLocatedErrors) {
  const fs::path dir = FreshDir("compare_spec_bad");
  const std::string hover = kConfigs + "hover.yaml";
  EXPECT_THROW_MESSAGE(LoadCompareSpec(WriteCompare(dir, "n.yaml", "  repetitions: 1\n"), {}),
                       "n\\.yaml:2:3: compare\\.optimizers: give either optimizers: or "
                       "controllers:");
  fs::create_directories(dir);
  std::ofstream(dir / "none.yaml") << "name: x\n";
  EXPECT_THROW_MESSAGE(LoadCompareSpec((dir / "none.yaml").string(), {}),
                       "none\\.yaml:1:1: compare: a compare config needs a compare: section");
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(WriteCompare(dir, "b.yaml", "  base: nowhere.yaml\n  optimizers: [pso]\n"),
                      {}),
      "b\\.yaml:2:9: compare\\.base = nowhere\\.yaml: names a file that does not exist");
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(WriteCompare(dir, "t.yaml",
                                   "  tune: {seeds: [1]}\n  controllers:\n    - {name: H, "
                                   "config: " +
                                       hover + "}\n"),
                      {}),
      "t\\.yaml:4:\\d+: compare\\.controllers\\[0\\]\\.config = .*hover\\.yaml: has no tuning: "
      "section with gains, which compare's tune: needs");
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(WriteCompare(dir, "g.yaml",
                                   "  controllers:\n    - {name: H, config: " + hover +
                                       ", gains_from: /nonexistent/result.json}\n"),
                      {}),
      "g\\.yaml:3:\\d+: compare\\.controllers\\[0\\]\\.gains_from = /nonexistent/result\\.json: "
      "cannot read /nonexistent/result\\.json");
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(
          WriteCompare(dir, "u.yaml",
                       "  repetition: 2\n  controllers:\n    - {name: H, config: " + hover + "}\n"),
          {}),
      "u\\.yaml:2:3: unknown key 'compare\\.repetition' \\(did you mean 'repetitions'\\?\\)");
  fs::remove_all(dir);
}

// A seed becomes a run's tuning.seed and its folder's name: a fraction was
// cut to its whole part (1.5 ran seed 1), a number past a long's range was
// undefined, and a seed given twice ran twice into one folder.
TEST(CompareSpec, SeedsAreDistinctWholeNumbersInTuningSeedsRange) {
  const fs::path dir = FreshDir("compare_spec_seeds");
  const std::string base = "  base: " + kConfigs + "baseline_tune.yaml\n  optimizers: [pso]\n";
  const std::string hover = kConfigs + "baseline_tune.yaml";
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(WriteCompare(dir, "f.yaml", base + "  seeds: [1, 1.5]\n"), {}),
      "f\\.yaml:4:14: compare\\.seeds\\[1\\] = 1\\.5: a seed is a whole number "
      "from 0 to 9223372036854775807");
  EXPECT_THROW_MESSAGE(LoadCompareSpec(WriteCompare(dir, "h.yaml", base + "  seeds: [1e20]\n"), {}),
                       "compare\\.seeds\\[0\\] = 1e20: a seed is a whole number");
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(WriteCompare(dir, "d.yaml", base + "  seeds: [2, 3, 2]\n"), {}),
      "compare\\.seeds\\[2\\] = 2: listed twice \\(also \\[0\\]\\)");
  EXPECT_THROW_MESSAGE(
      LoadCompareSpec(WriteCompare(dir, "t.yaml",
                                   "  tune: {seeds: [4, 4]}\n  controllers:\n    - {name: H, "
                                   "config: " +
                                       hover + "}\n"),
                      {}),
      "compare\\.tune\\.seeds\\[1\\] = 4: listed twice");
  const CompareSpec ok =
      LoadCompareSpec(WriteCompare(dir, "ok.yaml", base + "  seeds: [0, 9007199254740992]\n"), {});
  EXPECT_EQ(std::get<OptimizerComparison>(ok.comparison).seeds,
            (std::vector<double>{0, 9007199254740992.0}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtune::config
