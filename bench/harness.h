// The benchmark harness behind `quadtune bench` and bench/pagmo_bench:
// timing loops, the reference tuning (configs/roac_setpoint.yaml: 30
// particles x 100 generations, 10 s at 1 kHz, run the way `quadtune tune`
// runs it), child processes that measure their own peak memory (fork, pipe,
// getrusage), the CVODE-against-RK4 comparison, and the helper programs of
// bench/ run as children. The CLI's bench command formats what these
// measure; nothing here writes a file.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune::bench {

using Clock = std::chrono::steady_clock;
inline double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Repeats `run` (which returns the work it did) until `budget_s` has passed,
// at least twice; returns seconds per unit of work.
template <class F>
double SecondsPerUnit(double budget_s, F&& run) {
  const auto start = Clock::now();
  double work = 0.0;
  int reps = 0;
  while (reps < 2 || Seconds(start) < budget_s) {
    work += run();
    ++reps;
  }
  return Seconds(start) / work;
}

// `n` copies of rc's controller with every tuned gain scaled by a factor in
// [lo, hi] (seeded), as a swarm would spread them.
std::vector<ControllerSpec> Swarm(const config::RunConfig& rc, int n, double lo, double hi,
                                  uint64_t seed);

struct StepTimes {
  double scalar_ns = 0.0, lane_ns = 0.0;
};

// ns per RK4 step of one simulation on the scalar path, and per lane of a
// full batch of `lanes`, both as a tuning takes them (no output-error
// integrals where the cost does not read them).
StepTimes TimeSteps(const config::RunConfig& rc, int lanes, double budget_s);

struct ReferenceTuningFigures {
  double wall_s = 0.0;        // the optimiser's wall time
  double evaluation_s = 0.0;  // of which inside batch cost evaluation
  double best_J = 0.0;
  long evaluations = 0;
  int threads = 0;
  // RK4 steps (problems/cost_evaluator.h SimulationCounts): of the
  // candidates' own runs, and what the batches of lanes took.
  long lane_steps = 0;
  long pack_steps = 0;
};

// Tunes `rc` with its own optimiser settings (threads 0: every core) on
// SIMD batches of `lanes`, with exact early stopping or without. Throws
// what Minimize throws.
ReferenceTuningFigures RunReferenceTuning(const config::RunConfig& rc, int lanes,
                                          bool early_stop = true);

struct TuningFigures : ReferenceTuningFigures {
  double peak_rss_mib = 0.0;
};

// This process's peak resident set (getrusage RUSAGE_SELF), MiB. In a
// forked child it starts from the parent's resident set at the fork.
double OwnPeakRssMib();

// Forks; the child runs child(fd), fd the write end of a pipe, and exits
// with its return value. Returns what the child wrote, and whether it exited
// with 0.
bool CaptureChild(const std::function<int(int)>& child, std::string* text);

// RunReferenceTuning in a child process, so that its peak RSS is the
// tuning's own.
TuningFigures ReferenceTuningInChild(const config::RunConfig& rc, int lanes,
                                     bool early_stop = true);

struct CvodeFigures {
  double rk4_s = 0.0, cvode_s = 0.0, rk4_error = 0.0, cvode_error = 0.0, relative_tolerance = 0.0;
  bool matched = false;  // CVODE reached RK4's accuracy within the tolerances tried
};

// RK4 at its configured step against CVODE at the loosest tolerance that is
// as accurate, both measured against RK4 at a tenth of the step.
CvodeFigures CompareCvode(const config::RunConfig& rc, double budget_s);

// A helper program of bench/ (pagmo_bench, flop_count) run as a child, its
// one JSON object parsed: null when it was not built or failed, with why.
// `given` overrides where it is looked for: bench/NAME beside this
// executable (the build tree's layout).
nlohmann::ordered_json RunHelperProgram(const std::string& name, const std::string& given,
                                        std::vector<std::string> args, std::string* why);

// The CPU model and clock /proc/cpuinfo reports ("unknown", 0 if none).
std::string CpuModel();
double CpuMegahertz();

}  // namespace quadtune::bench
