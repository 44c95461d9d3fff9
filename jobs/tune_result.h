// result.json, the record of a tuning: what the tune job writes into its
// folder, what sweep reads back from each point's folder, and what the
// Python module's tune() returns. Numbers that do not exist are null.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "quadtune/jobs/tune.h"

namespace quadtune::jobs {

// result.json as a JSON document.
nlohmann::ordered_json TuneResultJson(const TuneReport& report);

// The run's status as result.json writes it: "interrupted", or the
// optimiser's status (optim::ToString).
std::string TuneStatus(const TuneReport& report);
// The best point's cost term i (0 SIVCL, 1 SST, 2 SLRS); NaN when the
// optimiser recorded none.
double TuneComponent(const TuneReport& report, size_t i);

}  // namespace quadtune::jobs
