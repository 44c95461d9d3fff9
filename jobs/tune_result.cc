#include "quadtune/jobs/tune_result.h"

#include <cmath>

#include "quadtune/jobs/metrics_json.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/version.h"
#include "quadtune/problems/requirement.h"

namespace quadtune::jobs {
namespace {

nlohmann::ordered_json GainsJson(const TuneReport& r, bool best) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (const TunedGainReport& t : r.gains) g[t.gain.name] = best ? t.best : t.initial;
  return g;
}

nlohmann::ordered_json NamedGains(const std::vector<TunedGain>& gains, const Eigen::VectorXd& x) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (size_t i = 0; i < gains.size(); ++i) g[gains[i].name] = x[static_cast<Eigen::Index>(i)];
  return g;
}

// A J that may not exist (a failed run: +inf) as a number or null.
nlohmann::ordered_json MaybeJ(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

// result.json's "robustness": the figures, then the flags.
nlohmann::ordered_json RobustnessJson(const Robustness& r, const TuneReport& report) {
  std::vector<TunedGain> gains;
  for (const TunedGainReport& g : report.gains) gains.push_back(g.gain);
  nlohmann::ordered_json j;
  j["printed_digits"] = r.printed_digits;
  j["printed_gains"] = NamedGains(gains, r.printed_gains);
  j["J_printed"] = MaybeJ(r.J_printed);
  j["J_printed_relative"] = r.RelativeToBest(r.J_printed);
  j["directions"] = r.directions;
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (const PerturbationLevel& p : r.perturbations)
    per.push_back({{"relative", p.relative},
                   {"worst_J", MaybeJ(p.worst_J)},
                   {"worst_relative", r.RelativeToBest(p.worst_J)},
                   {"worst_gains", NamedGains(gains, p.worst_gains)}});
  j["perturbations"] = per;
  j["fragile"] = r.fragile();
  j["fragile_above_relative"] = kFragileRelative;
  j["candidates"] = r.candidates;
  j["candidate_source"] = r.candidate_source;
  j["nominal_best"] = {{"J", r.best_J}, {"worst_J", r.best_worst_J}};
  nlohmann::ordered_json at_bound = nlohmann::ordered_json::object();
  for (size_t i = 0; i < gains.size(); ++i) {
    const std::string side = AtBound(gains[i], r.robust_gains[static_cast<Eigen::Index>(i)]);
    at_bound[gains[i].name] =
        side.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(side);
  }
  j["flattest_candidate"] = {{"gains", NamedGains(gains, r.robust_gains)},
                             {"J", r.robust_J},
                             {"worst_J", r.robust_worst_J},
                             {"rank", r.robust_rank},
                             {"same_as_best", r.robust_rank == 0},
                             {"at_bound", at_bound}};
  j["evaluations"] = r.evaluations;
  j["wall_time_s"] = r.wall_time_s;
  j["flags"] = r.flags;
  return j;
}

}  // namespace

std::string TuneStatus(const TuneReport& r) {
  return r.interrupted ? std::string("interrupted") : optim::ToString(r.result.status);
}

double TuneComponent(const TuneReport& r, size_t i) {
  return r.result.best_components.size() == 3 ? r.result.best_components[i] : NAN;
}

nlohmann::ordered_json TuneResultJson(const TuneReport& r) {
  nlohmann::ordered_json j;
  j["optimizer"] = r.result.optimizer;
  j["seed"] = r.result.seed;
  j["threads"] = r.threads;
  j["evaluations"] = r.result.evaluations;
  j["iterations"] = r.result.iterations;
  j["wall_time_s"] = r.result.wall_time_seconds;
  j["status"] = TuneStatus(r);
  j["message"] = r.result.message;
  j["cost_kind"] = ToString(r.cost_kind);
  // Only for cost.references: auto (config.resolved.yaml says `auto`; the
  // numbers it resolved to are here), so other results keep their keys.
  if (r.cost_references.enabled) j["cost_references"] = CostReferencesJson(r.cost_references);
  j["feasible"] = r.result.feasible;
  nlohmann::ordered_json best;
  best["gains"] = GainsJson(r, true);
  best["J"] = JsonNumber(r.result.best_cost);
  for (size_t i = 0; i < 3; ++i)
    best[i == 0 ? "SIVCL" : i == 1 ? "SST" : "SLRS"] = JsonNumber(TuneComponent(r, i));
  nlohmann::ordered_json at_bound = nlohmann::ordered_json::object();
  for (const TunedGainReport& t : r.gains)
    at_bound[t.gain.name] =
        t.at_bound.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(t.at_bound);
  best["at_bound"] = at_bound;
  j["best"] = best;
  j["initial"] = {{"gains", GainsJson(r, false)},
                  {"J", JsonNumber(r.initial_cost)},
                  {"feasible", r.initial_feasible}};
  nlohmann::ordered_json constraints = nlohmann::ordered_json::array();
  for (const ConstraintReport& c : r.constraints) {
    nlohmann::ordered_json entry = {
        {"name", c.name}, {"value", c.value}, {"limit", c.limit}, {"margin", c.margin}};
    if (c.requirement) {
      entry["metric"] = c.requirement->metric;
      entry["bound"] = c.requirement->bound == Requirement::Bound::kMin ? "min" : "max";
      entry["met"] = c.margin >= 0.0;
    }
    constraints.push_back(entry);
  }
  j["constraints"] = constraints;
  const ModalSummary& modes = r.hover_modes;
  nlohmann::ordered_json eig = nlohmann::ordered_json::array();
  for (const auto& l : modes.eigenvalues) eig.push_back({l.real(), l.imag()});
  j["linearization"] = {
      {"at", "hover at the z reference, level (GAC: R_d), no disturbance, nominal parameters"},
      {"slowest_mode", {{"re", modes.slowest.real()}, {"im", modes.slowest.imag()}}},
      {"slowest_damping", modes.slowest_damping},
      {"slowest_time_constant_s", modes.slowest_time_constant_s},
      // What the hover.* requirements read (problems/requirement.h).
      {"min_damping", JsonNumber(HoverMetrics(modes).Number("hover.min_damping").value_or(NAN))},
      {"unstable_modes", modes.unstable_modes},
      {"marginal_modes", modes.marginal_modes},
      {"eigenvalues", eig}};
  j["scenarios"] = r.scenarios;
  j["aggregation"] = ToString(r.aggregation);
  // Only a tuning with a gain tolerance has the key, so that every other
  // result.json keeps its form.
  if (r.gain_members > 1)
    j["gain_tolerance"] = {{"relative", r.gain_tolerance},
                           {"gain_sets", r.gain_members},
                           {"J_own_gains", JsonNumber(r.J_own_gains)}};
  j["diverged_candidates"] = r.diverged_candidates;
  j["flat_first_generation"] = r.flat_first_generation;
  j["instruction_set"] = r.instruction_set;
  j["lanes"] = r.lanes;
  j["config"] = r.config_source;
  j["config_sha256"] = r.config_sha256;
  j["quadtune_version"] = Version();
  if (r.robustness) j["robustness"] = RobustnessJson(*r.robustness, r);
  return j;
}

}  // namespace quadtune::jobs
