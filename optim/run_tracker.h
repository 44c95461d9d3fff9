// Bookkeeping shared by every optimiser run: evaluation and iteration
// counts, the best point under Deb's feasibility rules, the best-so-far
// history, the progress callback and the stopping rules every optimiser
// honours (target cost, callback, budgets). Internal to optim/: optimisers
// use it, callers see only the Result it produces.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

// Deb's feasibility rules: true when `a` is strictly better than `b`.
// A point is feasible when its total violation is <= tolerance; a feasible
// point beats an infeasible one, two infeasible points compare by violation,
// two feasible ones by cost (not-computed or diverged costs are +inf).
bool DebBetter(const Evaluation& a, const Evaluation& b, double tolerance);

class RunTracker {
 public:
  RunTracker(const Problem& problem, const RunOptions& options, std::string optimizer);

  // Counts one evaluated point and makes it the best if DebBetter. Returns
  // true when the best changed.
  bool Record(const Eigen::VectorXd& x, const Evaluation& evaluation);

  // Closes an iteration: appends a history entry, calls the progress
  // callback, and returns why the run must stop, if it must: target reached,
  // callback, iteration budget, or too few evaluations left for a further
  // batch of `next_batch_size` points (checked in that order).
  std::optional<Status> EndIteration(int64_t next_batch_size);

  // True when the best point is feasible with cost <= target_cost.
  bool TargetReached() const;
  bool BestFeasible() const;
  // Best feasible cost, +inf when no feasible point has been seen.
  double BestFeasibleCost() const;
  int64_t evaluations() const { return evaluations_; }
  int64_t iterations() const { return iterations_; }
  int64_t RemainingEvaluations() const { return options_.max_evaluations - evaluations_; }
  const Eigen::VectorXd& best_x() const { return best_x_; }
  const Evaluation& best() const { return best_; }
  const std::vector<HistoryEntry>& history() const { return history_; }
  const RunOptions& options() const { return options_; }

  // Puts the bookkeeping back as captured in a checkpoint.
  void Restore(Eigen::VectorXd best_x, Evaluation best, std::vector<HistoryEntry> history,
               int64_t evaluations, int64_t iterations);

  // The Result: best point, history, counts, wall time since construction.
  // A run that ends for a budget, convergence or stall without a feasible
  // point reports kInfeasible, its message keeping the original reason.
  Result Finish(Status status, std::string message) const;

 private:
  const Problem& problem_;
  RunOptions options_;
  std::string optimizer_;
  std::chrono::steady_clock::time_point start_;
  Eigen::VectorXd best_x_;
  Evaluation best_;
  bool has_best_ = false;
  std::vector<HistoryEntry> history_;
  int64_t evaluations_ = 0;
  int64_t iterations_ = 0;
};

// The message of a stop found by RunTracker::EndIteration.
std::string StopMessage(Status status, const RunTracker& tracker);

}  // namespace quadtune::optim
