// Tunes a run config's gains with PSO, as `quadtune tune` does, from a
// program of one's own: the config loader gives the scenario, controller,
// cost and the tuning: section; problems/ turns them into an optim::Problem;
// optim::Minimize runs the swarm.
//
//   tune_config CONFIG [KEY=VALUE ...]
//
// KEY=VALUE are the overrides of `quadtune tune --set`, e.g.
//   tune_config configs/roac_setpoint.yaml simulation.horizon=3 tuning.max_evaluations=60
#include <quadtune/config/run_config.h>
#include <quadtune/config/tuning_config.h>
#include <quadtune/optim/minimize.h>
#include <quadtune/optim/parallel_for.h>
#include <quadtune/optim/transform.h>
#include <quadtune/problems/cost_evaluator.h>
#include <quadtune/problems/tuning_problem.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace qt = quadtune;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CONFIG [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  try {
    const std::vector<std::string> overrides(argv + 2, argv + argc);
    qt::config::RunConfig rc = qt::config::LoadRunConfig(argv[1], overrides);
    if (!rc.tuning.present || rc.tuning.gains.empty())
      throw qt::config::ConfigError(rc.source + ": no tuning: section with gains to tune");
    qt::optim::OptimizerOptions options = rc.tuning.optimizer;
    options.optimizer = "pso";
    // The config's 0 is "every hardware thread" (up to limits.max_threads).
    options.threads = qt::optim::ResolveThreadCount(options.threads, rc.limits.max_threads);
    // tuning.cost_kind "auto" means the thesis cost for PSO.
    qt::config::SetCostKind(&rc,
                            qt::config::ResolveCostKind(rc.tuning.cost_kind, options.optimizer));

    // The scenario set (the nominal one plus any sampled variants) and its
    // cost; the problem: the config's controller with the tuned gains free.
    const qt::CostEvaluator evaluator =
        qt::CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
    const qt::TuningProblem problem(evaluator, rc.controller, rc.tuning.gains,
                                    rc.tuning.requirements);
    // Gains marked `scale: log` are searched on log10.
    std::vector<qt::optim::Scale> scales;
    for (const qt::TunedGain& g : rc.tuning.gains)
      scales.push_back(g.log_scale ? qt::optim::Scale::kLog10 : qt::optim::Scale::kLinear);
    const qt::optim::TransformedProblem search(problem, scales);

    // The config's gains join the initial swarm, so the best J can only
    // improve on theirs.
    const Eigen::VectorXd start = search.transform().ToSearch(problem.InitialPoint());
    options.initial_points = {start};
    const qt::optim::Evaluation initial = search.Evaluate(start);

    const qt::optim::Result result = qt::optim::Minimize(search, options);
    const Eigen::VectorXd best = search.transform().ToNatural(result.best_x);

    std::printf("%s: %d gains, seed %llu, %lld evaluations on %d threads\n", rc.source.c_str(),
                problem.Dimension(), static_cast<unsigned long long>(result.seed),
                static_cast<long long>(result.evaluations), options.threads);
    std::printf("status: %s (%s)\n", qt::optim::ToString(result.status).c_str(),
                result.message.c_str());
    for (int i = 0; i < problem.Dimension(); ++i)
      std::printf("  %-12s %.6g\n", problem.gains()[i].name.c_str(), best[i]);
    const std::vector<std::string> terms = problem.ComponentNames();
    for (size_t i = 0; i < terms.size() && i < result.best_components.size(); ++i)
      std::printf("  %-12s %.6g\n", terms[i].c_str(), result.best_components[i]);
    // Full precision: these are the numbers `quadtune tune` would report.
    std::printf("initial J = %.17g\n", initial.cost);
    std::printf("best J = %.17g\n", result.best_cost);
    return result.feasible && std::isfinite(result.best_cost) ? 0 : 1;
  } catch (const qt::config::ConfigError& e) {
    std::fprintf(stderr, "tune_config: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tune_config: %s\n", e.what());
    return 1;
  }
}
