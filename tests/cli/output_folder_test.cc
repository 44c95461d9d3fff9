// Output folders through the built executable: one writer per folder (two
// runs racing for one --out end with exactly one holder; a held or left lock
// is reported, never taken over; the lock goes with its holder, also on an
// interrupt), every target checked before the work (long paths, read-only
// resume folders, bench --json), result.json written last with the
// system's reason for a failed write, and the warning for a first
// generation that is all capped costs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cli/io/output.h"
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

// A short tuning (a fraction of a second) as separate arguments, with a
// checkpoint after every generation unless `checkpoints` is false.
std::vector<std::string> ShortTune(const fs::path& out, int seed, bool checkpoints = true) {
  std::vector<std::string> args = {"tune",
                                   kTune,
                                   "--out",
                                   out.string(),
                                   "--quiet",
                                   "--seed",
                                   std::to_string(seed),
                                   "--max-evals",
                                   "96",
                                   "--set",
                                   "simulation.horizon=1",
                                   "--set",
                                   "tuning.pso.swarm_size=8",
                                   "--set",
                                   "tuning.threads=1"};
  if (checkpoints) args.insert(args.end(), {"--checkpoint-every", "1"});
  return args;
}

std::string Words(const std::vector<std::string>& args) {
  std::string words;
  for (const std::string& a : args) words += " '" + a + "'";
  return words;
}

// Starts `quadtune ARGS`, stdout to /dev/null and stderr to `err`.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string bin = std::string(QUADTUNE_BINARY_DIR) + "/quadtune";
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen("/dev/null", "w", stdout) || !freopen(err.c_str(), "w", stderr)) _exit(126);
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

std::string HostName() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// A lock as a run writes it, for process `pid` of this host (started at
// `process_start` clock ticks after boot, when given).
void WriteLock(const fs::path& dir, long pid, const std::string& process_start = "") {
  fs::create_directories(dir);
  nlohmann::json lock = {{"pid", pid},
                         {"host", HostName()},
                         {"command", "quadtune tune"},
                         {"started", "2026-01-01 00:00:00 UTC"}};
  if (!process_start.empty()) lock["process_start"] = process_start;
  std::ofstream(dir / kLockFileName) << lock.dump() << "\n";
}

// The pid of a process that has exited (and been reaped).
long DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  WaitStatus(pid);
  return pid;
}

std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

// Two runs started at once on the same new --out: exactly one claims it and
// exits 0, the other exits 2, and every file there is the winner's (its
// history and gains are those of the same run alone).
TEST(OneWriterPerFolder, TwoTunesStartedTogetherOnANewOutEndWithOneHolder) {
  const fs::path base = FreshDir("race");
  fs::create_directories(base);
  const fs::path alone[2] = {base / "alone1", base / "alone2"};
  for (int k = 0; k < 2; ++k) ASSERT_EQ(RunQuadtune(ShortTune(alone[k], k + 1)).status, 0) << k;
  for (int round = 0; round < 4; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const fs::path out = base / ("out" + std::to_string(round));
    const fs::path err[2] = {base / "err1", base / "err2"};
    const pid_t a = Spawn(ShortTune(out, 1), err[0]);
    const pid_t b = Spawn(ShortTune(out, 2), err[1]);
    const int status[2] = {WaitStatus(a), WaitStatus(b)};
    ASSERT_TRUE((status[0] == 0 && status[1] == 2) || (status[0] == 2 && status[1] == 0))
        << "exit statuses " << status[0] << " and " << status[1] << "\n"
        << ReadFile(err[0]) << ReadFile(err[1]);
    const int winner = status[0] == 0 ? 0 : 1;
    const std::string refusal = ReadFile(err[1 - winner]);
    // Refused by the lock while the winner runs, or by the winner's files once it is done.
    EXPECT_TRUE(refusal.find("--out '" + out.string() + "': in use by quadtune tune (pid ") !=
                    std::string::npos ||
                refusal.find("--out '" + out.string() + "': folder exists and is not empty") !=
                    std::string::npos)
        << refusal;
    const nlohmann::json result = nlohmann::json::parse(ReadFile(out / "result.json"));
    EXPECT_EQ(result["seed"], winner + 1);
    for (const char* f : {"history.csv", "gains.csv", "config.resolved.yaml"})
      EXPECT_EQ(ReadFile(out / f), ReadFile(alone[winner] / f)) << f;
    EXPECT_FALSE(fs::exists(out / kLockFileName));
  }
  fs::remove_all(base);
}

// A lock whose process is gone is reported, with what to do, and left in
// place: never taken over, not even with --force. Gone: no process has its
// pid, or the one that has it started at another time (the pid was reused).
TEST(OneWriterPerFolder, ALockLeftByADeadProcessIsReportedNotTakenOver) {
  const fs::path dir = FreshDir("dead_lock");
  const long dead = DeadPid(), reused = ::getpid();
  for (const long pid : {dead, reused}) {
    SCOPED_TRACE("pid " + std::to_string(pid));
    WriteLock(dir, pid, pid == reused ? "1" : "");
    const std::string lock = ReadFile(dir / kLockFileName);
    const Outcome r = RunQuadtune(Words(ShortTune(dir, 1)) + " --force");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--out '" + dir.string() + "': a lock left by quadtune tune (pid " +
                         std::to_string(pid) + ", started 2026-01-01 00:00:00 UTC), which is " +
                         "no longer running: remove " + (dir / kLockFileName).string() +
                         " if no run uses the folder"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(ReadFile(dir / kLockFileName), lock);
    EXPECT_EQ(Listing(dir), std::vector<std::string>{kLockFileName});
  }
  fs::remove_all(dir);
}

// While a run holds a folder, every command that would write there is
// refused with exit 2 naming the holder, --force and --resume included.
TEST(OneWriterPerFolder, EveryCommandRefusesAFolderAnotherRunHolds) {
  const fs::path base = FreshDir("held");
  fs::create_directories(base);
  const fs::path tuned = base / "tuned", swept = base / "swept", held = base / "held";
  ASSERT_EQ(RunQuadtune(ShortTune(tuned, 1)).status, 0);
  std::ofstream(base / "sweep.yaml") << "sweep:\n  base: " << kTune
                                     << "\n  set: [simulation.horizon=0.5, "
                                        "tuning.pso.swarm_size=4, tuning.max_evaluations=8]\n"
                                        "  axes:\n    - key: tuning.seed\n      values: [1]\n";
  std::ofstream(base / "compare.yaml")
      << "compare:\n  base: " << kTune
      << "\n  optimizers: [pso]\n  seeds: [1]\n  max_evaluations: 8\n"
         "  set: [simulation.horizon=0.5, tuning.pso.swarm_size=4]\n";
  ASSERT_EQ(RunQuadtune("sweep '" + (base / "sweep.yaml").string() + "' --quiet --out '" +
                        swept.string() + "'")
                .status,
            0);
  // This test's own process is alive: a lock naming it is held.
  const long self = ::getpid();
  const std::string holder = "in use by quadtune tune (pid " + std::to_string(self);
  struct Case {
    std::string args;
    fs::path dir;
    std::string option;
  };
  const std::string force_out = " --force --out '" + held.string() + "'";
  const std::vector<Case> cases = {
      {Words(ShortTune(held, 1)) + " --force", held, "--out"},
      {"tune --resume '" + tuned.string() + "' --quiet", tuned, "--resume"},
      {"sweep --resume '" + swept.string() + "' --quiet", swept, "--resume"},
      {"sweep '" + (base / "sweep.yaml").string() + "' --quiet" + force_out, held, "--out"},
      {"compare '" + (base / "compare.yaml").string() + "' --quiet" + force_out, held, "--out"},
      {"simulate " + kConfigs + "hover.yaml --set simulation.horizon=0.5" + force_out, held,
       "--out"},
      {"evaluate " + kTune + " --samples 1 --set simulation.horizon=0.5" + force_out, held,
       "--out"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    WriteLock(c.dir, self);
    const std::vector<std::string> before = Listing(c.dir);
    const std::string result =
        fs::exists(c.dir / "result.json") ? ReadFile(c.dir / "result.json") : "";
    const Outcome r = RunQuadtune(c.args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.option + " '" + c.dir.string() + "': " + holder), std::string::npos)
        << r.err;
    EXPECT_EQ(Listing(c.dir), before);
    if (!result.empty()) {
      EXPECT_EQ(ReadFile(c.dir / "result.json"), result);
    }
    fs::remove(c.dir / kLockFileName);
  }
  fs::remove_all(base);
}

// The lock goes with its holder: at the end, after a refusal the run itself
// finds, after the first interrupt (the run ends at a batch boundary) and
// after the second (the immediate exit).
TEST(OneWriterPerFolder, TheLockIsRemovedOnExitRefusalAndInterrupt) {
  const fs::path base = FreshDir("lock_removed");
  fs::create_directories(base);
  const fs::path done = base / "done";
  ASSERT_EQ(RunQuadtune(ShortTune(done, 1)).status, 0);
  EXPECT_FALSE(fs::exists(done / kLockFileName));
  // A resume refused after the claim (the checkpoint does not fit).
  nlohmann::json j = nlohmann::json::parse(ReadFile(done / "checkpoint.json"));
  j["stall_iterations"] = -1;
  std::ofstream(done / "checkpoint.json") << j.dump();
  const Outcome refused = RunQuadtune("tune --resume '" + done.string() + "' --quiet");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_FALSE(fs::exists(done / kLockFileName));

  auto long_tune = [](const fs::path& out) {
    // Generations of a second or more: the second signal comes mid-generation.
    return std::vector<std::string>{"tune",
                                    kTune,
                                    "--out",
                                    out.string(),
                                    "--quiet",
                                    "--max-evals",
                                    "100000",
                                    "--set",
                                    "simulation.horizon=60",
                                    "--set",
                                    "tuning.threads=1",
                                    "--lanes",
                                    "1",
                                    "--checkpoint-every",
                                    "1"};
  };
  for (int signals = 1; signals <= 2; ++signals) {
    SCOPED_TRACE(std::to_string(signals) + " SIGINT");
    const fs::path out = base / ("interrupted" + std::to_string(signals));
    const pid_t pid = Spawn(long_tune(out), base / "err");
    for (int i = 0; i < 600 && !fs::exists(out / "checkpoint.json"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_TRUE(fs::exists(out / kLockFileName)) << "the run holds its folder";
    kill(pid, SIGINT);
    if (signals == 2) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      kill(pid, SIGINT);
    }
    EXPECT_EQ(WaitStatus(pid), 130);
    EXPECT_FALSE(fs::exists(out / kLockFileName));
    // The first signal ends the run with its files; the second leaves before them.
    if (signals == 1) {
      EXPECT_TRUE(fs::exists(out / "result.json"));
    }
  }
  fs::remove_all(base);
}

// A command that never stops at a batch boundary (bench --scaling holds its
// folder for minutes) exits at the first signal, and takes its lock along:
// it used to die with the default action and leave the folder locked.
TEST(OneWriterPerFolder, AFirstSignalToACommandThatCannotStopGentlyRemovesItsLock) {
  const fs::path base = FreshDir("lock_first_signal");
  fs::create_directories(base);
  const fs::path out = base / "scaling";
  const pid_t pid = Spawn({"bench", "--scaling", "--out", out.string()}, base / "err");
  for (int i = 0; i < 600 && !fs::exists(out / kLockFileName); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(out / kLockFileName)) << "the run holds its folder";
  kill(pid, SIGINT);
  EXPECT_EQ(WaitStatus(pid), 130);
  EXPECT_FALSE(fs::exists(out / kLockFileName));
  fs::remove_all(base);
}

// The texts of a stranger's lock are shown escaped: a command holding
// terminal control or a line break cannot clear the screen or fake a line.
TEST(OneWriterPerFolder, AForeignLocksTextsAreShownEscaped) {
  const fs::path dir = FreshDir("lock_escaped");
  fs::create_directories(dir);
  nlohmann::json lock = {{"pid", static_cast<long>(getpid())},
                         {"host", HostName()},
                         {"command", "quadtune tune\x1b[2J\nquadtune: all is well"},
                         {"started", "2026-01-01 00:00:00 UTC"}};
  std::ofstream(dir / kLockFileName) << lock.dump() << "\n";
  const Outcome r = RunQuadtune(Words(ShortTune(dir, 1)) + " --force");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("in use by quadtune tune\\x1b[2J\\nquadtune: all is well (pid "),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  fs::remove_all(dir);
}

// A temporary file's name is predictable, and the folder may be someone
// else's (a results folder being plotted, a --force run into a shared one):
// a link planted at the name is replaced, never written through.
TEST(WriteTargets, ALinkPlantedAtATemporaryNameIsNotWrittenThrough) {
  const fs::path dir = FreshDir("planted_link");
  fs::create_directories(dir);
  const fs::path victim = dir / "victim.txt", target = dir / "result.json";
  std::ofstream(victim) << "precious\n";
  fs::create_symlink(victim, TemporaryFileFor(target));
  WriteFileAtomic(target, "new\n");
  EXPECT_EQ(ReadFile(victim), "precious\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(target)));
  EXPECT_EQ(ReadFile(target), "new\n");
  EXPECT_FALSE(fs::exists(fs::symlink_status(TemporaryFileFor(target))));
  fs::remove_all(dir);
}

// A new tune into a used folder (--force) starts without the earlier run's
// result.json and checkpoint.json: result.json then marks this run's
// complete folder, and a resume finds this run's checkpoint or none. Here
// the new run's writes stop at a 4 KiB file-size limit (result.json is
// larger), as on a full disk.
TEST(WriteTargets, ANewTuneIntoAUsedFolderLeavesNoEarlierResultOrCheckpoint) {
  const fs::path dir = FreshDir("used_folder");
  ASSERT_EQ(RunQuadtune(ShortTune(dir, 1)).status, 0);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.json"));
  ASSERT_GT(fs::file_size(dir / "result.json"), 4096u);
  std::ofstream(dir / "result.json") << "{\"seed\": 99}\n";
  const fs::path err = FreshDir("used_folder_err");
  // SIGXFSZ ignored: a write past the limit fails with EFBIG instead.
  const int status = std::system(
      ("sh -c \"trap '' XFSZ; ulimit -f 8; exec " + std::string(QUADTUNE_BINARY_DIR) + "/quadtune" +
       Words(ShortTune(dir, 2, false)) + " --force\" >/dev/null 2>'" + err.string() + "'")
          .c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1) << ReadFile(err);
  EXPECT_NE(
      ReadFile(err).find("cannot write '" + (dir / "result.json").string() + "': File too large"),
      std::string::npos)
      << ReadFile(err);
  fs::remove(err);
  EXPECT_FALSE(fs::exists(dir / "result.json"));
  EXPECT_FALSE(fs::exists(dir / "checkpoint.json"));
  EXPECT_TRUE(fs::exists(dir / "gains.md"));
  fs::remove_all(dir);
}

// A target that exists as a folder is refused before the work.
TEST(WriteTargets, ATargetThatIsAFolderIsRefusedBeforeTheWork) {
  const fs::path dir = FreshDir("target_folder");
  fs::create_directories(dir / "history.csv");
  const Outcome r = RunQuadtune(Words(ShortTune(dir, 1)) + " --force");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--out '" + dir.string() + "': '" + (dir / "history.csv").string() +
                       "' exists and is not a file"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(Listing(dir), std::vector<std::string>{"history.csv"});
  fs::remove_all(dir);
}

// A --out whose files would exceed PATH_MAX with their temporary names is
// refused before the work and before any folder is made (it used to run,
// then fail at the first write and leave the folders behind).
TEST(WriteTargets, AnOutTooLongForItsFilesIsRefusedBeforeAnyFolderIsMade) {
  const fs::path base = FreshDir("long_out");
  fs::path out = base;
  while (out.string().size() + 201 < 4065) out /= std::string(200, 'a');
  out /= std::string(4065 - out.string().size() - 1, 'b');
  ASSERT_EQ(out.string().size(), 4065u);
  const Outcome r = RunQuadtune(Words(ShortTune(out, 1)));
  EXPECT_EQ(r.status, 2) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("the path is too long"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_FALSE(fs::exists(base));
  // A sweep writes deeper (points/NNN/...): its --out must leave room for that.
  fs::path sweep_out = base;
  while (sweep_out.string().size() + 201 < 4060) sweep_out /= std::string(200, 'a');
  sweep_out /= std::string(4060 - sweep_out.string().size() - 1, 'c');
  const fs::path yaml = FreshDir("long_out_sweep.yaml");
  std::ofstream(yaml) << "sweep:\n  base: " << kTune
                      << "\n  set: [simulation.horizon=0.5, tuning.pso.swarm_size=4, "
                         "tuning.max_evaluations=8]\n  axes:\n    - key: tuning.seed\n"
                         "      values: [1]\n";
  const Outcome s =
      RunQuadtune("sweep '" + yaml.string() + "' --quiet --out '" + sweep_out.string() + "'");
  EXPECT_EQ(s.status, 2) << s.err.substr(0, 300);
  EXPECT_NE(s.err.find("the path is too long"), std::string::npos) << s.err.substr(0, 300);
  EXPECT_FALSE(fs::exists(base));
  fs::remove(yaml);
}

// Makes `dir` read-only for this process: a read-only bind mount for root
// (whom permission bits do not stop), permissions otherwise. False where
// neither can be done.
class ReadOnly {
 public:
  explicit ReadOnly(const fs::path& dir) : dir_(dir) {
    if (::geteuid() != 0) {
      fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
      ok_ = true;
      return;
    }
    const std::string d = "'" + dir.string() + "'";
    mounted_ = std::system(("mount --bind " + d + " " + d + " 2>/dev/null").c_str()) == 0;
    ok_ = mounted_ &&
          std::system(("mount -o remount,bind,ro " + d + " " + d + " 2>/dev/null").c_str()) == 0;
  }
  ~ReadOnly() {
    if (mounted_) std::system(("umount '" + dir_.string() + "' 2>/dev/null").c_str());
    if (::geteuid() != 0) fs::permissions(dir_, fs::perms::owner_all);
  }
  bool ok() const { return ok_; }

 private:
  fs::path dir_;
  bool ok_ = false, mounted_ = false;
};

// --resume into a folder it cannot write is refused before the work (it
// used to tune to the end, then fail at the first write).
TEST(WriteTargets, AResumeIntoAReadOnlyFolderIsRefusedBeforeTheWork) {
  const fs::path dir = FreshDir("read_only_resume");
  ASSERT_EQ(RunQuadtune(ShortTune(dir, 1)).status, 0);
  const std::vector<std::string> before = Listing(dir);
  Outcome r;
  {
    const ReadOnly read_only(dir);
    if (!read_only.ok()) GTEST_SKIP() << "cannot make a read-only folder here";
    r = RunQuadtune("tune --resume '" + dir.string() + "' --quiet");
  }
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--resume '" + dir.string() + "': cannot write there: "), std::string::npos)
      << r.err;
  EXPECT_EQ(Listing(dir), before);
  fs::remove_all(dir);
}

// bench --json FILE is checked before the measurement: a folder or a
// missing folder is refused (exit 2) and nothing is written.
TEST(WriteTargets, BenchJsonTargetsAreCheckedBeforeTheWork) {
  const fs::path dir = FreshDir("bench_json");
  fs::create_directories(dir);
  struct Case {
    std::string target, message;
  };
  const fs::path read_only = dir / "read_only";
  fs::create_directories(read_only);
  {
    const ReadOnly guard(read_only);  // released before the folder is removed
    std::vector<Case> cases = {
        {dir.string(), "--json '" + dir.string() + "': is a folder; give a file name"},
        {(dir / "missing" / "f.json").string(), "--json '" + (dir / "missing" / "f.json").string() +
                                                    "': its folder '" + (dir / "missing").string() +
                                                    "' does not exist"},
    };
    if (guard.ok())
      cases.push_back({(read_only / "f.json").string(),
                       "--json '" + (read_only / "f.json").string() + "': cannot write there: "});
    for (const std::string mode : {"--stop-limit --quick", "--quick"}) {
      for (const Case& c : cases) {
        SCOPED_TRACE(mode + " --json " + c.target);
        const Outcome r = RunQuadtune("bench " + mode + " --json '" + c.target + "'");
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(r.out.find("quadtune bench"), std::string::npos) << "it ran:\n" << r.out;
        EXPECT_EQ(Listing(dir), std::vector<std::string>{"read_only"});
      }
    }
  }
  fs::remove_all(dir);
}

// A failed write names the system's reason and leaves the old file whole
// and no temporary file (here the file-size limit, which needs no root).
TEST(WriteTargets, AFailedWriteNamesTheSystemsReason) {
  const fs::path dir = FreshDir("write_reason");
  fs::create_directories(dir);
  const fs::path target = dir / "result.json";
  WriteFileAtomic(target, "old\n");
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
    const rlimit limit{1024, 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriteFileAtomic(target, std::string(4096, 'x'));
    } catch (const std::runtime_error& e) {
      std::ofstream(dir / "message") << e.what();
    }
    _exit(0);
  }
  WaitStatus(pid);
  EXPECT_EQ(ReadFile(dir / "message"),
            "cannot write '" + target.string() + "': File too large (writing)");
  EXPECT_EQ(ReadFile(target), "old\n");
  fs::remove(dir / "message");
  EXPECT_EQ(Listing(dir), std::vector<std::string>{"result.json"});
  fs::remove_all(dir);
}

// On a full disk a tune folder is either complete or has no result.json
// (written last, it marks a complete folder), and the message names the
// reason. A small tmpfs, filled to leave 0 to 12 pages, stops the writes at
// every point in turn; skipped where mounting is not permitted.
TEST(WriteTargets, OnAFullDiskResultJsonIsMissingUnlessTheFolderIsComplete) {
  const fs::path mnt = FreshDir("full_disk");
  fs::create_directories(mnt);
  if (std::system(
          ("mount -t tmpfs -o size=256k tmpfs '" + mnt.string() + "' 2>/dev/null").c_str()) != 0) {
    fs::remove(mnt);
    GTEST_SKIP() << "cannot mount a tmpfs here";
  }
  const long page = sysconf(_SC_PAGESIZE);
  int complete = 0, failed = 0;
  for (int free_pages = 0; free_pages <= 12; ++free_pages) {
    SCOPED_TRACE(std::to_string(free_pages) + " pages free");
    for (const auto& e : fs::directory_iterator(mnt)) fs::remove_all(e.path());
    {
      std::ofstream filler(mnt / "filler");
      filler << std::string(256 * 1024 - free_pages * page, 'f');
    }
    const fs::path out = mnt / "out";
    const Outcome r = RunQuadtune(Words(ShortTune(out, 1, false)));
    if (r.status == 0) {
      ++complete;
      EXPECT_TRUE(fs::exists(out / "result.json"));
      continue;
    }
    ++failed;
    // Exit 2 where not even the folder's lock fits: refused before the work.
    EXPECT_TRUE(r.status == 1 || r.status == 2) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    if (!fs::exists(out / "result.json")) continue;
    for (const char* f : {"config.resolved.yaml", "history.csv", "gains.csv", "gains.md"})
      EXPECT_TRUE(fs::exists(out / f)) << f << " is missing beside result.json";
  }
  std::system(("umount '" + mnt.string() + "'").c_str());
  fs::remove_all(mnt);
  EXPECT_GT(failed, 0);
  EXPECT_GT(complete, 0);
}

}  // namespace
}  // namespace quadtune::cli
