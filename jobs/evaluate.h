// The evaluation job: tuned gains on held-out scenarios (a seed the tuning
// did not use), with the continuous controller and in sampled-data mode at
// simulation.control.rate_hz, as mean, worst and CVaR of J. The CLI's
// `evaluate` and the Python module's evaluate() call EvaluateGains.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"

namespace quadtune::jobs {

struct EvaluateOptions {
  std::string gains;             // a tune result.json (empty: the config's own gains)
  int samples = 20;              // held-out scenarios
  std::optional<uint64_t> seed;  // default: the config's scenarios.seed + 1000003 (held out)
  double cvar_level = 0.8;
  // Relative gain error of every held-out sample: sample k flies the gains
  // g_i (1 + u_ki) instead of g_i, u_ki uniform in [-T, T], drawn from the
  // held-out seed (0: the gains as given). The gains perturbed are
  // `perturbed_gains` when given (Python's gains dict), else the gains
  // file's best.gains, else the config's tuning.gains; the draws go by gain
  // name in sorted order, so the same gains draw the same errors however
  // they were named.
  double gain_tolerance = 0.0;
  std::vector<std::string> perturbed_gains;
  std::optional<int> threads;  // unset or 0: every hardware thread (capped by limits.max_threads)
  // How each option is named in messages ("--samples" for the CLI's flag,
  // "evaluate(samples=)" for Python's argument).
  struct Names {
    std::string samples = "samples", cvar_level = "cvar_level", threads = "threads",
                gains = "gains", gain_tolerance = "gain_tolerance";
  };
  Names names;
};

// One control mode's costs on the held-out scenarios.
struct EvaluateModeReport {
  std::string mode;  // "continuous" or "sampled"
  double mean_J = 0.0, worst_J = 0.0, cvar_J = 0.0;
  int diverged = 0;
  double control_rate_hz = 0.0;  // the sampled mode's controller rate
  std::vector<double> costs;     // J per sample, in sample order
  std::vector<bool> sample_diverged;
};

// What an evaluation measured, typed: the CLI writes it as evaluate.json
// (EvaluateJson) and evaluate.csv; the Python module returns EvaluateJson.
struct EvaluateReport {
  std::string config_source;
  std::string gains_from;  // the --gains file ("" for the config's own gains)
  int samples = 0;
  uint64_t seed = 0;
  CostKind cost_kind = CostKind::kThesis;
  bool default_distributions = false;
  // The held-out set in words: each sampled quantity and its distribution
  // ("mass_factor", "uniform [0.8, 1.2]"), then what the factors multiply.
  std::vector<std::pair<std::string, std::string>> held_out;
  std::string factors_multiply;  // "the scenario's plant: mass 0.8125 kg, ..."
  double gain_tolerance = 0.0;
  std::vector<std::string> perturbed_gains;  // the gains gain_tolerance perturbs
  double cvar_level = 0.8;
  std::vector<EvaluateModeReport> modes;  // continuous, then sampled
};

// Sets the best.gains of a tune result.json at `path` on `spec`. Throws
// ConfigError "LABEL 'PATH': FIELD ..." naming the missing or mistyped field.
// `names`, when given, receives the gain names set, in the file's order.
void ApplyGainsFile(const std::string& path, ControllerSpec* spec,
                    const std::string& label = "--gains",
                    std::vector<std::string>* names = nullptr);

// The checks of `options` that need no config (samples, cvar_level, a
// negative thread count), made before one is read. Throws ConfigError.
void ValidateEvaluateOptions(const EvaluateOptions& options);

// The checks of `options` against rc made before any work (those above,
// the thread and sample caps, the gains file, the sampled mode's rules).
// Throws ConfigError.
void ValidateEvaluate(const config::RunConfig& rc, const EvaluateOptions& options);

// When the config's scenarios: section samples nothing, a default set is
// used: mass and inertia x U(0.8, 1.2), disturbance phase U(-pi, pi),
// initial angles +- U(5 deg); the output says so. Validates first.
EvaluateReport EvaluateGains(const config::RunConfig& rc, const EvaluateOptions& options);
// evaluate.json: config, gains_from, samples, seed, cost_kind,
// default_distributions, held_out ({quantity: distribution, ...,
// factors_multiply}), gain_tolerance (with perturbed_gains when > 0),
// cvar_level, then per mode {mean_J, worst_J, cvar_J,
// diverged} (the sampled mode adds control_rate_hz).
nlohmann::ordered_json EvaluateJson(const EvaluateReport& report);

}  // namespace quadtune::jobs
