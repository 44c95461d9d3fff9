#include "quadtune/optim/random_search.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "quadtune/core/check.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/random.h"
#include "quadtune/optim/run_tracker.h"

namespace quadtune::optim {

void RandomSearchOptions::Validate() const {
  CheckGt("RandomSearchOptions", "batch_size", batch_size, 0);
}

Result MinimizeRandomSearch(const Problem& problem, const RunOptions& run,
                            const RandomSearchOptions& options, const std::string& optimizer_name) {
  run.Validate(problem);
  options.Validate();
  const Eigen::VectorXd lower = problem.LowerBounds();
  const Eigen::VectorXd upper = problem.UpperBounds();
  ThreadPool pool(run.threads);
  EvaluateOptions evaluate_options;
  evaluate_options.skip_cost_when_infeasible = problem.NumConstraints() > 0;
  evaluate_options.constraint_tolerance = run.constraint_tolerance;
  evaluate_options.pool = &pool;
  RunTracker tracker(problem, run, optimizer_name);
  std::mt19937_64 rng(*run.seed);

  size_t next_initial = 0;
  std::vector<Eigen::VectorXd> xs;
  std::vector<Evaluation> out;
  std::vector<double> thresholds;
  std::optional<Status> stop;
  while (!stop) {
    const int64_t size = std::min<int64_t>(options.batch_size, tracker.RemainingEvaluations());
    xs.resize(size);
    out.assign(size, Evaluation{});
    for (int64_t i = 0; i < size; ++i) {
      xs[i] = next_initial < run.initial_points.size() ? run.initial_points[next_initial++]
                                                       : UniformInBox(rng, lower, upper);
    }
    // Early stopping: no point costing >= the best feasible cost so far can
    // become the best (DebBetter is strict), so that cost is every point's
    // threshold.
    const double best = tracker.BestFeasibleCost();
    thresholds.assign(run.early_stop && best < INFINITY ? size : 0, best);
    evaluate_options.thresholds = thresholds;
    problem.EvaluateBatch(xs, out, evaluate_options);
    for (int64_t i = 0; i < size; ++i) tracker.Record(xs[i], out[i]);
    // A cut last batch is fine here, so only an empty budget stops us.
    stop = tracker.EndIteration(1);
  }
  return tracker.Finish(*stop, StopMessage(*stop, tracker));
}

}  // namespace quadtune::optim
