// A sweep config (`quadtune sweep`): a base tuning config and axes (sets of
// values for any config key: cost weights, optimisers, seeds, ...); every
// point of their product is one tuning run.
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

#include <optional>
#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/run_config.h"

namespace quadtune::config {

struct SweepAxis {
  std::string key;    // a config key path, e.g. cost.weights
  std::string label;  // column name in the tables (default: the key)
  // Each value as written (a number, a list or a map), set at `key` whole.
  std::vector<ConfigValue> values;
};

struct SweepSpec {
  std::string source;            // the sweep file
  std::string base;              // path of the base config (relative to the working folder)
  std::vector<std::string> set;  // the sweep's set:, then the command line's --set
  std::vector<SweepAxis> axes;   // at least one; keys distinct

  // The number of points: the product of the axes' sizes.
  size_t NumPoints() const;
  // The value index on each axis of point `index` (mixed radix, last axis
  // fastest).
  std::vector<size_t> PointIndices(size_t index) const;
};

// Reads the sweep file at `path`; `overrides` (the command line's --set) are
// applied to every point after the sweep's own set:. Every point's config is
// loaded and must be a tuning config, so that a bad point is refused before
// any runs. Throws ConfigError, located at the sweep file's key or prefixed
// "sweep point N: ".
SweepSpec LoadSweepSpec(const std::string& path, const std::vector<std::string>& overrides);

// Point `index`'s config: the base, the set: list, the axis values, then
// tuning.threads = `threads` where given.
RunConfig LoadSweepPoint(const SweepSpec& spec, size_t index, const std::optional<int>& threads);

}  // namespace quadtune::config
