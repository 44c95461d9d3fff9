#include "cli/io/evaluate_report.h"

#include <sstream>

#include "cli/io/output.h"
#include "quadtune/core/format.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/robustness.h"

namespace quadtune::cli {

std::string EvaluateCsv(const jobs::EvaluateReport& report) {
  std::ostringstream csv;
  csv << "mode,sample,J,diverged\n";
  for (const jobs::EvaluateModeReport& m : report.modes)
    for (size_t i = 0; i < m.costs.size(); ++i)
      csv << m.mode << "," << i + 1 << "," << FormatDouble(m.costs[i]) << ","
          << (m.sample_diverged[i] ? "true" : "false") << "\n";
  return csv.str();
}

void WriteEvaluateFiles(const std::filesystem::path& dir, const jobs::EvaluateReport& report) {
  WriteFileAtomic(dir / "evaluate.csv", EvaluateCsv(report));
  WriteFileAtomic(dir / "evaluate.json",
                  jobs::EvaluateJson(report).dump(2) + "\n");  // last: complete
}

void PrintEvaluateSummary(const jobs::EvaluateReport& report, std::ostream& os) {
  os << "evaluated "
     << (report.gains_from.empty() ? std::string("the config's gains") : report.gains_from)
     << " on " << report.samples << " held-out scenarios (seed " << report.seed
     << (report.default_distributions ? ", default distributions" : "") << ")\n";
  // What the held-out set is, so that a reader can tell which plants the
  // numbers speak for.
  for (const auto& [name, distribution] : report.held_out)
    os << "  held out: " << name << " " << distribution << "\n";
  os << "  the factors multiply " << report.factors_multiply << "\n";
  if (report.gain_tolerance > 0.0) {
    os << "  gain error: each sample flies";
    for (const std::string& g : report.perturbed_gains) os << " " << g;
    os << " times (1 + u), u uniform in +-" << jobs::Percent(report.gain_tolerance) << " %\n";
  }
  for (const jobs::EvaluateModeReport& m : report.modes) {
    os << "  " << m.mode << ": mean J " << jobs::Significant(m.mean_J) << ", worst "
       << jobs::Significant(m.worst_J) << ", CVaR(" << report.cvar_level << ") "
       << jobs::Significant(m.cvar_J) << ", diverged " << m.diverged << "\n";
  }
}

}  // namespace quadtune::cli
