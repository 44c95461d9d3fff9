// How a comparison's report is written: compare.csv, compare.md,
// data_profile.csv and convergence.csv for optimisers; controllers.csv,
// controllers.md and the overlays for controllers; and the terminal summary
// (the Markdown), all functions of the typed jobs::CompareReport
// (jobs/compare.h). CSV keeps full precision; the Markdown writes
// significant digits (6, fewer for measured times and costs: their columns
// say how many).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/io/table.h"
#include "quadtune/jobs/compare.h"

namespace quadtune::cli {

// The files of a compare folder (runs/ aside, which the runs write), by name,
// in the order they are written.
struct CompareFiles {
  std::vector<std::pair<std::string, std::string>> files;
  // The Markdown (compare.md or controllers.md), also the terminal summary.
  const std::string& markdown() const;
};

// compare.csv: a row per optimiser.
Table OptimizerSummaryTable(const jobs::OptimizerComparisonReport& report);
// data_profile.csv (`convergence` false: the share of each optimiser's runs
// that reached the target within e evaluations) or convergence.csv (true:
// the median best J so far); evaluations, then a column per optimiser.
Table OptimizerProfileTable(const jobs::OptimizerComparisonReport& report, bool convergence);
// controllers.csv: the tuned runs, then the published gains.
Table ControllersTable(const jobs::ControllerComparisonReport& report);
// overlay.csv / overlay_published.csv: t, then <name>_z and
// <name>_attitude_error_deg per controller.
Table OverlayTable(const std::vector<std::string>& names, const jobs::ControllerOverlay& overlay);

CompareFiles RenderCompareReport(const jobs::CompareReport& report);

// Writes every file of `files` into `dir`, each atomically.
void WriteCompareFiles(const std::filesystem::path& dir, const CompareFiles& files);

// What compare prints when it finishes: the Markdown.
void PrintCompareSummary(const jobs::CompareReport& report, std::ostream& os);

}  // namespace quadtune::cli
