// quadtune simulate: one closed-loop run of a config, written as
// metrics.json, trajectory.csv and config.resolved.yaml. Returns the exit
// status; throws ConfigError for bad input (exit 2).
#pragma once

#include <string>
#include <vector>

namespace quadtune::cli {

struct SimulateArgs {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
};
int RunSimulate(const SimulateArgs& args);

}  // namespace quadtune::cli
