// Refusals through the built executable: every exit-2 answer of every
// command (simulate, tune, sweep, compare, evaluate) leaves no file or
// folder behind, names what it refused, and an unusable --out is refused
// before any work. Also: a run with no feasible point writes null, not 0.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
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
const std::string kShort =
    " --set simulation.horizon=0.5 --set tuning.pso.swarm_size=4 --max-evals 8 --quiet";

// Everything under `dir`, as relative paths (to see that nothing appeared).
std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

// A scratch folder for one case: the working directory of the command (so
// that the default results/runs/ location lands here, never in the source
// tree) holding the case's input files.
class Scratch {
 public:
  explicit Scratch(const std::string& name) : dir_(FreshDir("refusal_" + name)) {
    fs::create_directories(dir_);
  }
  ~Scratch() { fs::remove_all(dir_); }
  const fs::path& dir() const { return dir_; }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

 private:
  fs::path dir_;
};

struct Refusal {
  std::string name;
  std::string args;     // after the subcommand's inputs; --out is added
  std::string message;  // a part of stderr
};

// Expects exit 2, `message` on stderr, no --out folder and nothing new in the
// working folder; then the same without --out (the default results/runs/).
void ExpectRefusedAndNothingWritten(const Scratch& s, const std::string& args,
                                    const std::string& message) {
  const std::vector<std::string> before = Listing(s.dir());
  const fs::path out = s.dir() / "out";
  Outcome o = RunQuadtune(args + " --out '" + out.string() + "'", s.dir());
  EXPECT_EQ(o.status, 2) << args << "\n" << o.err;
  EXPECT_NE(o.err.find(message), std::string::npos)
      << args << "\nstderr: " << o.err << "\nexpected: " << message;
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out)) << args << " created " << out;
  EXPECT_EQ(Listing(s.dir()), before) << args;
  o = RunQuadtune(args, s.dir());
  EXPECT_EQ(o.status, 2) << args << " (default --out)\n" << o.err;
  EXPECT_FALSE(fs::exists(s.dir() / "results"))
      << args << " created results/ under its working folder";
  EXPECT_EQ(Listing(s.dir()), before) << args;
}

TEST(Refusals, TuneRefusesBeforeItMakesTheOutputFolder) {
  Scratch s("tune");
  const std::vector<Refusal> cases = {
      {"lanes", "tune " + kTune + kShort + " --lanes 3", "--lanes 3: this build supports 1"},
      {"swarm_over_budget",
       "tune " + kTune + " --quiet --set tuning.pso.swarm_size=50 --max-evals 20",
       "tuning.pso.swarm_size = 50: larger than max_evaluations = 20"},
      {"no_tuning_section", "tune " + kHover + " --quiet", "no tuning: section with gains to tune"},
      {"checkpoint_every", "tune " + kTune + kShort + " --checkpoint-every -3",
       "--checkpoint-every: must be a whole number >= 0, got '-3'"},
      {"ipopt_budget", "tune " + kTune + " --quiet --optimizer ipopt --max-evals 5",
       "tuning.max_evaluations = 5: Ipopt needs >= 2 n + 1 = 9"},
  };
  for (const Refusal& c : cases) {
    SCOPED_TRACE(c.name);
    ExpectRefusedAndNothingWritten(s, c.args, c.message);
  }
}

TEST(Refusals, EvaluateRefusesAGainsFileOfTheWrongShapeNamingTheFileAndTheField) {
  Scratch s("evaluate");
  const std::string not_object = s.Write("array.json", "[1, 2]");
  const std::string no_gains = s.Write("no_gains.json", R"({"best": {"J": 1}})");
  const std::string best_number = s.Write("best_number.json", R"({"best": 3})");
  const std::string text_gain =
      s.Write("text_gain.json", R"({"best": {"gains": {"kp_z": "high"}}})");
  const std::string unknown_gain =
      s.Write("unknown_gain.json", R"({"best": {"gains": {"kp_zz": 2.0}}})");
  const std::vector<Refusal> cases = {
      {"not_an_object", "evaluate " + kTune + " --samples 1 --gains " + not_object,
       "--gains '" + not_object + "': expected a tune result.json (a JSON object), got array"},
      {"no_gains", "evaluate " + kTune + " --samples 1 --gains " + no_gains,
       "--gains '" + no_gains + "': no best.gains"},
      {"best_not_object", "evaluate " + kTune + " --samples 1 --gains " + best_number,
       "--gains '" + best_number + "': best: expected an object, got number"},
      {"text_gain", "evaluate " + kTune + " --samples 1 --gains " + text_gain,
       "--gains '" + text_gain + "': best.gains.kp_z = \"high\": must be a number"},
      {"unknown_gain", "evaluate " + kTune + " --samples 1 --gains " + unknown_gain,
       "--gains '" + unknown_gain + "': best.gains.kp_zz: unknown"},
      {"threads_over_raised_limit",
       "evaluate " + kTune + " --samples 1 --threads 3 --set limits.max_threads=2",
       "--threads 3: more than the limit limits.max_threads = 2"},
      {"threads_over_limit", "evaluate " + kTune + " --samples 1 --threads 5000",
       "--threads 5000: more than the limit limits.max_threads = 1024"},
      {"samples_over_cap", "evaluate " + kTune + " --samples 200000",
       "--samples 200000: must be <= 100000"},
      // evaluate's second mode is the sampled-data controller at the
      // config's rate, even for a continuous config: its rules are checked
      // before anything runs, at the key (the default 500 Hz has no whole
      // number of 5 ms steps per sample; CVODE runs the continuous loop only).
      {"sampled_rate_off_the_step",
       "evaluate " + kTune + " --samples 1 --set simulation.time_step=0.005",
       "simulation.control.rate_hz = 500: its period must be a whole multiple of time_step"},
      {"sampled_mode_under_cvode",
       "evaluate " + kTune + " --samples 1 --set simulation.integrator=cvode",
       "simulation.integrator = cvode: the CVODE reference integrator runs the continuous closed "
       "loop only"},
  };
  for (const Refusal& c : cases) {
    SCOPED_TRACE(c.name);
    ExpectRefusedAndNothingWritten(s, c.args, c.message);
  }
}

TEST(Refusals, SweepAndCompareCheckEveryRunBeforeTheyWriteAnything) {
  Scratch s("sweep_compare");
  // Point 0 is fine, point 1's budget is below one generation.
  const std::string sweep = s.Write(
      "sweep.yaml", "sweep:\n  base: " + kTune +
                        "\n  set: [\"simulation.horizon=0.5\", \"tuning.pso.swarm_size=4\"]\n"
                        "  axes:\n    - key: tuning.max_evaluations\n      values: [8, 3]\n");
  // Every point fine: only the command line is wrong.
  const std::string sweep_ok = s.Write(
      "sweep_ok.yaml", "sweep:\n  base: " + kTune +
                           "\n  set: [\"simulation.horizon=0.5\", \"tuning.pso.swarm_size=4\"]\n"
                           "  axes:\n    - key: tuning.max_evaluations\n      values: [8, 4]\n");
  const std::string compare =
      s.Write("compare.yaml", "compare:\n  base: " + kTune +
                                  "\n  optimizers: [random, pso]\n  seeds: [1]\n"
                                  "  max_evaluations: 3\n  set: [\"simulation.horizon=0.5\"]\n");
  const std::string bad_gains = s.Write("bad_gains.json", R"({"best": {"gains": []}})");
  const std::string controllers =
      s.Write("controllers.yaml", "compare:\n  controllers:\n    - {name: PD, config: " + kTune +
                                      ", gains_from: " + bad_gains + "}\n  repetitions: 1\n");
  // Two names that keep the same letters and digits: one runs/PD_1-seed1.
  const std::string same_folder = s.Write(
      "same_folder.yaml",
      "compare:\n  repetitions: 1\n  tune: {seeds: [1], max_evaluations: 8, swarm_size: 4}\n"
      "  set: [\"simulation.horizon=0.5\"]\n  controllers:\n    - {name: PD-1, config: " +
          kTune + "}\n    - {name: PD_1, config: " + kTune + "}\n");
  const std::string twice =
      s.Write("twice.yaml", "compare:\n  base: " + kTune +
                                "\n  optimizers: [random, random]\n  seeds: [1]\n"
                                "  max_evaluations: 4\n  set: [\"simulation.horizon=0.5\"]\n");
  const std::vector<Refusal> cases = {
      {"sweep_point_budget", "sweep " + sweep + " --quiet",
       "sweep point 1: --set tuning.pso.swarm_size: tuning.pso.swarm_size = 4: larger than "
       "max_evaluations = 3"},
      {"sweep_lanes", "sweep " + sweep_ok + " --quiet --lanes 3",
       "--lanes 3: this build supports 1"},
      {"compare_budget", "compare " + compare + " --quiet",
       "tuning.pso.swarm_size = 20: larger than max_evaluations = 3"},
      {"compare_gains_from", "compare " + controllers + " --quiet",
       "gains_from '" + bad_gains +
           "': best.gains: expected an object of gain names and numbers, got array"},
      {"compare_runs_sharing_a_folder", "compare " + same_folder + " --quiet",
       "controller 'PD-1' (seed 1) and controller 'PD_1' (seed 1) would both write "
       "runs/PD_1-seed1"},
      {"compare_optimizer_twice", "compare " + twice + " --quiet",
       "optimizer 'random' (seed 1) and optimizer 'random' (seed 1) would both write "
       "runs/random-seed1"},
  };
  for (const Refusal& c : cases) {
    SCOPED_TRACE(c.name);
    ExpectRefusedAndNothingWritten(s, c.args, c.message);
  }
}

TEST(Refusals, AnUnusableOutIsExitTwoBeforeAnyWork) {
  Scratch s("unusable_out");
  const std::string file = s.Write("a_file", "x");
  struct Out {
    std::string name, out, message;
  };
  const std::vector<Out> outs = {
      {"under_a_regular_file", file + "/sub",
       "--out '" + file + "/sub': cannot create the folder: Not a directory"},
      {"a_regular_file", file, "--out '" + file + "': exists and is not a folder"},
      {"in_proc", "/proc/quadtune_refusal_test",
       "--out '/proc/quadtune_refusal_test': cannot create the folder"},
      {"proc_with_force", "/proc/self --force", "--out '/proc/self': cannot write there"},
  };
  // --out is checked before any work. A simulation that would itself be
  // refused tells, without a clock, whether it ran: ROAC on the attitude-only
  // rigid body is a config that loads and a run that SimulateScenario
  // refuses ("full or the design plant"), so a simulate that reached the
  // simulation before --out would answer that, not --out's message.
  const std::string simulate =
      "simulate " + kConfigs + "roac_ndo.yaml --set plant.model=rigid_body";
  {
    const Outcome refused_run =
        RunQuadtune(simulate + " --out '" + (s.dir() / "refused_run").string() + "'", s.dir());
    ASSERT_EQ(refused_run.status, 2) << refused_run.err;
    ASSERT_NE(refused_run.err.find("full or the design plant"), std::string::npos)
        << refused_run.err;
    ASSERT_FALSE(fs::exists(s.dir() / "refused_run"));
  }
  const std::vector<std::string> commands = {
      simulate,
      "tune " + kTune + kShort,
      "evaluate " + kTune + " --samples 1",
      "sweep " +
          s.Write("sweep.yaml", "sweep:\n  base: " + kTune +
                                    "\n  axes:\n    - key: tuning.seed\n      values: [1]\n") +
          " --quiet",
      "compare " +
          s.Write("compare.yaml",
                  "compare:\n  base: " + kTune + "\n  optimizers: [pso]\n  seeds: [1]\n") +
          " --quiet",
  };
  for (const std::string& command : commands) {
    for (const Out& o : outs) {
      SCOPED_TRACE(command + " --out " + o.out);
      const Outcome r = RunQuadtune(command + " --out " + o.out, s.dir());
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_NE(r.err.find(o.message), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
      // Refused before simulating: --out's message, not the simulation's.
      if (command == simulate)
        EXPECT_EQ(r.err.find("full or the design plant"), std::string::npos) << r.err;
      EXPECT_TRUE(fs::is_regular_file(file));
    }
  }
  EXPECT_FALSE(fs::exists("/proc/quadtune_refusal_test"));
}

// compare checks --out before it reads its config, which loads every
// controller's config: here the config is broken too, and --out is named.
TEST(Refusals, CompareChecksItsOutBeforeItReadsItsConfig) {
  Scratch s("compare_out_first");
  const std::string file = s.Write("a_file", "x");
  const std::string controllers = s.Write(
      "controllers.yaml", "compare:\n  controllers:\n    - {name: PD, config: missing.yaml}\n");
  const Outcome r =
      RunQuadtune("compare " + controllers + " --quiet --out '" + file + "/sub'", s.dir());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--out '" + file + "/sub': cannot create the folder"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("missing.yaml"), std::string::npos) << r.err;
}

TEST(Refusals, AReadOnlyOutFolderIsExitTwo) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders: nothing to refuse";
  Scratch s("read_only");
  const fs::path ro = s.dir() / "ro";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  const Outcome r =
      RunQuadtune("tune " + kTune + kShort + " --out '" + (ro / "x").string() + "'", s.dir());
  fs::permissions(ro, fs::perms::owner_all);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot create the folder: Permission denied"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(ro / "x"));
}

// No point is feasible: gac_tune.yaml's Lyapunov bound c <= c_max(k_R,
// k_Omega) fails everywhere in a box of small k_R, k_Omega and c near 2
// (margin about -1.8), so no candidate is simulated and there is no J.
const std::string kGac = kConfigs + "gac_tune.yaml";
const std::vector<std::string> kInfeasible = {"simulation.horizon=0.5",
                                              "tuning.pso.swarm_size=4",
                                              "controller.gac.k_R=0.055",
                                              "controller.gac.k_Omega=0.055",
                                              "controller.gac.c=1.95",
                                              "tuning.gains=[{name: k_R, lower: 0.05, upper: "
                                              "0.06}, {name: k_Omega, lower: 0.05, upper: 0.06}, "
                                              "{name: c, lower: 1.9, upper: 2.0}]"};

TEST(Metrics, ARunWithNoFeasiblePointWritesNullNotZero) {
  Scratch s("no_feasible");
  const fs::path out = s.dir() / "out";
  std::string args = "tune " + kGac + " --quiet --max-evals 8 --out '" + out.string() + "'";
  for (const std::string& o : kInfeasible) args += " --set '" + o + "'";
  const Outcome r = RunQuadtune(args, s.dir());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out / "result.json"));
  ASSERT_EQ(j["status"], "infeasible") << j["message"];
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_LT(j["constraints"][0]["margin"].get<double>(), 0.0);
  for (const char* key : {"J", "SIVCL", "SST", "SLRS"})
    EXPECT_TRUE(j["best"][key].is_null()) << key << ": " << j["best"];
  // The start was simulated (its J is a number) though it is infeasible.
  EXPECT_TRUE(j["initial"]["J"].is_number()) << j["initial"];
  EXPECT_NE(ReadFile(out / "gains.md").find("\nJ = n/a ("), std::string::npos)
      << ReadFile(out / "gains.md");
  EXPECT_NE(r.out.find("(start, infeasible) -> n/a (SIVCL n/a, SST n/a, SLRS n/a)"),
            std::string::npos)
      << r.out;
}

TEST(Metrics, SweepAndCompareTablesShowAMissingJAsEmptyNaAndNull) {
  Scratch s("no_feasible_tables");
  std::string set;
  for (const std::string& o : kInfeasible) set += "\n    - '" + o + "'";
  const std::string sweep = s.Write(
      "sweep.yaml", "sweep:\n  base: " + kGac + "\n  set:" + set +
                        "\n  axes:\n    - key: tuning.max_evaluations\n      values: [8]\n");
  const fs::path sweep_out = s.dir() / "sweep_out";
  Outcome r =
      RunQuadtune("sweep " + sweep + " --quiet --out '" + sweep_out.string() + "'", s.dir());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = ReadFile(sweep_out / "table.csv");
  const std::string md = ReadFile(sweep_out / "table.md");
  const nlohmann::json table = nlohmann::json::parse(ReadFile(sweep_out / "table.json"));
  EXPECT_TRUE(table["rows"][0]["J"].is_null()) << table["rows"][0];
  // The J column of the one row: empty in the CSV, n/a in Markdown.
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string row = csv.substr(csv.find('\n') + 1);
  auto field = [](const std::string& line, size_t k) {
    size_t b = 0;
    for (size_t i = 0; i < k; ++i) b = line.find(',', b) + 1;
    return line.substr(b, line.find_first_of(",\n", b) - b);
  };
  size_t jcol = 0;
  while (field(header, jcol) != "J") ++jcol;
  EXPECT_EQ(field(row, jcol), "") << csv;
  EXPECT_NE(md.find("| n/a | n/a | n/a | n/a |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| 0 | 0 |"), std::string::npos) << md;

  const std::string compare =
      s.Write("compare.yaml", "compare:\n  base: " + kGac +
                                  "\n  optimizers: [pso]\n  seeds: [1]\n  max_evaluations: 8\n"
                                  "  set:" +
                                  set + "\n");
  const fs::path compare_out = s.dir() / "compare_out";
  r = RunQuadtune("compare " + compare + " --quiet --out '" + compare_out.string() + "'", s.dir());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string ccsv = ReadFile(compare_out / "compare.csv");
  EXPECT_NE(ccsv.find("\npso,1,,,,,,"), std::string::npos) << ccsv;
  EXPECT_NE(ReadFile(compare_out / "compare.md").find("| pso | 1 | n/a [n/a, n/a] | n/a | n/a |"),
            std::string::npos)
      << ReadFile(compare_out / "compare.md");
  const nlohmann::json run =
      nlohmann::json::parse(ReadFile(compare_out / "runs" / "pso-seed1" / "result.json"));
  EXPECT_TRUE(run["best"]["J"].is_null());
}

}  // namespace
}  // namespace quadtune::cli
