#include "quadtune/jobs/tuning_setup.h"

#include <stdexcept>
#include <string>
#include <variant>

#include "quadtune/config/cost_references.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/roac_spec.h"

namespace quadtune::jobs {

TuningSetup::TuningSetup(const config::RunConfig& rc, TuningSetupOptions setup) : rc_(rc) {
  const std::string& src = rc_.source;
  if (!rc_.tuning.present || rc_.tuning.gains.empty())
    throw config::ConfigError(src + ": no tuning: section with gains to tune");
  options_ = rc_.tuning.optimizer;
  try {
    options_.threads = optim::ResolveThreadCount(options_.threads, rc_.limits.max_threads);
    // The budget rules that depend on the dimension (a swarm larger than
    // the budget, Ipopt's starts * (2 n + 1), NLopt's starts), before any
    // simulation.
    options_.Validate(static_cast<int>(rc_.tuning.gains.size()));
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(src + ": tuning: " + e.what());
  }
  config::SetCostKind(&rc_, config::ResolveCostKind(rc_.tuning.cost_kind, options_.optimizer));
  try {
    evaluator_ = std::make_unique<CostEvaluator>(
        CostEvaluator::FromSampling(rc_.scenario, rc_.sampling, rc_.cost, rc_.aggregation));
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(src + ": " + e.what());
  }
  if (setup.lanes) {
    try {
      evaluator_->set_lanes(*setup.lanes);  // default: the widest SIMD register
    } catch (const std::invalid_argument& e) {
      // The evaluator's rule, in the caller's words: "Invalid lanes = N: why".
      const std::string what = e.what();
      const size_t colon = what.find(": ");
      throw config::ConfigError(setup.lanes_label + " " + std::to_string(*setup.lanes) + ": " +
                                (colon == std::string::npos ? what : what.substr(colon + 2)));
    }
  }
  try {
    // What the optimisers and the simulations check only once they start,
    // which is after a command has made its output folder.
    if (const auto* roac = std::get_if<RoacSpec>(&rc_.controller))
      for (const Scenario& s : evaluator_->scenarios()) CheckRoacBoundsContainTruth(s, *roac);
    problem_ = std::make_unique<TuningProblem>(*evaluator_, rc_.controller, rc_.tuning.gains,
                                               rc_.tuning.requirements, rc_.tuning.robust);
    const optim::Problem& searched = setup.wrap ? setup.wrap(*problem_) : *problem_;
    search_ = std::make_unique<optim::TransformedProblem>(searched, problem_->SearchScales());
    start_ = problem_->InitialPoint();
    options_.initial_points = {search_->transform().ToSearch(start_)};
    options_.Validate(*search_);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(src + ": " + e.what());
  }
}

}  // namespace quadtune::jobs
