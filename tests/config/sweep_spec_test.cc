// The sweep reader (config/sweep_spec.h): the typed spec, the points it
// expands to, and located refusals.
#include "quadtune/config/sweep_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/testing/files.h"
#include "tests/testing/matchers.h"

namespace quadtune::config {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;

const std::string kTune = std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml";

// A sweep file `name` in `dir` whose sweep: section is `body`.
std::string WriteSweep(const fs::path& dir, const std::string& name, const std::string& body) {
  return quadtune::testing::WriteSection(dir, name, "sweep", body);
}

TEST(SweepSpec, ReadsBaseSetAndAxesInOrder) {
  const fs::path dir = FreshDir("sweep_spec_read");
  fs::create_directories(dir / "sub");
  fs::copy_file(kTune, dir / "sub" / "base.yaml");
  fs::copy_file(std::string(QUADTUNE_SOURCE_DIR) + "/configs/hover.yaml",
                dir / "sub" / "hover.yaml");  // what base.yaml extends
  const std::string path = WriteSweep(dir, "s.yaml",
                                      "  base: sub/base.yaml\n"
                                      "  set: [\"simulation.horizon=2\"]\n"
                                      "  axes:\n"
                                      "    - {key: tuning.seed, values: [7, 9]}\n"
                                      "    - {key: cost.weights, label: w, values: [{sivcl: 1}, "
                                      "{sivcl: 2}, {sivcl: 3}]}\n");
  const SweepSpec s = LoadSweepSpec(path, {"tuning.max_evaluations=40"});
  EXPECT_EQ(s.source, path);
  // base is relative to the sweep file, not to the working folder.
  EXPECT_EQ(fs::path(s.base), dir / "sub" / "base.yaml");
  // The file's set: first, then the command line's.
  EXPECT_EQ(s.set, (std::vector<std::string>{"simulation.horizon=2", "tuning.max_evaluations=40"}));
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].key, "tuning.seed");
  EXPECT_EQ(s.axes[0].label, "tuning.seed");  // the default label is the key
  EXPECT_EQ(s.axes[1].label, "w");
  ASSERT_EQ(s.axes[1].values.size(), 3u);
  EXPECT_EQ(RenderFlow(s.axes[1].values[2]), "{sivcl: 3}");
  EXPECT_EQ(s.NumPoints(), 6u);
  fs::remove_all(dir);
}

TEST(SweepSpec, PointsCountInMixedRadixWithTheLastAxisFastest) {
  SweepSpec s;
  s.axes.resize(2);
  s.axes[0].values.resize(2);
  s.axes[1].values.resize(3);
  ASSERT_EQ(s.NumPoints(), 6u);
  // 0..5 -> (0,0) (0,1) (0,2) (1,0) (1,1) (1,2).
  EXPECT_EQ(s.PointIndices(0), (std::vector<size_t>{0, 0}));
  EXPECT_EQ(s.PointIndices(2), (std::vector<size_t>{0, 2}));
  EXPECT_EQ(s.PointIndices(3), (std::vector<size_t>{1, 0}));
  EXPECT_EQ(s.PointIndices(5), (std::vector<size_t>{1, 2}));
}

TEST(SweepSpec, APointIsTheBaseThenSetThenItsAxisValuesThenThreads) {
  const fs::path dir = FreshDir("sweep_spec_point");
  const std::string path = WriteSweep(dir, "s.yaml",
                                      "  base: " + kTune +
                                          "\n"
                                          "  set: [\"tuning.seed=5\", \"simulation.horizon=2\"]\n"
                                          "  axes:\n"
                                          "    - {key: tuning.seed, values: [7, 9]}\n");
  const SweepSpec s = LoadSweepSpec(path, {"simulation.horizon=3"});
  const RunConfig p1 = LoadSweepPoint(s, 1, 3);
  EXPECT_EQ(p1.tuning.optimizer.seed, 9u);  // the axis value wins over set:
  EXPECT_EQ(p1.tuning.optimizer.threads, 3);
  EXPECT_EQ(p1.scenario.simulation.horizon, 3.0);  // --set follows set:
  const RunConfig p0 = LoadSweepPoint(s, 0, std::nullopt);
  EXPECT_EQ(p0.tuning.optimizer.seed, 7u);
  // Without threads, the base's own value (the same as loading it alone).
  EXPECT_EQ(p0.tuning.optimizer.threads, LoadRunConfig(kTune, {}).tuning.optimizer.threads);
  fs::remove_all(dir);
}

TEST(SweepSpec, BadSweepConfigsAreLocatedErrors) {
  const fs::path dir = FreshDir("sweep_spec_bad");
  EXPECT_THROW_MESSAGE(
      LoadSweepSpec(WriteSweep(dir, "s.yaml", "  base: nowhere.yaml\n  axes: []\n"), {}),
      "s\\.yaml:2:9: sweep\\.base = nowhere\\.yaml: names a file that does not exist");
  EXPECT_THROW_MESSAGE(
      LoadSweepSpec(
          WriteSweep(dir, "e.yaml",
                     "  base: " + kTune + "\n  axes:\n    - {key: tuning.seed, values: []}\n"),
          {}),
      "^[^:]*e\\.yaml:4:\\d+: sweep\\.axes\\[0\\]\\.values = .*: must be a non-empty list$");
  EXPECT_THROW_MESSAGE(
      LoadSweepSpec(WriteSweep(dir, "d.yaml",
                               "  base: " + kTune +
                                   "\n  axes:\n    - {key: tuning.seed, values: [1]}\n"
                                   "    - {key: tuning.seed, values: [2]}\n"),
                    {}),
      "d\\.yaml:5:\\d+: sweep\\.axes\\[1\\]\\.key = tuning\\.seed: appears in two axes");
  EXPECT_THROW_MESSAGE(LoadSweepSpec(WriteSweep(dir, "n.yaml", "  base: " + kTune + "\n"), {}),
                       "n\\.yaml:2:3: sweep\\.axes: must list at least one axis");
  EXPECT_THROW_MESSAGE(
      LoadSweepSpec(
          WriteSweep(dir, "u.yaml",
                     "  base: " + kTune +
                         "\n  axis: []\n  axes:\n    - {key: tuning.seed, values: [1]}\n"),
          {}),
      "u\\.yaml:3:3: unknown key 'sweep\\.axis' \\(did you mean 'axes'\\?\\)");
  fs::remove_all(dir);
}

TEST(SweepSpec, EveryPointMustBeATuningConfig) {
  const fs::path dir = FreshDir("sweep_spec_points");
  fs::create_directories(dir);
  std::ofstream(dir / "plain.yaml") << "name: no tuning\n";
  EXPECT_THROW_MESSAGE(
      LoadSweepSpec(WriteSweep(dir, "s.yaml",
                               "  base: plain.yaml\n  axes:\n    - {key: name, values: [a]}\n"),
                    {}),
      "^sweep point 0: .*plain\\.yaml: the sweep's base config has no tuning: section$");
  // A bad value on the second point is refused before any point runs.
  EXPECT_THROW_MESSAGE(LoadSweepSpec(WriteSweep(dir, "t.yaml",
                                                "  base: " + kTune +
                                                    "\n  axes:\n    - {key: simulation.horizon, "
                                                    "values: [2, -1]}\n"),
                                     {}),
                       "^sweep point 1: .*simulation\\.horizon = -1: must be > 0");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtune::config
