// quadtune sweep: every point of a sweep config (config/sweep_spec.h: a base
// tuning config and axes of values for any config key) is one tuning run.
// Writes DIR/table.{csv,md,json} (a row per point, then aggregates over the
// seed axis) and DIR/points/NNN/ with each run's own files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/sweep_spec.h"

namespace quadtune::cli {

struct SweepArgs {
  std::string config;
  std::string out;
  std::string resume;                  // DIR of an earlier sweep to finish
  std::vector<std::string> overrides;  // applied to every point's config
  std::optional<int> threads;
  std::optional<int> lanes;  // SIMD lanes per batch of simulations (default: the widest; 1: scalar)
  bool force = false;
  bool quiet = false;
};
int RunSweep(const SweepArgs& args);

// The tables of a finished sweep from its rows (point results), exposed for
// tests: {table.csv, table.md, table.json} contents.
struct SweepTables {
  std::string csv, md;
  nlohmann::ordered_json json;
};
SweepTables MakeSweepTables(const config::SweepSpec& sweep,
                            const std::vector<nlohmann::ordered_json>& rows);

}  // namespace quadtune::cli
