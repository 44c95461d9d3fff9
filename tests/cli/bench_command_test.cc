// quadtune bench --quick runs and writes every figure the issue asks for.
// No speed is asserted: only that the figures exist and are sane numbers.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Runs `argv` as scripts/bench does: in a process that first waited for a
// child holding `mib` MiB resident, then exec'd it (stdout to /dev/null).
// Returns the exit status.
int RunAfterABigChild(std::vector<std::string> argv, size_t mib) {
  const pid_t pid = fork();
  if (pid == 0) {
    const pid_t big = fork();
    if (big == 0) {
      std::vector<char> block(mib << 20);
      std::memset(block.data(), 1, block.size());  // resident, not only reserved
      _exit(block[block.size() / 2] == 1 ? 0 : 1);
    }
    int s = 0;
    waitpid(big, &s, 0);
    if (!WIFEXITED(s) || WEXITSTATUS(s) != 0) _exit(3);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BenchCommand, QuickRunWritesTheJsonKeys) {
  const fs::path json =
      fs::temp_directory_path() / ("quadtune_bench_" + std::to_string(::getpid()) + ".json");
  fs::remove(json);
  // After a 1 GiB child, as scripts/bench runs after its compile: the
  // tuning's peak memory must still be its own (the figure once read
  // getrusage(RUSAGE_CHILDREN), which keeps what the process waited for
  // before its exec, and reported 784 MiB for a 7 MiB tuning).
  ASSERT_EQ(RunAfterABigChild(
                {std::string(QUADTUNE_BINARY_DIR) + "/quadtune", "bench", "--quick", "--configs",
                 std::string(QUADTUNE_SOURCE_DIR) + "/configs", "--json", json.string()},
                1024),
            0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* k : {"roac_scalar", "roac_lane", "gac_scalar", "gac_lane"}) {
    ASSERT_TRUE(j["ns_per_step"].contains(k)) << k;
    EXPECT_GT(j["ns_per_step"][k].get<double>(), 0.0) << k;
  }
  for (const char* k : {"threads_1", "threads_2"})
    EXPECT_GT(j["evals_per_s"][k].get<double>(), 0.0) << k;
  EXPECT_GT(j["thread_scaling"].get<double>(), 0.0);
  const double overhead = j["pso_overhead_fraction"].get<double>();
  EXPECT_GE(overhead, 0.0);
  EXPECT_LE(overhead, 1.0);  // a fraction of the run
  EXPECT_GT(j["default_tune_wall_s"].get<double>(), 0.0);
  EXPECT_GT(j["default_tune_peak_rss_mib"].get<double>(), 0.0);
  EXPECT_LT(j["default_tune_peak_rss_mib"].get<double>(), 512.0) << "not the tuning's own";
  EXPECT_EQ(j["default_tune"]["evaluations"].get<long>(),
            150);  // --quick: 30 particles x 5 generations
  EXPECT_GT(j["cvode_vs_rk4_time_ratio"].get<double>(), 0.0);
  // Exact early stopping: the reference tuning with and without it, in the
  // same run, ending at the same best J; a share of steps saved in [0, 1).
  EXPECT_GT(j["reference_tuning_wall_s"]["early_stop"].get<double>(), 0.0);
  EXPECT_GT(j["reference_tuning_wall_s"]["no_early_stop"].get<double>(), 0.0);
  const double saved = j["early_stop_fraction"].get<double>();
  EXPECT_GE(saved, 0.0);
  EXPECT_LT(saved, 1.0);
  EXPECT_TRUE(j["early_stop"]["same_best_J"].get<bool>());
  EXPECT_LE(j["early_stop"]["lane_steps"]["early_stop"].get<long>(),
            j["early_stop"]["lane_steps"]["no_early_stop"].get<long>());
  // pagmo2's comparison where bench/pagmo_bench was built: the same
  // evaluations on both sides; null (never missing) elsewhere.
  ASSERT_TRUE(j.contains("pagmo_ratio"));
  if (!j["pagmo_ratio"].is_null()) {
    EXPECT_GT(j["pagmo_ratio"].get<double>(), 0.0);
    EXPECT_EQ(j["pagmo"]["quadtune_evaluations"].get<long>(), 150);
    EXPECT_EQ(j["pagmo"]["pagmo_evaluations"].get<long>(), 150);
    EXPECT_EQ(j["pagmo"]["pagmo_batch_evaluations"].get<long>(), 150);
  }
  for (const char* k : {"cpu", "cores", "instruction_set", "lanes"})
    EXPECT_TRUE(j["machine"].contains(k)) << k;
  // Counted flops (where bench/flop_count is built): at least RK4's own
  // arithmetic, 12 flops per state a step (three stage sums x + c k at 2
  // each, and the final x + h/6 (k1 + 2 (k2 + k3) + k4) at 6), for the
  // 59 states of ROAC on the full plant and the 27 of GAC on the rigid body.
  ASSERT_TRUE(j.contains("flops_per_step"));
  if (!j["flops_per_step"].is_null()) {
    EXPECT_GT(j["flops_per_step"]["roac"].get<double>(), 12.0 * 59);
    EXPECT_GT(j["flops_per_step"]["gac"].get<double>(), 12.0 * 27);
    EXPECT_GT(j["gflops_per_core"]["roac"].get<double>(), 0.0);
  }
  fs::remove(json);
}

TEST(BenchCommand, WithoutThePagmoProgramTheRatioIsNull) {
  const fs::path json = fs::temp_directory_path() /
                        ("quadtune_bench_nopagmo_" + std::to_string(::getpid()) + ".json");
  fs::remove(json);
  const std::string command = std::string(QUADTUNE_BINARY_DIR) +
                              "/quadtune bench --quick --configs " + QUADTUNE_SOURCE_DIR +
                              "/configs --pagmo /nonexistent/pagmo_bench --json " + json.string() +
                              " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("pagmo_ratio"));
  EXPECT_TRUE(j["pagmo_ratio"].is_null());
  fs::remove(json);
}

TEST(BenchCommand, StopLimitQuickWritesEveryRuleAndReproducesTheTuningsCounts) {
  const fs::path json = fs::temp_directory_path() /
                        ("quadtune_bench_stop_limit_" + std::to_string(::getpid()) + ".json");
  fs::remove(json);
  const std::string command =
      std::string(QUADTUNE_BINARY_DIR) + "/quadtune bench --stop-limit --quick --configs " +
      QUADTUNE_SOURCE_DIR + "/configs --json " + json.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["batches"].get<long>(), 5);  // --quick: 30 particles x 5 generations
  ASSERT_EQ(j["rules"].size(), 6u);
  const std::vector<std::string> names = {
      "none", "bound", "bound+final_sivcl", "bound+final_sst", "bound+final_slrs", "clairvoyant"};
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(j["rules"][i]["rule"], names[i]);
  EXPECT_EQ(j["rules"][1]["candidate_steps"].get<long>(), j["measured_lane_steps"].get<long>());
  EXPECT_EQ(j["rules"][1]["pack_steps"].get<long>(), j["measured_pack_steps"].get<long>());
  fs::remove(json);
}

// --stop-limit is a run of its own: what the other runs take is refused
// (exit 2), not ignored, and nothing is written.
TEST(BenchCommand, StopLimitRefusesTheOtherRunsOptionsWritingNothing) {
  const fs::path dir =
      fs::temp_directory_path() / ("quadtune_bench_both_" + std::to_string(::getpid()));
  const fs::path json = dir / "stop_limit.json";
  for (const std::string& extra :
       std::vector<std::string>{"--scaling", "--out " + dir.string(), "--pagmo /bin/true"}) {
    fs::remove_all(dir);
    const std::string command = std::string(QUADTUNE_BINARY_DIR) + "/quadtune bench --stop-limit " +
                                extra + " --quick --configs " + QUADTUNE_SOURCE_DIR +
                                "/configs --json " + json.string() + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 2) << command;
    EXPECT_FALSE(fs::exists(dir)) << "a refused bench wrote " << dir;
  }
}

}  // namespace
