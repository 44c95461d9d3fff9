#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>

#include "cli/commands.h"
#include "cli/compare.h"
#include "cli/evaluate.h"
#include "cli/interrupt.h"
#include "cli/output.h"
#include "cli/run_config.h"
#include "problems/gains.h"
#include "problems/simulate_scenario.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Short(double v, int precision = 6) {
  if (!std::isfinite(v)) return "n/a";  // as sweep's table.md; empty in the CSV, null in JSON
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string CsvNumber(double v) { return std::isfinite(v) ? FormatDouble(v) : ""; }

std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

struct Run {
  std::string optimizer;
  uint64_t seed = 0;
  double best = NAN;
  double wall = 0.0;
  double margin = NAN;  // smallest constraint margin (NaN without constraints)
  bool feasible = false;
  std::vector<std::pair<long, double>> history;  // (evaluations, best J)
};

// `prepare` makes the output folder; it is called once every run's config has
// been loaded and checked, so that a refusal leaves nothing behind.
using PrepareDir = std::function<fs::path()>;

int CompareOptimizers(ConfigMap& m, const std::string& source, const CompareArgs& args,
                      const PrepareDir& prepare) {
  const std::string base = (fs::path(source).parent_path() / m.String("base", "")).string();
  if (!fs::exists(base)) m.Fail("base", "names a file that does not exist: " + base);
  std::vector<std::string> optimizers;
  if (const ConfigValue* v = m.Raw("optimizers"); v != nullptr && v->kind == ConfigValue::Kind::kSequence) {
    for (const ConfigValue& o : v->sequence) optimizers.push_back(o.scalar);
  }
  if (optimizers.empty()) m.Fail("optimizers", "must list at least one optimiser");
  std::vector<double> seeds = m.Numbers("seeds", {1, 2, 3, 4, 5}, 0, Range::NonNegative());
  const long budget = m.Integer("max_evaluations", 600, 1);
  const std::string cost_kind = m.Choice("cost_kind", "thesis", {"thesis", "itae"});
  const double target_relative = m.Number("target_relative", 0.01, Range::NonNegative());
  std::vector<std::string> set;
  if (const ConfigValue* v = m.Raw("set"); v != nullptr) {
    for (const ConfigValue& o : v->sequence) set.push_back(o.scalar);
  }
  set.insert(set.end(), args.overrides.begin(), args.overrides.end());
  m.Finish();

  // Every run's config, loaded and checked before anything runs or is written.
  TuneArgs targs;
  targs.quiet = args.quiet;
  targs.lanes = args.lanes;
  std::vector<RunConfig> configs;
  for (const std::string& optimizer : optimizers) {
    for (double seed : seeds) {
      std::vector<std::string> o = set;
      o.push_back("tuning.optimizer=" + optimizer);
      o.push_back("tuning.seed=" + std::to_string(static_cast<long>(seed)));
      o.push_back("tuning.max_evaluations=" + std::to_string(budget));
      o.push_back("tuning.cost_kind=" + cost_kind);
      if (args.threads) o.push_back("tuning.threads=" + std::to_string(*args.threads));
      configs.push_back(LoadRunConfig(base, o));
      ValidateTuning(configs.back(), targs);
    }
  }
  const fs::path dir = prepare();

  std::vector<Run> runs;
  size_t next_config = 0;
  for (const std::string& optimizer : optimizers) {
    for (double seed : seeds) {
      if (InterruptRequested()) break;
      const RunConfig& rc = configs[next_config++];
      if (!args.quiet) std::cerr << "compare: " << optimizer << " seed " << seed << "\n";
      const TuneOutcome out = RunTuning(rc, targs);
      const fs::path run_dir = dir / "runs" / (Slug(optimizer) + "-seed" + std::to_string(static_cast<long>(seed)));
      fs::create_directories(run_dir);
      WriteFileAtomic(run_dir / "result.json", out.json.dump(2) + "\n");
      WriteFileAtomic(run_dir / "history.csv", out.history_csv);
      Run r;
      r.optimizer = optimizer;
      r.seed = static_cast<uint64_t>(seed);
      r.feasible = out.result.feasible;
      r.best = out.result.feasible ? out.result.best_cost : NAN;
      r.wall = out.result.wall_time_seconds;
      for (const auto& c : out.json["constraints"]) {
        const double mg = c["margin"].get<double>();
        r.margin = std::isnan(r.margin) ? mg : std::min(r.margin, mg);
      }
      for (const auto& h : out.result.history) r.history.emplace_back(h.evaluations, h.best_cost);
      runs.push_back(r);
    }
  }

  double best_any = INFINITY;
  for (const Run& r : runs)
    if (std::isfinite(r.best)) best_any = std::min(best_any, r.best);
  const double target = best_any + target_relative * std::fabs(best_any);
  auto evals_to_target = [&](const Run& r) -> double {
    for (const auto& [e, j] : r.history)
      if (j <= target) return static_cast<double>(e);
    return NAN;
  };

  std::ostringstream csv, md, profile;
  csv << "optimizer,runs,median_J,min_J,max_J,median_ci_low,median_ci_high,reached_target,median_evals_to_target,"
         "median_wall_time_s,min_constraint_margin\n";
  md << "# Optimiser comparison: " << source << "\n\n"
     << "Budget " << budget << " evaluations per run, " << seeds.size() << " seeds, " << cost_kind
     << " cost. Target J = " << Short(target) << " (best J of any run " << Short(best_any) << " + "
     << target_relative * 100 << " %). NLopt evaluates one point at a time (serially), so its wall times are not"
     << " comparable with the batch-parallel PSO and Ipopt gradients.\n\n"
     << "| optimizer | runs | median J [95 % CI] | min J | max J | reached target | median evals to target | median wall s | min margin |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& optimizer : optimizers) {
    std::vector<double> bests, evals, walls, margins;
    int reached = 0, count = 0;
    for (const Run& r : runs) {
      if (r.optimizer != optimizer) continue;
      ++count;
      if (std::isfinite(r.best)) bests.push_back(r.best);
      walls.push_back(r.wall);
      if (!std::isnan(r.margin)) margins.push_back(r.margin);
      const double e = evals_to_target(r);
      if (!std::isnan(e)) ++reached, evals.push_back(e);
    }
    const auto [lo, hi] = BootstrapMedianInterval(bests, 2000, 0.95, 12345);
    const double med = Median(bests);
    const double mn = bests.empty() ? NAN : *std::min_element(bests.begin(), bests.end());
    const double mx = bests.empty() ? NAN : *std::max_element(bests.begin(), bests.end());
    const double margin = margins.empty() ? NAN : *std::min_element(margins.begin(), margins.end());
    csv << optimizer << "," << count << "," << CsvNumber(med) << "," << CsvNumber(mn) << "," << CsvNumber(mx) << ","
        << CsvNumber(lo) << "," << CsvNumber(hi) << "," << reached << "," << CsvNumber(Median(evals)) << ","
        << CsvNumber(Median(walls)) << "," << CsvNumber(margin) << "\n";
    md << "| " << optimizer << " | " << count << " | " << Short(med) << " [" << Short(lo) << ", " << Short(hi) << "] | "
       << Short(mn) << " | " << Short(mx) << " | " << reached << "/" << count << " | " << Short(Median(evals)) << " | "
       << Short(Median(walls), 3) << " | " << Short(margin) << " |\n";
  }
  // Data profile: the share of each optimiser's runs that reached the target
  // within e evaluations.
  profile << "evaluations";
  for (const auto& o : optimizers) profile << "," << o;
  profile << "\n";
  const int steps = static_cast<int>(std::min<long>(40, budget));
  for (int k = 1; k <= steps; ++k) {
    const long e = budget * k / steps;
    profile << e;
    for (const auto& o : optimizers) {
      int n = 0, ok = 0;
      for (const Run& r : runs) {
        if (r.optimizer != o) continue;
        ++n;
        const double et = evals_to_target(r);
        if (!std::isnan(et) && et <= e) ++ok;
      }
      profile << "," << FormatDouble(n ? static_cast<double>(ok) / n : 0.0);
    }
    profile << "\n";
  }
  // Convergence: best J against evaluations, median over seeds (Fig. 4.6).
  std::ostringstream conv;
  conv << "evaluations";
  for (const auto& o : optimizers) conv << "," << o;
  conv << "\n";
  for (int k = 1; k <= steps; ++k) {
    const long e = budget * k / steps;
    conv << e;
    for (const auto& o : optimizers) {
      std::vector<double> at;
      for (const Run& r : runs) {
        if (r.optimizer != o) continue;
        double b = NAN;
        for (const auto& [ev, j] : r.history)
          if (ev <= e && std::isfinite(j)) b = j;
        if (!std::isnan(b)) at.push_back(b);
      }
      conv << "," << CsvNumber(Median(at));
    }
    conv << "\n";
  }
  WriteFileAtomic(dir / "compare.csv", csv.str());
  WriteFileAtomic(dir / "compare.md", md.str());
  WriteFileAtomic(dir / "data_profile.csv", profile.str());
  WriteFileAtomic(dir / "convergence.csv", conv.str());
  std::cout << md.str() << "\nresults in " << dir.string() << "/\n";
  return InterruptRequested() ? InterruptExitCode() : 0;
}

int CompareControllers(ConfigMap& m, const std::string& source, const CompareArgs& args,
                       const PrepareDir& prepare) {
  const long repetitions = m.Integer("repetitions", 5, 1, 1000);
  struct Entry {
    std::string name;
    RunConfig rc;
  };
  std::vector<Entry> entries;
  for (ConfigMap& c : m.MapList("controllers")) {
    Entry e;
    e.name = c.String("name", "");
    if (e.name.empty()) c.Fail("name", "is required");
    const std::string config = (fs::path(source).parent_path() / c.String("config", "")).string();
    if (!fs::exists(config)) c.Fail("config", "names a file that does not exist: " + config);
    e.rc = LoadRunConfig(config, args.overrides);
    const std::string gains_from = c.String("gains_from", "");
    if (!gains_from.empty()) {
      std::ifstream in(gains_from);
      if (!in) c.Fail("gains_from", "cannot read " + gains_from);
      ApplyGainsFile(gains_from, &e.rc.controller,
                     "gains_from");  // names the file and the field it refuses
    }
    c.Finish();
    entries.push_back(std::move(e));
  }
  if (entries.empty()) m.Fail("controllers", "must list at least one controller");
  m.Finish();

  std::ostringstream csv, md;
  csv << "controller,attitude_settling_time_s,altitude_settling_time_s,attitude_overshoot_pct,altitude_overshoot_pct,J,"
         "diverged,run_time_ms\n";
  md << "# Controller comparison: " << source << "\n\n"
     << "Settling (response) time: 2 % band with the configured floors; attitude = the slowest angle output "
        "(ROAC: phi, theta, psi; GAC: the attitude error angle). Run time: median wall time of one simulation over "
     << repetitions << " repetitions (this machine, C++; the thesis reports MATLAB seconds).\n\n"
     << "| controller | attitude settling s | altitude settling s | attitude overshoot % | altitude overshoot % | J | run time ms |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const Entry& e : entries) {
    std::vector<double> times;
    SimulationResult r;
    for (long k = 0; k < repetitions; ++k) {
      SimulationOptions o = e.rc.scenario.simulation;
      o.record_every = 0;
      const auto t0 = std::chrono::steady_clock::now();
      r = SimulateScenario(e.rc.scenario, e.rc.controller, o);
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e3);
    }
    const CostBreakdown c = EvaluateCost(r, e.rc.cost);
    double att_settle = 0.0, att_over = 0.0, alt_settle = NAN, alt_over = NAN;
    for (size_t k = 0; k < c.output_names.size(); ++k) {
      if (c.output_names[k] == "z") {
        alt_settle = c.settling_time_s[k];
        alt_over = c.overshoot_pct[k];
      } else {
        att_settle = std::max(att_settle, c.settling_time_s[k]);
        att_over = std::max(att_over, c.overshoot_pct[k]);
      }
    }
    if (std::isnan(alt_settle) && !r.trajectory.rows.empty()) alt_settle = NAN;
    const double run_ms = Median(times);
    csv << e.name << "," << CsvNumber(att_settle) << "," << CsvNumber(alt_settle) << "," << CsvNumber(att_over) << ","
        << CsvNumber(alt_over) << "," << CsvNumber(c.J) << "," << (c.diverged ? "true" : "false") << ","
        << CsvNumber(run_ms) << "\n";
    md << "| " << e.name << " | " << Short(att_settle, 3) << " | " << Short(alt_settle, 3) << " | " << Short(att_over, 3)
       << " | " << Short(alt_over, 3) << " | " << Short(c.J, 5) << " | " << Short(run_ms, 3) << " |\n";
  }
  const fs::path dir = prepare();  // after the simulations, which may refuse a config too
  WriteFileAtomic(dir / "controllers.csv", csv.str());
  WriteFileAtomic(dir / "controllers.md", md.str());
  std::cout << md.str() << "\nresults in " << dir.string() << "/\n";
  return 0;
}

}  // namespace

std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& values, int resamples, double level,
                                                  unsigned long seed) {
  if (values.empty()) return {NAN, NAN};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, values.size() - 1);
  std::vector<double> medians, sample(values.size());
  for (int b = 0; b < resamples; ++b) {
    for (double& x : sample) x = values[pick(rng)];
    medians.push_back(Median(sample));
  }
  std::sort(medians.begin(), medians.end());
  auto quantile = [&](double q) {
    const size_t i = static_cast<size_t>(std::clamp(q * (medians.size() - 1), 0.0, double(medians.size() - 1)));
    return medians[i];
  };
  return {quantile((1.0 - level) / 2.0), quantile((1.0 + level) / 2.0)};
}

int RunCompare(const CompareArgs& args) {
  ConfigValue tree = LoadConfigFile(args.config);
  YAML::Node resolved(YAML::NodeType::Map);
  ConfigMap root(&tree, "", resolved, Location{args.config, 1, 1});
  if (!root.IsMap("compare")) root.Fail("compare", "a compare config needs a compare: section");
  ConfigMap m = root.Map("compare");
  root.Finish();
  const bool controllers = m.Has("controllers");
  if (controllers == m.Has("optimizers")) m.Fail("optimizers", "give either optimizers: or controllers:");
  CheckOutputDir(ResolveOutputDir(args.out, "compare"), args.force);  // before any work
  fs::path created;
  const PrepareDir prepare = [&] {
    return PrepareOutputDir(args.out, args.force, "compare", &created);
  };
  InstallInterruptHandlers();
  try {
    return controllers ? CompareControllers(m, args.config, args, prepare)
                       : CompareOptimizers(m, args.config, args, prepare);
  } catch (const ConfigError&) {  // a refusal only a run could find: exit 2 leaves nothing
    DiscardOutputDir(created);
    throw;
  } catch (const std::invalid_argument&) {
    DiscardOutputDir(created);
    throw;
  }
}

}  // namespace quadtune::cli
