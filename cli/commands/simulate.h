// quadtune simulate: one closed-loop run of a config. RunSimulation is the
// run, typed; the command writes it as metrics.json, trajectory.csv and
// config.resolved.yaml and prints its summary. The Python module's
// quadtune.simulate returns the same report.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/simulation_options.h"

namespace quadtune::cli {

struct SimulateArgs {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
};

// What one run of a config produced.
struct SimulationReport {
  SimulationResult result;         // the run: trajectory, responses, integrals
  CostBreakdown cost;              // the config's cost of it
  nlohmann::ordered_json metrics;  // metrics.json
  std::string scenario_name;
  std::string controller;     // "roac", "gac", ...
  std::string resolved_yaml;  // config.resolved.yaml
};

// Simulates rc's nominal scenario with its controller and measures it (and,
// when the config samples scenarios, the cost over the whole set).
SimulationReport RunSimulation(const config::RunConfig& rc);
// config.resolved.yaml, trajectory.csv and metrics.json, each atomically;
// metrics.json last (the summary: a folder that has it is complete).
void WriteSimulationFiles(const std::filesystem::path& dir, const SimulationReport& report);
// The terminal summary (numbers to 6 significant digits).
void PrintSimulationSummary(const SimulationReport& report, std::ostream& os);

// The command. Returns the exit status; throws ConfigError for bad input (exit 2).
int RunSimulate(const SimulateArgs& args);

}  // namespace quadtune::cli
