// The resolved form keeps its promise (config/config_tree.h): for every config
// in configs/ (found when the test runs, so a new config is covered the day
// it is added), `config.resolved.yaml` loads back, resolves to the same text
// and reproduces the run bit for bit; and an interrupted tuning of every
// shipped tuning config, resumed from its own folder, ends exactly where an
// uninterrupted one does.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands/tune.h"
#include "quadtune/config/config_tree.h"
#include "quadtune/config/run_config.h"
#include "tests/testing/files.h"
#include "tests/testing/run_quadtune.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;
using quadtune::testing::Outcome;
using quadtune::testing::ReadFile;
using quadtune::testing::RunQuadtune;

const fs::path kConfigs = fs::path(QUADTUNE_SOURCE_DIR) / "configs";

std::vector<std::string> ShippedConfigs() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(kConfigs))
    if (e.is_regular_file() && e.path().extension() == ".yaml")
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Sweep and compare specs are not run configs: their own readers expand them
// into run configs (tested in sweep_command_test.cc and compare_command_test.cc).
std::string SpecKind(const fs::path& file) {
  const config::ConfigValue tree = config::LoadConfigFile(file.string());
  for (const char* kind : {"sweep", "compare"})
    if (tree.Find(kind) != nullptr) return kind;
  return "";
}

// Short runs: a 1 s horizon, and a ROAC metrics window inside it (a config
// may state its own window, which a shorter horizon would cut).
std::vector<std::string> ShortRunOverrides(const fs::path& file) {
  std::vector<std::string> o = {"simulation.horizon=1"};
  const config::RunConfig rc = config::LoadRunConfig(file.string(), {});
  if (std::holds_alternative<RoacSpec>(rc.controller))
    o.push_back("controller.roac.metrics_window=[0.5, 1]");
  return o;
}

std::vector<std::string> WithSets(std::vector<std::string> args,
                                  const std::vector<std::string>& sets) {
  for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
  return args;
}

// `check`'s output less its first line ("# FILE: valid").
std::string ResolvedText(const std::string& check_output) {
  const size_t eol = check_output.find('\n');
  return eol == std::string::npos ? "" : check_output.substr(eol + 1);
}

// metrics.json less what is not a property of the run: the wall times, and
// "config", the path of the file read (which differs by construction).
nlohmann::json RunMetrics(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(ReadFile(file));
  j.erase("config");
  std::vector<nlohmann::json*> stack = {&j};
  while (!stack.empty()) {
    nlohmann::json* node = stack.back();
    stack.pop_back();
    if (node->is_object()) {
      node->erase("wall_time_s");
      for (auto& [key, value] : node->items()) stack.push_back(&value);
    } else if (node->is_array()) {
      for (auto& value : *node) stack.push_back(&value);
    }
  }
  return j;
}

class ShippedConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedConfig, ResolvedFormChecksResolvesToItselfAndSimulatesIdentically) {
  const fs::path config = kConfigs / (GetParam() + ".yaml");
  if (const std::string kind = SpecKind(config); !kind.empty())
    GTEST_SKIP() << "a " << kind << " spec, resolved by the " << kind
                 << " reader, not a run config";
  const fs::path dir = FreshDir("round_trip_" + GetParam());
  fs::create_directories(dir);
  const std::vector<std::string> sets = ShortRunOverrides(config);

  const Outcome first = RunQuadtune(WithSets({"check", config.string()}, sets), dir);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string resolved = ResolvedText(first.out);
  const fs::path resolved_file = dir / "resolved.yaml";
  std::ofstream(resolved_file) << resolved;

  // The resolved form is a config `check` accepts, and a fixed point.
  const Outcome second = RunQuadtune({"check", resolved_file.string()}, dir);
  ASSERT_EQ(second.status, 0) << second.err << "\n--- resolved form:\n" << resolved;
  EXPECT_EQ(ResolvedText(second.out), resolved);

  // Both simulate to the same run: the same metrics, trajectory and resolved file.
  const fs::path a = dir / "from_config", b = dir / "from_resolved";
  const Outcome run_a =
      RunQuadtune(WithSets({"simulate", config.string(), "--out", a.string()}, sets), dir);
  ASSERT_EQ(run_a.status, 0) << run_a.err;
  const Outcome run_b =
      RunQuadtune(WithSets({"simulate", resolved_file.string(), "--out", b.string()}, sets), dir);
  ASSERT_EQ(run_b.status, 0) << run_b.err;
  EXPECT_EQ(RunMetrics(a / "metrics.json"), RunMetrics(b / "metrics.json"));
  EXPECT_EQ(ReadFile(a / "trajectory.csv"), ReadFile(b / "trajectory.csv"));
  EXPECT_EQ(ReadFile(a / "config.resolved.yaml"), ReadFile(b / "config.resolved.yaml"));
  EXPECT_EQ(ReadFile(a / "config.resolved.yaml"), resolved);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedConfig, ::testing::ValuesIn(ShippedConfigs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// ---------------------------------------------------------------------------
// tune --resume of every shipped tuning config.

class ShippedTuningConfig : public ::testing::TestWithParam<std::string> {};

TuneArgs ShortTune(const fs::path& config, const fs::path& out) {
  TuneArgs args;
  args.config = config.string();
  args.out = out.string();
  args.overrides = ShortRunOverrides(config);
  // 5 generations of 3 particles; no stall stop, so both runs use the budget.
  // A small swarm also keeps the robustness check after the whole and the
  // resumed run small (32 simulations a particle).
  for (const char* o : {"tuning.pso.swarm_size=3", "tuning.max_evaluations=15",
                        "tuning.pso.stall_iterations=0", "tuning.threads=1"})
    args.overrides.push_back(o);
  // A robust tuning keeps its gain tolerance and its scenario set, at two
  // members each, so that the resume covers them at a twentieth of the runs.
  if (config::LoadRunConfig(config.string(), {}).tuning.robust.active())
    for (const char* o :
         {"tuning.robust.members=samples", "tuning.robust.samples=1", "scenarios.samples=1"})
      args.overrides.push_back(o);
  args.checkpoint_every = 1;
  args.quiet = true;
  return args;
}

TEST_P(ShippedTuningConfig, AnInterruptedTuneResumedEndsIdenticalToAnUninterruptedOne) {
  const fs::path config = kConfigs / (GetParam() + ".yaml");
  if (const std::string kind = SpecKind(config); !kind.empty())
    GTEST_SKIP() << "a " << kind << " spec, not a run config";
  const config::RunConfig rc = config::LoadRunConfig(config.string(), {});
  if (!rc.tuning.present) GTEST_SKIP() << "no tuning: section";
  if (rc.tuning.optimizer.optimizer != "pso")
    GTEST_SKIP() << "optimizer " << rc.tuning.optimizer.optimizer
                 << ": only PSO writes checkpoints";

  const fs::path whole = FreshDir("resume_whole_" + GetParam()),
                 part = FreshDir("resume_part_" + GetParam());
  ASSERT_EQ(RunTune(ShortTune(config, whole)), 0);

  // Interrupted after its third generation: the progress callback answers
  // "stop", as it does on SIGINT (cli/commands/tune.cc), and the last checkpoint
  // stays in the folder beside config.resolved.yaml.
  TuneArgs interrupted = ShortTune(config, part);
  interrupted.stop = [](const optim::Progress& p) { return p.iteration >= 3; };
  ASSERT_EQ(RunTune(interrupted), 0);
  const nlohmann::json stopped = nlohmann::json::parse(ReadFile(part / "result.json"));
  const nlohmann::json finished = nlohmann::json::parse(ReadFile(whole / "result.json"));
  ASSERT_LT(stopped["evaluations"].get<long>(), finished["evaluations"].get<long>())
      << "not interrupted";
  ASSERT_TRUE(fs::exists(part / "checkpoint.json"));

  // What the interrupted run prints: quadtune tune --resume DIR.
  TuneArgs resume;
  resume.resume = part.string();
  resume.quiet = true;
  ASSERT_EQ(RunTune(resume), 0);
  const nlohmann::json resumed = nlohmann::json::parse(ReadFile(part / "result.json"));
  EXPECT_EQ(resumed["evaluations"], finished["evaluations"]);
  EXPECT_EQ(resumed["best"].dump(), finished["best"].dump());
  EXPECT_EQ(ReadFile(part / "history.csv"), ReadFile(whole / "history.csv"));
  EXPECT_EQ(ReadFile(part / "gains.csv"), ReadFile(whole / "gains.csv"));
  fs::remove_all(whole);
  fs::remove_all(part);
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedTuningConfig, ::testing::ValuesIn(ShippedConfigs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace quadtune::cli
