// quadtune sweep: a sweep config names a base tuning config and axes (sets
// of values for any config key: cost weights, optimisers, seeds, ...); every
// point of their product is one tuning run. Writes DIR/table.{csv,md,json}
// (a row per point, then aggregates over seeds) and DIR/points/NNN/ with
// each run's own files.
//
//   sweep:
//     base: roac_setpoint.yaml        # relative to the sweep file
//     set: ["simulation.horizon=5"]   # applied to every point (optional)
//     axes:
//       - key: cost.weights
//         label: weights              # column name (default: the key)
//         values: [{sivcl: 1, sst: 1, slrs: 1}, {sivcl: 2, sst: 1, slrs: 1}]
//       - key: tuning.seed
//         values: [1, 2, 3]
//
// The axis whose key is tuning.seed is the seed axis: rows that differ only
// in it are aggregated (median, min, max, standard deviation of J and of
// each gain).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/config_tree.h"

namespace quadtune::cli {

struct SweepAxis {
  std::string key;
  std::string label;
  std::vector<config::ConfigValue> values;
};

struct SweepConfig {
  std::string source;
  std::string base;  // path of the base config
  std::vector<std::string> set;
  std::vector<SweepAxis> axes;
  size_t NumPoints() const;
};

SweepConfig LoadSweepConfig(const std::string& path, const std::vector<std::string>& overrides);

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
SweepTables MakeSweepTables(const SweepConfig& sweep,
                            const std::vector<nlohmann::ordered_json>& rows);

}  // namespace quadtune::cli
