#include "quadtune/optim/parallel_for.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

#include "tests/testing/matchers.h"
#include "tests/testing/sanitizers.h"

namespace quadtune::optim {
namespace {

std::vector<double> Compute(int threads, int n) {
  ThreadPool pool(threads);
  std::vector<double> out(n);
  pool.ParallelFor(n, [&](int64_t i) { out[i] = std::sin(0.1 * i) * std::exp(-1e-3 * i); });
  return out;
}

TEST(ThreadPool, GivesBitIdenticalResultsForAnyThreadCount) {
  const std::vector<double> one = Compute(1, 1000);
  for (int threads : {2, 3, 4}) EXPECT_EQ(Compute(threads, 1000), one) << threads << " threads";
}

TEST(ThreadPool, CallsEveryIndexExactlyOnceOverManyJobs) {
  ThreadPool pool(3);
  for (int job = 0; job < 200; ++job) {
    std::vector<std::atomic<int>> hits(37);
    pool.ParallelFor(37, [&](int64_t i) { ++hits[i]; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << "job " << job;
  }
}

TEST(ThreadPool, OneThreadRunsInlineOnTheCaller) {
  ThreadPool pool(1);
  EXPECT_EQ(pool.NumThreads(), 1);
  const std::thread::id caller = std::this_thread::get_id();
  pool.ParallelFor(10, [&](int64_t) { EXPECT_EQ(std::this_thread::get_id(), caller); });
}

TEST(ThreadPool, RethrowsAWorkersExceptionOnTheCaller) {
  ThreadPool pool(2);
  EXPECT_THROW_MESSAGE(pool.ParallelFor(100,
                                        [](int64_t i) {
                                          if (i == 63) throw std::runtime_error("index 63 failed");
                                        }),
                       "index 63 failed");
  // The pool is still usable afterwards.
  std::vector<int> out(10, 0);
  pool.ParallelFor(10, [&](int64_t i) { out[i] = 1; });
  EXPECT_EQ(out, std::vector<int>(10, 1));
}

TEST(ThreadPool, NestedCallsRunInlineInsteadOfDeadlocking) {
  ThreadPool pool(2);
  std::vector<int> out(16, 0);
  // Inline: each inner index runs on the thread that runs its outer index.
  std::vector<std::thread::id> outer(4), inner(16);
  pool.ParallelFor(4, [&](int64_t i) {
    outer[i] = std::this_thread::get_id();
    pool.ParallelFor(4, [&](int64_t j) {
      out[4 * i + j] = 1;
      inner[4 * i + j] = std::this_thread::get_id();
    });
  });
  EXPECT_EQ(out, std::vector<int>(16, 1));
  for (int k = 0; k < 16; ++k) EXPECT_EQ(inner[k], outer[k / 4]) << "inner index " << k;
}

TEST(ThreadPool, RejectsFewerThanOneThread) {
  EXPECT_THROW_MESSAGE(ThreadPool(0), "Invalid ThreadPool threads = 0: must be >= 1");
}

// One meaning of a requested count everywhere: 0 is every hardware thread,
// within the cap; a negative count or one above the cap is refused.
TEST(ResolveThreadCount, ZeroIsEveryHardwareThreadWithinTheCap) {
  EXPECT_EQ(ResolveThreadCount(0, 1024), std::min(DefaultThreadCount(), 1024));
  EXPECT_EQ(ResolveThreadCount(0, 1), 1);
  EXPECT_EQ(ResolveThreadCount(3, 1024), 3);
  EXPECT_EQ(ResolveThreadCount(1024, 1024), 1024);
  EXPECT_THROW_MESSAGE(ResolveThreadCount(-1, 1024),
                       "must be >= 0 \\(0: every hardware thread\\), got -1");
  EXPECT_THROW_MESSAGE(ResolveThreadCount(1025, 1024), "more than the limit of 1024 threads");
}

// Under an address-space limit that holds a few thread stacks (8 MiB each)
// and not 1024 of them, the system refuses a thread part way. The pool must
// then join the workers it started and throw, not hang (the workers waiting
// on its condition variable kept its destruction from returning) nor
// terminate. In a child process, so the limit binds only there, with a
// deadline so that a hang fails the test instead of stopping the suite.
TEST(ThreadPool, AThreadTheSystemRefusesIsAnErrorNotADeadlock) {
  if (quadtune::testing::kAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
  long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;  // the address space in use now
  ASSERT_GT(pages, 0);
  const rlim_t limit = static_cast<rlim_t>(pages) * ::sysconf(_SC_PAGESIZE) + (256u << 20);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit rl{limit, limit};
    if (setrlimit(RLIMIT_AS, &rl) != 0) _exit(10);
    try {
      ThreadPool pool(1024);
      _exit(11);  // the limit did not bind: nothing was tested
    } catch (const std::system_error& e) {
      const std::string what = e.what();
      _exit(what.find("cannot start 1024 threads") != std::string::npos ? 0 : 12);
    } catch (...) {
      _exit(13);
    }
  }
  int status = 0;
  pid_t done = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((done = waitpid(pid, &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "ThreadPool(1024) under RLIMIT_AS hung (killed after 30 s)";
  }
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "10: setrlimit failed, 11: no thread was refused, 12: wrong message, "
         "13: another exception";
}

TEST(ParallelFor, WithoutAPoolRunsInIndexOrder) {
  std::vector<int64_t> order;
  ParallelFor(nullptr, 5, [&](int64_t i) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<int64_t>{0, 1, 2, 3, 4}));
}

}  // namespace
}  // namespace quadtune::optim
