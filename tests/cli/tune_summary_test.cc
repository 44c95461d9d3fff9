// tune's report: the terminal summary is for a reader (kSummaryDigits
// significant digits), the files keep every digit, and both are functions of
// the same typed TuneReport (cli/io/tune_report.h).
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "cli/commands/tune.h"
#include "cli/io/tune_report.h"
#include "quadtune/core/format.h"
#include "quadtune/jobs/numbers.h"

namespace quadtune::cli {
namespace {

jobs::TuneReport ShortRoacTuning() {
  const config::RunConfig rc = config::LoadRunConfig(
      std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml",
      {"simulation.horizon=1", "tuning.max_evaluations=16", "tuning.pso.swarm_size=4"});
  TuneArgs args;
  args.quiet = true;
  return RunTuningCommand(rc, args);
}

// The number of significant digits of a decimal number's text.
int SignificantDigitsOf(std::string s) {
  if (const size_t e = s.find_first_of("eE"); e != std::string::npos) s = s.substr(0, e);
  std::string digits;
  for (char c : s)
    if (c >= '0' && c <= '9') digits += c;
  const size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? 1 : static_cast<int>(digits.size() - first);
}

TEST(TuneSummary, PrintsSixSignificantDigitsWhereTheFilesKeepEveryDigit) {
  const jobs::TuneReport report = ShortRoacTuning();
  std::ostringstream os;
  PrintTuneSummary(report, os);
  const std::string text = os.str();
  // Every number in the summary, times and counts included, has at most 6
  // significant digits (a count like 16 has 2).
  const std::regex number(R"([-+]?[0-9]+\.?[0-9]*(e[-+][0-9]+)?)");
  int numbers = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it, ++numbers)
    EXPECT_LE(SignificantDigitsOf(it->str()), jobs::kSummaryDigits) << it->str() << " in\n" << text;
  EXPECT_GT(numbers, 10);
  // The best J is printed rounded, and result.json keeps it exactly.
  EXPECT_NE(text.find("-> " + jobs::Significant(report.result.best_cost) + " (SIVCL"),
            std::string::npos)
      << text;
  const TuneFiles files = RenderTuneReport(report);
  EXPECT_EQ(files.json["best"]["J"].get<double>(), report.result.best_cost);
  EXPECT_GT(SignificantDigitsOf(FormatDouble(report.result.best_cost)), jobs::kSummaryDigits);
  // gains.csv holds the tuned gains in full (they read back exactly).
  for (const jobs::TunedGainReport& g : report.gains)
    EXPECT_NE(files.gains_csv.find(g.gain.name + "," + FormatDouble(g.best) + ","),
              std::string::npos);
}

TEST(TuneSummary, TheFilesAreFunctionsOfTheReportAlone) {
  const jobs::TuneReport report = ShortRoacTuning();
  const TuneFiles a = RenderTuneReport(report);
  const TuneFiles b = RenderTuneReport(report);
  EXPECT_EQ(a.json.dump(), b.json.dump());
  EXPECT_EQ(a.gains_md, b.gains_md);
  // The history table has a row per history entry, and its header.
  const Table history = TuneHistoryTable(report);
  EXPECT_EQ(history.rows().size(), report.result.history.size());
  EXPECT_EQ(a.history_csv.rfind("evaluations,best_J,iteration\n", 0), 0u);
  EXPECT_EQ(a.json["lanes"].get<int>(), report.lanes);
  EXPECT_EQ(a.json["best"]["gains"].size(), report.gains.size());
}

}  // namespace
}  // namespace quadtune::cli
