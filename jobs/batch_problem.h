// A Problem whose every batch is spread over the ranks of an Ranks: on
// rank 0 the optimiser sees `inner` unchanged, except that EvaluateBatch
// hands point i to rank i mod K (K ranks; rank 0 keeps its share) and
// gathers the evaluations back by index. The other ranks sit in Serve(),
// evaluating the slices they are sent on their own thread pools.
//
// The answer is identical to a single-process run, bit for bit: a point's
// evaluation depends on the point alone (Problem::EvaluateBatch writes by
// index), and evaluations travel as raw bytes. With one rank it is `inner`.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "quadtune/jobs/ranks.h"
#include "quadtune/optim/problem.h"

namespace quadtune::jobs {

class DistributedBatchProblem : public optim::ForwardingProblem {
 public:
  // `inner` and `mpi` must outlive this object.
  DistributedBatchProblem(const optim::Problem& inner, const Ranks& mpi);
  // Rank 0: tells the serving ranks to leave Serve().
  ~DistributedBatchProblem() override;
  DistributedBatchProblem(const DistributedBatchProblem&) = delete;
  DistributedBatchProblem& operator=(const DistributedBatchProblem&) = delete;

  // Rank 0 only. Throws std::runtime_error when a serving rank failed on its
  // slice (naming the rank and its error).
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override;

  // Ranks other than 0: evaluate slices with `threads` threads until rank 0
  // destroys its problem. `counter` (optional) reads a count kept by the
  // inner problem (TuningProblem::diverged_candidates); its growth over each
  // slice is reported back, so rank 0's RemoteCount() adds up the whole run.
  void Serve(int threads, const std::function<int64_t()>& counter = {}) const;
  // Rank 0: the sum of the serving ranks' counter growth so far.
  int64_t RemoteCount() const { return remote_count_.load(); }

 private:
  const Ranks& mpi_;
  mutable std::atomic<int64_t> remote_count_{0};
};

}  // namespace quadtune::jobs
