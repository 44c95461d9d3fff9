// How evaluate's report is written: evaluate.json, evaluate.csv and the
// terminal summary, all functions of the typed jobs::EvaluateReport
// (jobs/evaluate.h). Files keep full precision; the summary writes
// kSummaryDigits significant digits.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "cli/commands/evaluate.h"

namespace quadtune::cli {

// evaluate.csv: mode,sample,J,diverged, a row per sample and mode.
std::string EvaluateCsv(const jobs::EvaluateReport& report);
// Both files into `dir`, each atomically, evaluate.json last (the summary:
// a folder that has it is complete).
void WriteEvaluateFiles(const std::filesystem::path& dir, const jobs::EvaluateReport& report);
// What evaluate prints: the scenarios, then a line per mode.
void PrintEvaluateSummary(const jobs::EvaluateReport& report, std::ostream& os);

}  // namespace quadtune::cli
