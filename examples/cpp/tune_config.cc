// Tunes a run config's gains as `quadtune tune` does, from a program of
// one's own, through the tuning job: the config loader gives the scenario,
// controller, cost and the tuning: section; jobs::RunTuning sets the tuning
// up (jobs/tuning_setup.h), runs the config's optimiser and reports the
// optimum with its constraints, hover modes and robustness.
//
//   tune_config CONFIG [KEY=VALUE ...]
//
// KEY=VALUE are the overrides of `quadtune tune --set`, e.g.
//   tune_config configs/roac_setpoint.yaml simulation.horizon=3 tuning.max_evaluations=60
#include <quadtune/config/run_config.h>
#include <quadtune/jobs/tune.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace qt = quadtune;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CONFIG [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  try {
    const std::vector<std::string> overrides(argv + 2, argv + argc);
    const qt::config::RunConfig rc = qt::config::LoadRunConfig(argv[1], overrides);
    qt::jobs::TuneOptions options;
    // A line per generation; `quadtune tune` draws a progress bar here.
    options.on_progress = [](int64_t evaluations, double best) {
      std::fprintf(stderr, "  %lld evaluations, best J %.6g\n", static_cast<long long>(evaluations),
                   best);
    };
    const qt::jobs::TuneReport report = qt::jobs::RunTuning(rc, options);
    const qt::optim::Result& result = report.result;

    std::printf("%s: %zu gains, seed %llu, %lld evaluations on %d threads\n", rc.source.c_str(),
                report.gains.size(), static_cast<unsigned long long>(result.seed),
                static_cast<long long>(result.evaluations), report.threads);
    std::printf("status: %s (%s)\n", qt::optim::ToString(result.status).c_str(),
                result.message.c_str());
    for (const qt::jobs::TunedGainReport& g : report.gains)
      std::printf("  %-12s %.6g%s\n", g.gain.name.c_str(), g.best,
                  g.at_bound.empty() ? "" : ("  (at its " + g.at_bound + " bound)").c_str());
    const char* terms[] = {"SIVCL", "SST", "SLRS"};
    for (size_t i = 0; i < 3 && i < result.best_components.size(); ++i)
      std::printf("  %-12s %.6g\n", terms[i], result.best_components[i]);
    for (const qt::jobs::ConstraintReport& c : report.constraints)
      std::printf("  %-12s %.6g (limit %.6g, margin %.6g)\n", c.name.c_str(), c.value, c.limit,
                  c.margin);
    std::printf("hover: slowest mode damping %.3g\n", report.hover_modes.slowest_damping);
    // Full precision: these are the numbers `quadtune tune` reports.
    std::printf("initial J = %.17g\n", report.initial_cost);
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
