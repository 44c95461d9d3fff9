#include "cli/commands/compare.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <variant>

#include "cli/commands/evaluate.h"
#include "cli/commands/tune.h"
#include "cli/interrupt.h"
#include "cli/io/numbers.h"
#include "cli/io/output.h"
#include "cli/io/tune_report.h"
#include "config/compare_spec.h"
#include "config/run_config.h"
#include "problems/gains.h"
#include "problems/simulate_scenario.h"
#include "problems/tuning_problem.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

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
  std::vector<std::string> at_bound;             // gains at a bound of the box
};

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

// `prepare` makes the output folder; it is called once every run's config has
// been loaded and checked, so that a refusal leaves nothing behind.
using PrepareDir = std::function<fs::path()>;

int CompareOptimizers(const config::OptimizerComparison& spec, const config::CompareSpec& compare,
                      const CompareArgs& args, const PrepareDir& prepare) {
  const std::string& source = compare.source;
  const std::string& base = spec.base;
  const std::vector<std::string>& optimizers = spec.optimizers;
  const std::vector<double>& seeds = spec.seeds;
  const long budget = spec.max_evaluations;
  const std::string& cost_kind = spec.cost_kind;
  const double target_relative = spec.target_relative;
  const std::vector<std::string>& set = compare.set;

  // Every run's config, loaded and checked before anything runs or is written.
  TuneArgs targs;
  targs.quiet = args.quiet;
  targs.lanes = args.lanes;
  std::vector<config::RunConfig> configs;
  for (const std::string& optimizer : optimizers) {
    for (double seed : seeds) {
      configs.push_back(config::LoadRunConfig(
          base, TuningOverrides(set, optimizer, seed, budget, cost_kind, 0, args.threads)));
      ValidateTuning(configs.back(), targs);
    }
  }
  const fs::path dir = prepare();

  std::vector<Run> runs;
  size_t next_config = 0;
  for (const std::string& optimizer : optimizers) {
    for (double seed : seeds) {
      if (InterruptRequested()) break;
      const config::RunConfig& rc = configs[next_config++];
      if (!args.quiet) std::cerr << "compare: " << optimizer << " seed " << seed << "\n";
      const TuneReport report = RunTuning(rc, targs);
      const TuneFiles out = RenderTuneReport(report);
      const fs::path run_dir =
          dir / "runs" / (Slug(optimizer) + "-seed" + std::to_string(static_cast<long>(seed)));
      fs::create_directories(run_dir);
      WriteFileAtomic(run_dir / "result.json", out.json.dump(2) + "\n");
      WriteFileAtomic(run_dir / "history.csv", out.history_csv);
      Run r;
      r.optimizer = optimizer;
      r.seed = static_cast<uint64_t>(seed);
      r.feasible = report.result.feasible;
      r.best = report.result.feasible ? report.result.best_cost : NAN;
      r.wall = report.result.wall_time_seconds;
      for (const auto& c : out.json["constraints"]) {
        const double mg = c["margin"].get<double>();
        r.margin = std::isnan(r.margin) ? mg : std::min(r.margin, mg);
      }
      for (const auto& h : report.result.history)
        r.history.emplace_back(h.evaluations, h.best_cost);
      for (const auto& [name, side] : out.json["best"]["at_bound"].items())
        if (side.is_string()) r.at_bound.push_back(name + "=" + side.get<std::string>());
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
  csv << "optimizer,runs,median_J,min_J,max_J,median_ci_low,median_ci_high,reached_target,median_"
         "evals_to_target,"
         "median_wall_time_s,min_constraint_margin,runs_at_bound\n";
  md << "# Optimiser comparison: " << source << "\n\n"
     << "Budget " << budget << " evaluations per run, " << seeds.size() << " seeds, " << cost_kind
     << " cost. Target J = " << Significant(target) << " (best J of any run "
     << Significant(best_any) << " + " << target_relative * 100
     << " %). NLopt evaluates one point at a time (serially), so its wall times are not"
     << " comparable with the batch-parallel PSO and Ipopt gradients.\n\n"
     << "| optimizer | runs | median J [95 % CI] | min J | max J | reached target | median evals "
        "to target | median wall s | min margin | runs at a bound |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  bool any_at_bound = false;
  for (const std::string& optimizer : optimizers) {
    std::vector<double> bests, evals, walls, margins;
    int reached = 0, count = 0, bounded = 0;
    std::vector<std::string> bound_names;
    for (const Run& r : runs) {
      if (r.optimizer != optimizer) continue;
      ++count;
      if (std::isfinite(r.best)) bests.push_back(r.best);
      walls.push_back(r.wall);
      if (!std::isnan(r.margin)) margins.push_back(r.margin);
      if (!r.at_bound.empty()) ++bounded;
      for (const std::string& b : r.at_bound)
        if (std::find(bound_names.begin(), bound_names.end(), b) == bound_names.end())
          bound_names.push_back(b);
      const double e = evals_to_target(r);
      if (!std::isnan(e)) ++reached, evals.push_back(e);
    }
    const auto [lo, hi] = BootstrapMedianInterval(bests, 2000, 0.95, 12345);
    const double med = Median(bests);
    const double mn = bests.empty() ? NAN : *std::min_element(bests.begin(), bests.end());
    const double mx = bests.empty() ? NAN : *std::max_element(bests.begin(), bests.end());
    const double margin = margins.empty() ? NAN : *std::min_element(margins.begin(), margins.end());
    csv << optimizer << "," << count << "," << CsvNumber(med) << "," << CsvNumber(mn) << ","
        << CsvNumber(mx) << "," << CsvNumber(lo) << "," << CsvNumber(hi) << "," << reached << ","
        << CsvNumber(Median(evals)) << "," << CsvNumber(Median(walls)) << "," << CsvNumber(margin)
        << "," << bounded << "\n";
    std::string bounds = std::to_string(bounded) + "/" + std::to_string(count);
    for (size_t b = 0; b < bound_names.size(); ++b) bounds += (b ? ", " : " (") + bound_names[b];
    if (!bound_names.empty()) bounds += ")\\*", any_at_bound = true;
    md << "| " << optimizer << " | " << count << " | " << Significant(med) << " ["
       << Significant(lo) << ", " << Significant(hi) << "] | " << Significant(mn) << " | "
       << Significant(mx) << " | " << reached << "/" << count << " | " << Significant(Median(evals))
       << " | " << Significant(Median(walls), 3) << " | " << Significant(margin) << " | " << bounds
       << " |\n";
  }
  if (any_at_bound)
    md << "\n\\* runs whose best has a gain within 1 % of a bound of its box (on its search "
          "scale): the box, "
          "not the cost, chose it.\n";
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

// Settling and overshoot measured at every simulation step in the same
// way for every controller (the controllers' own costs regulate different
// outputs: ROAC phi, theta, psi and z; GAC the attitude error angle), with
// the band of the thesis cost: relative * |step|, at least the floor.
using Band = config::SettlingBand;

struct ControllerMetrics {
  double att_settle = NAN, att_over = NAN, alt_settle = NAN, alt_over = NAN;
  double J = NAN, SIVCL = NAN, SST = NAN, SLRS = NAN, run_ms = NAN;
  bool diverged = false;
};

// Last time the column leaves ref +- band (NaN: never inside at the end),
// and the overshoot past ref in % of the step.
std::pair<double, double> SettleAndOvershoot(const Trajectory& tr, int col, int ref_col,
                                             double floor, double relative) {
  if (col < 0 || ref_col < 0 || tr.rows.empty()) return {NAN, NAN};
  const double y0 = tr.rows.front()[col], ref = tr.rows.back()[ref_col];
  const double step = ref - y0;
  const double band = std::max(relative * std::fabs(step), floor);
  double settle = tr.rows.front()[0];
  bool inside = true;
  double over = 0.0;
  for (const auto& row : tr.rows) {
    const double e = row[col] - row[ref_col];
    if (std::fabs(e) > band)
      settle = row[0], inside = false;
    else if (!inside)
      inside = true;
    if (step != 0.0) over = std::max(over, (step > 0 ? e : -e) / std::fabs(step) * 100.0);
  }
  const double last = tr.rows.back()[col] - tr.rows.back()[ref_col];
  if (std::fabs(last) > band) return {NAN, over};
  return {settle, over};
}

// The attitude error angle (deg) between R(phi, theta, psi) and the
// reference attitude, per trajectory row (ZYX Euler angles, core/so3.h).
std::vector<double> AttitudeErrorDeg(const Trajectory& tr) {
  std::vector<double> out;
  const int c[3] = {tr.Column("phi"), tr.Column("theta"), tr.Column("psi")};
  const int r[3] = {tr.Column("phi_ref"), tr.Column("theta_ref"), tr.Column("psi_ref")};
  for (int k = 0; k < 3; ++k)
    if (c[k] < 0 || r[k] < 0) return out;
  auto rot = [](double phi, double theta, double psi) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()));
  };
  for (const auto& row : tr.rows) {
    const Eigen::Matrix3d e =
        rot(row[r[0]], row[r[1]], row[r[2]]).transpose() * rot(row[c[0]], row[c[1]], row[c[2]]);
    out.push_back(std::acos(std::clamp((e.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI);
  }
  return out;
}

ControllerMetrics MeasureController(const config::RunConfig& rc, long repetitions, const Band& band,
                                    Trajectory* trajectory) {
  ControllerMetrics m;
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

// t, then <name>_z and <name>_attitude_error_deg per controller: the overlay
// of the thesis's Fig. 4.18 (plot draws it).
std::string OverlayCsv(const std::vector<std::string>& names, const std::vector<Trajectory>& trs) {
  std::ostringstream os;
  os << "t";
  for (const auto& n : names) os << "," << n << "_z," << n << "_attitude_error_deg";
  os << "\n";
  size_t rows = 0;
  const Trajectory* longest = nullptr;
  std::vector<std::vector<double>> errors;
  for (const Trajectory& t : trs) {
    errors.push_back(AttitudeErrorDeg(t));
    if (t.rows.size() > rows) rows = t.rows.size(), longest = &t;
  }
  for (size_t i = 0; i < rows; ++i) {
    os << FormatDouble(longest->rows[i][0]);
    for (size_t k = 0; k < trs.size(); ++k) {
      const int z = trs[k].Column("z");
      const bool have = i < trs[k].rows.size() && z >= 0;
      os << "," << (have ? FormatDouble(trs[k].rows[i][z]) : "") << ","
         << (i < errors[k].size() ? FormatDouble(errors[k][i]) : "");
    }
    os << "\n";
  }
  return os.str();
}

std::string Spread(const std::vector<double>& v, int precision) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.empty()) return "never";
  std::string s = Significant(Median(finite), precision) + " [" +
                  Significant(*std::min_element(finite.begin(), finite.end()), precision) + ", " +
                  Significant(*std::max_element(finite.begin(), finite.end()), precision) + "]";
  if (finite.size() < v.size()) s += " (" + std::to_string(v.size() - finite.size()) + " never)";
  return s;
}

int CompareControllers(config::ControllerComparison spec, const config::CompareSpec& compare,
                       const CompareArgs& args, const PrepareDir& prepare) {
  const std::string& source = compare.source;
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

  std::ostringstream csv, md;
  csv << "block,controller,seed,attitude_settling_time_s,altitude_settling_time_s,attitude_"
         "overshoot_pct,"
         "altitude_overshoot_pct,J,SIVCL,SST,SLRS,diverged,run_time_ms,gains,at_bound\n";
  auto csv_row = [&](const std::string& block, const std::string& name, const std::string& seed,
                     const ControllerMetrics& x, const std::string& gains,
                     const std::string& at_bound) {
    csv << block << "," << name << "," << seed << "," << CsvNumber(x.att_settle) << ","
        << CsvNumber(x.alt_settle) << "," << CsvNumber(x.att_over) << "," << CsvNumber(x.alt_over)
        << "," << CsvNumber(x.J) << "," << CsvNumber(x.SIVCL) << "," << CsvNumber(x.SST) << ","
        << CsvNumber(x.SLRS) << "," << (x.diverged ? "true" : "false") << "," << CsvNumber(x.run_ms)
        << "," << gains << "," << at_bound << "\n";
  };
  auto gains_text = [](const nlohmann::ordered_json& gains, const nlohmann::ordered_json& at_bound,
                       bool markdown) {
    std::string s;
    for (const auto& [name, v] : gains.items()) {
      s += (s.empty()  ? ""
            : markdown ? ", "
                       : ";") +
           name + (markdown ? " " : "=") + Significant(v.get<double>());
      if (markdown && at_bound.contains(name) && at_bound[name].is_string()) s += "\\*";
    }
    return s;
  };
  auto bound_text = [](const nlohmann::ordered_json& at_bound) {
    std::string s;
    for (const auto& [name, v] : at_bound.items())
      if (v.is_string()) s += (s.empty() ? "" : ";") + name + "=" + v.get<std::string>();
    return s;
  };
  md << "# Controller comparison: " << source << "\n\n"
     << "Settling (response) time: the last exit from the 2 % band (relative " << band.relative
     << " of the step, "
     << "at least " << band.floor_position << " m or " << band.floor_angle * 180.0 / M_PI
     << " deg), measured at every simulation step in the same way for every controller; attitude = "
        "the slowest of "
        "phi, theta, psi; overshoot past the reference in % of the step (the largest of the three "
        "angles). "
        "J, SIVCL, SST, SLRS: each controller's own cost (ROAC regulates z, phi, theta, psi; GAC "
        "its attitude error "
        "angle), so J compares tunings of one controller, not the two controllers. Run time: "
        "median wall time of "
        "one simulation over "
     << repetitions << " repetitions (this machine, C++; the thesis reports MATLAB seconds).\n\n";
  const std::string header =
      "| controller | attitude settling s | attitude overshoot % | altitude settling s | altitude "
      "overshoot % | J | "
      "SIVCL | SST | SLRS | run time ms | gains |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool any_at_bound = false;
  std::vector<Trajectory> tuned_tr;
  if (tune) {
    md << "## Tuned: " << optimizer << ", " << budget << " evaluations, seeds";
    for (double s : seeds) md << " " << static_cast<long>(s);
    md << ", " << cost_kind
       << " cost\n\nMedian [min, max] over the seeds; gains of the seed with the lowest J.\n\n"
       << header;
  }
  // Every tuning's config, loaded and checked before anything runs or is
  // written, so that a refusal leaves nothing behind.
  TuneArgs targs;
  targs.quiet = args.quiet;
  targs.lanes = args.lanes;
  std::vector<std::vector<config::RunConfig>> tune_configs(entries.size());
  for (size_t i = 0; tune && i < entries.size(); ++i) {
    for (double seed : seeds) {
      tune_configs[i].push_back(config::LoadRunConfig(
          entries[i].config,
          TuningOverrides(set, optimizer, seed, budget, cost_kind, swarm, args.threads)));
      ValidateTuning(tune_configs[i].back(), targs);
    }
  }
  const fs::path dir = prepare();

  for (size_t i = 0; tune && i < entries.size(); ++i) {
    const Entry& e = entries[i];
    std::vector<ControllerMetrics> per_seed;
    std::vector<nlohmann::ordered_json> results;
    for (size_t k = 0; k < seeds.size(); ++k) {
      if (InterruptRequested()) break;
      const double seed = seeds[k];
      const config::RunConfig& rc = tune_configs[i][k];
      if (!args.quiet)
        std::cerr << "compare: tuning " << e.name << " seed " << static_cast<long>(seed) << "\n";
      const TuneReport report = RunTuning(rc, targs);
      const TuneFiles out = RenderTuneReport(report);
      const fs::path run_dir =
          dir / "runs" / (Slug(e.name) + "-seed" + std::to_string(static_cast<long>(seed)));
      fs::create_directories(run_dir);
      WriteFileAtomic(run_dir / "result.json", out.json.dump(2) + "\n");
      WriteFileAtomic(run_dir / "history.csv", out.history_csv);
      WriteFileAtomic(run_dir / "gains.csv", out.gains_csv);
      config::RunConfig tuned = rc;
      for (int i = 0; i < report.best_natural.size(); ++i)
        SetGain(&tuned.controller, rc.tuning.gains[i].name, report.best_natural[i]);
      per_seed.push_back(MeasureController(tuned, repetitions, band, nullptr));
      results.push_back(out.json);
      const auto& best = out.json["best"];
      csv_row("tuned", e.name, std::to_string(static_cast<long>(seed)), per_seed.back(),
              gains_text(best["gains"], best["at_bound"], false), bound_text(best["at_bound"]));
    }
    if (per_seed.empty()) continue;
    size_t best_seed = 0;
    for (size_t k = 1; k < per_seed.size(); ++k)
      if (results[k]["best"]["J"].get<double>() < results[best_seed]["best"]["J"].get<double>())
        best_seed = k;
    // The figure's trajectory: the best seed's gains, recorded once more.
    config::RunConfig best_rc = e.rc;
    for (const auto& [name, v] : results[best_seed]["best"]["gains"].items())
      SetGain(&best_rc.controller, name, v.get<double>());
    Trajectory tr;
    MeasureController(best_rc, 0, band, &tr);
    tuned_tr.push_back(tr);
    auto col = [&](double ControllerMetrics::*f) {
      std::vector<double> v;
      for (const auto& x : per_seed) v.push_back(x.*f);
      return v;
    };
    const auto& bb = results[best_seed]["best"];
    for (const auto& [name, v] : bb["at_bound"].items())
      any_at_bound = any_at_bound || v.is_string();
    md << "| " << e.name << " | " << Spread(col(&ControllerMetrics::att_settle), 3) << " | "
       << Spread(col(&ControllerMetrics::att_over), 3) << " | "
       << Spread(col(&ControllerMetrics::alt_settle), 3) << " | "
       << Spread(col(&ControllerMetrics::alt_over), 3) << " | "
       << Spread(col(&ControllerMetrics::J), 5) << " | "
       << Spread(col(&ControllerMetrics::SIVCL), 4) << " | "
       << Spread(col(&ControllerMetrics::SST), 4) << " | "
       << Spread(col(&ControllerMetrics::SLRS), 4) << " | "
       << Spread(col(&ControllerMetrics::run_ms), 3) << " | "
       << gains_text(bb["gains"], bb["at_bound"], true) << " |\n";
  }
  if (tune && any_at_bound)
    md << "\n\\* at a bound of its box (within 1 % of the box on its search scale): the box, not "
          "the cost, chose it.\n";

  md << (tune ? "\n## Published gains (each config's own)\n\n" : "") << header;
  std::vector<Trajectory> published_tr;
  for (const Entry& e : entries) {
    Trajectory tr;
    const ControllerMetrics x = MeasureController(e.rc, repetitions, band, &tr);
    published_tr.push_back(tr);
    nlohmann::ordered_json gains = nlohmann::ordered_json::object();
    for (const TunedGain& g : e.rc.tuning.gains) gains[g.name] = GetGain(e.rc.controller, g.name);
    csv_row("published", e.name, "", x, gains_text(gains, {}, false), "");
    md << "| " << e.name << " | "
       << (std::isnan(x.att_settle) ? "never" : Significant(x.att_settle, 3)) << " | "
       << Significant(x.att_over, 3) << " | "
       << (std::isnan(x.alt_settle) ? "never" : Significant(x.alt_settle, 3)) << " | "
       << Significant(x.alt_over, 3) << " | " << Significant(x.J, 5) << " | "
       << Significant(x.SIVCL, 4) << " | " << Significant(x.SST, 4) << " | "
       << Significant(x.SLRS, 4) << " | " << Significant(x.run_ms, 3) << " | "
       << gains_text(gains, {}, true) << " |\n";
  }
  std::vector<std::string> names;
  for (const Entry& e : entries) names.push_back(e.name);
  WriteFileAtomic(dir / "controllers.csv", csv.str());
  WriteFileAtomic(dir / "controllers.md", md.str());
  WriteFileAtomic(dir / "overlay_published.csv", OverlayCsv(names, published_tr));
  if (tune && tuned_tr.size() == entries.size())
    WriteFileAtomic(dir / "overlay.csv", OverlayCsv(names, tuned_tr));
  std::cout << md.str() << "\nresults in " << dir.string() << "/\n";
  return InterruptRequested() ? InterruptExitCode() : 0;
}

}  // namespace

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

int RunCompare(const CompareArgs& args) {
  config::CompareSpec spec = config::LoadCompareSpec(args.config, args.overrides);
  CheckOutputDir(ResolveOutputDir(args.out, "compare"), args.force);  // before any work
  fs::path created;
  const PrepareDir prepare = [&] {
    return PrepareOutputDir(args.out, args.force, "compare", &created);
  };
  InstallInterruptHandlers();
  try {
    if (auto* c = std::get_if<config::ControllerComparison>(&spec.comparison))
      return CompareControllers(std::move(*c), spec, args, prepare);
    return CompareOptimizers(std::get<config::OptimizerComparison>(spec.comparison), spec, args,
                             prepare);
  } catch (const config::ConfigError&) {  // a refusal only a run could find: exit 2 leaves nothing
    DiscardOutputDir(created);
    throw;
  } catch (const std::invalid_argument&) {
    DiscardOutputDir(created);
    throw;
  }
}

}  // namespace quadtune::cli
