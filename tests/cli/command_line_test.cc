// The command line's values, through the built executable: a path or a name
// that is empty or looks like a flag, a count too large for its type, an
// --optimizer that names no optimiser, and what --threads 0 means. Every
// refusal is exit 2 with the flag named and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/testing/files.h"
#include "tests/testing/run_quadtune.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;
using quadtune::testing::Outcome;
using quadtune::testing::ReadFile;
using quadtune::testing::RunQuadtune;

const std::string kConfigs = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";
const std::string kTune = kConfigs + "baseline_tune.yaml";
const std::string kHover = kConfigs + "hover.yaml";
// Seconds, not minutes, for whatever does run.
const std::vector<std::string> kShort = {
    "--set",  "simulation.horizon=0.5", "--set", "tuning.pso.swarm_size=4", "--max-evals", "8",
    "--quiet"};

std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Case {
  std::vector<std::string> args;
  std::string message;  // a part of stderr
};

// Runs every case in a scratch working folder (so that a default --out
// would land there) and expects exit 2, the message, and nothing written.
void ExpectRefused(const std::string& name, const std::vector<Case>& cases) {
  const fs::path dir = FreshDir("command_line_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "result.json") << R"({"best": {"gains": {"kp_z": 2.0}}})";
  for (const Case& c : cases) {
    std::string shown;
    for (const std::string& a : c.args) shown += "'" + a + "' ";
    SCOPED_TRACE(shown);
    const std::vector<std::string> before = Listing(dir);
    const Outcome o = RunQuadtune(c.args, dir);
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(c.message), std::string::npos)
        << "stderr: " << o.err << "\nexpected: " << c.message;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
    EXPECT_EQ(Listing(dir), before) << "the refusal wrote something";
  }
  fs::remove_all(dir);
}

TEST(CommandLineValues, AFlagTakenAsAPathOrANameIsRefused) {
  const std::string flag = "(a flag? A path that starts with '-' can be written ./";
  ExpectRefused(
      "flag_like",
      {
          {{"simulate", kHover, "--out", "--force"},
           "--out: expected a folder, got '--force' " + flag},
          {Join({"tune", kTune, "--out", "--quiet"}, kShort),
           "--out: expected a folder, got '--quiet' " + flag + "--quiet)"},
          {{"tune", "--resume", "--quiet"}, "--resume: expected a folder, got '--quiet'"},
          {{"sweep", "--resume", "--quiet"}, "--resume: expected a folder, got '--quiet'"},
          {{"compare", kTune, "--out", "--quiet"}, "--out: expected a folder, got '--quiet'"},
          {{"evaluate", kTune, "--gains", "--samples", "1"},
           "--gains: expected a tune result.json, got '--samples'"},
          {{"evaluate", kTune, "--out", "-h"}, "--out: expected a folder, got '-h'"},
          {{"bench", "--json", "--quick"}, "--json: expected a file, got '--quick'"},
          {{"bench", "--configs", "--quick"}, "--configs: expected a folder, got '--quick'"},
          {{"bench", "--pagmo", "--quick"}, "--pagmo: expected a program, got '--quick'"},
          {{"bench", "--scaling", "--out", "--quick"}, "--out: expected a folder, got '--quick'"},
          {Join({"tune", kTune, "--optimizer", "--quiet"}, kShort),
           "--optimizer: expected an optimizer name, got '--quiet' (a flag?)"},
          {{"check", kHover, "--set", "--help"}, "--set: expected key.path=value, got '--help'"},
      });
}

TEST(CommandLineValues, AnEmptyPathOrNameIsRefusedNotTakenForTheDefault) {
  ExpectRefused(
      "empty",
      {
          {{"simulate", kHover, "--out", ""}, "--out: expected a folder, got an empty value"},
          {{"simulate", kHover, "--out="}, "--out"},  // CLI11: "1 required TEXT missing"
          {Join({"tune", kTune, "--out", ""}, kShort), "--out: expected a folder, got an empty"},
          {{"tune", "--resume", ""}, "--resume: expected a folder, got an empty value"},
          {{"sweep", "--resume", ""}, "--resume: expected a folder, got an empty value"},
          {{"compare", kTune, "--out", ""}, "--out: expected a folder, got an empty value"},
          {{"evaluate", kTune, "--gains", ""},
           "--gains: expected a tune result.json, got an empty"},
          {{"bench", "--json", ""}, "--json: expected a file, got an empty value"},
          {{"bench", "--configs", ""}, "--configs: expected a folder, got an empty value"},
          {{"bench", "--pagmo", ""}, "--pagmo: expected a program, got an empty value"},
          {{"simulate", ""}, "config: expected a YAML config, got an empty value"},
          {{"check", ""}, "config: expected a YAML config, got an empty value"},
          {{"tune", ""}, "config: expected a YAML config, got an empty value"},
          {{"plot", ""}, "dir: expected a folder, got an empty value"},
          {{"check", kHover, "--set", ""}, "--set: expected key.path=value, got an empty value"},
          {Join({"tune", kTune, "--optimizer", ""}, kShort),
           "--optimizer: expected an optimizer name, got an empty value; the optimizers are pso, "
           "cmaes, "
           "random, ipopt and nlopt:<ALG>"},
      });
}

TEST(CommandLineValues, AnOptimizerIsCheckedByNameAndNloptWithoutAnAlgorithmSaysWhatIsExpected) {
  ExpectRefused(
      "optimizer",
      {
          {Join({"tune", kTune, "--optimizer", "nlopt:"}, kShort),
           "--optimizer: 'nlopt:' names no algorithm: expected nlopt:<ALG> with ALG one "
           "of GN_DIRECT"},
          {Join({"tune", kTune, "--optimizer", "psoo"}, kShort),
           "--optimizer: tuning.optimizer = psoo: must be one of: pso, cmaes, random, ipopt, "
           "nlopt:<ALG> with ALG one of GN_DIRECT"},
          {Join({"tune", kTune, "--optimizer", "psoo"}, kShort), "(did you mean 'pso'?)"},
          // YAML would read what follows '#' as a comment, and run pso.
          {Join({"tune", kTune, "--optimizer", "pso # random"}, kShort),
           "--optimizer: tuning.optimizer = pso # random: must be one of"},
          {Join({"tune", kTune, "--optimizer", "nlopt:LD_MMA"}, kShort),
           "tuning.optimizer = nlopt:LD_MMA: must be one of"},
      });
}

TEST(CommandLineValues, ACountTooLargeForItsTypeIsRefusedWithItsRange) {
  ExpectRefused(
      "numbers",
      {
          // tune's seed is tuning.seed, a signed 64-bit key; evaluate's the
          // sampler's, unsigned.
          {Join({"tune", kTune, "--seed", "18446744073709551616"}, kShort),
           "--seed: 18446744073709551616 is larger than the largest seed, 9223372036854775807"},
          {Join({"tune", kTune, "--seed", "9223372036854775808"}, kShort),
           "--seed: 9223372036854775808 is larger than the largest seed, 9223372036854775807"},
          {{"evaluate", kTune, "--samples", "1", "--seed", "18446744073709551616"},
           "--seed: 18446744073709551616 is larger than the largest seed, "
           "18446744073709551615"},
          {{"tune", kTune, "--quiet", "--max-evals", "99999999999999999999"},
           "--max-evals: 99999999999999999999 is larger than the largest budget, "
           "9223372036854775807"},
          {Join({"tune", kTune, "--threads", "2147483648"}, kShort),
           "--threads: 2147483648 is larger than the largest thread count, 2147483647"},
          {{"evaluate", kTune, "--threads", "99999999999"},
           "--threads: 99999999999 is larger than the largest thread count, 2147483647"},
          {{"sweep", kTune, "--lanes", "4294967296"},
           "--lanes: 4294967296 is larger than the largest lane count, 2147483647"},
          {{"compare", kTune, "--threads", "4294967297"},
           "--threads: 4294967297 is larger than the largest thread count"},
          {{"evaluate", kTune, "--samples", "2147483648"},
           "--samples: 2147483648 is larger than the largest sample count, 2147483647"},
          {Join({"tune", kTune, "--checkpoint-every", "2147483648"}, kShort),
           "--checkpoint-every: 2147483648 is larger than the largest interval, 2147483647"},
          {{"bench", "--lanes", "99999999999"}, "--lanes: 99999999999 is larger than the largest"},
          // Negative counts are refused as written, never wrapped.
          {{"evaluate", kTune, "--threads", "-1"},
           "--threads: must be a whole number >= 0, got '-1'"},
          {Join({"tune", kTune, "--threads", "-2"}, kShort),
           "--threads: must be a whole number >= 0, got '-2'"},
          {{"tune", kTune, "--quiet", "--max-evals", "-5"},
           "--max-evals: must be a whole number >= 0, got '-5'"},
      });
}

TEST(CommandLineValues, TheLargestSeedIsAccepted) {
  const fs::path dir = FreshDir("command_line_largest_seed");
  Outcome o = RunQuadtune(
      Join({"tune", kTune, "--seed", "9223372036854775807", "--out", dir.string()}, kShort));
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json result = nlohmann::json::parse(ReadFile(dir / "result.json"));
  EXPECT_EQ(result["seed"].get<uint64_t>(), 9223372036854775807ull);
  o = RunQuadtune({"evaluate", kTune, "--set", "simulation.horizon=0.5", "--samples", "1", "--seed",
                   "18446744073709551615", "--out", (dir / "evaluate").string()});
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(
      nlohmann::json::parse(ReadFile(dir / "evaluate" / "evaluate.json"))["seed"].get<uint64_t>(),
      18446744073709551615ull);
  fs::remove_all(dir);
}

// optim::ResolveThreadCount: 0 is every hardware thread (capped at
// limits.max_threads), for tune, evaluate and the config alike.
int AllThreads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

TEST(CommandLineValues, ThreadsZeroMeansEveryHardwareThreadInEveryCommand) {
  const fs::path dir = FreshDir("command_line_threads");
  Outcome o = RunQuadtune(
      Join({"tune", kTune, "--threads", "0", "--out", (dir / "tune").string()}, kShort));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir / "tune" / "result.json"))["threads"].get<int>(),
            std::min(AllThreads(), 1024));
  // The config's own 0 (its default) means the same; a cap below the
  // hardware's bounds it.
  o = RunQuadtune(Join({"tune", kTune, "--set", "tuning.threads=0", "--set", "limits.max_threads=1",
                        "--out", (dir / "capped").string()},
                       kShort));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir / "capped" / "result.json"))["threads"].get<int>(),
            1);
  o = RunQuadtune({"evaluate", kTune, "--set", "simulation.horizon=0.5", "--samples", "1",
                   "--threads", "0", "--out", (dir / "evaluate").string()});
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir / "evaluate" / "evaluate.json"));
  fs::remove_all(dir);
}

TEST(CommandLineValues, TheHelpSaysWhatThreadsZeroMeans) {
  for (const char* command : {"tune", "sweep", "compare", "evaluate"}) {
    const Outcome o = RunQuadtune(std::string(command) + " --help");
    EXPECT_EQ(o.status, 0) << command;
    EXPECT_NE(o.out.find("0 = every hardware thread"), std::string::npos) << command << o.out;
  }
}

TEST(CommandLineValues, AnInvalidGainInAGainsFileNamesTheFileAndTheKey) {
  const fs::path dir = FreshDir("command_line_gains");
  fs::create_directories(dir);
  struct Gain {
    std::string json, message;
  };
  for (const Gain& g : std::vector<Gain>{
           {R"({"best": {"gains": {"kp_z": -1}}})", "best.gains.kp_z = -1: must be > 0"},
           {R"({"best": {"gains": {"kp_z": 2.0, "kd_attitude": 0}}})",
            "best.gains.kd_attitude = 0: must be > 0"},
       }) {
    const std::string file = (dir / "result.json").string();
    std::ofstream(file) << g.json;
    ExpectRefused("gains_" + std::to_string(g.message.size()),
                  {{{"evaluate", kTune, "--samples", "1", "--gains", file},
                    "--gains '" + file + "': " + g.message}});
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtune::cli
