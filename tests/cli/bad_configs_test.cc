// The bad-config corpus and the command-line misuse contract.
//
// Every YAML file directly in tests/data/bad_configs/ is one way to get a
// config wrong. Its header states the message it must produce:
//
//   # expect: REGEX
//
// (ECMAScript, searched in the message; several lines must all match;
// {FILE} stands for the file's own path and {DIR} for the corpus folder, both
// regex-escaped). Files in subfolders (parts/) are only the bases that the
// cases extend. Each case is loaded with LoadRunConfig and must throw a
// ConfigError; a few are also run through the real binary, which must exit
// with status 2 and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/check.h"
#include "quadtune/core/roac_controller.h"
#include "tests/testing/files.h"
#include "tests/testing/matchers.h"
#include "tests/testing/run_quadtune.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(QUADTUNE_SOURCE_DIR) / "tests" / "data" / "bad_configs";

using quadtune::testing::Outcome;
using quadtune::testing::ReadFile;
using quadtune::testing::RunQuadtune;

std::string RegexEscape(const std::string& text) {
  static const std::string kSpecial = R"(\^$.|?*+()[]{})";
  std::string out;
  for (char c : text) {
    if (kSpecial.find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The `# expect:` patterns of a case, with {FILE} and {DIR} filled in.
std::vector<std::string> ExpectedPatterns(const fs::path& file) {
  std::vector<std::string> patterns;
  std::istringstream lines(ReadFile(file));
  const std::string marker = "# expect: ";
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(marker, 0) != 0) continue;
    std::string pattern = line.substr(marker.size());
    pattern = ReplaceAll(pattern, "{FILE}", RegexEscape(file.string()));
    pattern = ReplaceAll(pattern, "{DIR}", RegexEscape(kCorpus.string()));
    patterns.push_back(pattern);
  }
  return patterns;
}

std::vector<std::string> CorpusCaseNames() {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path CasePath(const std::string& name) { return kCorpus / (name + ".yaml"); }

// The message LoadRunConfig throws for `file`, or "" when it throws nothing
// (a failure is recorded when it throws something other than a ConfigError).
std::string LoadError(const fs::path& file) {
  try {
    config::LoadRunConfig(file.string(), {});
  } catch (const config::ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a " << typeid(e).name()
                  << " rather than a config::ConfigError: " << e.what();
    return e.what();
  }
  return "";
}

class BadConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(BadConfig, IsRejectedWithTheMessageItsHeaderStates) {
  const fs::path file = CasePath(GetParam());
  const std::vector<std::string> patterns = ExpectedPatterns(file);
  ASSERT_FALSE(patterns.empty()) << file << " has no '# expect: REGEX' line";
  const std::string message = LoadError(file);
  ASSERT_FALSE(message.empty()) << file << " was accepted";
  // Every message opens with FILE:LINE:COLUMN (1-based, so never 0), the
  // place a user's editor can jump to; the header's pattern then pins the
  // exact file, place, key path, value and rule.
  EXPECT_TRUE(std::regex_search(message, std::regex(R"(^[^:]+\.yaml:[1-9][0-9]*:[1-9][0-9]*: )")))
      << "not located: " << message;
  for (const std::string& pattern : patterns) {
    EXPECT_TRUE(std::regex_search(message, std::regex(pattern)))
        << "message:  " << message << "\nexpected: " << pattern;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadConfig, ::testing::ValuesIn(CorpusCaseNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(BadConfigCorpus, HoldsACaseForEveryFailureTheLoaderMustCatch) {
  const std::vector<std::string> names = CorpusCaseNames();
  // One representative per rule the issue lists; the corpus holds more.
  for (const char* required :
       {"unknown_key_gets_a_suggestion", "text_where_a_number_is_expected", "mass_of_zero",
        "negative_inertia", "time_step_of_zero", "time_step_longer_than_the_horizon",
        "gain_lower_bound_not_below_upper", "not_a_number", "infinite_horizon", "empty_swarm",
        "negative_cost_weight", "missing_required_key", "missing_extends_file", "extends_cycle",
        "unknown_optimizer", "yaml_syntax_error", "duplicate_key",
        // encoding, nesting past the YAML parser's guard, workload limits
        "non_utf8_byte_in_the_name", "nesting_deeper_than_the_yaml_parser_allows",
        "steps_per_simulation_above_the_limit", "recorded_rows_above_the_limit",
        "swarm_above_the_limit", "threads_above_the_limit", "limit_that_is_not_a_count"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
}

// Files that cannot be configs: these need no corpus entry of their own.
TEST(ConfigFile, AMissingFileIsReportedAsMissing) {
  const fs::path missing = kCorpus / "no_such_config.yaml";
  EXPECT_THROW_MESSAGE(
      config::LoadRunConfig(missing.string(), {}),
      "^cannot read config file '" + RegexEscape(missing.string()) + "' \\(no such file\\)$");
}

TEST(ConfigFile, AFolderIsNotReadAsAnEmptyConfig) {
  // An ifstream opens a folder and reads nothing, which used to pass as an
  // empty (all-defaults) config.
  const fs::path folder = kCorpus / "parts";
  EXPECT_THROW_MESSAGE(config::LoadRunConfig(folder.string(), {}),
                       "^'" + RegexEscape(folder.string()) + "' is a folder, not a config file$");
}

// `text`, read as inline.yaml, is refused with a message matching `pattern`.
void ExpectInlineRefusal(const std::string& text, const std::string& pattern) {
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(text, "inline.yaml", {}, {}), pattern);
}

// Validation written once: a range is Validate's rule, and the
// config places it at the key that set the field. The truth here is
// RoacOptions::Validate itself: the config's message must carry its rule word
// for word, at the key's line and column, with the value as written.
TEST(ValidateRule, IsReportedAtTheKeyThatSetTheField) {
  RoacOptions options;
  options.min_tilt_cosine = 1.5;
  std::string rule;
  try {
    options.Validate();
  } catch (const CheckError& e) {
    EXPECT_EQ(e.struct_name(), "RoacOptions");
    EXPECT_EQ(e.field(), "min_tilt_cosine");
    rule = e.rule();
  }
  ASSERT_EQ(rule, "must be in (0, 1]");
  const std::string text =
      "controller:\n"
      "  type: roac\n"
      "  roac:\n"
      "    min_tilt_cosine: 1.50\n";
  ExpectInlineRefusal(text, "^inline\\.yaml:4:22: controller\\.roac\\.min_tilt_cosine = 1\\.50: " +
                                RegexEscape(rule) + "$");
}

TEST(ValidateRule, AListItemIsReportedAtTheItem) {
  // RoacGains lambda[2] is the third entry of controller.roac.lambda; the
  // config keeps its own stricter rule for gains (every entry > 0), the
  // projection's d_max is Validate's.
  const std::string text =
      "controller:\n"
      "  type: roac\n"
      "  roac:\n"
      "    projection: {d_max: [3, 0.5, -2, 0.1]}\n";
  ExpectInlineRefusal(
      text, R"(^inline\.yaml:4:34: controller\.roac\.projection\.d_max\[2\] = -2: must be > 0$)");
}

TEST(ValidateRule, TheRuleIsValidatesOwnWording) {
  // RigidBodyOptions::Validate's rule, which the reader no longer restates:
  // its words (not a generic "must be > 0") reach the user at the item.
  const std::string text =
      "plant:\n"
      "  model: rigid_body\n"
      "controller:\n"
      "  type: gac\n"
      "  gac:\n"
      "    torque_limit: [1, 0, 1]\n";
  ExpectInlineRefusal(
      text,
      R"(^inline\.yaml:6:23: controller\.gac\.torque_limit\[1\] = 0: must be > 0 \(infinity: unlimited\)$)");
}

TEST(ValidateRule, ABoundThatIsAnotherFieldIsNamedByItsKey) {
  // VehicleParams::Validate says "must be > w_min (350)"; the config names the key.
  const std::string text =
      "vehicle:\n"
      "  w_min: 350\n"
      "  w_max: 300\n";
  ExpectInlineRefusal(
      text, R"(^inline\.yaml:3:10: vehicle\.w_max = 300: must be > vehicle\.w_min \(350\)$)");
}

// ---------------------------------------------------------------------------
// The binary: exit status 2, the message on stderr, nothing written.

fs::path Scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("quadtune_bad_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class BadConfigThroughTheBinary : public ::testing::TestWithParam<std::string> {};

TEST_P(BadConfigThroughTheBinary, CheckExitsWithStatusTwoAndPrintsTheLoadersMessage) {
  const fs::path file = CasePath(GetParam());
  const std::string message = LoadError(file);
  ASSERT_FALSE(message.empty());
  const Outcome o = RunQuadtune("check " + Quoted(file));
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(o.err, "quadtune: error: " + message + "\n");
  EXPECT_EQ(o.out, "");  // no resolved config for a config that does not resolve
}

TEST_P(BadConfigThroughTheBinary, SimulateAndTuneExitWithStatusTwoAndWriteNothing) {
  const fs::path file = CasePath(GetParam());
  for (const std::string command : {"simulate", "tune --quiet"}) {
    const fs::path out = Scratch("out");
    const Outcome o = RunQuadtune(command + " " + Quoted(file) + " --out " + Quoted(out));
    EXPECT_EQ(o.status, 2) << command << ": " << o.err;
    EXPECT_EQ(o.err.rfind("quadtune: error: ", 0), 0u) << command << ": " << o.err;
    EXPECT_FALSE(fs::exists(out)) << command << " created " << out;
    fs::remove_all(out);
  }
}

// A syntax error, a range error in a base file, a cyclic extends, two
// tuning errors that used to surface only after the output folder was made,
// a non-UTF-8 name that used to fail in the JSON writer after the whole run
// (exit 1, partial output), and a workload over its limit.
INSTANTIATE_TEST_SUITE_P(
    Cases, BadConfigThroughTheBinary,
    ::testing::Values("yaml_syntax_error", "error_in_a_base_file", "extends_cycle",
                      "unknown_optimizer", "swarm_of_one_particle", "non_utf8_byte_in_the_name",
                      "steps_per_simulation_above_the_limit", "swarm_above_the_limit",
                      "nesting_deeper_than_the_yaml_parser_allows"),
    [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---------------------------------------------------------------------------
// Command-line misuse: exit status 2 and a hint on how to get it right.

const std::string kHover = std::string(QUADTUNE_SOURCE_DIR) + "/configs/hover.yaml";
const std::string kTune = std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml";

TEST(QuadtuneCommandLine, AnUnknownFlagExitsWithStatusTwoAndPointsToHelp) {
  const Outcome o = RunQuadtune("check " + kHover + " --frobnicate");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--frobnicate"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--help"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, AnUnknownSubcommandExitsWithStatusTwoAndPointsToHelp) {
  const Outcome o = RunQuadtune("simulat " + kHover);
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--help"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, AMissingConfigArgumentExitsWithStatusTwoAndPointsToHelp) {
  const Outcome o = RunQuadtune("check");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("config"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--help"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, ASetWithoutAnEqualsSignExitsWithStatusTwoAndShowsTheForm) {
  const Outcome o = RunQuadtune("check " + kHover + " --set simulation.horizon");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--set 'simulation.horizon': expected key.path=value"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("for example --set simulation.horizon=2"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, ASetWithAnEmptyKeyExitsWithStatusTwo) {
  const Outcome o = RunQuadtune("check " + kHover + " --set 'simulation..horizon=2'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("empty key in 'simulation..horizon'"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, ASetThroughAPlainValueExitsWithStatusTwo) {
  // simulation.horizon is a number, so it has no keys below it.
  const Outcome o = RunQuadtune("check " + kHover + " --set simulation.horizon.max=2");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("'horizon' is not a map"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, ASetWithUnparsableYamlExitsWithStatusTwo) {
  const Outcome o = RunQuadtune("check " + kHover + " --set 'initial.position=[0, 0'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("YAML syntax error"), std::string::npos) << o.err;
}

TEST(QuadtuneCommandLine, ASetOfAnUnknownKeyExitsWithStatusTwoAndSuggestsTheKnownOne) {
  const Outcome o = RunQuadtune("check " + kHover + " --set simulation.horizont=2");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("unknown key 'simulation.horizont' (did you mean 'horizon'?)"),
            std::string::npos)
      << o.err;
}

TEST(QuadtuneCommandLine, AnUnknownOptimizerExitsWithStatusTwoListsTheValidOnesAndWritesNothing) {
  const fs::path out = Scratch("unknown_optimizer");
  const Outcome o = RunQuadtune("tune " + kTune + " --optimizer psoo --quiet --out " + Quoted(out));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(
      o.err.find("tuning.optimizer = psoo: must be one of: pso, cmaes, random, ipopt, nlopt:"),
      std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(out);
}

TEST(QuadtuneCommandLine, ANonNumericSeedExitsWithStatusTwo) {
  const Outcome o =
      RunQuadtune("tune " + kTune + " --seed one --quiet --out " + Quoted(Scratch("seed")));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--seed"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace quadtune::cli
