// A small fixed-size thread pool with a deterministic parallel-for.
//
// ParallelFor(n, fn) calls fn(i) exactly once for every i in [0, n). Work is
// handed out by index and every caller writes its result into a pre-sized
// output at that index, so the answer never depends on the number of threads
// or on scheduling (the pattern of pagmo's thread_bfe). Nothing random lives
// here: workers receive work, never a random engine.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace quadtune::optim {

class ThreadPool {
 public:
  // Starts `threads - 1` workers; the thread that calls ParallelFor is the
  // last one. threads = 1 starts no thread at all and runs everything inline.
  // Throws std::invalid_argument when threads < 1, and std::system_error
  // (naming the count and the limit to raise) when the system refuses a
  // thread; the workers it had started are joined first, so it never hangs.
  explicit ThreadPool(int threads);
  ~ThreadPool();

  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int NumThreads() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(i) for every i in [0, n) and returns when all calls have
  // finished. If any call throws, the remaining indices are abandoned and the
  // exception of the lowest failing index seen is rethrown here, on the
  // caller. A call made from inside a running ParallelFor (nested use) or
  // while another thread is using the pool runs inline on its caller instead
  // of deadlocking. fn must be safe to call concurrently for distinct i.
  void ParallelFor(int64_t n, const std::function<void(int64_t)>& fn);

 private:
  void WorkerLoop();
  // Tells every worker to leave and joins them.
  void StopWorkers();
  // Claims and runs indices of the current job until none is left.
  void RunIndices();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  std::mutex submit_mutex_;  // one job at a time

  // The current job, guarded by mutex_ except `next_` reads under it too:
  // indices are few (a swarm) and each call is expensive (a simulation), so
  // a lock per index costs nothing measurable and keeps this simple.
  const std::function<void(int64_t)>* job_ = nullptr;
  int64_t job_size_ = 0;
  int64_t next_ = 0;
  int64_t unfinished_ = 0;
  uint64_t generation_ = 0;
  int active_workers_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  int64_t error_index_ = -1;
};

// The thread count a run uses when its caller names none: one per hardware
// thread, as std::thread::hardware_concurrency() reports them, and 1 where
// the system cannot tell (it returns 0 then). The CLI, the Python module and
// the examples all default to this one value, so that they agree. Results
// never depend on it (see ParallelFor above), only wall times do.
int DefaultThreadCount();

// The one meaning of a requested thread count, for tuning.threads, every
// command's --threads and the Python module's threads=: 0 asks for every
// hardware thread (DefaultThreadCount(), at most `max_threads`), 1 ..
// max_threads is itself. Throws std::invalid_argument with the rule broken
// for a negative count ("must be >= 0 (0: every hardware thread)") or one
// above max_threads ("more than the limit of N threads"); callers prefix
// what they read it from.
int ResolveThreadCount(long requested, long max_threads);

// Runs fn(i) for i in [0, n) on `pool`, or inline in index order when pool is
// null.
void ParallelFor(ThreadPool* pool, int64_t n, const std::function<void(int64_t)>& fn);

}  // namespace quadtune::optim
