#include "cli/commands/reference_tuning.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "optim/minimize.h"
#include "optim/transform.h"
#include "problems/tuning_problem.h"

namespace quadtune::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Forwards everything to `inner` and adds up the time spent evaluating.
class TimedProblem : public optim::ForwardingProblem {
 public:
  explicit TimedProblem(const optim::Problem& inner) : ForwardingProblem(inner) {}
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override {
    const auto start = Clock::now();
    inner_.EvaluateBatch(xs, out, options);
    seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  }
  double seconds() const { return seconds_; }

 private:
  mutable double seconds_ = 0.0;
};

}  // namespace

ReferenceTuningFigures RunReferenceTuning(const config::RunConfig& rc, int lanes) {
  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
  evaluator.set_lanes(lanes);
  const TuningProblem problem(evaluator, rc.controller, rc.tuning.gains);
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : rc.tuning.gains)
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  const TimedProblem timed(search);
  optim::OptimizerOptions options = rc.tuning.optimizer;
  if (options.threads == 0)
    options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.initial_points = {search.transform().ToSearch(problem.InitialPoint())};
  const optim::Result result = optim::Minimize(timed, options);
  ReferenceTuningFigures f;
  f.wall_s = result.wall_time_seconds;
  f.evaluation_s = timed.seconds();
  f.best_J = result.best_cost;
  f.evaluations = result.evaluations;
  f.threads = options.threads;
  return f;
}

}  // namespace quadtune::cli
