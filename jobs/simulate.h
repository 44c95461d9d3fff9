// The simulation job: one closed-loop run of a config's nominal scenario
// with its controller, measured (metrics.json) and costed. The CLI's
// `simulate` writes the report; the Python module's simulate() returns it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/simulation_options.h"

namespace quadtune::jobs {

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
}  // namespace quadtune::jobs
