// The one way a config becomes a tuning: the cost evaluator over the
// config's scenario set, the TuningProblem over its gains, the search in
// the optimiser's coordinates (log10 for log-scaled gains), the start point
// and the optimiser's options, resolved and validated once. Every caller
// that tunes (jobs/tune.h, the benchmarks, the Python module, a C++ user)
// builds one, so that all of them tune the same problem.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "quadtune/config/run_config.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::jobs {

struct TuningSetupOptions {
  // SIMD lanes per batch of simulations; unset: the widest the build
  // supports (CostEvaluator). Results do not depend on it.
  std::optional<int> lanes;
  // How an unsupported width is named in its message ("--lanes" for the
  // CLI's flag): "LABEL N: this build supports 1, 2, 4, 8".
  std::string lanes_label = "lanes";
  // Wraps the TuningProblem before the search transform sees it (the
  // benchmarks' recorders); null: none. It must forward to the problem it
  // is given, and live as long as the setup.
  std::function<const optim::Problem&(const TuningProblem&)> wrap;
};

class TuningSetup {
 public:
  // Throws config::ConfigError, naming rc.source, for a config that cannot
  // be tuned: no tuning: section, options the problem refuses (a budget
  // below one generation, a start outside the box, MLSL with constraints,
  // ...), ROAC's projection bounds missing a sampled plant, an unsupported
  // lane width ("lanes N: this build supports ...").
  explicit TuningSetup(const config::RunConfig& rc, TuningSetupOptions options = {});
  TuningSetup(const TuningSetup&) = delete;
  TuningSetup& operator=(const TuningSetup&) = delete;

  // The config as tuned: tuning.cost_kind resolved for the optimiser
  // (config::ResolveCostKind), so config().cost is the cost minimised.
  const config::RunConfig& config() const { return rc_; }
  const CostEvaluator& evaluator() const { return *evaluator_; }
  const TuningProblem& problem() const { return *problem_; }
  // The problem in the optimiser's coordinates.
  const optim::TransformedProblem& search() const { return *search_; }
  // The start, in natural gains (TuningProblem::InitialPoint).
  const Eigen::VectorXd& start() const { return start_; }
  // rc.tuning.optimizer with threads resolved (0: every hardware thread,
  // capped by limits.max_threads) and initial_points = {the start in search
  // coordinates}; validated against search().
  const optim::OptimizerOptions& options() const { return options_; }

 private:
  config::RunConfig rc_;
  std::unique_ptr<CostEvaluator> evaluator_;
  std::unique_ptr<TuningProblem> problem_;
  std::unique_ptr<optim::TransformedProblem> search_;
  Eigen::VectorXd start_;
  optim::OptimizerOptions options_;
};

}  // namespace quadtune::jobs
