// How a sweep's report is written: table.csv, table.md and table.json and
// the terminal summary, all functions of the typed jobs::SweepReport
// (jobs/sweep.h). The CSV and the JSON keep full precision; the Markdown
// (which is also the terminal summary) writes kSummaryDigits significant
// digits.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "cli/io/table.h"
#include "quadtune/jobs/sweep.h"

namespace quadtune::cli {

// The contents of a sweep folder's tables.
struct SweepFiles {
  std::string csv;              // table.csv: a row per point
  std::string md;               // table.md: the points, then the aggregates over seeds
  nlohmann::ordered_json json;  // table.json: {sweep, base, rows, aggregates}
};

// A row per point: point, the axes, optimizer and seed (unless an axis is
// named so), the gains, then J, SIVCL, SST, SLRS, evaluations, wall_time_s,
// status. With `markdown` false (table.csv) an at_bound column after the
// gains names the gains at a bound ("Gamma1=lower;K_D=upper"); with it true
// (table.md) such a gain is marked "\*" instead. No value: Missing.
Table SweepPointsTable(const jobs::SweepReport& report, bool markdown);
// group, runs, then J and each gain as "median [min, max] +- std".
Table SweepAggregatesTable(const jobs::SweepReport& report);

SweepFiles RenderSweepReport(const jobs::SweepReport& report);

// Writes table.csv, table.md and table.json into `dir`, each atomically.
void WriteSweepFiles(const std::filesystem::path& dir, const SweepFiles& files);

// What sweep prints when it finishes: table.md.
void PrintSweepSummary(const jobs::SweepReport& report, std::ostream& os);

}  // namespace quadtune::cli
