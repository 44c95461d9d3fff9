#include "quadtune/jobs/compare.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <variant>

#include "quadtune/config/compare_spec.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/format.h"
#include "quadtune/core/so3.h"
#include "quadtune/jobs/evaluate.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/run_metrics.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::jobs {
namespace {

namespace fs = std::filesystem;

std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

// The --set list of one tuning run of a comparison: the comparison's own
// overrides, then its optimiser, seed, budget and cost (swarm 0: the config's).
std::vector<std::string> TuningOverrides(std::vector<std::string> o, const std::string& optimizer,
                                         double seed, long budget, const std::string& cost_kind,
                                         long swarm, const std::optional<int>& threads) {
  o.push_back("tuning.optimizer=" + optimizer);
  o.push_back("tuning.seed=" + std::to_string(static_cast<long>(seed)));
  o.push_back("tuning.max_evaluations=" + std::to_string(budget));
  o.push_back("tuning.cost_kind=" + cost_kind);
  if (swarm > 0) o.push_back("tuning.pso.swarm_size=" + std::to_string(swarm));
  if (threads) o.push_back("tuning.threads=" + std::to_string(*threads));
  return o;
}

// The checks of a tuning of `rc` before anything runs or is written.
void CheckTuning(const config::RunConfig& rc, const TuneOptions& options) {
  ValidateTuning(TuningSetup(rc, options.setup), options);
}

bool Interrupted(const CompareOptions& options) { return options.interrupt && options.interrupt(); }

// options.prepare's folder (none: the working folder's relative paths).
fs::path Prepare(const CompareOptions& options, const std::vector<fs::path>& files) {
  return options.prepare ? options.prepare(files) : fs::path();
}

// A run's folder under the comparison's: runs/NAME-seedN.
fs::path RunFolder(const std::string& name, double seed) {
  return fs::path("runs") / (Slug(name) + "-seed" + std::to_string(static_cast<long>(seed)));
}

// Two runs of a comparison never share a folder: a folder name keeps only a
// name's letters and digits, so "PD-1" and "PD_1" (or a name given twice)
// would write one runs/NAME-seedN twice, the second run's files over the
// first's. `runs` names each folder's run for the message.
void RequireDistinctRunFolders(const std::vector<fs::path>& folders,
                               const std::vector<std::string>& runs, const std::string& source) {
  for (size_t i = 0; i < folders.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (folders[j] == folders[i])
        throw config::ConfigError(source + ": " + runs[j] + " and " + runs[i] +
                                  " would both write " + folders[i].string() +
                                  " (a run's folder keeps its name's letters and digits): give "
                                  "them names that differ there");
}

OptimizerComparisonReport CompareOptimizers(const config::OptimizerComparison& spec,
                                            const config::CompareSpec& compare,
                                            const CompareOptions& options) {
  const std::string& base = spec.base;
  const std::vector<std::string>& optimizers = spec.optimizers;
  const std::vector<double>& seeds = spec.seeds;
  const long budget = spec.max_evaluations;
  const std::string& cost_kind = spec.cost_kind;
  const double target_relative = spec.target_relative;
  const std::vector<std::string>& set = compare.set;

  // Every run's config, loaded and checked before anything runs or is written.
  const TuneOptions tune_options = options.EachTuning();
  std::vector<config::RunConfig> configs;
  std::vector<fs::path> run_folders;
  std::vector<std::string> run_names;
  for (const std::string& optimizer : optimizers) {
    for (double seed : seeds) {
      configs.push_back(config::LoadRunConfig(
          base, TuningOverrides(set, optimizer, seed, budget, cost_kind, 0, options.threads)));
      CheckTuning(configs.back(), tune_options);
      run_folders.push_back(RunFolder(optimizer, seed));
      run_names.push_back("optimizer '" + optimizer + "' (seed " + FormatDouble(seed) + ")");
    }
  }
  RequireDistinctRunFolders(run_folders, run_names, compare.source);
  const fs::path dir = Prepare(options, CompareFileNames(run_folders));

  OptimizerComparisonReport out;
  out.source = compare.source;
  out.budget = budget;
  out.seeds = seeds.size();
  out.cost_kind = cost_kind;
  out.target_relative = target_relative;
  out.optimizers = optimizers;
  std::vector<OptimizerRun>& runs = out.runs;
  size_t next_config = 0;
  for (const std::string& optimizer : optimizers) {
    for (double seed : seeds) {
      if (Interrupted(options)) break;
      const config::RunConfig& rc = configs[next_config++];
      if (options.on_run_started) options.on_run_started(optimizer, seed);
      const TuneReport report = RunTuningWithProgress(rc, tune_options, options.progress);
      if (options.write_run) options.write_run(dir / RunFolder(optimizer, seed), report);
      OptimizerRun r;
      r.optimizer = optimizer;
      r.seed = static_cast<uint64_t>(seed);
      r.feasible = report.result.feasible;
      r.best = report.result.feasible ? report.result.best_cost : NAN;
      r.wall_time_s = report.result.wall_time_seconds;
      // The gain constraints' margin (GAC's Lyapunov bound); requirements,
      // in their own units, are in each run's result.json.
      for (const ConstraintReport& c : report.constraints)
        if (!c.requirement)
          r.margin = std::isnan(r.margin) ? c.margin : std::min(r.margin, c.margin);
      for (const auto& h : report.result.history)
        r.history.emplace_back(h.evaluations, h.best_cost);
      for (const TunedGainReport& g : report.gains)
        if (!g.at_bound.empty()) r.at_bound.push_back(g.gain.name + "=" + g.at_bound);
      runs.push_back(r);
    }
  }

  double best_any = INFINITY;
  for (const OptimizerRun& r : runs)
    if (std::isfinite(r.best)) best_any = std::min(best_any, r.best);
  const double target = best_any + target_relative * std::fabs(best_any);
  out.best_J = best_any;
  out.target_J = target;
  auto evals_to_target = [&](const OptimizerRun& r) -> double {
    for (const auto& [e, j] : r.history)
      if (j <= target) return static_cast<double>(e);
    return NAN;
  };

  for (const std::string& optimizer : optimizers) {
    std::vector<double> bests, evals, walls, margins;
    OptimizerSummary m;
    m.optimizer = optimizer;
    for (const OptimizerRun& r : runs) {
      if (r.optimizer != optimizer) continue;
      ++m.runs;
      if (std::isfinite(r.best)) bests.push_back(r.best);
      walls.push_back(r.wall_time_s);
      if (!std::isnan(r.margin)) margins.push_back(r.margin);
      if (!r.at_bound.empty()) ++m.runs_at_bound;
      for (const std::string& b : r.at_bound)
        if (std::find(m.bound_gains.begin(), m.bound_gains.end(), b) == m.bound_gains.end())
          m.bound_gains.push_back(b);
      const double e = evals_to_target(r);
      if (!std::isnan(e)) ++m.reached_target, evals.push_back(e);
    }
    std::tie(m.ci_low, m.ci_high) = BootstrapMedianInterval(bests, 2000, 0.95, 12345);
    m.median_J = Median(bests);
    m.min_J = bests.empty() ? NAN : *std::min_element(bests.begin(), bests.end());
    m.max_J = bests.empty() ? NAN : *std::max_element(bests.begin(), bests.end());
    m.min_constraint_margin =
        margins.empty() ? NAN : *std::min_element(margins.begin(), margins.end());
    m.median_evals_to_target = Median(evals);
    m.median_wall_time_s = Median(walls);
    out.summaries.push_back(m);
  }
  // Data profile: the share of each optimiser's runs that reached the target
  // within e evaluations. Convergence: best J against evaluations, median
  // over seeds (Fig. 4.6).
  const int steps = static_cast<int>(std::min<long>(40, budget));
  for (int k = 1; k <= steps; ++k) {
    const long e = budget * k / steps;
    out.evaluations.push_back(e);
    std::vector<double> shares, medians;
    for (const auto& o : optimizers) {
      int n = 0, ok = 0;
      std::vector<double> at;
      for (const OptimizerRun& r : runs) {
        if (r.optimizer != o) continue;
        ++n;
        const double et = evals_to_target(r);
        if (!std::isnan(et) && et <= e) ++ok;
        double b = NAN;
        for (const auto& [ev, j] : r.history)
          if (ev <= e && std::isfinite(j)) b = j;
        if (!std::isnan(b)) at.push_back(b);
      }
      shares.push_back(n ? static_cast<double>(ok) / n : 0.0);
      medians.push_back(Median(at));
    }
    out.reached_share.push_back(shares);
    out.median_best_J.push_back(medians);
  }
  return out;
}

// Settling and overshoot measured at every simulation step in the same
// way for every controller (the controllers' own costs regulate different
// outputs: ROAC phi, theta, psi and z; GAC the attitude error angle), with
// the band of the thesis cost: relative * |step|, at least the floor.
using Band = config::SettlingBand;

// The settling time (NaN: outside the band at the end) and the overshoot
// past the final reference in % of the step, as metrics.json defines them
// (MeasureTrajectoryResponse: the band entry interpolated between samples).
std::pair<double, double> SettleAndOvershoot(const Trajectory& tr, int col, int ref_col,
                                             double floor, double relative) {
  if (col < 0 || ref_col < 0 || tr.rows.empty()) return {NAN, NAN};
  const ResponseTracker r = MeasureTrajectoryResponse(tr, col, ref_col, {relative, floor});
  return {r.settling().settled() ? r.settling().settling_time() : NAN, r.overshoot_percent()};
}

// The attitude error angle (deg) between R(phi, theta, psi) and the
// reference attitude, per trajectory row (ZYX Euler angles), by the angle
// function GAC's attitude_error output uses (core/so3.h, RotationAngle).
std::vector<double> AttitudeErrorDeg(const Trajectory& tr) {
  std::vector<double> out;
  const int c[3] = {tr.Column("phi"), tr.Column("theta"), tr.Column("psi")};
  const int r[3] = {tr.Column("phi_ref"), tr.Column("theta_ref"), tr.Column("psi_ref")};
  for (int k = 0; k < 3; ++k)
    if (c[k] < 0 || r[k] < 0) return out;
  for (const auto& row : tr.rows) {
    const Mat3<double> e = RotationFromEuler(row[r[0]], row[r[1]], row[r[2]]).Transpose() *
                           RotationFromEuler(row[c[0]], row[c[1]], row[c[2]]);
    out.push_back(RotationAngle(e) * 180.0 / M_PI);
  }
  return out;
}

ControllerMeasurement MeasureController(const config::RunConfig& rc, long repetitions,
                                        const Band& band, Trajectory* trajectory) {
  ControllerMeasurement m;
  // Settling and overshoot are read off the trajectory, so it is recorded at
  // every step: the figures must not depend on simulation.record_every
  // (J does not: the cost integrals are accumulated per step).
  SimulationOptions every_step = rc.scenario.simulation;
  every_step.record_every = 1;
  const SimulationResult r = SimulateScenario(rc.scenario, rc.controller, every_step);
  const CostBreakdown c = EvaluateCost(r, rc.cost);
  m.J = c.J, m.SIVCL = c.SIVCL, m.SST = c.SST, m.SLRS = c.SLRS, m.diverged = c.diverged;
  const Trajectory& tr = r.trajectory;
  m.att_settle = 0.0, m.att_over = 0.0;
  for (const char* a : {"phi", "theta", "psi"}) {
    const auto [st, ov] = SettleAndOvershoot(tr, tr.Column(a), tr.Column(std::string(a) + "_ref"),
                                             band.floor_angle, band.relative);
    m.att_settle = std::isnan(st) || std::isnan(m.att_settle) ? NAN : std::max(m.att_settle, st);
    m.att_over = std::max(m.att_over, std::isnan(ov) ? 0.0 : ov);
  }
  std::tie(m.alt_settle, m.alt_over) = SettleAndOvershoot(tr, tr.Column("z"), tr.Column("z_ref"),
                                                          band.floor_position, band.relative);
  std::vector<double> times;
  for (long k = 0; k < repetitions; ++k) {
    SimulationOptions o = rc.scenario.simulation;
    o.record_every = 0;
    const auto t0 = std::chrono::steady_clock::now();
    SimulateScenario(rc.scenario, rc.controller, o);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() *
                    1e3);
  }
  m.run_ms = Median(times);
  if (trajectory != nullptr) {  // the overlay keeps the config's recording interval
    const long every = std::max(1, rc.scenario.simulation.record_every);
    *trajectory = tr;
    trajectory->rows.clear();
    for (size_t i = 0; i < tr.rows.size(); ++i)
      if (i % every == 0 || i + 1 == tr.rows.size()) trajectory->rows.push_back(tr.rows[i]);
  }
  return m;
}

// The overlay of `trs`, one trajectory per controller.
ControllerOverlay MakeOverlay(const std::vector<Trajectory>& trs) {
  ControllerOverlay o;
  size_t rows = 0;
  const Trajectory* longest = nullptr;
  for (const Trajectory& t : trs) {
    o.attitude_error_deg.push_back(AttitudeErrorDeg(t));
    std::vector<double> z;
    if (const int c = t.Column("z"); c >= 0)
      for (const auto& row : t.rows) z.push_back(row[c]);
    o.z.push_back(z);
    if (t.rows.size() > rows) rows = t.rows.size(), longest = &t;
  }
  for (size_t i = 0; i < rows; ++i) o.t.push_back(longest->rows[i][0]);
  return o;
}

ControllerComparisonReport CompareControllers(config::ControllerComparison spec,
                                              const config::CompareSpec& compare,
                                              const CompareOptions& options) {
  const long repetitions = spec.repetitions;
  const Band band = spec.settling;
  const bool tune = spec.tune.present;
  const std::vector<double>& seeds = spec.tune.seeds;
  const long budget = spec.tune.max_evaluations;
  const std::string& optimizer = spec.tune.optimizer;
  const std::string& cost_kind = spec.tune.cost_kind;
  const long swarm = spec.tune.swarm_size;
  const std::vector<std::string>& set = compare.set;
  using Entry = config::ComparedController;
  std::vector<Entry>& entries = spec.controllers;
  for (Entry& e : entries)
    if (!e.gains_from.empty())
      ApplyGainsFile(e.gains_from, &e.rc.controller,
                     "gains_from");  // names the file and the field it refuses

  // Every tuning's config, loaded and checked before anything runs or is
  // written, so that a refusal leaves nothing behind.
  const TuneOptions tune_options = options.EachTuning();
  std::vector<std::vector<config::RunConfig>> tune_configs(entries.size());
  std::vector<fs::path> run_folders;
  std::vector<std::string> run_names;
  for (size_t i = 0; tune && i < entries.size(); ++i) {
    for (double seed : seeds) {
      tune_configs[i].push_back(config::LoadRunConfig(
          entries[i].config,
          TuningOverrides(set, optimizer, seed, budget, cost_kind, swarm, options.threads)));
      CheckTuning(tune_configs[i].back(), tune_options);
      run_folders.push_back(RunFolder(entries[i].name, seed));
      run_names.push_back("controller '" + entries[i].name + "' (seed " + FormatDouble(seed) + ")");
    }
  }
  RequireDistinctRunFolders(run_folders, run_names, compare.source);
  const fs::path dir = Prepare(options, CompareFileNames(run_folders));

  ControllerComparisonReport out;
  out.source = compare.source;
  out.repetitions = repetitions;
  out.settling = band;
  out.tune = spec.tune;
  std::vector<Trajectory> tuned_tr, published_tr;
  for (size_t i = 0; tune && i < entries.size(); ++i) {
    const Entry& e = entries[i];
    TunedController tuned;
    tuned.name = e.name;
    for (size_t k = 0; k < seeds.size(); ++k) {
      if (Interrupted(options)) break;
      const double seed = seeds[k];
      const config::RunConfig& rc = tune_configs[i][k];
      if (options.on_run_started) options.on_run_started(e.name, seed);
      const TuneReport report = RunTuningWithProgress(rc, tune_options, options.progress);
      if (options.write_run) options.write_run(dir / RunFolder(e.name, seed), report);
      config::RunConfig measured = rc;
      for (int i = 0; i < report.best_natural.size(); ++i)
        SetGain(&measured.controller, rc.tuning.gains[i].name, report.best_natural[i]);
      TunedControllerRun run;
      run.seed = static_cast<long>(seed);
      run.measured = MeasureController(measured, repetitions, band, nullptr);
      run.best_J = report.result.best_cost;
      for (const TunedGainReport& g : report.gains) {
        run.gains.emplace_back(g.gain.name, g.best);
        run.at_bound.emplace_back(g.gain.name, g.at_bound);
      }
      tuned.runs.push_back(std::move(run));
    }
    if (tuned.runs.empty()) continue;
    for (size_t k = 1; k < tuned.runs.size(); ++k)
      if (tuned.runs[k].best_J < tuned.runs[tuned.best_run].best_J) tuned.best_run = k;
    // The figure's trajectory: the best seed's gains, recorded once more.
    config::RunConfig best_rc = e.rc;
    for (const auto& [name, v] : tuned.runs[tuned.best_run].gains)
      SetGain(&best_rc.controller, name, v);
    Trajectory tr;
    MeasureController(best_rc, 0, band, &tr);
    tuned_tr.push_back(tr);
    out.tuned.push_back(std::move(tuned));
  }

  for (const Entry& e : entries) {
    PublishedController published;
    published.name = e.name;
    Trajectory tr;
    published.measured = MeasureController(e.rc, repetitions, band, &tr);
    published_tr.push_back(tr);
    for (const TunedGain& g : e.rc.tuning.gains)
      published.gains.emplace_back(g.name, GetGain(e.rc.controller, g.name));
    out.published.push_back(std::move(published));
    out.names.push_back(e.name);
  }
  out.published_overlay = MakeOverlay(published_tr);
  if (tune && tuned_tr.size() == entries.size()) out.tuned_overlay = MakeOverlay(tuned_tr);
  return out;
}

}  // namespace

std::vector<fs::path> CompareFileNames(const std::vector<fs::path>& runs) {
  std::vector<fs::path> names = {"compare.csv",           "compare.md",      "data_profile.csv",
                                 "convergence.csv",       "controllers.csv", "controllers.md",
                                 "overlay_published.csv", "overlay.csv"};
  for (const fs::path& run : runs)
    for (const char* f : {"history.csv", "gains.csv", "result.json"}) names.push_back(run / f);
  return names;
}

std::pair<double, double> BootstrapMedianInterval(const std::vector<double>& values, int resamples,
                                                  double level, unsigned long seed) {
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
    const size_t i =
        static_cast<size_t>(std::clamp(q * (medians.size() - 1), 0.0, double(medians.size() - 1)));
    return medians[i];
  };
  return {quantile((1.0 - level) / 2.0), quantile((1.0 + level) / 2.0)};
}

CompareReport RunComparison(config::CompareSpec spec, const CompareOptions& options) {
  if (auto* c = std::get_if<config::ControllerComparison>(&spec.comparison))
    return CompareControllers(std::move(*c), spec, options);
  return CompareOptimizers(std::get<config::OptimizerComparison>(spec.comparison), spec, options);
}

}  // namespace quadtune::jobs
