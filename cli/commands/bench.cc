// quadtune bench: the engine's speed in one run, as ratios on one machine.
//
//   ns per closed-loop RK4 step, ROAC and GAC, scalar and per SIMD lane;
//   cost evaluations per second at 1 and 2 threads and their ratio;
//   the reference tuning (configs/roac_setpoint.yaml: 30 particles x 100
//   generations, 10 s at 1 kHz) in a child process: wall time, peak RSS and
//   the fraction of it spent outside cost evaluation (PSO bookkeeping);
//   RK4 against CVODE at equal accuracy on one scenario;
//   flops per step, counted by bench/flop_count (a child), and the
//   fraction of the FMA peak the measured ns per step reach;
//   pagmo2's pso_gen on the same cost and evaluations, from
//   bench/pagmo_bench run as a child (pagmo2 is an optional, benchmark-only
//   dependency this command does not link: null where it was not built).
// --quick shortens every horizon and the tuning so that it runs in seconds.
#include "cli/commands/bench.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "bench/harness.h"
#include "cli/io/output.h"
#include "cli/version.h"
#include "core/simd.h"
#include "optim/minimize.h"
#include "optim/transform.h"
#include "problems/simulate_scenario.h"
#include "problems/tuning_problem.h"

namespace quadtune::cli {
namespace {

using bench::Clock;
using bench::CompareCvode;
using bench::CpuMegahertz;
using bench::CpuModel;
using bench::CvodeFigures;
using bench::ReferenceTuningInChild;
using bench::RunHelperProgram;
using bench::Seconds;
using bench::StepTimes;
using bench::Swarm;
using bench::TimeSteps;
using bench::TuningFigures;

std::string FindConfigDir(const std::string& given) {
  if (!given.empty()) return given;
  if (std::filesystem::exists("configs/roac_setpoint.yaml")) return "configs";
  if (const char* src = std::getenv("QUADTUNE_SOURCE_DIR")) return std::string(src) + "/configs";
  return QUADTUNE_DEFAULT_CONFIG_DIR;
}

}  // namespace

int RunBench(const BenchArgs& args) {
  const std::string dir = FindConfigDir(args.config_dir);
  const int lanes = args.lanes ? *args.lanes : NativeLaneWidth();
  if (!IsSupportedLaneWidth(lanes))
    DispatchLaneWidth(lanes, []<int W>() {});  // throws, naming the widths
  const bool quick = args.quick;
  const double budget = quick ? 0.05 : 0.5;
  const std::string horizon = quick ? "simulation.horizon=1.0" : "simulation.horizon=10.0";
  nlohmann::ordered_json j;
  j["quadtune_version"] = kVersion;
  j["quick"] = quick;
  j["machine"] = {{"cpu", CpuModel()},
                  {"cores", std::thread::hardware_concurrency()},
                  {"instruction_set", InstructionSetName()},
                  {"lanes", lanes},
                  {"cpu_mhz", CpuMegahertz()}};

  // 1. The reference tuning first, in a child, while this process is small.
  std::vector<std::string> tune_overrides = {horizon};
  if (quick)
    tune_overrides.push_back("tuning.max_evaluations=150");  // 30 particles x 5 generations
  const config::RunConfig roac = config::LoadRunConfig(dir + "/roac_setpoint.yaml", tune_overrides);
  const TuningFigures tuning = ReferenceTuningInChild(roac, lanes);

  // 2. ns per step.
  const StepTimes roac_steps = TimeSteps(roac, lanes, budget);
  const config::RunConfig gac = config::LoadRunConfig(dir + "/gac_tune.yaml", {horizon});
  const StepTimes gac_steps = TimeSteps(gac, lanes, budget);

  // 3. Cost evaluations per second of a 30-particle batch at 1 and 2 threads.
  CostEvaluator evaluator =
      CostEvaluator::FromSampling(roac.scenario, roac.sampling, roac.cost, roac.aggregation);
  evaluator.set_lanes(lanes);
  const std::vector<ControllerSpec> swarm = Swarm(roac, 30, 0.7, 1.4, 5);
  // The machines are shared: 1 and 2 threads take turns, and each keeps
  // its fastest repetition (what the hardware does when nothing else runs),
  // so that a neighbour's burst does not land on one side of the ratio.
  std::vector<AggregatedCost> costs(swarm.size());
  double best_s[2] = {INFINITY, INFINITY};
  optim::ThreadPool pools[2] = {optim::ThreadPool(1), optim::ThreadPool(2)};
  const auto scaling_start = Clock::now();
  for (int rep = 0; rep < 3 || (rep < 20 && Seconds(scaling_start) < budget * 4); ++rep) {
    for (int threads : {1, 2}) {
      const auto start = Clock::now();
      evaluator.Evaluate(swarm, costs, &pools[threads - 1]);
      best_s[threads - 1] = std::min(best_s[threads - 1], Seconds(start));
    }
  }
  const double evals_per_s[2] = {swarm.size() / best_s[0], swarm.size() / best_s[1]};

  // 4. RK4 against CVODE on a smooth loop (the baseline's set point).
  const config::RunConfig smooth = config::LoadRunConfig(
      dir + "/baseline_tune.yaml", {quick ? "simulation.horizon=1.0" : "simulation.horizon=5.0"});
  const CvodeFigures cvode = CompareCvode(smooth, budget);

  j["ns_per_step"] = {{"roac_scalar", roac_steps.scalar_ns},
                      {"roac_lane", roac_steps.lane_ns},
                      {"gac_scalar", gac_steps.scalar_ns},
                      {"gac_lane", gac_steps.lane_ns}};
  j["lane_speedup"] = {{"roac", roac_steps.scalar_ns / roac_steps.lane_ns},
                       {"gac", gac_steps.scalar_ns / gac_steps.lane_ns}};
  j["evals_per_s"] = {{"threads_1", evals_per_s[0]}, {"threads_2", evals_per_s[1]}};
  j["thread_scaling"] = evals_per_s[1] / evals_per_s[0];
  j["pso_overhead_fraction"] =
      tuning.wall_s > 0.0 ? std::max(0.0, tuning.wall_s - tuning.evaluation_s) / tuning.wall_s
                          : 0.0;
  j["default_tune_wall_s"] = tuning.wall_s;
  j["default_tune_peak_rss_mib"] = tuning.peak_rss_mib;
  j["default_tune"] = {{"config", dir + "/roac_setpoint.yaml"},
                       {"evaluations", tuning.evaluations},
                       {"threads", tuning.threads},
                       {"best_J", tuning.best_J},
                       {"horizon_s", roac.scenario.simulation.horizon}};
  j["cvode_vs_rk4_time_ratio"] = cvode.cvode_s / cvode.rk4_s;
  j["cvode_vs_rk4"] = {{"scenario", dir + "/baseline_tune.yaml"},
                       {"rk4_s", cvode.rk4_s},
                       {"cvode_s", cvode.cvode_s},
                       {"rk4_final_state_error", cvode.rk4_error},
                       {"cvode_final_state_error", cvode.cvode_error},
                       {"cvode_relative_tolerance", cvode.relative_tolerance},
                       {"equal_accuracy_reached", cvode.matched}};
  std::string pagmo_why, flops_why;
  std::vector<std::string> pagmo_args = {dir + "/roac_setpoint.yaml"};
  pagmo_args.insert(pagmo_args.end(), tune_overrides.begin(), tune_overrides.end());
  nlohmann::ordered_json pagmo =
      RunHelperProgram("pagmo_bench", args.pagmo, pagmo_args, &pagmo_why);
  if (pagmo.is_null() && args.pagmo.empty()) pagmo_why += " (install libpagmo-dev and rebuild)";

  // 5. Flops per step, counted (bench/flop_count), against the peak: the
  // clock x lanes x 2 FMA pipes x 2 flops per FMA (the build contracts no
  // FMA, so twice what the arithmetic here can reach).
  const nlohmann::ordered_json flops = RunHelperProgram("flop_count", "", {dir}, &flops_why);
  const double mhz = CpuMegahertz();
  const double peak_gflops = mhz * 1e-3 * lanes * 4.0;
  if (!flops.is_null()) {
    const double roac_gflops = flops["roac"].get<double>() / roac_steps.lane_ns;
    const double gac_gflops = flops["gac"].get<double>() / gac_steps.lane_ns;
    j["flops_per_step"] = {{"roac", flops["roac"]}, {"gac", flops["gac"]}};
    j["gflops_per_core"] = {{"roac", roac_gflops}, {"gac", gac_gflops}};
    j["peak_gflops_per_core"] =
        peak_gflops > 0.0 ? nlohmann::ordered_json(peak_gflops) : nlohmann::ordered_json();
    j["peak_fraction"] = peak_gflops > 0.0
                             ? nlohmann::ordered_json{{"roac", roac_gflops / peak_gflops},
                                                      {"gac", gac_gflops / peak_gflops}}
                             : nlohmann::ordered_json();
  } else {
    j["flops_per_step"] = nullptr;
  }
  j["pagmo_ratio"] = pagmo.is_null() ? nlohmann::ordered_json() : pagmo["pagmo_ratio"];
  j["pagmo"] = pagmo;

  std::cout << std::setprecision(4) << "quadtune bench" << (quick ? " --quick" : "") << " on "
            << CpuModel() << " (" << std::thread::hardware_concurrency() << " cores, "
            << InstructionSetName() << ", " << lanes << " lanes)\n"
            << "  ns/step   ROAC scalar " << roac_steps.scalar_ns << ", per lane "
            << roac_steps.lane_ns << " (x" << roac_steps.scalar_ns / roac_steps.lane_ns << ")\n"
            << "            GAC  scalar " << gac_steps.scalar_ns << ", per lane "
            << gac_steps.lane_ns << " (x" << gac_steps.scalar_ns / gac_steps.lane_ns << ")\n"
            << "  evals/s   1 thread " << evals_per_s[0] << ", 2 threads " << evals_per_s[1]
            << " (x" << evals_per_s[1] / evals_per_s[0] << ")\n"
            << "  tuning    " << tuning.evaluations << " evaluations in " << tuning.wall_s
            << " s on " << tuning.threads << " threads, peak RSS " << tuning.peak_rss_mib
            << " MiB, PSO bookkeeping " << 100.0 * j["pso_overhead_fraction"].get<double>()
            << " %\n"
            << "  CVODE/RK4 time at equal accuracy " << cvode.cvode_s / cvode.rk4_s << " (rtol "
            << cvode.relative_tolerance << (cvode.matched ? "" : ", RK4's accuracy not reached")
            << ")\n"
            << "  flops     ";
  if (flops.is_null()) {
    std::cout << flops_why << "\n";
  } else {
    std::cout << "per step ROAC " << flops["roac"].get<double>() << ", GAC "
              << flops["gac"].get<double>() << ": " << j["gflops_per_core"]["roac"].get<double>()
              << " and " << j["gflops_per_core"]["gac"].get<double>() << " GFLOP/s per core";
    if (peak_gflops > 0.0)
      std::cout << ", " << 100.0 * j["peak_fraction"]["roac"].get<double>() << " % and "
                << 100.0 * j["peak_fraction"]["gac"].get<double>() << " % of the " << peak_gflops
                << " GFLOP/s FMA peak";
    std::cout << "\n";
  }
  std::cout << "  pagmo2    ";
  if (pagmo.is_null()) {
    std::cout << pagmo_why << " (pagmo_ratio: null)\n";
  } else {
    std::cout << "pso_gen + thread_bfe " << pagmo["pagmo_s"].get<double>()
              << " s, + member_bfe on quadtune's batches " << pagmo["pagmo_batch_s"].get<double>()
              << " s, quadtune " << pagmo["quadtune_s"].get<double>() << " s for "
              << pagmo["quadtune_evaluations"].get<long>() << " evaluations each (pagmo/quadtune x"
              << pagmo["pagmo_ratio"].get<double>() << ", batched x"
              << pagmo["pagmo_batch_ratio"].get<double>() << ")\n";
  }
  if (!args.json.empty()) {
    WriteFileAtomic(args.json, j.dump(2) + "\n");
    std::cout << "wrote " << args.json << "\n";
  }
  return 0;
}

}  // namespace quadtune::cli
