#include "cli/io/compare_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cli/io/output.h"
#include "quadtune/jobs/numbers.h"

namespace quadtune::cli {
namespace {

std::string OptimizerMarkdown(const jobs::OptimizerComparisonReport& r) {
  std::ostringstream md;
  md << "# Optimiser comparison: " << r.source << "\n\n"
     << "Budget " << r.budget << " evaluations per run, " << r.seeds << " seeds, " << r.cost_kind
     << " cost. Target J = " << jobs::Significant(r.target_J) << " (best J of any run "
     << jobs::Significant(r.best_J) << " + " << r.target_relative * 100
     << " %). NLopt evaluates one point at a time (serially), so its wall times are not"
     << " comparable with the batch-parallel PSO and Ipopt gradients.\n\n";
  Table t(std::vector<Table::Column>{{"optimizer"},
                                     {"runs"},
                                     {"median J [95 % CI]"},
                                     {"min J"},
                                     {"max J"},
                                     {"reached target"},
                                     {"median evals to target"},
                                     {"median wall s", 3},
                                     {"min margin"},
                                     {"runs at a bound"}});
  bool any_at_bound = false;
  for (const jobs::OptimizerSummary& s : r.summaries) {
    std::string bounds = std::to_string(s.runs_at_bound) + "/" + std::to_string(s.runs);
    for (size_t b = 0; b < s.bound_gains.size(); ++b)
      bounds += (b ? ", " : " (") + s.bound_gains[b];
    if (!s.bound_gains.empty()) bounds += ")\\*", any_at_bound = true;
    t.AddRow({s.optimizer, Table::Count(s.runs),
              jobs::Significant(s.median_J) + " [" + jobs::Significant(s.ci_low) + ", " +
                  jobs::Significant(s.ci_high) + "]",
              Table::Number(s.min_J), Table::Number(s.max_J),
              std::to_string(s.reached_target) + "/" + std::to_string(s.runs),
              Table::Number(s.median_evals_to_target), Table::Number(s.median_wall_time_s),
              Table::Number(s.min_constraint_margin), bounds});
  }
  md << t.Markdown();
  if (any_at_bound)
    md << "\n\\* runs whose best has a gain within 1 % of a bound of its box (on its search "
          "scale): the box, not the cost, chose it.\n";
  return md.str();
}

// "name=value;..." (CSV) or "name value, ..." with a gain at a bound marked
// "\*" (Markdown), values to 6 significant digits.
std::string GainsText(const std::vector<std::pair<std::string, double>>& gains,
                      const std::vector<std::pair<std::string, std::string>>& at_bound,
                      bool markdown) {
  std::string s;
  for (const auto& [name, v] : gains) {
    s += (s.empty()  ? ""
          : markdown ? ", "
                     : ";") +
         name + (markdown ? " " : "=") + jobs::Significant(v);
    if (markdown)
      for (const auto& [bound_name, side] : at_bound)
        if (bound_name == name && !side.empty()) {
          s += "\\*";
          break;
        }
  }
  return s;
}

// "gain=side;..." for the gains at a bound.
std::string BoundText(const std::vector<std::pair<std::string, std::string>>& at_bound) {
  std::string s;
  for (const auto& [name, side] : at_bound)
    if (!side.empty()) s += (s.empty() ? "" : ";") + name + "=" + side;
  return s;
}

// Median [min, max] of the finite values to `precision` significant digits,
// "(k never)" after it for the others; "never" when none is finite.
std::string Spread(const std::vector<double>& v, int precision) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.empty()) return "never";
  std::string s =
      jobs::Significant(jobs::Median(finite), precision) + " [" +
      jobs::Significant(*std::min_element(finite.begin(), finite.end()), precision) + ", " +
      jobs::Significant(*std::max_element(finite.begin(), finite.end()), precision) + "]";
  if (finite.size() < v.size()) s += " (" + std::to_string(v.size() - finite.size()) + " never)";
  return s;
}

// The two Markdown tables' columns: the tuned table's cells are spreads
// (text), the published table's numbers, to these digits.
std::vector<Table::Column> ControllerColumns() {
  return {{"controller"},
          {"attitude settling s", 3, "never"},
          {"attitude overshoot %", 3},
          {"altitude settling s", 3, "never"},
          {"altitude overshoot %", 3},
          {"J", 5},
          {"SIVCL", 4},
          {"SST", 4},
          {"SLRS", 4},
          {"run time ms", 3},
          {"gains"}};
}

std::string ControllerMarkdown(const jobs::ControllerComparisonReport& r) {
  const config::SettlingBand& band = r.settling;
  const bool tune = r.tune.present;
  std::ostringstream md;
  md << "# Controller comparison: " << r.source << "\n\n"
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
     << r.repetitions << " repetitions (this machine, C++; the thesis reports MATLAB seconds).\n\n";
  bool any_at_bound = false;
  if (tune) {
    md << "## Tuned: " << r.tune.optimizer << ", " << r.tune.max_evaluations
       << " evaluations, seeds";
    for (double s : r.tune.seeds) md << " " << static_cast<long>(s);
    md << ", " << r.tune.cost_kind
       << " cost\n\nMedian [min, max] over the seeds; gains of the seed with the lowest J.\n\n";
    Table tuned(ControllerColumns());
    for (const jobs::TunedController& c : r.tuned) {
      auto col = [&c](double jobs::ControllerMeasurement::*f) {
        std::vector<double> v;
        for (const jobs::TunedControllerRun& run : c.runs) v.push_back(run.measured.*f);
        return v;
      };
      const jobs::TunedControllerRun& best = c.runs[c.best_run];
      for (const auto& ab : best.at_bound) any_at_bound = any_at_bound || !ab.second.empty();
      tuned.AddRow({c.name, Spread(col(&jobs::ControllerMeasurement::att_settle), 3),
                    Spread(col(&jobs::ControllerMeasurement::att_over), 3),
                    Spread(col(&jobs::ControllerMeasurement::alt_settle), 3),
                    Spread(col(&jobs::ControllerMeasurement::alt_over), 3),
                    Spread(col(&jobs::ControllerMeasurement::J), 5),
                    Spread(col(&jobs::ControllerMeasurement::SIVCL), 4),
                    Spread(col(&jobs::ControllerMeasurement::SST), 4),
                    Spread(col(&jobs::ControllerMeasurement::SLRS), 4),
                    Spread(col(&jobs::ControllerMeasurement::run_ms), 3),
                    GainsText(best.gains, best.at_bound, true)});
    }
    md << tuned.Markdown();
  }
  if (tune && any_at_bound)
    md << "\n\\* at a bound of its box (within 1 % of the box on its search scale): the box, not "
          "the cost, chose it.\n";
  md << (tune ? "\n## Published gains (each config's own)\n\n" : "");
  Table published(ControllerColumns());
  for (const jobs::PublishedController& c : r.published) {
    const jobs::ControllerMeasurement& x = c.measured;
    published.AddRow({c.name, Table::Number(x.att_settle), Table::Number(x.att_over),
                      Table::Number(x.alt_settle), Table::Number(x.alt_over), Table::Number(x.J),
                      Table::Number(x.SIVCL), Table::Number(x.SST), Table::Number(x.SLRS),
                      Table::Number(x.run_ms), GainsText(c.gains, {}, true)});
  }
  md << published.Markdown();
  return md.str();
}

std::vector<Table::Cell> MeasurementCells(const std::string& block, const std::string& name,
                                          const std::string& seed,
                                          const jobs::ControllerMeasurement& x,
                                          const std::string& gains, const std::string& at_bound) {
  return {block,
          name,
          seed,
          Table::Number(x.att_settle),
          Table::Number(x.alt_settle),
          Table::Number(x.att_over),
          Table::Number(x.alt_over),
          Table::Number(x.J),
          Table::Number(x.SIVCL),
          Table::Number(x.SST),
          Table::Number(x.SLRS),
          std::string(x.diverged ? "true" : "false"),
          Table::Number(x.run_ms),
          gains,
          at_bound};
}

}  // namespace

const std::string& CompareFiles::markdown() const {
  for (const auto& [name, content] : files)
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".md") == 0) return content;
  throw std::logic_error("CompareFiles: no Markdown file");
}

Table OptimizerSummaryTable(const jobs::OptimizerComparisonReport& r) {
  Table t(std::vector<std::string>{"optimizer", "runs", "median_J", "min_J", "max_J",
                                   "median_ci_low", "median_ci_high", "reached_target",
                                   "median_evals_to_target", "median_wall_time_s",
                                   "min_constraint_margin", "runs_at_bound"});
  for (const jobs::OptimizerSummary& s : r.summaries)
    t.AddRow({s.optimizer, Table::Count(s.runs), Table::Number(s.median_J), Table::Number(s.min_J),
              Table::Number(s.max_J), Table::Number(s.ci_low), Table::Number(s.ci_high),
              Table::Count(s.reached_target), Table::Number(s.median_evals_to_target),
              Table::Number(s.median_wall_time_s), Table::Number(s.min_constraint_margin),
              Table::Count(s.runs_at_bound)});
  return t;
}

Table OptimizerProfileTable(const jobs::OptimizerComparisonReport& r, bool convergence) {
  std::vector<std::string> columns = {"evaluations"};
  columns.insert(columns.end(), r.optimizers.begin(), r.optimizers.end());
  Table t(columns);
  for (size_t k = 0; k < r.evaluations.size(); ++k) {
    std::vector<Table::Cell> row = {Table::Count(r.evaluations[k])};
    for (size_t o = 0; o < r.optimizers.size(); ++o) {
      // A share always exists (0 without runs); a median J may not.
      if (convergence)
        row.push_back(Table::Number(r.median_best_J[k][o]));
      else
        row.push_back(r.reached_share[k][o]);
    }
    t.AddRow(std::move(row));
  }
  return t;
}

Table ControllersTable(const jobs::ControllerComparisonReport& r) {
  Table t(std::vector<std::string>{"block", "controller", "seed", "attitude_settling_time_s",
                                   "altitude_settling_time_s", "attitude_overshoot_pct",
                                   "altitude_overshoot_pct", "J", "SIVCL", "SST", "SLRS",
                                   "diverged", "run_time_ms", "gains", "at_bound"});
  for (const jobs::TunedController& c : r.tuned)
    for (const jobs::TunedControllerRun& run : c.runs)
      t.AddRow(MeasurementCells("tuned", c.name, std::to_string(run.seed), run.measured,
                                GainsText(run.gains, run.at_bound, false),
                                BoundText(run.at_bound)));
  for (const jobs::PublishedController& c : r.published)
    t.AddRow(
        MeasurementCells("published", c.name, "", c.measured, GainsText(c.gains, {}, false), ""));
  return t;
}

Table OverlayTable(const std::vector<std::string>& names, const jobs::ControllerOverlay& o) {
  std::vector<std::string> columns = {"t"};
  for (const std::string& n : names) {
    columns.push_back(n + "_z");
    columns.push_back(n + "_attitude_error_deg");
  }
  Table t(columns);
  for (size_t i = 0; i < o.t.size(); ++i) {
    // Every value as the trajectory holds it (a diverged run's too); a
    // trajectory that ended is empty.
    std::vector<Table::Cell> row = {o.t[i]};
    for (size_t k = 0; k < names.size(); ++k) {
      row.push_back(i < o.z[k].size() ? Table::Cell(o.z[k][i]) : Table::Missing{});
      row.push_back(i < o.attitude_error_deg[k].size() ? Table::Cell(o.attitude_error_deg[k][i])
                                                       : Table::Missing{});
    }
    t.AddRow(std::move(row));
  }
  return t;
}

CompareFiles RenderCompareReport(const jobs::CompareReport& report) {
  CompareFiles f;
  if (const auto* r = std::get_if<jobs::OptimizerComparisonReport>(&report)) {
    f.files = {{"compare.csv", OptimizerSummaryTable(*r).Csv()},
               {"compare.md", OptimizerMarkdown(*r)},
               {"data_profile.csv", OptimizerProfileTable(*r, false).Csv()},
               {"convergence.csv", OptimizerProfileTable(*r, true).Csv()}};
    return f;
  }
  const auto& r = std::get<jobs::ControllerComparisonReport>(report);
  f.files = {{"controllers.csv", ControllersTable(r).Csv()},
             {"controllers.md", ControllerMarkdown(r)},
             {"overlay_published.csv", OverlayTable(r.names, r.published_overlay).Csv()}};
  if (r.tuned_overlay)
    f.files.emplace_back("overlay.csv", OverlayTable(r.names, *r.tuned_overlay).Csv());
  return f;
}

void WriteCompareFiles(const std::filesystem::path& dir, const CompareFiles& f) {
  for (const auto& [name, content] : f.files) WriteFileAtomic(dir / name, content);
}

void PrintCompareSummary(const jobs::CompareReport& report, std::ostream& os) {
  if (const auto* r = std::get_if<jobs::OptimizerComparisonReport>(&report))
    os << OptimizerMarkdown(*r);
  else
    os << ControllerMarkdown(std::get<jobs::ControllerComparisonReport>(report));
}

}  // namespace quadtune::cli
