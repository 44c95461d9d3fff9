// quadtune evaluate CONFIG --gains result.json: tuned gains on held-out
// sampled scenarios (a seed other than the tuning's), with the continuous
// controller and in sampled-data mode at the configured controller rate, as
// mean, worst and CVaR of J.
#include "cli/commands/evaluate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/io/numbers.h"
#include "cli/io/output.h"
#include "config/cost_config.h"
#include "config/run_config.h"
#include "problems/cost_evaluator.h"
#include "problems/gains.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

bool AllFixed(const ScenarioSampling& s) {
  for (const Distribution* d : {&s.mass_factor, &s.inertia_factor, &s.disturbance_amplitude,
                                &s.disturbance_phase, &s.initial_euler_offset})
    if (d->kind != Distribution::Kind::kFixed) return false;
  return s.noise.IsIdentity();
}

struct Summary {
  double mean = 0.0, worst = 0.0, cvar = 0.0;
  int diverged = 0;
  std::vector<double> costs;
};

Summary Summarise(const AggregatedCost& a, double cvar_level) {
  Summary s;
  for (const CostBreakdown& m : a.members) {
    s.costs.push_back(m.J);
    s.diverged += m.diverged ? 1 : 0;
  }
  s.worst = *std::max_element(s.costs.begin(), s.costs.end());
  for (double j : s.costs) s.mean += j / s.costs.size();
  AggregationOptions cv;
  cv.rule = Aggregation::kCvar;
  cv.cvar_level = cvar_level;
  const std::vector<double> w = AggregationShares(s.costs, cv);
  for (size_t i = 0; i < w.size(); ++i) s.cvar += w[i] * s.costs[i];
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
  }
}

EvaluateOutcome EvaluateGains(const config::RunConfig& rc_in, const EvaluateArgs& args) {
  config::RunConfig rc = rc_in;
  if (!args.gains.empty()) ApplyGainsFile(args.gains, &rc.controller);
  ScenarioSampling sampling = rc.sampling;
  sampling.samples = args.samples;
  // Held out: a seed the tuning did not use.
  sampling.seed = args.seed.value_or(rc.sampling.seed + 1000003);
  sampling.include_nominal = false;
  EvaluateOutcome out;
  if (AllFixed(sampling)) {
    // The config samples nothing: use a default robustness set, stated in the output.
    sampling.mass_factor = {Distribution::Kind::kUniform, 0.8, 1.2};
    sampling.inertia_factor = {Distribution::Kind::kUniform, 0.8, 1.2};
    sampling.disturbance_phase = {Distribution::Kind::kUniform, -M_PI, M_PI};
    sampling.initial_euler_offset = {Distribution::Kind::kUniform, -5.0 * M_PI / 180.0,
                                     5.0 * M_PI / 180.0};
    out.default_distributions = true;
  }
  const int threads =
      args.threads.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  optim::ThreadPool pool(threads);
  AggregationOptions mean;  // members are read individually below
  nlohmann::ordered_json j;
  j["config"] = rc.source;
  j["gains_from"] = args.gains;
  j["samples"] = args.samples;
  j["seed"] = sampling.seed;
  j["cost_kind"] = ToString(rc.cost.kind);
  j["default_distributions"] = out.default_distributions;
  j["cvar_level"] = args.cvar_level;
  std::ostringstream csv;
  csv << "mode,sample,J,diverged\n";
  for (const bool sampled : {false, true}) {
    Scenario nominal = rc.scenario;
    if (sampled) nominal.simulation.control_mode = ControlMode::kSampled;
    const CostEvaluator evaluator = CostEvaluator::FromSampling(nominal, sampling, rc.cost, mean);
    AggregatedCost a;
    evaluator.Evaluate(std::span<const ControllerSpec>(&rc.controller, 1),
                       std::span<AggregatedCost>(&a, 1), &pool);
    const Summary s = Summarise(a, args.cvar_level);
    const std::string mode = sampled ? "sampled" : "continuous";
    nlohmann::ordered_json m = {
        {"mean_J", s.mean}, {"worst_J", s.worst}, {"cvar_J", s.cvar}, {"diverged", s.diverged}};
    if (sampled) m["control_rate_hz"] = nominal.simulation.control_rate_hz;
    j[mode] = m;
    for (size_t i = 0; i < s.costs.size(); ++i)
      csv << mode << "," << i + 1 << "," << FormatDouble(s.costs[i]) << ","
          << (a.members[i].diverged ? "true" : "false") << "\n";
  }
  out.json = j;
  out.csv = csv.str();
  return out;
}

int RunEvaluate(const EvaluateArgs& args) {
  if (args.samples < 1)
    throw config::ConfigError("--samples " + std::to_string(args.samples) + ": must be >= 1");
  if (!(args.cvar_level >= 0.0 && args.cvar_level < 1.0))
    throw config::ConfigError("--cvar-level: must be in [0, 1)");
  if (args.threads && *args.threads < 1)
    throw config::ConfigError("--threads " + std::to_string(*args.threads) + ": must be >= 1");
  const config::RunConfig rc = config::LoadRunConfig(args.config, args.overrides);
  // The same workload caps as a config's (docs/troubleshooting.md, Limits).
  if (args.threads && *args.threads > rc.limits.max_threads)
    throw config::ConfigError("--threads " + std::to_string(*args.threads) + ": " +
                              config::RaiseLimitHint("max_threads", rc.limits.max_threads));
  if (args.samples > config::kMaxScenarioSamples)
    throw config::ConfigError("--samples " + std::to_string(args.samples) +
                              ": must be <= " + std::to_string(config::kMaxScenarioSamples) +
                              " (the cap of scenarios.samples)");
  // Every refusal before the folder exists: the gains file (read again by
  // EvaluateGains, cheaply), and --out itself before the work.
  if (!args.gains.empty()) {
    ControllerSpec spec = rc.controller;
    ApplyGainsFile(args.gains, &spec);
  }
  CheckOutputDir(ResolveOutputDir(args.out, "evaluate"), args.force);
  const EvaluateOutcome out = EvaluateGains(rc, args);
  const fs::path dir = PrepareOutputDir(args.out, args.force, "evaluate");
  WriteFileAtomic(dir / "evaluate.json", out.json.dump(2) + "\n");
  WriteFileAtomic(dir / "evaluate.csv", out.csv);
  const auto& j = out.json;
  std::cout << "evaluated " << (args.gains.empty() ? "the config's gains" : args.gains) << " on "
            << args.samples << " held-out scenarios (seed " << j["seed"]
            << (out.default_distributions ? ", default distributions" : "") << ")\n";
  for (const char* mode : {"continuous", "sampled"}) {
    std::cout << "  " << mode << ": mean J " << Significant(j[mode]["mean_J"].get<double>())
              << ", worst " << Significant(j[mode]["worst_J"].get<double>()) << ", CVaR("
              << args.cvar_level << ") " << Significant(j[mode]["cvar_J"].get<double>())
              << ", diverged " << j[mode]["diverged"] << "\n";
  }
  std::cout << "results in " << dir.string() << "/\n";
  return 0;
}

}  // namespace quadtune::cli
