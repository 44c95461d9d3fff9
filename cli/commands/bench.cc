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
//
// --scaling measures instead how a small PSO tuning on roac_setpoint.yaml
// grows with horizon, swarm size, scenarios per candidate and threads
// (bench/scaling.h), and writes DIR/scaling.json, DIR/scaling.csv and one
// log-log PNG per factor (through gnuplot, as `quadtune plot` does).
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
#include "bench/scaling.h"
#include "bench/stop_limit.h"
#include "cli/io/output.h"
#include "cli/io/process.h"
#include "quadtune/core/simd.h"
#include "quadtune/jobs/version.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"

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

// The 1, 5 and 15 minute load averages (what `uptime` prints).
std::vector<double> LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::vector<double> v(3, 0.0);
  in >> v[0] >> v[1] >> v[2];
  return v;
}

std::string Fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

// What each factor is called on a plot's x axis.
std::string AxisLabel(const std::string& factor) {
  if (factor == "horizon") return "horizon (s)";
  if (factor == "swarm_size") return "swarm size (particles, fixed generations)";
  if (factor == "scenarios") return "scenarios per candidate";
  return "threads";
}

// One PNG per factor, wall time and peak RSS side by side on log-log axes,
// each with its fitted line and exponent in the title. Rendered to a
// temporary file and renamed, as `quadtune plot` does, so that a failed
// gnuplot never leaves half a figure. gnuplot runs in `out` without a shell
// (cli/io/process.h), so the scripts name their files relative to it and
// --out's path reaches neither a script nor a command line. Returns the
// PNGs made.
std::vector<std::string> PlotScaling(const std::filesystem::path& out,
                                     const bench::ScalingStudy& study) {
  namespace fs = std::filesystem;
  std::vector<std::string> made;
  const fs::path gnuplot = FindProgram("gnuplot");
  if (gnuplot.empty()) {
    std::cerr << "quadtune bench --scaling: gnuplot is not installed (Debian: gnuplot-nox); "
                 "no plots\n";
    return made;
  }
  for (const bench::ScalingFit& fit : study.fits) {
    std::ostringstream data;
    for (const bench::ScalingPoint& p : study.points)
      if (p.factor == fit.factor)
        data << std::setprecision(17) << p.value << " " << p.wall_s << " " << p.peak_rss_mib << " "
             << p.cpu_s << "\n";
    const fs::path png = out / ("scaling_" + fit.factor + ".png");
    const std::string tmp_name = ".scaling_" + fit.factor + ".tmp.png";  // relative to `out`
    const std::string gp_name = ".scaling_" + fit.factor + ".gp";
    const fs::path tmp = out / tmp_name, gp = out / gp_name;
    std::error_code ec;
    fs::remove(tmp, ec);  // a link left in its place is not written through
    std::ostringstream os;
    os << std::setprecision(17) << "set terminal pngcairo noenhanced size 1200,500 font 'Sans,10'\n"
       << "set output '" << tmp_name << "'\n"
       << "$data << EOD\n"
       << data.str() << "EOD\n"
       << "set grid\nset logscale xy\nset key top left\nset format y '%g'\n"
       << "set xlabel '" << AxisLabel(fit.factor) << "'\n"
       << "set multiplot layout 1,2\n"
       << "set title 'wall time against " << fit.factor << ": exponent "
       << Fixed(fit.time.exponent, 3) << " (r^2 " << Fixed(fit.time.r_squared, 3)
       << ")'\nset ylabel 'wall time (s)'\n"
       << "plot $data using 1:2 with linespoints pt 7 title 'wall, measured', "
       << fit.time.coefficient << " * x ** " << fit.time.exponent
       << " with lines dt 2 title 'wall, fit', $data using 1:4 with linespoints pt 6 title 'CPU "
          "(all threads), exponent "
       << Fixed(fit.cpu.exponent, 3) << "'\n"
       << "set title 'peak RSS against " << fit.factor << ": exponent "
       << Fixed(fit.memory.exponent, 3) << "'\n"
       << "set ylabel 'peak RSS (MiB)'\n"
       << "plot $data using 1:3 with linespoints pt 7 title 'measured', " << fit.memory.coefficient
       << " * x ** " << fit.memory.exponent << " with lines dt 2 title 'fit'\n"
       << "unset multiplot\n";
    WriteFileAtomic(gp.string(), os.str());
    const fs::path log = out / (".scaling_" + fit.factor + ".log");
    const int status = RunProgram({gnuplot, {gp_name}, out, log});
    if (status != 0 || !fs::is_regular_file(fs::symlink_status(tmp, ec)) ||
        fs::file_size(tmp, ec) == 0 || ec) {
      std::cerr << "quadtune bench --scaling: gnuplot failed on " << gp.string() << " (see "
                << log.string() << ")\n";
      fs::remove(tmp, ec);
      continue;
    }
    fs::rename(tmp, png);
    fs::remove(gp);
    fs::remove(log);
    made.push_back(png.string());
  }
  return made;
}

nlohmann::ordered_json FitJson(const bench::LogLogFit& f) {
  return {{"exponent", f.exponent},
          {"coefficient", f.coefficient},
          {"r_squared", f.r_squared},
          {"points", f.points}};
}

// What scaling.json says about its load average.
constexpr const char* kLoadNote =
    "1, 5 and 15 minute load averages (/proc/loadavg, as uptime prints them) at the start and "
    "the end; the machine may be shared, and wall times then include waits for a core";

int RunScalingBench(const BenchArgs& args, const std::string& dir, int lanes) {
  namespace fs = std::filesystem;
  const bool quick = args.quick;
  const std::string config = dir + "/roac_setpoint.yaml";
  const config::RunConfig rc = config::LoadRunConfig(config, {});
  bench::ScalingOptions options;
  options.lanes = lanes;
  if (quick) {  // the same factors on a tenth of the horizons and two generations
    options.horizons_s = {0.5, 1.0, 2.0, 4.0};
    options.base_horizon_s = 1.0;
    options.swarm_sizes = {10, 20, 40};
    options.scenario_counts = {1, 4, 16};
    options.generations = 2;
    options.repetitions = 1;
  }
  // Claimed before the measurement (one writer per folder), and checked for
  // every file it gets; a folder of earlier figures is written over.
  const OutputDir folder =
      PrepareOutputDir(args.out, /*force=*/true, "bench",
                       {"scaling.json", "scaling.csv", "scaling_horizon.png",
                        "scaling_swarm_size.png", "scaling_scenarios.png", "scaling_threads.png"});
  const fs::path& out = folder.path;
  const std::vector<double> load_start = LoadAverage();
  std::cout << "quadtune bench --scaling" << (quick ? " --quick" : "") << ": PSO on " << config
            << ", " << options.generations << " generations, base point horizon "
            << options.base_horizon_s << " s, swarm " << options.base_swarm_size << ", "
            << options.base_scenarios << " scenario, " << options.base_threads << " threads, "
            << lanes << " lanes; load average " << load_start[0] << "\n";
  const auto start = Clock::now();
  const bench::ScalingStudy study =
      bench::MeasureScaling(rc, options, [](const bench::ScalingPoint& p) {
        std::cout << std::setprecision(4) << "  " << std::setw(10) << std::left << p.factor
                  << std::right << " " << std::setw(5) << p.value << ": " << std::setw(8)
                  << p.wall_s << " s (CPU " << std::setw(8) << p.cpu_s << " s), " << std::setw(9)
                  << p.steps << " steps, " << std::setw(6) << 1e9 * p.wall_s / p.steps
                  << " ns/step, peak RSS " << std::setw(6) << p.peak_rss_mib << " MiB\n"
                  << std::flush;
      });
  const double total_s = Seconds(start);
  const std::vector<double> load_end = LoadAverage();

  nlohmann::ordered_json j;
  j["quadtune_version"] = jobs::Version();
  j["quick"] = quick;
  j["config"] = config;
  j["machine"] = {{"cpu", CpuModel()},
                  {"cores", std::thread::hardware_concurrency()},
                  {"instruction_set", InstructionSetName()},
                  {"lanes", lanes}};
  j["load_average"] = {{"start", load_start}, {"end", load_end}, {"note", kLoadNote}};
  j["workload"] = {{"optimizer", "pso"},
                   {"generations", options.generations},
                   {"repetitions", options.repetitions},
                   {"time_step_s", rc.scenario.simulation.time_step},
                   {"base",
                    {{"horizon_s", options.base_horizon_s},
                     {"swarm_size", options.base_swarm_size},
                     {"scenarios", options.base_scenarios},
                     {"threads", options.base_threads}}},
                   {"scenario_variants", "nominal plus mass_factor uniform in [0.9, 1.1]"}};
  j["fork_rss_mib"] = study.fork_rss_mib;
  j["total_wall_s"] = total_s;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  std::ostringstream csv;
  csv << "factor,value,horizon_s,swarm_size,scenarios,threads,evaluations,steps,wall_s,cpu_s,"
         "ns_per_step,peak_rss_mib,best_J\n"
      << std::setprecision(17);
  for (const bench::ScalingPoint& p : study.points) {
    const double ns = 1e9 * p.wall_s / p.steps;
    points.push_back({{"factor", p.factor},
                      {"value", p.value},
                      {"horizon_s", p.horizon_s},
                      {"swarm_size", p.swarm_size},
                      {"scenarios", p.scenarios},
                      {"threads", p.threads},
                      {"evaluations", p.evaluations},
                      {"steps", p.steps},
                      {"wall_s", p.wall_s},
                      {"cpu_s", p.cpu_s},
                      {"ns_per_step", ns},
                      {"peak_rss_mib", p.peak_rss_mib},
                      {"best_J", p.best_J}});
    csv << p.factor << "," << p.value << "," << p.horizon_s << "," << p.swarm_size << ","
        << p.scenarios << "," << p.threads << "," << p.evaluations << "," << p.steps << ","
        << p.wall_s << "," << p.cpu_s << "," << ns << "," << p.peak_rss_mib << "," << p.best_J
        << "\n";
  }
  j["points"] = points;
  nlohmann::ordered_json fits = nlohmann::ordered_json::object();
  std::cout << "  fitted exponents (log-log least squares):\n";
  for (const bench::ScalingFit& f : study.fits) {
    fits[f.factor] = {
        {"time", FitJson(f.time)}, {"cpu", FitJson(f.cpu)}, {"memory", FitJson(f.memory)}};
    std::cout << "    " << std::setw(10) << std::left << f.factor << std::right << " time "
              << Fixed(f.time.exponent, 3) << " (r^2 " << Fixed(f.time.r_squared, 3) << "), CPU "
              << Fixed(f.cpu.exponent, 3) << ", memory " << Fixed(f.memory.exponent, 3) << "\n";
  }
  j["fits"] = fits;
  WriteFileAtomic((out / "scaling.json").string(), j.dump(2) + "\n");
  WriteFileAtomic((out / "scaling.csv").string(), csv.str());
  std::cout << "wrote " << (out / "scaling.json").string() << ", "
            << (out / "scaling.csv").string();
  for (const std::string& png : PlotScaling(out, study)) std::cout << ", " << png;
  std::cout << " in " << Fixed(total_s, 1) << " s; load average " << load_end[0] << " at the end\n";
  return 0;
}

int RunStopLimitBench(const BenchArgs& args, const std::string& dir, int lanes) {
  const bool quick = args.quick;
  const std::string config = dir + "/roac_setpoint.yaml";
  std::vector<std::string> overrides;
  if (quick) overrides = {"simulation.horizon=1.0", "tuning.max_evaluations=150"};
  const config::RunConfig rc = config::LoadRunConfig(config, overrides);
  const std::vector<double> load_start = LoadAverage();
  std::cout << "quadtune bench --stop-limit" << (quick ? " --quick" : "") << ": " << config << ", "
            << lanes << " lanes; load average " << load_start[0] << "\n";
  const auto start = Clock::now();
  const bench::StopLimitFigures f = bench::MeasureStopLimit(rc, lanes, 0);
  const double total_s = Seconds(start);
  const bench::StopRuleSteps& none = f.rules.front();
  const bench::StopRuleSteps& today = f.rules[1];
  std::cout << "  " << f.batches << " batches on " << f.threads << " threads; " << f.candidates
            << " candidates with a threshold, " << f.candidates_at_or_above
            << " of them end at or above it; best J " << f.best_J << "\n"
            << "  the tuning's own counts: " << f.measured_lane_steps << " candidate steps, "
            << f.measured_pack_steps
            << " pack lane-steps (the replay's bound rule: " << today.candidate_steps << ", "
            << today.pack_steps << ")\n"
            << "  rule                 candidate steps   wall lock-step   wall refill\n";
  nlohmann::ordered_json rules = nlohmann::ordered_json::array();
  for (const bench::StopRuleSteps& r : f.rules) {
    const double lock = static_cast<double>(none.wall_lockstep) / r.wall_lockstep;
    const double refill = static_cast<double>(none.wall_lockstep) / r.wall_refill;
    std::cout << "  " << std::setw(20) << std::left << r.rule << std::right << std::setw(16)
              << r.candidate_steps << std::setw(12) << r.wall_lockstep << " (" << Fixed(lock, 2)
              << "x)" << std::setw(12) << r.wall_refill << " (" << Fixed(refill, 2) << "x)\n";
    rules.push_back({{"rule", r.rule},
                     {"candidate_steps", r.candidate_steps},
                     {"pack_steps", r.pack_steps},
                     {"wall_lockstep_steps", r.wall_lockstep},
                     {"wall_refill_steps", r.wall_refill}});
  }
  std::cout << "  (x: wall against no stopping, lock-step; " << Fixed(total_s, 1) << " s)\n";
  // The replay is only as good as its match with the engine: under today's
  // bound every candidate must end where the tuning ended it.
  const bool reproduced =
      today.candidate_steps == f.measured_lane_steps && today.pack_steps == f.measured_pack_steps;
  if (!reproduced) {  // nothing is written: the figures would be wrong
    std::cerr << "quadtune bench --stop-limit: the replay does not reproduce the tuning's own "
                 "step counts, so its figures do not describe this engine (a bug: please report "
                 "it with the config); nothing written\n";
    return 1;
  }
  if (!args.json.empty()) {
    nlohmann::ordered_json j;
    j["quadtune_version"] = jobs::Version();
    j["quick"] = quick;
    j["config"] = config;
    j["lanes"] = f.lanes;
    j["threads"] = f.threads;
    j["batches"] = f.batches;
    j["candidates"] = f.candidates;
    j["candidates_at_or_above"] = f.candidates_at_or_above;
    j["best_J"] = f.best_J;
    j["measured_lane_steps"] = f.measured_lane_steps;
    j["measured_pack_steps"] = f.measured_pack_steps;
    j["rules"] = rules;
    j["load_average"] = {{"start", load_start}, {"end", LoadAverage()}, {"note", kLoadNote}};
    WriteFileAtomic(args.json, j.dump(2) + "\n");
    std::cout << "wrote " << args.json << "\n";
  }
  return 0;
}

}  // namespace

int RunBench(const BenchArgs& args) {
  const std::string dir = FindConfigDir(args.config_dir);
  const int lanes = args.lanes ? *args.lanes : NativeLaneWidth();
  RequireSupportedLaneWidth(lanes);
  if (args.scaling && args.stop_limit)
    throw std::invalid_argument("bench: --scaling and --stop-limit are separate runs; give one");
  // Before the work, which takes seconds to minutes: a --json that could not
  // be written would lose it.
  if (!args.json.empty()) CheckOutputFile(args.json, "--json");
  if (args.scaling) return RunScalingBench(args, dir, lanes);
  if (args.stop_limit) return RunStopLimitBench(args, dir, lanes);
  const bool quick = args.quick;
  const double budget = quick ? 0.05 : 0.5;
  const std::string horizon = quick ? "simulation.horizon=1.0" : "simulation.horizon=10.0";
  nlohmann::ordered_json j;
  j["quadtune_version"] = jobs::Version();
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
  // The same tuning without early stopping, for its figures.
  const TuningFigures tuning_full = ReferenceTuningInChild(roac, lanes, false);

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
  // Exact early stopping: the share of the machine's RK4 steps it saves
  // (batch steps times lanes), the wall times with and without it, and what
  // lanes that stopped (or diverged, or pad a batch) cost by keeping their
  // batch alive.
  auto share = [](double part, double whole) { return whole > 0.0 ? part / whole : 0.0; };
  j["early_stop_fraction"] = 1.0 - share(static_cast<double>(tuning.pack_steps),
                                         static_cast<double>(tuning_full.pack_steps));
  j["reference_tuning_wall_s"] = {{"early_stop", tuning.wall_s},
                                  {"no_early_stop", tuning_full.wall_s}};
  j["early_stop"] = {
      {"same_best_J", tuning.best_J == tuning_full.best_J},
      {"lane_steps",
       {{"early_stop", tuning.lane_steps}, {"no_early_stop", tuning_full.lane_steps}}},
      {"pack_steps",
       {{"early_stop", tuning.pack_steps}, {"no_early_stop", tuning_full.pack_steps}}},
      {"idle_lane_fraction",
       {{"early_stop", share(tuning.pack_steps - tuning.lane_steps, tuning.pack_steps)},
        {"no_early_stop",
         share(tuning_full.pack_steps - tuning_full.lane_steps, tuning_full.pack_steps)}}}};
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

  // 5. Flops per step, counted (bench/flop_count: a fused multiply-add is 2
  // of them, and its count is reported as well), against the peak: the
  // clock x lanes x 2 FMA pipes x 2 flops per FMA (the build fuses only the
  // multiply-adds the code names, so the peak is reached only where every
  // operation is one of them).
  const nlohmann::ordered_json flops = RunHelperProgram("flop_count", "", {dir}, &flops_why);
  const double mhz = CpuMegahertz();
  const double peak_gflops = mhz * 1e-3 * lanes * 4.0;
  if (!flops.is_null()) {
    const double roac_gflops = flops["roac"].get<double>() / roac_steps.lane_ns;
    const double gac_gflops = flops["gac"].get<double>() / gac_steps.lane_ns;
    j["flops_per_step"] = {{"roac", flops["roac"]}, {"gac", flops["gac"]}};
    j["fmas_per_step"] = {{"roac", flops.value("roac_fmas", nlohmann::ordered_json())},
                          {"gac", flops.value("gac_fmas", nlohmann::ordered_json())}};
    j["gflops_per_core"] = {{"roac", roac_gflops}, {"gac", gac_gflops}};
    j["peak_gflops_per_core"] =
        peak_gflops > 0.0 ? nlohmann::ordered_json(peak_gflops) : nlohmann::ordered_json();
    j["peak_fraction"] = peak_gflops > 0.0
                             ? nlohmann::ordered_json{{"roac", roac_gflops / peak_gflops},
                                                      {"gac", gac_gflops / peak_gflops}}
                             : nlohmann::ordered_json();
  } else {
    j["flops_per_step"] = nullptr;
    j["fmas_per_step"] = nullptr;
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
              << flops["gac"].get<double>();
    if (flops.contains("roac_fmas"))
      std::cout << " (of which " << flops["roac_fmas"].get<double>() << " and "
                << flops["gac_fmas"].get<double>() << " FMAs, 2 flops each)";
    std::cout << ": " << j["gflops_per_core"]["roac"].get<double>() << " and "
              << j["gflops_per_core"]["gac"].get<double>() << " GFLOP/s per core";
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
