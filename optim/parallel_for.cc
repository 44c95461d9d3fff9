#include "quadtune/optim/parallel_for.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>

namespace quadtune::optim {
namespace {
// Marks threads that are currently executing a ParallelFor body, so nested
// calls run inline instead of waiting on the pool they occupy.
thread_local bool inside_parallel_for = false;

void RunInline(int64_t n, const std::function<void(int64_t)>& fn) {
  const bool was_inside = inside_parallel_for;
  inside_parallel_for = true;
  try {
    for (int64_t i = 0; i < n; ++i) fn(i);
  } catch (...) {
    inside_parallel_for = was_inside;
    throw;
  }
  inside_parallel_for = was_inside;
}
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("Invalid ThreadPool threads = " + std::to_string(threads) +
                                ": must be >= 1");
  }
  workers_.reserve(threads - 1);
  try {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { WorkerLoop(); });
  } catch (const std::system_error& e) {
    // The system refused a thread (a process or memory limit). Stop and join
    // the workers already started: leaving them waiting on work_ready_ would
    // hang its destruction (and joinable threads would terminate).
    const int started = static_cast<int>(workers_.size());
    StopWorkers();
    throw std::system_error(
        e.code(), "cannot start " + std::to_string(threads) +
                      " threads: the system refused thread " + std::to_string(started + 2) +
                      "; use fewer threads or raise the process's thread or memory limit");
  }
}

void ThreadPool::StopWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& worker : workers_) worker.join();
  workers_.clear();
}

ThreadPool::~ThreadPool() { StopWorkers(); }

void ThreadPool::ParallelFor(int64_t n, const std::function<void(int64_t)>& fn) {
  if (n <= 0) return;
  if (workers_.empty() || n == 1 || inside_parallel_for) {
    RunInline(n, fn);
    return;
  }
  std::unique_lock<std::mutex> submit(submit_mutex_, std::try_to_lock);
  if (!submit.owns_lock()) {  // another thread holds the pool: do not queue behind it
    RunInline(n, fn);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    job_size_ = n;
    next_ = 0;
    unfinished_ = n;
    error_ = nullptr;
    error_index_ = -1;
    ++generation_;
  }
  work_ready_.notify_all();
  inside_parallel_for = true;
  RunIndices();
  inside_parallel_for = false;
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    // Wait for every claimed index to finish and for every worker to leave
    // the job, so `fn` (owned by our caller) is no longer referenced.
    work_done_.wait(lock, [this] { return unfinished_ == 0 && active_workers_ == 0; });
    job_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

void ThreadPool::RunIndices() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < job_size_) {
    const int64_t i = next_++;
    const std::function<void(int64_t)>* job = job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job)(i);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error) {
      if (error_index_ < 0 || i < error_index_) {
        error_ = error;
        error_index_ = i;
      }
      // Abandon indices not yet claimed; they count as finished.
      unfinished_ -= job_size_ - next_;
      next_ = job_size_;
    }
    --unfinished_;
  }
  if (unfinished_ == 0) work_done_.notify_all();
}

void ThreadPool::WorkerLoop() {
  uint64_t seen_generation = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_ready_.wait(lock, [&] { return stop_ || generation_ != seen_generation; });
    if (stop_) return;
    seen_generation = generation_;
    if (job_ == nullptr) continue;
    ++active_workers_;
    lock.unlock();
    inside_parallel_for = true;
    RunIndices();
    inside_parallel_for = false;
    lock.lock();
    --active_workers_;
    if (active_workers_ == 0 && unfinished_ == 0) work_done_.notify_all();
  }
}

int DefaultThreadCount() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int ResolveThreadCount(long requested, long max_threads) {
  if (requested < 0)
    throw std::invalid_argument("must be >= 0 (0: every hardware thread), got " +
                                std::to_string(requested));
  if (requested > max_threads)
    throw std::invalid_argument("more than the limit of " + std::to_string(max_threads) +
                                " threads");
  if (requested == 0) return static_cast<int>(std::min<long>(DefaultThreadCount(), max_threads));
  return static_cast<int>(requested);
}

void ParallelFor(ThreadPool* pool, int64_t n, const std::function<void(int64_t)>& fn) {
  if (pool == nullptr) {
    RunInline(n, fn);
    return;
  }
  pool->ParallelFor(n, fn);
}

}  // namespace quadtune::optim
