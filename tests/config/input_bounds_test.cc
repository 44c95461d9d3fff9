// Every config input has a bound, and every refusal says what happened:
// the size of a config text, the length of an
// extends: chain, the values a text holds, the encoding of the text, of its
// file name and of --set values, and the workload caps and how to raise
// them. Cases that fit one file are in the bad-config corpus
// (tests/data/bad_configs/); these need generated files, links or devices.
// The command line's side is tests/cli/input_bounds_test.cc.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/run_config.h"
#include "tests/testing/files.h"
#include "tests/testing/matchers.h"

namespace quadtune::config {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;

std::string LoadError(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadRunConfig(path, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string ParseError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ParseRunConfig(text, "t.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// --- Size -------------------------------------------------------------------

TEST(ConfigSize, ADeviceThatNeverEndsIsRefusedOnceItPassesTheCap) {
  // /dev/zero used to be read until memory ran out.
  const std::string message = LoadError("/dev/zero");
  EXPECT_EQ(message, "config file '/dev/zero' is larger than the limit of " +
                         std::to_string(config::kMaxConfigBytes) +
                         " bytes (a config is a few KB; is it a device or a stream?)");
}

TEST(ConfigSize, AnEndlessStreamThroughAFifoIsRefusedOnceItPassesTheCap) {
  const fs::path dir = FreshDir("fifo");
  fs::create_directories(dir);
  const fs::path fifo = dir / "stream.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // `yes` writes without end; it dies of SIGPIPE once the reader is gone.
  ASSERT_EQ(std::system(("yes 'name: x' > '" + fifo.string() + "' 2>/dev/null &").c_str()), 0);
  EXPECT_EQ(LoadError(fifo.string()),
            "config file '" + fifo.string() + "' is larger than the limit of " +
                std::to_string(config::kMaxConfigBytes) +
                " bytes (a config is a few KB; is it a device or a stream?)");
  fs::remove_all(dir);
}

TEST(ConfigSize, AFiftyMegabyteListFailsFastWithoutBlamingAliases) {
  // It used to take 3 GB and 34 s, and was then blamed on aliases. Failing
  // fast means refusing on the raw text's size, before the YAML parser sees
  // it: that refusal is this exact message, with no line:column (every
  // message from a parse carries the YAML mark of where it stopped).
  std::string text = "initial:\n  position: [";
  while (text.size() < 50u << 20) text += "1, 1, 1, 1, 1, 1, 1, 1, 1, 1, ";
  text += "1]\n";
  const std::string message = ParseError(text);
  EXPECT_EQ(message, "t.yaml: config: " + std::to_string(text.size()) +
                         " bytes, more than the limit of " +
                         std::to_string(config::kMaxConfigBytes) +
                         " bytes for one config text (a config is a few KB)");
  EXPECT_EQ(message.find("alias"), std::string::npos) << message;
}

TEST(ConfigSize, AListOfMoreValuesThanTheCapIsToldItIsLongNotAliased) {
  // Under the byte cap, over the value cap, with no anchor in the text.
  std::string text = "initial:\n  position: [";
  for (size_t i = 0; i < config::kMaxConfigValues + 10; ++i) text += "1,";
  text += "1]\n";
  ASSERT_LT(text.size(), config::kMaxConfigBytes);
  const std::string message = ParseError(text);
  EXPECT_NE(message.find(": initial.position[" + std::to_string(config::kMaxConfigValues - 3) +
                         "]: the config holds more than " +
                         std::to_string(config::kMaxConfigValues) + " values"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find("alias"), std::string::npos) << message;
}

TEST(ConfigSize, AnOverlongSetValueIsRefusedBySize) {
  const std::string value = "[" + std::string(config::kMaxConfigBytes, '1') + "]";
  EXPECT_NE(ParseError("", {"initial.position=" + value}).find("more than the limit of"),
            std::string::npos);
}

// --- extends: ---------------------------------------------------------------

// dir/c0.yaml extends c1.yaml ... extends c{n-1}.yaml, which is a plain config.
std::string WriteChain(const fs::path& dir, int n) {
  fs::create_directories(dir);
  for (int i = 0; i < n; ++i) {
    std::ofstream out(dir / ("c" + std::to_string(i) + ".yaml"));
    if (i + 1 < n) out << "extends: c" << i + 1 << ".yaml\n";
    out << "name: c" << i << "\n";
  }
  return (dir / "c0.yaml").string();
}

TEST(ExtendsChain, AChainAtTheCapLoadsAndTheTopFileWins) {
  const fs::path dir = FreshDir("chain_at_cap");
  const config::RunConfig rc =
      config::LoadRunConfig(WriteChain(dir, config::kMaxExtendsDepth + 1), {});
  EXPECT_EQ(rc.scenario.name, "c0");
  fs::remove_all(dir);
}

TEST(ExtendsChain, AChainLongerThanTheCapIsRefusedWhereTheLastBaseIsNamed) {
  const fs::path dir = FreshDir("chain_over_cap");
  const std::string top = WriteChain(dir, config::kMaxExtendsDepth + 2);
  const std::string last = std::to_string(config::kMaxExtendsDepth);
  EXPECT_EQ(LoadError(top),
            (dir / ("c" + std::to_string(config::kMaxExtendsDepth) + ".yaml")).string() +
                ":1:10: extends = c" + std::to_string(config::kMaxExtendsDepth + 1) +
                ".yaml: the extends: chain is longer than " + last +
                " files (c0.yaml and its bases)");
  fs::remove_all(dir);
}

TEST(ExtendsChain, AChainOfThousandsOfFilesIsRefusedNotACrash) {
  // Three thousand files used to overflow the stack (a segmentation fault).
  const fs::path dir = FreshDir("chain_of_thousands");
  const std::string top = WriteChain(dir, 3000);
  EXPECT_NE(LoadError(top).find("the extends: chain is longer than"), std::string::npos);
  fs::remove_all(dir);
}

// --- Files that are not plain files ---------------------------------------

TEST(ConfigFile, ASymlinkLoopIsReportedAsALoopNotAsMissing) {
  const fs::path dir = FreshDir("symlink_loop");
  fs::create_directories(dir);
  fs::create_symlink(dir / "b.yaml", dir / "a.yaml");
  fs::create_symlink(dir / "a.yaml", dir / "b.yaml");
  EXPECT_EQ(LoadError((dir / "a.yaml").string()),
            "cannot read config file '" + (dir / "a.yaml").string() +
                "' (a symbolic link loop: the links point at each other)");
  // Named by extends:, located where it is named.
  std::ofstream(dir / "child.yaml") << "extends: a.yaml\n";
  EXPECT_EQ(LoadError((dir / "child.yaml").string()),
            (dir / "child.yaml").string() + ":1:10: extends = a.yaml: cannot read config file '" +
                (dir / "a.yaml").string() +
                "' (a symbolic link loop: the links point at each other)");
  fs::remove_all(dir);
}

// --- Encoding ---------------------------------------------------------------

TEST(Encoding, ANonUtf8FileNameIsRefusedWithTheByteEscaped) {
  const fs::path dir = FreshDir("non_utf8_name");
  fs::create_directories(dir);
  const fs::path file = dir / "caf\xe9.yaml";
  std::ofstream(file) << "name: fine\n";
  const std::string message = LoadError(file.string());
  EXPECT_EQ(message,
            "config file name '" + dir.string() + "/caf\\xe9.yaml': byte 0xe9 at offset " +
                std::to_string(dir.string().size() + 4) +
                " is not UTF-8 (results record the name; rename the file or a folder above it)");
  fs::remove_all(dir);
}

TEST(Encoding, ANonUtf8SetValueIsRefused) {
  EXPECT_EQ(
      ParseError("", {"name=caf\xe9"}),
      "--set name: byte 0xe9 at offset 8 of the assignment is not UTF-8 (values are UTF-8 text)");
}

TEST(Encoding, AnEscapeThatIsNoCharacterIsRefusedAtLoadTime) {
  // The text is ASCII; the escape of a lone surrogate is not a character
  // (the YAML parser refuses it; Convert checks every scalar too).
  const std::string message = ParseError("name: \"\\ud800\"\n");
  EXPECT_EQ(message.rfind("t.yaml:1:", 0), 0u) << message;
  EXPECT_NE(message.find("invalid unicode"), std::string::npos) << message;
}

TEST(Encoding, Utf8TextIsAccepted) {
  EXPECT_EQ(
      config::ParseRunConfig("name: \"caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x81\"\n", "t.yaml")
          .scenario.name,
      "caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x81");
}

// --- Workload limits --------------------------------------------------------

TEST(WorkloadLimits, ARaisedLimitAdmitsWhatTheDefaultRefuses) {
  const std::string tune = "tuning:\n  gains: [{name: kp_z, lower: 1, upper: 50}]\n";
  EXPECT_NE(ParseError(tune, {"tuning.pso.swarm_size=20000"}).find("limits.max_swarm_size = 10000"),
            std::string::npos);
  EXPECT_EQ(config::ParseRunConfig(tune, "t.yaml",
                                   {"tuning.pso.swarm_size=20000", "tuning.max_evaluations=20000",
                                    "limits.max_swarm_size=20000"})
                .tuning.optimizer.pso.swarm_size,
            20000);
  EXPECT_NE(ParseError(tune, {"tuning.optimizer=cmaes", "tuning.cmaes.population=20000"})
                .find("limits.max_swarm_size = 10000"),
            std::string::npos);
  const optim::CmaesOptions cmaes =
      config::ParseRunConfig(
          tune, "t.yaml",
          {"tuning.optimizer=cmaes", "tuning.cmaes.population=12", "tuning.cmaes.restarts=3",
           "tuning.cmaes.active=true", "tuning.cmaes.initial_sigma=0.2"})
          .tuning.optimizer.cmaes;
  EXPECT_EQ(cmaes.population, 12);
  EXPECT_EQ(cmaes.restarts, 3);
  EXPECT_TRUE(cmaes.active);
  EXPECT_EQ(cmaes.initial_sigma, 0.2);
  EXPECT_EQ(
      config::ParseRunConfig(tune, "t.yaml", {"tuning.threads=2000", "limits.max_threads=2048"})
          .tuning.optimizer.threads,
      2000);
  EXPECT_EQ(config::ParseRunConfig(
                "simulation: {time_step: 1.0e-6, horizon: 20}\n", "t.yaml",
                {"limits.max_steps_per_simulation=20000000", "limits.max_recorded_rows=2000000"})
                .scenario.simulation.NumSteps(),
            20000000);
}

TEST(WorkloadLimits, TheLimitsAreInTheResolvedForm) {
  // A raised limit must survive into config.resolved.yaml, or the resolved
  // form of a config that loads would be refused.
  const config::RunConfig rc = config::ParseRunConfig("limits: {max_threads: 4096}\n", "t.yaml");
  EXPECT_NE(config::EmitYaml(rc.resolved).find("max_threads: 4096"), std::string::npos);
}

// --- Numbers in messages -----------------------------------------------------

TEST(GacConfig, AHugeConeAxisIsNormalisedLikeItsDirection) {
  // The squares of 1e300 overflow: the axis used to become 0 / inf and was
  // refused with "norm = 0.000000" (std::to_string of a double).
  auto config = [](const std::string& sensor, const std::string& axis) {
    return "plant: {model: rigid_body}\ncontroller:\n  type: gac\n  gac:\n    sensor: " + sensor +
           "\n    constraints: [{v: " + axis + ", theta_deg: 20}]\n";
  };
  const config::RunConfig plain =
      config::ParseRunConfig(config("[1, 0, 0]", "[0, 1, 1]"), "t.yaml");
  const config::RunConfig huge =
      config::ParseRunConfig(config("[1e300, 0, 0]", "[0, 1e300, 1e300]"), "t.yaml");
  const GacGeometry& p = std::get<GacSpec>(plain.controller).settings.geometry;
  const GacGeometry& h = std::get<GacSpec>(huge.controller).settings.geometry;
  EXPECT_EQ(h.sensor.x, 1.0);
  EXPECT_EQ(h.sensor.y, 0.0);
  EXPECT_EQ(h.sensor.z, 0.0);
  ASSERT_EQ(h.num_cones, 1);
  EXPECT_EQ(h.cones[0].v.x, p.cones[0].v.x);
  EXPECT_EQ(h.cones[0].v.y, p.cones[0].v.y);
  EXPECT_EQ(h.cones[0].v.z, p.cones[0].v.z);
}

}  // namespace
}  // namespace quadtune::config
