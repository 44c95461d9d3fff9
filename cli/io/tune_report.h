// How a tuning's report is written: the files of a tune folder and the
// terminal summary, all functions of the typed TuneReport (commands/tune.h).
// Files keep full precision; the summary prints kSummaryDigits significant
// digits.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "cli/io/table.h"
#include "quadtune/jobs/tune.h"

namespace quadtune::cli {

// The contents of a tune folder's files.
struct TuneFiles {
  nlohmann::ordered_json json;  // result.json
  std::string history_csv;      // history.csv: evaluations,best_J,iteration
  std::string gains_csv;        // gains.csv: one row per gain
  std::string gains_md;         // gains.md: the gains, J, the hover modes, warnings
  std::string resolved_yaml;    // config.resolved.yaml
};

// history.csv and gains.csv as Tables.
Table TuneHistoryTable(const jobs::TuneReport& report);
Table TunedGainsTable(const jobs::TuneReport& report);

TuneFiles RenderTuneReport(const jobs::TuneReport& report);

// Every file of a tune folder, for the checks before the work
// (CheckOutputDir): config.resolved.yaml, checkpoint.json and the files
// WriteTuneFiles writes.
std::vector<std::filesystem::path> TuneFileNames();

// Writes history.csv, gains.csv, gains.md and then result.json into `dir`,
// each atomically (config.resolved.yaml is written by tune before the run).
// result.json comes last: a folder that has one is complete, whatever
// stopped a write before it (a full disk).
void WriteTuneFiles(const std::filesystem::path& dir, const TuneFiles& files);

// What tune prints when it finishes: the run, J from start to best, the
// gains, the hover modes, the constraints, warnings and robustness.
void PrintTuneSummary(const jobs::TuneReport& report, std::ostream& os);

}  // namespace quadtune::cli
