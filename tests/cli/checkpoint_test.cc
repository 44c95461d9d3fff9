// Checkpoints are data from a file: one that parses but holds counts,
// shapes, values or a best that no run could have written is refused,
// naming the file and the field, and `tune --resume` then writes nothing.
#include "quadtune/jobs/checkpoint.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli/commands/tune.h"
#include "cli/io/output.h"
#include "quadtune/config/config_tree.h"
#include "tests/testing/files.h"
#include "tests/testing/matchers.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

const std::vector<std::string> kShort = {"simulation.horizon=0.5", "tuning.max_evaluations=60",
                                         "tuning.pso.swarm_size=6", "tuning.threads=1"};

config::RunConfig ShortTuning(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = kShort;
  o.insert(o.end(), extra.begin(), extra.end());
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml", o);
}

// The checkpoint a real run writes after its third generation (6 particles,
// 4 gains: 18 evaluations).
const nlohmann::json& RealCheckpoint() {
  static const nlohmann::json checkpoint = [] {
    const fs::path dir = FreshDir("checkpoint_src");
    fs::create_directories(dir);
    jobs::TuneOptions options;
    options.checkpoint_every = 1;
    options.write_checkpoint = [path = dir / "checkpoint.json"](const std::string& text) {
      WriteFileAtomic(path, text);
    };
    options.stop = [](const optim::Progress& p) {
      return p.iteration >= 4;
    };  // the last checkpoint: before generation 4
    jobs::RunTuning(ShortTuning(), options);
    const nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "checkpoint.json"));
    fs::remove_all(dir);
    return j;
  }();
  return checkpoint;
}

// Reads `j` as a checkpoint and checks it against the short tuning, as
// `tune --resume` does; returns the ConfigError's message ("" when valid).
std::string Refusal(const nlohmann::json& j, std::vector<std::string> extra = {}) {
  try {
    optim::PsoState state;
    try {
      state = jobs::PsoStateFromJson(j);
    } catch (const std::exception& e) {
      throw config::ConfigError(std::string("ck.json: ") + e.what());
    }
    jobs::TuneOptions options;
    options.resume_from = state;
    options.checkpoint_source = "ck.json";
    jobs::ValidateTuning(jobs::TuningSetup(ShortTuning(extra)), options);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, ARealCheckpointIsAccepted) {
  const nlohmann::json& j = RealCheckpoint();
  ASSERT_EQ(j["iteration"], 3);
  ASSERT_EQ(j["evaluations"], 18);
  EXPECT_EQ(Refusal(j), "");
}

TEST(Checkpoint, CountsThatNoRunWritesAreRefusedNamingTheField) {
  struct Case {
    std::string field;
    nlohmann::json value;
    std::string message;
  };
  const int64_t max = std::numeric_limits<int64_t>::max();
  const std::vector<Case> cases = {
      {"evaluations", -6, "ck.json: evaluations = -6: must be >= 0"},
      {"evaluations", 19, "ck.json: evaluations = 19: must be iteration * swarm_size = 3 * 6 = 18"},
      {"evaluations", 1e30, "ck.json: evaluations: expected an integer, got 1e+30"},
      {"evaluations", std::numeric_limits<uint64_t>::max(),
       "ck.json: evaluations: 18446744073709551615 exceeds the int64 range"},
      {"evaluations", "18", "ck.json: evaluations: expected an integer, got \"18\""},
      {"iteration", max / 2,
       "ck.json: iteration = " + std::to_string(max / 2) + ": times the swarm size overflows"},
      {"iteration", 0, "ck.json: iteration = 0: must be >= 1"},
      {"stall_iterations", 3, "ck.json: stall_iterations = 3: must be in [0, iteration - 1 = 2]"},
      {"stall_iterations", -1, "ck.json: stall_iterations = -1: must be in [0, iteration - 1 = 2]"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = RealCheckpoint();
    j[c.field] = c.value;
    EXPECT_EQ(Refusal(j).rfind(c.message, 0), 0u)
        << c.field << " = " << c.value << ": " << Refusal(j);
  }
  // A count that fits the config's budget no longer does after --max-evals
  // lowers it.
  EXPECT_EQ(
      Refusal(RealCheckpoint(), {"tuning.max_evaluations=12"}),
      "ck.json: evaluations = 18: exceeds tuning.max_evaluations = 12 (raise it with --max-evals)");
  // Near the top of the int64 range one more generation would overflow (a
  // shape with that budget: the count checks come before the others).
  optim::PsoState state = jobs::PsoStateFromJson(RealCheckpoint());
  state.iteration = max / 6;
  state.evaluations = state.iteration * 6;
  jobs::CheckpointShape shape;
  shape.swarm_size = 6;
  shape.max_evaluations = max;
  EXPECT_THROW_MESSAGE(jobs::ValidatePsoState(state, shape),
                       "^evaluations = " + std::to_string(state.evaluations) +
                           ": plus one generation overflows the evaluation count$");
}

TEST(Checkpoint, ShapesAndValuesThatDoNotFitTheConfigAreRefused) {
  auto with = [](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = RealCheckpoint();
    edit(j);
    return Refusal(j);
  };
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["positions"][2][1] = "nan";
            }).rfind("ck.json: positions[2][1] = nan: must be finite", 0),
            0u);
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["positions"][2][1] = "inf";
            }).rfind("ck.json: positions[2][1] = inf: must be finite", 0),
            0u);
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["positions"][2][1] = 0.5;
            }).rfind("ck.json: positions[2][1]: expected a number written as text, got 0.5", 0),
            0u);
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["positions"][2][1] = "0.5x";
            }).rfind("ck.json: positions[2][1]: '0.5x' is not a number", 0),
            0u);
  EXPECT_EQ(
      with([](nlohmann::json& j) {
        j["positions"][0].erase(3);
      }).rfind("ck.json: positions[0] = a list of 3: must hold one value per tuned gain (4)", 0),
      0u);
  EXPECT_EQ(with([](nlohmann::json& j) { j["velocities"].erase(5); })
                .rfind("ck.json: velocities = a list of 5: must hold one entry per particle "
                       "(tuning.pso.swarm_size = 6)",
                       0),
            0u);
  // The search box of kp_z is log10 [0.5, 50] = [-0.30103, 1.69897].
  EXPECT_EQ(with([](nlohmann::json& j) { j["personal_best_positions"][1][0] = "7"; })
                .rfind("ck.json: personal_best_positions[1][0] = 7: lies outside the search box "
                       "[-0.30102999",
                       0),
            0u);
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["velocities"][1][0] = "1e6";
            }).rfind("ck.json: velocities[1][0] = 1000000: exceeds the velocity limit", 0),
            0u);
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["personal_best"][4]["status"] = 9;
            }).rfind("ck.json: personal_best[4].status: 9 is not an evaluation status", 0),
            0u);
  EXPECT_EQ(with([](nlohmann::json& j) { j.erase("rng_state"); }), "ck.json: rng_state: missing");
  EXPECT_EQ(with([](nlohmann::json& j) {
              j["rng_state"] = "1 2 3";
            }).rfind("ck.json: rng_state = '1 2 3...'", 0),
            0u);
}

TEST(Checkpoint, ABestThatDoesNotMatchTheSwarmIsRefused) {
  // A best cost lower than anything the run recorded.
  nlohmann::json j = RealCheckpoint();
  j["best"]["cost"] = "1e-9";
  EXPECT_EQ(Refusal(j).rfind(
                "ck.json: best.cost = 1e-09: does not match the last history entry's best cost", 0),
            0u)
      << Refusal(j);
  // A personal best better than the run's best (and than its history).
  j = RealCheckpoint();
  j["personal_best"][3]["status"] = 1;  // ok
  j["personal_best"][3]["cost"] = "1e-9";
  EXPECT_NE(Refusal(j).find("ck.json: best.cost = "), std::string::npos) << Refusal(j);
  EXPECT_NE(Refusal(j).find("personal_best[3] is better (1e-09)"), std::string::npos) << Refusal(j);
  // The best point moved away from every personal best.
  j = RealCheckpoint();
  j["best_position"][0] =
      j["positions"][0][0] == j["best_position"][0] ? j["positions"][1][0] : j["positions"][0][0];
  EXPECT_EQ(Refusal(j).rfind("ck.json: best_position = a point: is no particle's personal best", 0),
            0u)
      << Refusal(j);
  // A history whose best cost rises.
  j = RealCheckpoint();
  j["history"][1][2] = "1e9";
  EXPECT_EQ(Refusal(j).rfind("ck.json: history[1][2] = 1000000000: a best cost cannot rise", 0), 0u)
      << Refusal(j);
}

TEST(Checkpoint, ResumeRefusesABadCheckpointWithExitTwoAndWritesNothing) {
  const fs::path dir = FreshDir("checkpoint_resume");
  const std::string bin = std::string(QUADTUNE_BINARY_DIR) + "/quadtune";
  std::string cmd = bin + " tune " + QUADTUNE_SOURCE_DIR +
                    "/configs/baseline_tune.yaml --quiet --checkpoint-every 1";
  for (const std::string& o : kShort) cmd += " --set " + o;
  cmd += " --out " + dir.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_TRUE(fs::exists(dir / "checkpoint.json"));
  for (const char* f : {"result.json", "history.csv", "gains.csv", "gains.md"}) fs::remove(dir / f);
  nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "checkpoint.json"));
  j["evaluations"] = -6;
  std::ofstream(dir / "checkpoint.json") << j.dump();
  const fs::path err = FreshDir("checkpoint_resume_err");
  const int status = std::system(
      (bin + " tune --resume " + dir.string() + " --quiet >/dev/null 2>" + err.string()).c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(ReadFile(err), "quadtune: error: " + (dir / "checkpoint.json").string() +
                               ": evaluations = -6: must be >= 0\n");
  for (const char* f : {"result.json", "history.csv", "gains.csv", "gains.md"})
    EXPECT_FALSE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
  fs::remove(err);
}

// Replaces the first `from` after `after` in `text` by `to` (a key of the
// resolved config, whose names repeat in several sections).
std::string Edited(std::string text, const std::string& after, const std::string& from,
                   const std::string& to) {
  const size_t at = text.find(from, text.find(after));
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A checkpoint names its config: a resume under a config that differs from
// it (config.resolved.yaml edited, or an option of this command) is refused
// with exit 2, naming the first key that differs and both values, and
// writes nothing. It used to carry the old swarm on under the new config.
TEST(CheckpointConfig, AResumeUnderAnotherConfigIsRefusedNamingTheKey) {
  const fs::path dir = FreshDir("checkpoint_config");
  const std::string bin = std::string(QUADTUNE_BINARY_DIR) + "/quadtune";
  std::string cmd = bin + " tune " + QUADTUNE_SOURCE_DIR +
                    "/configs/baseline_tune.yaml --quiet --checkpoint-every 1";
  for (const std::string& o : kShort) cmd += " --set " + o;
  ASSERT_EQ(std::system((cmd + " --out " + dir.string() + " >/dev/null 2>&1").c_str()), 0) << cmd;
  const fs::path yaml = dir / "config.resolved.yaml", checkpoint = dir / "checkpoint.json";
  const std::string resolved = ReadFile(yaml);
  const nlohmann::json written = nlohmann::json::parse(ReadFile(checkpoint));
  ASSERT_TRUE(written.contains("config")) << "the checkpoint does not name its config";
  EXPECT_EQ(written["config"]["resolved_yaml"], resolved);
  EXPECT_EQ(written["config"]["seed"], 1);
  EXPECT_EQ(written["config"]["optimizer"], "pso");
  EXPECT_EQ(written["config"]["max_evaluations"], 60);
  for (const char* f : {"result.json", "history.csv", "gains.csv", "gains.md"}) fs::remove(dir / f);
  struct Case {
    std::string name, yaml, options, message;
  };
  const std::string head = checkpoint.string() + ": written for ";
  const std::string now = ", but " + yaml.string() + " with this command's options now gives ";
  const std::vector<Case> cases = {
      {"seed edited", Edited(resolved, "\ntuning:", "seed: 1", "seed: 7"), "",
       head + "tuning.seed = 1" + now + "tuning.seed = 7: --resume continues only the run"},
      {"horizon edited", Edited(resolved, "\nsimulation:", "horizon: 0.5", "horizon: 2"), "",
       head + "simulation.horizon = 0.5" + now + "simulation.horizon = 2"},
      {"a gain's box edited", Edited(resolved, "\n  gains:", "upper: 50", "upper: 40"), "",
       head + "tuning.gains[0].upper = 50" + now + "tuning.gains[0].upper = 40"},
      {"--seed", resolved, " --seed 7", head + "tuning.seed = 1" + now + "tuning.seed = 7"},
      {"--max-evals", resolved, " --max-evals 66",
       head + "tuning.max_evaluations = 60" + now + "tuning.max_evaluations = 66"},
  };
  const fs::path err = FreshDir("checkpoint_config_err");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::ofstream(yaml) << c.yaml;
    const int status = std::system((bin + " tune --resume " + dir.string() + " --quiet" +
                                    c.options + " >/dev/null 2>" + err.string())
                                       .c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_EQ(ReadFile(err).rfind("quadtune: error: " + c.message, 0), 0u) << ReadFile(err);
    for (const char* f : {"result.json", "history.csv", "gains.csv", "gains.md"})
      EXPECT_FALSE(fs::exists(dir / f)) << f;
  }
  // What changes how a run is computed, never its result, may change.
  std::ofstream(yaml) << resolved;
  EXPECT_EQ(WEXITSTATUS(std::system(
                (bin + " tune --resume " + dir.string() + " --quiet --threads 2 >/dev/null 2>&1")
                    .c_str())),
            0);
  fs::remove_all(dir);
  fs::remove(err);
}

// A checkpoint without its config (an older quadtune's), or whose config
// does not match its digest, is refused: nothing tells which run it continues.
TEST(CheckpointConfig, ACheckpointThatDoesNotNameItsConfigIsRefused) {
  nlohmann::json j = RealCheckpoint();
  ASSERT_TRUE(j.contains("config"));
  EXPECT_NO_THROW(jobs::CheckpointConfigFromJson(j));
  nlohmann::json altered = j;
  altered["config"]["resolved_yaml"] = "name: other\n";
  try {
    jobs::CheckpointConfigFromJson(altered);
    ADD_FAILURE() << "an altered config was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "config.sha256: does not match config.resolved_yaml (the checkpoint was altered)");
  }
  j.erase("config");
  try {
    jobs::CheckpointConfigFromJson(j);
    ADD_FAILURE() << "a checkpoint without its config was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("config: missing: the checkpoint does not record the "
                                          "config it was written for",
                                          0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace quadtune::cli
