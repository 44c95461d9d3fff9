// The command line's side of the input bounds: --set
// values, seeds, intervals, subcommand names and file names, each refused
// with a message and status 2 before any work. The bounds of the config
// texts themselves are tests/config/input_bounds_test.cc.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/testing/files.h"
#include "tests/testing/run_quadtune.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;
using quadtune::testing::Outcome;
using quadtune::testing::RunQuadtune;

const std::string kHover = std::string(QUADTUNE_SOURCE_DIR) + "/configs/hover.yaml";
const std::string kTune = std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml";

// --- The command line --------------------------------------------------------

TEST(CommandLine, ASetWithAnEmptyValueIsAnErrorNotTheDefault) {
  const Outcome o = RunQuadtune("check " + kHover + " --set simulation.horizon=");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(
      o.err,
      "quadtune: error: --set 'simulation.horizon=': empty value; give one (for example --set "
      "simulation.horizon=1), or leave the --set out to keep the config's value\n");
  EXPECT_EQ(o.out, "");
}

TEST(CommandLine, ANegativeSeedIsReportedAsGiven) {
  const fs::path out = FreshDir("negative_seed");
  const Outcome o =
      RunQuadtune("tune " + kTune + " --seed -1 --quiet --out '" + out.string() + "'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--seed"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("must be a whole number >= 0, got '-1'"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("18446744073709551615"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CommandLine, ANegativeCheckpointIntervalIsRefused) {
  const fs::path out = FreshDir("negative_checkpoint");
  const Outcome o =
      RunQuadtune("tune " + kTune + " --checkpoint-every -3 --quiet --out '" + out.string() + "'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--checkpoint-every"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("got '-3'"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CommandLine, AnUnknownSubcommandIsNamedWithASuggestion) {
  const Outcome o = RunQuadtune("simulat " + kHover);
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(
      o.err.rfind(
          "quadtune: unknown subcommand 'simulat' (did you mean 'simulate'?); the subcommands are: "
          "simulate, tune, ",
          0),
      0u)
      << o.err;
  EXPECT_NE(o.err.find("Run with --help"), std::string::npos) << o.err;
}

TEST(CommandLine, ANonUtf8NameIsRefusedBeforeAnyWorkAndNothingIsWritten) {
  // It used to fail in the JSON writer after the whole run, exit 1, with
  // partial output.
  const fs::path dir = FreshDir("non_utf8_set");
  // (The shell's printf writes the byte: std::system's sh has no $'...'.)
  const Outcome o = RunQuadtune(
      "simulate " + kHover + " --set \"$(printf 'name=caf\\351')\" --out '" + dir.string() + "'");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("is not UTF-8"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CommandLine, AConfigUnderANonUtf8NameIsRefusedBeforeAnyWork) {
  const fs::path dir = FreshDir("non_utf8_file"), out = FreshDir("non_utf8_file_out");
  fs::create_directories(dir);
  fs::copy_file(kHover, dir / "hover\xff.yaml");
  const Outcome o = RunQuadtune("simulate \"$(printf '%s/hover\\377.yaml' '" + dir.string() +
                                "')\" --out '" + out.string() + "'");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("hover\\xff.yaml': byte 0xff"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtune::cli
