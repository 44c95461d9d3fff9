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
#include <random>
#include <span>
#include <variant>

#include "quadtune/config/cost_config.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/core/check.h"
#include "quadtune/core/format.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/random.h"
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

std::string Describe(const Distribution& d, double scale, const std::string& unit) {
  const auto n = [&](double v) { return FormatDouble(v * scale); };
  switch (d.kind) {
    case Distribution::Kind::kFixed: return "fixed " + n(d.a) + unit;
    case Distribution::Kind::kUniform: return "uniform [" + n(d.a) + ", " + n(d.b) + "]" + unit;
    case Distribution::Kind::kNormal:
      return "normal (mean " + n(d.a) + ", std " + n(d.b) + ")" + unit;
  }
  return "?";
}

// The sampled quantities (not the fixed ones that change nothing), in the
// config's names.
std::vector<std::pair<std::string, std::string>> DescribeSampling(const ScenarioSampling& s) {
  std::vector<std::pair<std::string, std::string>> out;
  const double deg = 180.0 / M_PI;
  const auto add = [&](const std::string& name, const Distribution& d, double neutral, double scale,
                       const std::string& unit) {
    if (d.kind == Distribution::Kind::kFixed && d.a == neutral) return;
    out.emplace_back(name, Describe(d, scale, unit));
  };
  add("mass_factor", s.mass_factor, 1.0, 1.0, "");
  add("inertia_factor", s.inertia_factor, 1.0, 1.0, "");
  add("disturbance_amplitude", s.disturbance_amplitude, 1.0, 1.0, "");
  add("disturbance_phase_deg", s.disturbance_phase, 0.0, deg, " deg");
  add("initial_euler_offset_deg", s.initial_euler_offset, 0.0, deg, " deg, each axis");
  if (!s.noise.IsIdentity()) out.emplace_back("noise", "the config's scenarios.noise");
  return out;
}

// What the sampled factors multiply: the scenario's own plant (its
// plant.mass_factor and inertia_factor already applied), not the nominal
// vehicle the controller models.
std::string DescribePlant(const Scenario& s) {
  return "the scenario's plant, not the nominal vehicle: mass " + FormatDouble(s.plant.mass) +
         " kg (" + FormatDouble(s.plant.mass / s.model.mass) + " x vehicle.mass), Ixx " +
         FormatDouble(s.plant.Ixx) + " kg m^2 (" + FormatDouble(s.plant.Ixx / s.model.Ixx) +
         " x vehicle.Ixx)";
}

// samples copies of `base` with each named gain times (1 + u), u uniform
// in [-tolerance, tolerance], drawn in (sample, gain) order from a stream
// of its own (the scenarios' seed, mixed, so that the scenarios drawn are
// the same with and without the gain error).
std::vector<ControllerSpec> PerturbedSpecs(const ControllerSpec& base,
                                           const std::vector<std::string>& names, double tolerance,
                                           uint64_t seed, int samples) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::vector<ControllerSpec> specs;
  for (int k = 0; k < samples; ++k) {
    ControllerSpec spec = base;
    for (const std::string& name : names) {
      const double u = optim::Uniform01(rng);
      SetGain(&spec, name, GetGain(base, name) * (1.0 + tolerance * (2.0 * u - 1.0)));
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

// specs[k] on scenarios[k], one run each, as members of one record (shares
// unset: the summary reads the members).
AggregatedCost EvaluatePairs(std::vector<Scenario> scenarios,
                             const std::vector<ControllerSpec>& specs, const CostOptions& cost,
                             optim::ThreadPool* pool) {
  AggregatedCost a;
  a.members.resize(scenarios.size());
  optim::ParallelFor(pool, static_cast<int64_t>(scenarios.size()), [&](int64_t k) {
    const CostEvaluator one({scenarios[static_cast<size_t>(k)]}, cost, AggregationOptions{});
    a.members[static_cast<size_t>(k)] = one.Evaluate(specs[static_cast<size_t>(k)]).members[0];
  });
  for (const CostBreakdown& m : a.members) a.any_diverged = a.any_diverged || m.diverged;
  return a;
}

}  // namespace

void ApplyGainsFile(const std::string& path, ControllerSpec* spec, const std::string& label,
                    std::vector<std::string>* names) {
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
    if (names != nullptr) names->push_back(name);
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
  if (!(args.gain_tolerance >= 0.0 && args.gain_tolerance < 0.5))
    throw config::ConfigError(args.names.gain_tolerance + " " + FormatDouble(args.gain_tolerance) +
                              ": must be in [0, 0.5) (a relative error of each gain)");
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
  } else if (args.gain_tolerance > 0.0 && rc.tuning.gains.empty() && args.perturbed_gains.empty()) {
    throw config::ConfigError(args.names.gain_tolerance + " " + FormatDouble(args.gain_tolerance) +
                              ": no gains to perturb: give a tune result.json (" +
                              args.names.gains + ") or a config with tuning.gains");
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
  std::vector<std::string> file_gains;  // the gains file's names, for the gain error
  if (!args.gains.empty())
    ApplyGainsFile(args.gains, &rc.controller, args.names.gains, &file_gains);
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
  out.held_out = DescribeSampling(sampling);
  out.factors_multiply = DescribePlant(rc.scenario);
  out.gain_tolerance = args.gain_tolerance;
  std::vector<std::string> gain_names = args.perturbed_gains;
  if (!gain_names.empty()) {
    for (const std::string& name : gain_names) GetGain(rc.controller, name);  // a known name
  } else if (!args.gains.empty()) {
    gain_names = file_gains;
  } else {
    for (const TunedGain& g : rc.tuning.gains) gain_names.push_back(g.name);
  }
  std::sort(gain_names.begin(), gain_names.end());
  gain_names.erase(std::unique(gain_names.begin(), gain_names.end()), gain_names.end());
  if (args.gain_tolerance > 0.0) out.perturbed_gains = gain_names;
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
    AggregatedCost a;
    if (args.gain_tolerance == 0.0) {
      const CostEvaluator evaluator = CostEvaluator::FromSampling(nominal, sampling, rc.cost, mean);
      evaluator.Evaluate(std::span<const ControllerSpec>(&rc.controller, 1),
                         std::span<AggregatedCost>(&a, 1), &pool);
    } else {
      a = EvaluatePairs(SampleScenarios(nominal, sampling),
                        PerturbedSpecs(rc.controller, gain_names, args.gain_tolerance,
                                       sampling.seed, args.samples),
                        rc.cost, &pool);
    }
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
  nlohmann::ordered_json held_out = nlohmann::ordered_json::object();
  for (const auto& [name, distribution] : report.held_out) held_out[name] = distribution;
  held_out["factors_multiply"] = report.factors_multiply;
  j["held_out"] = held_out;
  j["gain_tolerance"] = report.gain_tolerance;
  if (report.gain_tolerance > 0.0) j["perturbed_gains"] = report.perturbed_gains;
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
