// Numbers in reports, written one way everywhere: full precision in files
// (core/format.h's FormatDouble), a few significant digits for a reader, and
// what a missing value becomes in each format.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quadtune/core/format.h"

namespace quadtune::jobs {

// Significant digits of the terminal summaries and the Markdown tables.
inline constexpr int kSummaryDigits = 6;

// `v` to `digits` significant digits ("%.{digits}g", as iostream prints it),
// or "n/a" when it is not finite: a reader's number.
std::string Significant(double v, int digits = kSummaryDigits);

// `v` in full precision, or "" when it is not finite: a CSV cell.
std::string CsvNumber(double v);

// `v` as a JSON number, or null when it is not finite: JSON has no NaN and no
// infinity, and a missing value must not read as a number (0 would).
nlohmann::ordered_json JsonNumber(double v);

// The median of `values` (the mean of the middle two for an even count);
// NaN for none.
double Median(std::vector<double> values);

}  // namespace quadtune::jobs
