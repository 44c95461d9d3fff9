// quadtune simulate: one closed-loop run of a config. The run is
// jobs::RunSimulation (jobs/simulate.h); the command writes its report as
// metrics.json, trajectory.csv and config.resolved.yaml and prints its
// summary.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "quadtune/core/linearize.h"
#include "quadtune/jobs/simulate.h"

namespace quadtune::cli {

struct SimulateArgs {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  bool force = false;
};

// config.resolved.yaml, trajectory.csv and metrics.json, each atomically;
// metrics.json last (the summary: a folder that has it is complete).
void WriteSimulationFiles(const std::filesystem::path& dir, const jobs::SimulationReport& report);
// The terminal summary (numbers to 6 significant digits).
void PrintSimulationSummary(const jobs::SimulationReport& report, std::ostream& os);
// The config's loop linearised at hover (GAC: at R_d; nominal parameters, no
// disturbance), the line `tune` prints for its best gains: a run that stays
// bounded can still sit on a limit cycle of an unstable mode (rotor
// saturation bounds it), which the run's metrics do not show. `mismatch`
// (HoverModelMismatch): what that linearisation leaves out of the run, or "".
void PrintHoverModes(const ModalSummary& modes, const std::string& mismatch, std::ostream& os);

// The command. Returns the exit status; throws ConfigError for bad input (exit 2).
int RunSimulate(const SimulateArgs& args);

}  // namespace quadtune::cli
