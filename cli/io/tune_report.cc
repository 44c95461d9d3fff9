#include "cli/io/tune_report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "cli/io/output.h"
#include "quadtune/jobs/metrics_json.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/robustness.h"
#include "quadtune/jobs/tune_result.h"
#include "quadtune/jobs/version.h"

namespace quadtune::cli {
namespace {

// A cost as the reader sees it: "n/a" when there is none.
std::string CostText(double v, int digits) {
  return std::isfinite(v) ? (digits > 0 ? jobs::Significant(v, digits) : FormatDouble(v)) : "n/a";
}

// The warning for TuneReport::flat_first_generation, in the summary and gains.md.
std::string FlatFirstGenerationWarning() {
  return "warning: every point of the first generation cost " +
         jobs::Significant(kFinishedCostCap) +
         " or more (the cap of a finished run's J, or a diverged run), so the search had no "
         "slope to follow: check the cost weights and references (a J that overflows is "
         "capped), the gains' box and the simulation's envelope";
}

// The summary's lines about bounds and robustness, for the terminal
// (kSummaryDigits) or gains.md (full precision, and result.json's flags).
std::vector<std::string> ReportLines(const jobs::TuneReport& report, bool markdown) {
  std::vector<std::string> lines;
  for (const jobs::TunedGainReport& g : report.gains)
    if (!g.at_bound.empty())
      lines.push_back("warning: " + jobs::AtBoundWarning(g.gain.name, g.at_bound));
  if (!report.robustness) return lines;
  const jobs::Robustness& r = *report.robustness;
  auto text = [markdown](double v) { return markdown ? FormatDouble(v) : jobs::Significant(v); };
  // A J that a failed run leaves without a value: "-".
  auto maybe = [&text](double v) { return std::isfinite(v) ? text(v) : std::string("-"); };
  std::ostringstream printed;
  printed << "J at the gains as printed (" << r.printed_digits
          << " digits): " << maybe(r.J_printed);
  std::ostringstream worst;
  worst << "worst J with the gains moved by";
  bool first = true;
  for (const jobs::PerturbationLevel& p : r.perturbations) {
    worst << (first ? " +-" : "; +-") << jobs::Percent(p.relative) << " %: " << maybe(p.worst_J);
    first = false;
  }
  worst << " (" << r.directions << ")";
  std::ostringstream robust;
  if (r.robust_rank == 0) {
    robust << "flattest final candidate: the best itself (lowest worst J, "
           << text(r.robust_worst_J) << ", of " << r.candidates
           << " candidates: " << r.candidate_source << ")";
  } else {
    robust << "flattest final candidate (lowest worst J of " << r.candidates << " candidates, "
           << r.candidate_source << "): J " << text(r.robust_J) << ", worst J "
           << text(r.robust_worst_J) << " (the best's worst J: " << text(r.best_worst_J)
           << "); gains";
    for (size_t i = 0; i < report.gains.size(); ++i)
      robust << " " << report.gains[i].gain.name << " "
             << text(r.robust_gains[static_cast<Eigen::Index>(i)]);
  }
  lines.push_back(printed.str());
  lines.push_back(worst.str());
  lines.push_back(robust.str());
  // gains.md repeats result.json's flags; the terminal writes them anew from
  // the same figures, to its 6 digits.
  if (markdown) {
    for (const std::string& f : r.flags) lines.push_back("warning: " + f);
  } else if (std::isfinite(report.result.best_cost)) {
    auto value = [](double v) { return std::isfinite(v) ? v : std::nan(""); };
    std::vector<double> levels, worst_J;
    for (const jobs::PerturbationLevel& p : r.perturbations) {
      levels.push_back(p.relative);
      worst_J.push_back(value(p.worst_J));
    }
    for (const std::string& f :
         jobs::FragilityFlags(report.result.best_cost, value(r.J_printed), levels, worst_J, text))
      lines.push_back("warning: " + f);
  }
  // A fragile nominal optimum: name the workflow that tunes it away, not
  // only the full-precision gains.
  if (!markdown && r.fragile() && report.gain_members == 1)
    lines.push_back(
        "hint: for gains that hold, tune against gain error and a plant spread: add "
        "tuning.robust: {gain_tolerance: 0.01} and a scenarios: set to this config "
        "(configs/roac_setpoint_robust.yaml and configs/crazyflie_robust_tune.yaml do; "
        "README, \"Gains that hold\")");
  return lines;
}

}  // namespace

Table TuneHistoryTable(const jobs::TuneReport& r) {
  Table t(std::vector<std::string>{"evaluations", "best_J", "iteration"});
  for (const optim::HistoryEntry& h : r.result.history)
    t.AddRow({Table::Count(h.evaluations), Table::Number(h.best_cost), Table::Count(h.iteration)});
  return t;
}

Table TunedGainsTable(const jobs::TuneReport& r) {
  Table t(std::vector<std::string>{"gain", "value", "initial", "lower", "upper", "scale",
                                   "at_bound", "flattest_candidate_value"});
  for (const jobs::TunedGainReport& g : r.gains)
    t.AddRow({g.gain.name, g.best, g.initial, g.gain.lower, g.gain.upper,
              std::string(g.gain.log_scale ? "log" : "linear"), g.at_bound, g.robust});
  return t;
}

namespace {

// gains.md: a file, so full precision.
std::string GainsMarkdown(const jobs::TuneReport& r, const nlohmann::ordered_json& json) {
  Table gains(std::vector<Table::Column>{
      {"gain"}, {"tuned", 0}, {"start", 0}, {"lower", 0}, {"upper", 0}, {"scale"}});
  for (const jobs::TunedGainReport& g : r.gains)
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
  for (const jobs::ConstraintReport& c : r.constraints)
    md << "\nConstraint " << c.name << ": value " << FormatDouble(c.value) << ", limit "
       << FormatDouble(c.limit) << ", margin " << FormatDouble(c.margin) << ".\n";
  if (r.flat_first_generation) md << "\n" << FlatFirstGenerationWarning() << "\n";
  for (const std::string& l : ReportLines(r, true)) md << "\n" << l << "\n";
  return md.str();
}

}  // namespace

TuneFiles RenderTuneReport(const jobs::TuneReport& r) {
  TuneFiles f;
  f.json = jobs::TuneResultJson(r);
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

void PrintTuneSummary(const jobs::TuneReport& r, std::ostream& os) {
  const int d = jobs::kSummaryDigits;
  os << "tuned '" << r.scenario_name << "' with " << r.result.optimizer << " (seed "
     << r.result.seed << ", " << r.threads << " threads, " << ToString(r.cost_kind)
     << " cost): " << jobs::TuneStatus(r) << " after " << r.result.evaluations << " evaluations in "
     << std::fixed << std::setprecision(2) << r.result.wall_time_seconds << " s\n"
     << std::defaultfloat;
  os << "  J: " << CostText(r.initial_cost, d)
     << (r.initial_feasible ? " (start) -> " : " (start, infeasible) -> ")
     << CostText(r.result.best_cost, d) << " (SIVCL " << CostText(jobs::TuneComponent(r, 0), d)
     << ", SST " << CostText(jobs::TuneComponent(r, 1), d) << ", SLRS "
     << CostText(jobs::TuneComponent(r, 2), d) << ")\n";
  if (r.gain_members > 1)
    os << "  J is the " << ToString(r.aggregation) << " over " << r.scenarios << " scenarios x "
       << r.gain_members << " gain sets (the gains, and moved by +-"
       << jobs::Percent(r.gain_tolerance)
       << " %); at the gains alone: " << CostText(r.J_own_gains, d) << "\n";
  os << "\n  gain            tuned         start\n";
  for (const jobs::TunedGainReport& g : r.gains)
    os << "  " << std::left << std::setw(14) << g.gain.name << "  " << std::setw(12)
       << jobs::Significant(g.best, d) << "  " << jobs::Significant(g.initial, d) << std::right
       << "\n";
  os << "  closed loop at hover: slowest mode "
     << jobs::Significant(r.hover_modes.slowest.real(), d) << " (damping "
     << jobs::Significant(r.hover_modes.slowest_damping, d) << "), min damping "
     << jobs::Significant(HoverMetrics(r.hover_modes).Number("hover.min_damping").value_or(NAN), d)
     << ", " << r.hover_modes.unstable_modes << " unstable modes\n";
  for (const jobs::ConstraintReport& c : r.constraints) {
    os << "  " << (c.requirement ? "requirement " : "constraint ") << c.name << ": ";
    if (c.requirement)
      os << "value " << (std::isnan(c.value) ? std::string("none") : jobs::Significant(c.value, d))
         << ", ";
    os << "margin " << jobs::Significant(c.margin, d)
       << (c.requirement && !(c.margin >= 0.0) ? " (NOT MET)" : "") << "\n";
  }
  if (r.flat_first_generation) os << "  " << FlatFirstGenerationWarning() << "\n";
  for (const std::string& l : ReportLines(r, false)) os << "  " << l << "\n";
}

}  // namespace quadtune::cli
