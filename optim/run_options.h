// Options every optimiser honours: seed, budgets, target, threads, progress
// callback, starting points and the feasibility tolerance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "quadtune/optim/result.h"

namespace quadtune::optim {

class Problem;

struct RunOptions {
  // Seed of the run's single random engine. Must be set explicitly: a run
  // is only reproducible from its recorded seed, so there is no default.
  std::optional<uint64_t> seed;

  // Evaluation budget (points evaluated, finite-difference points included).
  // Population methods never start a batch that would exceed it.
  int64_t max_evaluations = 10000;

  // Iteration budget (batches for PSO and random search, evaluations for
  // NLopt, Ipopt iterations summed over starts); 0 means no limit.
  int64_t max_iterations = 0;

  // Stop as soon as a feasible point with cost <= target_cost is found
  // (status kTargetReached). -inf disables it.
  double target_cost = -std::numeric_limits<double>::infinity();

  // Threads for batch evaluation (the run makes one ThreadPool); 1 runs
  // inline. Results do not depend on it.
  int threads = 1;

  // Called after every batch or iteration; returning true stops the run.
  ProgressCallback callback;

  // Points to start from, in search coordinates (inside the bounds): PSO puts
  // them in its initial swarm, local methods use them as their first starts.
  std::vector<Eigen::VectorXd> initial_points;

  // A point is feasible when Sum_j max(0, g_j) <= constraint_tolerance.
  // Small and positive so that solvers that land on the boundary to within
  // rounding (COBYLA, Ipopt) are not declared infeasible.
  double constraint_tolerance = 1e-8;

  // Exact early stopping: PSO and random search pass each point a threshold
  // (EvaluateOptions::thresholds) that no cost at or above it could beat,
  // and a problem that honours it cuts those evaluations short. Results
  // (best point, best cost, history) are the same either way; only the
  // records of the stopped points and the time taken differ. Methods that
  // need every cost (NLopt, Ipopt) ignore it.
  bool early_stop = true;

  // Throws std::invalid_argument naming the first invalid field, e.g.
  // "Invalid RunOptions::max_evaluations = 0: must be > 0".
  void Validate() const;
  // As Validate, and checks initial_points against the problem's dimension
  // and bounds.
  void Validate(const Problem& problem) const;
};

}  // namespace quadtune::optim
