#include "cli/io/tune_report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "cli/commands/robustness.h"
#include "cli/io/metrics_json.h"
#include "cli/io/numbers.h"
#include "cli/io/output.h"
#include "cli/version.h"

namespace quadtune::cli {
namespace {

nlohmann::ordered_json GainsJson(const TuneReport& r, bool best) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (const TunedGainReport& t : r.gains) g[t.gain.name] = best ? t.best : t.initial;
  return g;
}

// A cost as the reader sees it: "n/a" when there is none.
std::string CostText(double v, int digits) {
  return std::isfinite(v) ? (digits > 0 ? Significant(v, digits) : FormatDouble(v)) : "n/a";
}

std::string Status(const TuneReport& r) {
  return r.interrupted ? std::string("interrupted") : optim::ToString(r.result.status);
}

double Component(const TuneReport& r, size_t i) {
  return r.result.best_components.size() == 3 ? r.result.best_components[i] : NAN;
}

// The warning for TuneReport::flat_first_generation, in the summary and gains.md.
std::string FlatFirstGenerationWarning() {
  return "warning: every point of the first generation cost " + Significant(kFinishedCostCap) +
         " or more (the cap of a finished run's J, or a diverged run), so the search had no "
         "slope to follow: check the cost weights and references (a J that overflows is "
         "capped), the gains' box and the simulation's envelope";
}

}  // namespace

nlohmann::ordered_json TuneResultJson(const TuneReport& r) {
  nlohmann::ordered_json j;
  j["optimizer"] = r.result.optimizer;
  j["seed"] = r.result.seed;
  j["threads"] = r.threads;
  j["evaluations"] = r.result.evaluations;
  j["iterations"] = r.result.iterations;
  j["wall_time_s"] = r.result.wall_time_seconds;
  j["status"] = Status(r);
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
    best[i == 0 ? "SIVCL" : i == 1 ? "SST" : "SLRS"] = JsonNumber(Component(r, i));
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
  j["diverged_candidates"] = r.diverged_candidates;
  j["flat_first_generation"] = r.flat_first_generation;
  j["instruction_set"] = r.instruction_set;
  j["lanes"] = r.lanes;
  j["config"] = r.config_source;
  j["config_sha256"] = r.config_sha256;
  j["quadtune_version"] = kVersion;
  if (!r.robustness.is_null()) j["robustness"] = r.robustness;
  return j;
}

Table TuneHistoryTable(const TuneReport& r) {
  Table t(std::vector<std::string>{"evaluations", "best_J", "iteration"});
  for (const optim::HistoryEntry& h : r.result.history)
    t.AddRow({Table::Count(h.evaluations), Table::Number(h.best_cost), Table::Count(h.iteration)});
  return t;
}

Table TunedGainsTable(const TuneReport& r) {
  Table t(std::vector<std::string>{"gain", "value", "initial", "lower", "upper", "scale",
                                   "at_bound", "robust_value"});
  for (const TunedGainReport& g : r.gains)
    t.AddRow({g.gain.name, g.best, g.initial, g.gain.lower, g.gain.upper,
              std::string(g.gain.log_scale ? "log" : "linear"), g.at_bound, g.robust});
  return t;
}

namespace {

// gains.md: a file, so full precision.
std::string GainsMarkdown(const TuneReport& r, const nlohmann::ordered_json& json) {
  Table gains(std::vector<Table::Column>{
      {"gain"}, {"tuned", 0}, {"start", 0}, {"lower", 0}, {"upper", 0}, {"scale"}});
  for (const TunedGainReport& g : r.gains)
    gains.AddRow({g.gain.name, g.best, g.initial, g.gain.lower, g.gain.upper,
                  std::string(g.gain.log_scale ? "log" : "linear")});
  const ModalSummary& modes = r.hover_modes;
  std::ostringstream md;
  md << "# Tuned gains: " << r.scenario_name << "\n\n" << gains.Markdown();
  md << "\nJ = " << CostText(r.result.best_cost, 0) << " (" << ToString(r.cost_kind) << " cost), "
     << r.result.evaluations << " evaluations, " << r.result.optimizer << ", seed " << r.result.seed
     << ".\n\n"
     << "Closed loop linearised at hover: slowest decaying mode "
     << FormatDouble(modes.slowest.real()) << (modes.slowest.imag() >= 0 ? " + " : " - ")
     << FormatDouble(std::fabs(modes.slowest.imag())) << "i (damping "
     << FormatDouble(modes.slowest_damping) << ", time constant "
     << FormatDouble(modes.slowest_time_constant_s) << " s); " << modes.unstable_modes
     << " unstable and " << modes.marginal_modes
     << " marginal modes (integrators: horizontal position, adaptive estimates, the rotation's "
        "redundant directions).\n";
  for (const ConstraintReport& c : r.constraints)
    md << "\nConstraint " << c.name << ": value " << FormatDouble(c.value) << ", limit "
       << FormatDouble(c.limit) << ", margin " << FormatDouble(c.margin) << ".\n";
  if (r.flat_first_generation) md << "\n" << FlatFirstGenerationWarning() << "\n";
  md << TuneReportMarkdown(json);
  return md.str();
}

}  // namespace

TuneFiles RenderTuneReport(const TuneReport& r) {
  TuneFiles f;
  f.json = TuneResultJson(r);
  f.history_csv = TuneHistoryTable(r).Csv();
  f.gains_csv = TunedGainsTable(r).Csv();
  f.gains_md = GainsMarkdown(r, f.json);
  f.resolved_yaml = r.resolved_yaml;
  return f;
}

std::vector<std::filesystem::path> TuneFileNames() {
  return {"config.resolved.yaml", "checkpoint.json", "history.csv", "gains.csv", "gains.md",
          "result.json"};
}

void WriteTuneFiles(const std::filesystem::path& dir, const TuneFiles& f) {
  WriteFileAtomic(dir / "history.csv", f.history_csv);
  WriteFileAtomic(dir / "gains.csv", f.gains_csv);
  WriteFileAtomic(dir / "gains.md", f.gains_md);
  WriteFileAtomic(dir / "result.json", f.json.dump(2) + "\n");  // last: the folder is complete
}

void PrintTuneSummary(const TuneReport& r, std::ostream& os) {
  const int d = kSummaryDigits;
  os << "tuned '" << r.scenario_name << "' with " << r.result.optimizer << " (seed "
     << r.result.seed << ", " << r.threads << " threads, " << ToString(r.cost_kind)
     << " cost): " << Status(r) << " after " << r.result.evaluations << " evaluations in "
     << std::fixed << std::setprecision(2) << r.result.wall_time_seconds << " s\n"
     << std::defaultfloat;
  os << "  J: " << CostText(r.initial_cost, d)
     << (r.initial_feasible ? " (start) -> " : " (start, infeasible) -> ")
     << CostText(r.result.best_cost, d) << " (SIVCL " << CostText(Component(r, 0), d) << ", SST "
     << CostText(Component(r, 1), d) << ", SLRS " << CostText(Component(r, 2), d) << ")\n\n";
  os << "  gain            tuned         start\n";
  for (const TunedGainReport& g : r.gains)
    os << "  " << std::left << std::setw(14) << g.gain.name << "  " << std::setw(12)
       << Significant(g.best, d) << "  " << Significant(g.initial, d) << std::right << "\n";
  os << "  closed loop at hover: slowest mode " << Significant(r.hover_modes.slowest.real(), d)
     << " (damping " << Significant(r.hover_modes.slowest_damping, d) << "), min damping "
     << Significant(HoverMetrics(r.hover_modes).Number("hover.min_damping").value_or(NAN), d)
     << ", " << r.hover_modes.unstable_modes << " unstable modes\n";
  for (const ConstraintReport& c : r.constraints) {
    os << "  " << (c.requirement ? "requirement " : "constraint ") << c.name << ": ";
    if (c.requirement)
      os << "value " << (std::isnan(c.value) ? std::string("none") : Significant(c.value, d))
         << ", ";
    os << "margin " << Significant(c.margin, d)
       << (c.requirement && !(c.margin >= 0.0) ? " (NOT MET)" : "") << "\n";
  }
  if (r.flat_first_generation) os << "  " << FlatFirstGenerationWarning() << "\n";
  PrintTuneReport(TuneResultJson(r), os);
}

}  // namespace quadtune::cli
