// The evaluation job: tuned gains on held-out sampled scenarios (a seed
// other than the tuning's), with the continuous controller and in
// sampled-data mode at the configured controller rate, as mean, worst and
// CVaR of J.
#include "quadtune/jobs/evaluate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <span>
#include <variant>

#include "quadtune/config/cost_config.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/core/check.h"
#include "quadtune/core/format.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/gains.h"

namespace quadtune::jobs {
namespace {

namespace fs = std::filesystem;

bool AllFixed(const ScenarioSampling& s) {
  for (const Distribution* d : {&s.mass_factor, &s.inertia_factor, &s.disturbance_amplitude,
                                &s.disturbance_phase, &s.initial_euler_offset})
    if (d->kind != Distribution::Kind::kFixed) return false;
  return s.noise.IsIdentity();
}

// A mode's mean, worst and CVaR of J over the samples, and which diverged.
EvaluateModeReport Summarise(const AggregatedCost& a, double cvar_level) {
  EvaluateModeReport s;
  for (const CostBreakdown& m : a.members) {
    s.costs.push_back(m.J);
    s.sample_diverged.push_back(m.diverged);
    s.diverged += m.diverged ? 1 : 0;
  }
  s.worst_J = *std::max_element(s.costs.begin(), s.costs.end());
  for (double j : s.costs) s.mean_J += j / s.costs.size();
  AggregationOptions cv;
  cv.rule = Aggregation::kCvar;
  cv.cvar_level = cvar_level;
  const std::vector<double> w = AggregationShares(s.costs, cv);
  for (size_t i = 0; i < w.size(); ++i) s.cvar_J += w[i] * s.costs[i];
  return s;
}

}  // namespace

void ApplyGainsFile(const std::string& path, ControllerSpec* spec, const std::string& label) {
  const std::string where = label + " '" + path + "'";
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw config::ConfigError(where + ": is a folder, not a tune result.json");
  std::ifstream in(path);
  if (!in) throw config::ConfigError(where + ": cannot read the file");
  nlohmann::json r;
  try {
    r = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw config::ConfigError(where + ": not JSON (" + e.what() + ")");
  }
  // The shape of a tune result.json, checked field by field so that the
  // message names what is missing or mistyped.
  if (!r.is_object())
    throw config::ConfigError(where + ": expected a tune result.json (a JSON object), got " +
                              r.type_name());
  if (!r.contains("best"))
    throw config::ConfigError(where + ": no best (expected a tune result.json)");
  if (!r["best"].is_object())
    throw config::ConfigError(where + ": best: expected an object, got " + r["best"].type_name());
  if (!r["best"].contains("gains"))
    throw config::ConfigError(where + ": no best.gains (expected a tune result.json)");
  const nlohmann::json& gains = r["best"]["gains"];
  if (!gains.is_object() || gains.empty())
    throw config::ConfigError(
        where + ": best.gains: expected an object of gain names and numbers, got " +
        (gains.is_object() ? std::string("an empty object") : std::string(gains.type_name())));
  for (const auto& [name, value] : gains.items()) {
    if (!value.is_number())
      throw config::ConfigError(where + ": best.gains." + name + " = " +
                                value.dump().substr(0, 40) + ": must be a number");
    const double v = value.get<double>();
    if (!std::isfinite(v))
      throw config::ConfigError(where + ": best.gains." + name + " = " + FormatDouble(v) +
                                ": must be finite");
    try {
      SetGain(spec, name, v);
    } catch (const std::invalid_argument& e) {
      throw config::ConfigError(where + ": best.gains." + name + ": " + e.what());
    }
    // The controller's own rules on its gains (kp_z > 0, ...), here where
    // the file and the key are known: the simulation would refuse the same
    // gain later, naming neither. The config's gains passed them, so a
    // failure is this key's.
    try {
      std::visit([](const auto& s) { s.gains.Validate(); }, *spec);
    } catch (const CheckError& e) {
      throw config::ConfigError(where + ": best.gains." + name + " = " + FormatDouble(v) + ": " +
                                e.rule());
    }
  }
}

namespace {

std::string ThreadsLabel(const EvaluateOptions& args) {
  return args.names.threads + " " + std::to_string(args.threads.value_or(0));
}

}  // namespace

void ValidateEvaluateOptions(const EvaluateOptions& args) {
  if (args.samples < 1)
    throw config::ConfigError(args.names.samples + " " + std::to_string(args.samples) +
                              ": must be >= 1");
  if (!(args.cvar_level >= 0.0 && args.cvar_level < 1.0))
    throw config::ConfigError(args.names.cvar_level + ": must be in [0, 1)");
  // A negative count before the config is read; the cap, which a config may
  // raise, in ValidateEvaluate.
  if (args.threads && *args.threads < 0)
    config::ResolveThreads(ThreadsLabel(args), *args.threads, config::WorkloadLimits{});
}

void ValidateEvaluate(const config::RunConfig& rc, const EvaluateOptions& args) {
  ValidateEvaluateOptions(args);
  // The same workload caps as a config's (docs/troubleshooting.md, Limits).
  if (args.threads) config::ResolveThreads(ThreadsLabel(args), *args.threads, rc.limits);
  if (args.samples > config::kMaxScenarioSamples)
    throw config::ConfigError(args.names.samples + " " + std::to_string(args.samples) +
                              ": must be <= " + std::to_string(config::kMaxScenarioSamples) +
                              " (the cap of scenarios.samples)");
  if (!args.gains.empty()) {
    ControllerSpec spec = rc.controller;
    ApplyGainsFile(args.gains, &spec, args.names.gains);
  }
  // evaluate's second mode runs the sampled-data controller at
  // simulation.control.rate_hz whatever the config's own mode, so the
  // sampled mode's rules (a whole number of steps per sample, RK4) hold for
  // every config it evaluates: refused here, naming the key, rather than
  // inside the scenario sampler after the continuous mode has run.
  SimulationOptions sampled = rc.scenario.simulation;
  sampled.control_mode = ControlMode::kSampled;
  try {
    sampled.Validate();
  } catch (const CheckError& e) {
    // The rule on the mode is the integrator's (CVODE has no sampled loop).
    const std::string key = e.field() == "control_mode" ? "simulation.integrator = cvode"
                            : e.field() == "control_rate_hz"
                                ? "simulation.control.rate_hz = " + e.value()
                                : "simulation." + e.field() + " = " + e.value();
    throw config::ConfigError(rc.source + ": " + key + ": " + e.rule() +
                              " (evaluate also runs the sampled-data controller at "
                              "simulation.control.rate_hz = " +
                              FormatDouble(sampled.control_rate_hz) + " Hz)");
  }
}

EvaluateReport EvaluateGains(const config::RunConfig& rc_in, const EvaluateOptions& args) {
  ValidateEvaluate(rc_in, args);
  config::RunConfig rc = rc_in;
  if (!args.gains.empty()) ApplyGainsFile(args.gains, &rc.controller, args.names.gains);
  ScenarioSampling sampling = rc.sampling;
  sampling.samples = args.samples;
  // Held out: a seed the tuning did not use.
  sampling.seed = args.seed.value_or(rc.sampling.seed + 1000003);
  sampling.include_nominal = false;
  EvaluateReport out;
  if (AllFixed(sampling)) {
    // The config samples nothing: use a default robustness set, stated in the output.
    sampling.mass_factor = {Distribution::Kind::kUniform, 0.8, 1.2};
    sampling.inertia_factor = {Distribution::Kind::kUniform, 0.8, 1.2};
    sampling.disturbance_phase = {Distribution::Kind::kUniform, -M_PI, M_PI};
    sampling.initial_euler_offset = {Distribution::Kind::kUniform, -5.0 * M_PI / 180.0,
                                     5.0 * M_PI / 180.0};
    out.default_distributions = true;
  }
  // Unset: every hardware thread, as --threads 0 and tuning.threads: 0 mean.
  optim::ThreadPool pool(
      config::ResolveThreads(ThreadsLabel(args), args.threads.value_or(0), rc.limits));
  AggregationOptions mean;  // members are read individually below
  out.config_source = rc.source;
  out.gains_from = args.gains;
  out.samples = args.samples;
  out.seed = sampling.seed;
  out.cost_kind = rc.cost.kind;
  out.cvar_level = args.cvar_level;
  for (const bool sampled : {false, true}) {
    Scenario nominal = rc.scenario;
    if (sampled) nominal.simulation.control_mode = ControlMode::kSampled;
    const CostEvaluator evaluator = CostEvaluator::FromSampling(nominal, sampling, rc.cost, mean);
    AggregatedCost a;
    evaluator.Evaluate(std::span<const ControllerSpec>(&rc.controller, 1),
                       std::span<AggregatedCost>(&a, 1), &pool);
    EvaluateModeReport m = Summarise(a, args.cvar_level);
    m.mode = sampled ? "sampled" : "continuous";
    m.control_rate_hz = nominal.simulation.control_rate_hz;
    out.modes.push_back(std::move(m));
  }
  return out;
}

nlohmann::ordered_json EvaluateJson(const EvaluateReport& report) {
  nlohmann::ordered_json j;
  j["config"] = report.config_source;
  j["gains_from"] = report.gains_from;
  j["samples"] = report.samples;
  j["seed"] = report.seed;
  j["cost_kind"] = ToString(report.cost_kind);
  j["default_distributions"] = report.default_distributions;
  j["cvar_level"] = report.cvar_level;
  for (const EvaluateModeReport& m : report.modes) {
    nlohmann::ordered_json mode = {{"mean_J", m.mean_J},
                                   {"worst_J", m.worst_J},
                                   {"cvar_J", m.cvar_J},
                                   {"diverged", m.diverged}};
    if (m.mode == "sampled") mode["control_rate_hz"] = m.control_rate_hz;
    j[m.mode] = mode;
  }
  return j;
}

}  // namespace quadtune::jobs
