// Interruption, resume and atomic writes, through the real binary where the
// behaviour is a process's (signals, a killed writer).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli/io/output.h"
#include "tests/testing/files.h"
#include "tests/testing/sanitizers.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

// Starts `quadtune ARGS` (stdout and stderr to /dev/null) and returns its pid.
pid_t Spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string bin = std::string(QUADTUNE_BINARY_DIR) + "/quadtune";
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int WaitStatus(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A tuning long enough to be interrupted: 20 s horizons, a large budget.
std::vector<std::string> LongTune(const fs::path& out) {
  return {"tune",
          std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml",
          "--out",
          out.string(),
          "--quiet",
          "--checkpoint-every",
          "1",
          "--max-evals",
          "100000",
          "--set",
          "simulation.horizon=20",
          "--set",
          "tuning.pso.swarm_size=8",
          "--set",
          "tuning.threads=1",
          "--lanes",
          "1"};
}

void WaitForFile(const fs::path& p) {
  for (int i = 0; i < 600 && !fs::exists(p); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

TEST(Interruption, SigintStopsATuneWithValidFilesAndStatusInterrupted) {
  const fs::path dir = FreshDir("sigint");
  const pid_t pid = Spawn(LongTune(dir));
  // Once a checkpoint exists the run is inside the optimiser.
  WaitForFile(dir / "checkpoint.json");
  ASSERT_TRUE(fs::exists(dir / "checkpoint.json"));
  kill(pid, SIGINT);
  EXPECT_EQ(WaitStatus(pid), 130);  // 128 + SIGINT
  const nlohmann::json r = nlohmann::json::parse(ReadFile(dir / "result.json"));
  EXPECT_EQ(r["status"], "interrupted");
  EXPECT_TRUE(std::isfinite(r["best"]["J"].get<double>()));
  // Every file parses whole; none is left half-written or as a temporary.
  EXPECT_NO_THROW(nlohmann::json::parse(ReadFile(dir / "checkpoint.json")));
  EXPECT_EQ(ReadFile(dir / "history.csv").rfind("evaluations,best_J,iteration\n", 0), 0u);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << e.path();
    const std::string text = ReadFile(e.path());
    ++files;
    ASSERT_FALSE(text.empty()) << name;
    EXPECT_EQ(text.back(), '\n') << name << " does not end with a whole line";
    if (e.path().extension() == ".json") {
      EXPECT_NO_THROW(nlohmann::json::parse(text)) << name;
    } else if (e.path().extension() == ".csv") {
      // A whole table: every row has the header's number of columns.
      std::istringstream in(text);
      std::string header, row;
      std::getline(in, header);
      const auto columns = std::count(header.begin(), header.end(), ',');
      while (std::getline(in, row))
        EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns) << name << ": " << row;
    }
  }
  EXPECT_GE(files, 4) << "result.json, checkpoint.json, history.csv, gains.csv at least";
  fs::remove_all(dir);
}

TEST(Interruption, SigtermGivesExitStatus143) {
  const fs::path dir = FreshDir("sigterm");
  const pid_t pid = Spawn(LongTune(dir));
  WaitForFile(dir / "checkpoint.json");
  kill(pid, SIGTERM);
  EXPECT_EQ(WaitStatus(pid), 143);
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir / "result.json"))["status"], "interrupted");
  fs::remove_all(dir);
}

TEST(Resume, AnInterruptedTuneResumedEndsIdenticalToAnUninterruptedOne) {
  auto args = [](const fs::path& out) {
    return std::vector<std::string>{
        "tune",
        std::string(QUADTUNE_SOURCE_DIR) + "/configs/baseline_tune.yaml",
        "--out",
        out.string(),
        "--quiet",
        "--checkpoint-every",
        "1",
        "--max-evals",
        "480",
        "--lanes",
        "1",
        "--set",
        "simulation.horizon=0.5",
        "--set",
        "tuning.pso.swarm_size=8",
        "--set",
        "tuning.pso.stall_iterations=0",
        "--set",
        "tuning.threads=1"};
  };
  const fs::path whole = FreshDir("resume_whole"), part = FreshDir("resume_part");
  ASSERT_EQ(WaitStatus(Spawn(args(whole))), 0);
  const pid_t pid = Spawn(args(part));
  WaitForFile(part / "checkpoint.json");
  kill(pid, SIGINT);
  const int status = WaitStatus(pid);
  if (status == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  ASSERT_EQ(status, 130);
  ASSERT_EQ(nlohmann::json::parse(ReadFile(part / "result.json"))["status"], "interrupted");
  ASSERT_EQ(WaitStatus(Spawn({"tune", "--resume", part.string(), "--quiet"})), 0);
  // Bit-identical: the same history (every best J to the last digit) and gains.
  EXPECT_EQ(ReadFile(part / "history.csv"), ReadFile(whole / "history.csv"));
  EXPECT_EQ(ReadFile(part / "gains.csv"), ReadFile(whole / "gains.csv"));
  fs::remove_all(whole);
  fs::remove_all(part);
}

// Under a 2 GiB address-space limit the system refuses some of 400 threads
// (8 MiB of stack each): the tune must end with a message, not hang in the
// thread pool's constructor. `timeout` turns a hang into a failure.
TEST(Threads, AThreadTheSystemRefusesEndsTheRunWithAMessage) {
  if (quadtune::testing::kAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
  const fs::path dir = FreshDir("threads_refused"), err = FreshDir("threads_refused_err");
  const std::string cmd = "ulimit -v 2097152 && exec timeout -s KILL 120 " +
                          std::string(QUADTUNE_BINARY_DIR) + "/quadtune tune " +
                          QUADTUNE_SOURCE_DIR +
                          "/configs/baseline_tune.yaml --quiet --threads 400 --max-evals 8 --set "
                          "tuning.pso.swarm_size=4 --set simulation.horizon=0.5 --out " +
                          dir.string() + " >/dev/null 2>" + err.string();
  const int status = std::system(("sh -c '" + cmd + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  EXPECT_TRUE(code == 1 || code == 2) << "exit " << code << " (137: killed by the timeout, a hang)";
  EXPECT_NE(ReadFile(err).find("cannot start 400 threads"), std::string::npos) << ReadFile(err);
  fs::remove_all(dir);
  fs::remove(err);
}

TEST(AtomicWrite, AKilledWriterLeavesTheOldFileWhole) {
  const fs::path dir = FreshDir("atomic");
  fs::create_directories(dir);
  const fs::path target = dir / "result.json";
  WriteFileAtomic(target, "old\n");
  // A child writes a 200 MB replacement and is killed mid-write.
  const pid_t pid = fork();
  if (pid == 0) {
    WriteFileAtomic(target, std::string(200u << 20, 'x'));
    _exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  kill(pid, SIGKILL);
  WaitStatus(pid);
  const std::string now = ReadFile(target);
  // Either the old file or the complete new one, never a prefix.
  EXPECT_TRUE(now == "old\n" || now.size() == (200u << 20)) << "size " << now.size();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadtune::cli
