#include "cli/io/evaluate_report.h"

#include <sstream>

#include "cli/io/numbers.h"
#include "cli/io/output.h"
#include "quadtune/core/format.h"

namespace quadtune::cli {

nlohmann::ordered_json EvaluateJson(const EvaluateReport& report) {
  nlohmann::ordered_json j;
  j["config"] = report.config_source;
  j["gains_from"] = report.gains_from;
  j["samples"] = report.samples;
  j["seed"] = report.seed;
  j["cost_kind"] = ToString(report.cost_kind);
  j["default_distributions"] = report.default_distributions;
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

std::string EvaluateCsv(const EvaluateReport& report) {
  std::ostringstream csv;
  csv << "mode,sample,J,diverged\n";
  for (const EvaluateModeReport& m : report.modes)
    for (size_t i = 0; i < m.costs.size(); ++i)
      csv << m.mode << "," << i + 1 << "," << FormatDouble(m.costs[i]) << ","
          << (m.sample_diverged[i] ? "true" : "false") << "\n";
  return csv.str();
}

void WriteEvaluateFiles(const std::filesystem::path& dir, const EvaluateReport& report) {
  WriteFileAtomic(dir / "evaluate.csv", EvaluateCsv(report));
  WriteFileAtomic(dir / "evaluate.json", EvaluateJson(report).dump(2) + "\n");  // last: complete
}

void PrintEvaluateSummary(const EvaluateReport& report, std::ostream& os) {
  os << "evaluated "
     << (report.gains_from.empty() ? std::string("the config's gains") : report.gains_from)
     << " on " << report.samples << " held-out scenarios (seed " << report.seed
     << (report.default_distributions ? ", default distributions" : "") << ")\n";
  for (const EvaluateModeReport& m : report.modes) {
    os << "  " << m.mode << ": mean J " << Significant(m.mean_J) << ", worst "
       << Significant(m.worst_J) << ", CVaR(" << report.cvar_level << ") " << Significant(m.cvar_J)
       << ", diverged " << m.diverged << "\n";
  }
}

}  // namespace quadtune::cli
