#include "bench/harness.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

#include "quadtune/jobs/tuning_setup.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/gains.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::bench {

namespace {

// Forwards everything to `inner` and adds up the time spent evaluating.
class TimedProblem : public optim::ForwardingProblem {
 public:
  explicit TimedProblem(const optim::Problem& inner) : ForwardingProblem(inner) {}
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override {
    const auto start = Clock::now();
    inner_.EvaluateBatch(xs, out, options);
    seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  }
  double seconds() const { return seconds_; }

 private:
  mutable double seconds_ = 0.0;
};

}  // namespace

ReferenceTuningFigures RunReferenceTuning(const config::RunConfig& rc, int lanes, bool early_stop) {
  // The tuning as `tune` sets it up (jobs/tuning_setup.h), timed.
  const jobs::TuningSetup setup(rc, {lanes});
  const CostEvaluator& evaluator = setup.evaluator();
  const TimedProblem timed(setup.search());
  optim::OptimizerOptions options = setup.options();
  options.early_stop = early_stop;
  evaluator.ResetCounts();
  const optim::Result result = optim::Minimize(timed, options);
  ReferenceTuningFigures f;
  f.wall_s = result.wall_time_seconds;
  f.evaluation_s = timed.seconds();
  f.best_J = result.best_cost;
  f.evaluations = result.evaluations;
  f.threads = options.threads;
  const SimulationCounts counts = evaluator.counts();
  f.lane_steps = counts.lane_steps;
  f.pack_steps = counts.pack_steps;
  return f;
}

namespace {

double FinalStateError(const SimulationResult& a, const SimulationResult& reference,
                       int plant_states) {
  double e = 0.0;
  for (int i = 0; i < plant_states; ++i)
    e = std::max(e, std::fabs(a.final_state[i] - reference.final_state[i]));
  return e;
}

}  // namespace

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// `n` copies of spec with every tuned gain scaled by a factor in [lo, hi]
// (seeded), as a swarm would spread them.
std::vector<ControllerSpec> Swarm(const config::RunConfig& rc, int n, double lo, double hi,
                                  uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < n; ++i) {
    ControllerSpec s = rc.controller;
    for (const TunedGain& g : rc.tuning.gains)
      SetGain(&s, g.name, GetGain(rc.controller, g.name) * std::exp(u(rng)));
    specs.push_back(s);
  }
  return specs;
}

// ns per RK4 step of one simulation on the scalar path, and per lane of a
// full batch of `lanes`.
StepTimes TimeSteps(const config::RunConfig& rc, int lanes, double budget_s) {
  SimulationOptions options = rc.scenario.simulation;
  options.record_every = 0;
  // As a tuning's batch takes its steps: without the output-error integrals
  // unless the cost reads them (CostEvaluator::Evaluate).
  options.error_integrals = ReadsErrorIntegrals(rc.cost);
  const std::vector<ControllerSpec> specs = Swarm(rc, lanes, 0.98, 1.02, 3);
  StepTimes t;
  t.scalar_ns =
      1e9 * SecondsPerUnit(budget_s, [&] {
        return static_cast<double>(SimulateScenario(rc.scenario, specs[0], options).steps);
      });
  if (lanes == 1) {
    t.lane_ns = t.scalar_ns;
    return t;
  }
  std::vector<const ControllerSpec*> pack;
  for (const ControllerSpec& s : specs) pack.push_back(&s);
  t.lane_ns =
      1e9 * SecondsPerUnit(budget_s, [&] {
        double steps = 0.0;
        for (const SimulationResult& r : SimulateScenarioLanes(rc.scenario, pack, options, lanes))
          steps += r.steps;
        return steps;
      });
  return t;
}

double OwnPeakRssMib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// In a child process, so that its peak RSS is the tuning's own.
// Forks; the child runs child(fd), fd the write end of a pipe, and exits
// with its return value. Returns what the child wrote, and whether it exited
// with 0.
bool CaptureChild(const std::function<int(int)>& child, std::string* text) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("bench: pipe() failed");
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench: fork() failed");
  if (pid == 0) {
    close(fd[0]);
    const int code = child(fd[1]);
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  text->clear();
  char buffer[512];
  for (ssize_t n; (n = read(fd[0], buffer, sizeof buffer)) > 0;)
    text->append(buffer, static_cast<size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TuningFigures ReferenceTuningInChild(const config::RunConfig& rc, int lanes, bool early_stop) {
  std::string text;
  const bool ok = CaptureChild(
      [&](int fd) {
        try {
          const ReferenceTuningFigures f = RunReferenceTuning(rc, lanes, early_stop);
          std::ostringstream os;
          // The child's own peak: getrusage(RUSAGE_CHILDREN) in the parent
          // would also hold whatever this process's image waited for before
          // an exec (scripts/bench's compiler, hundreds of MiB).
          os << std::setprecision(17) << f.wall_s << " " << f.evaluation_s << " " << f.best_J << " "
             << f.evaluations << " " << f.threads << " " << f.lane_steps << " " << f.pack_steps
             << " " << OwnPeakRssMib();
          const std::string s = os.str();
          return write(fd, s.data(), s.size()) == static_cast<ssize_t>(s.size()) ? 0 : 1;
        } catch (const std::exception& e) {
          std::cerr << "quadtune bench: reference tuning failed: " << e.what() << "\n";
          return 1;
        }
      },
      &text);
  if (!ok) throw std::runtime_error("bench: the reference tuning failed");
  TuningFigures f;
  std::istringstream(text) >> f.wall_s >> f.evaluation_s >> f.best_J >> f.evaluations >>
      f.threads >> f.lane_steps >> f.pack_steps >> f.peak_rss_mib;
  return f;
}

// RK4 at its configured step against CVODE at the loosest tolerance that is
// as accurate, both measured against RK4 at a tenth of the step.
CvodeFigures CompareCvode(const config::RunConfig& rc, double budget_s) {
  const Scenario& s = rc.scenario;
  SimulationOptions rk4 = s.simulation;
  rk4.record_every = 0;
  SimulationOptions fine = rk4;
  fine.time_step = rk4.time_step / 10.0;
  const SimulationResult reference = SimulateScenario(s, rc.controller, fine);
  constexpr int kPlantStates = 22;  // the full plant: p v R Omega w
  CvodeFigures f;
  f.rk4_error = FinalStateError(SimulateScenario(s, rc.controller, rk4), reference, kPlantStates);
  f.rk4_s = SecondsPerUnit(
      budget_s, [&] { return SimulateScenario(s, rc.controller, rk4).diverged ? 1.0 : 1.0; });
  SimulationOptions cv = rk4;
  cv.integrator = IntegratorKind::kCvode;
  cv.time_step = 10.0 * rk4.time_step;  // output interval: CVODE chooses its own steps in between
  for (double rtol = 1e-4; rtol >= 1e-13; rtol /= 10.0) {
    cv.cvode.relative_tolerance = rtol;
    cv.cvode.absolute_tolerance = rtol * 1e-2;
    f.cvode_error =
        FinalStateError(SimulateScenario(s, rc.controller, cv), reference, kPlantStates);
    f.relative_tolerance = rtol;
    f.matched = f.cvode_error <= f.rk4_error;
    if (f.matched) break;
  }
  f.cvode_s = SecondsPerUnit(
      budget_s, [&] { return SimulateScenario(s, rc.controller, cv).diverged ? 1.0 : 1.0; });
  return f;
}

// A helper program of bench/ (pagmo_bench, flop_count) run as a child, its
// one JSON object parsed: null when it was not built or failed, with why.
// `given` overrides where it is looked for: bench/NAME beside this
// executable (the build tree's layout).
nlohmann::ordered_json RunHelperProgram(const std::string& name, const std::string& given,
                                        std::vector<std::string> args, std::string* why) {
  std::string path = given;
  if (path.empty()) {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) path = (self.parent_path() / "bench" / name).string();
  }
  if (path.empty() || !std::filesystem::exists(path)) {
    *why = name + " not built";
    return nullptr;
  }
  std::vector<std::string> words = {path};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::string text;
  const bool ok = CaptureChild(
      [&](int fd) {  // no shell: the paths need no quoting
        dup2(fd, STDOUT_FILENO);
        execv(argv[0], argv.data());
        return 127;
      },
      &text);
  if (!ok) text.clear();
  try {
    if (!text.empty()) return nlohmann::ordered_json::parse(text);
  } catch (const std::exception&) {
  }
  *why = path + " failed";
  return nullptr;
}

// The clock /proc/cpuinfo reports (MHz), 0 if none.
double CpuMegahertz() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("cpu MHz", 0) == 0) return std::atof(line.substr(line.find(':') + 1).c_str());
  return 0.0;
}

}  // namespace quadtune::bench
