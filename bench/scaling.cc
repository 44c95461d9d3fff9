#include "bench/scaling.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bench/harness.h"

namespace quadtune::bench {

namespace {

void Require(bool ok, const std::string& field, const std::string& value, const char* rule) {
  if (!ok)
    throw std::invalid_argument("Invalid ScalingOptions::" + field + " = " + value + ": " + rule);
}

template <class T>
void RequireAllPositive(const std::vector<T>& values, const std::string& field) {
  for (size_t i = 0; i < values.size(); ++i) {
    std::ostringstream v;
    v << values[i];
    Require(values[i] > 0 && std::isfinite(static_cast<double>(values[i])),
            field + "[" + std::to_string(i) + "]", v.str(), "must be > 0");
  }
}

double OwnCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

bool WriteAll(int fd, const std::string& s) {
  return write(fd, s.data(), s.size()) == static_cast<ssize_t>(s.size());
}

// rc at one point: the horizon, the PSO swarm and budget, the threads, and
// `scenarios` members (the nominal plus mass variants of +-10 %, so that
// the members are distinct simulations).
config::RunConfig AtPoint(config::RunConfig rc, const ScalingPoint& p, int generations) {
  rc.scenario.simulation.horizon = p.horizon_s;
  rc.scenario.simulation.record_every = 0;  // a tuning records no trajectory
  rc.tuning.optimizer.pso.swarm_size = p.swarm_size;
  rc.tuning.optimizer.max_evaluations = static_cast<int64_t>(p.swarm_size) * generations;
  rc.tuning.optimizer.threads = p.threads;
  rc.sampling.samples = p.scenarios - 1;
  rc.sampling.include_nominal = true;
  if (p.scenarios > 1) rc.sampling.mass_factor = {Distribution::Kind::kUniform, 0.9, 1.1};
  return rc;
}

// One repetition of `p` in a fresh child: its wall time, evaluations, best
// J and own peak RSS.
void MeasureOnce(const config::RunConfig& rc, int lanes, int generations, ScalingPoint* p) {
  std::string text;
  const bool ok = CaptureChild(
      [&](int fd) {
        try {
          const ReferenceTuningFigures f = RunReferenceTuning(AtPoint(rc, *p, generations), lanes);
          std::ostringstream os;
          os << std::setprecision(17) << f.wall_s << " " << f.evaluations << " " << f.best_J << " "
             << OwnPeakRssMib() << " " << OwnCpuSeconds();
          return WriteAll(fd, os.str()) ? 0 : 1;
        } catch (const std::exception& e) {
          std::cerr << "quadtune bench --scaling: " << p->factor << " = " << p->value
                    << " failed: " << e.what() << "\n";
          return 1;
        }
      },
      &text);
  if (!ok)
    throw std::runtime_error("bench --scaling: the point " + p->factor + " = " +
                             std::to_string(p->value) + " failed");
  double wall_s = 0.0, best_J = 0.0, rss = 0.0, cpu_s = 0.0;
  long evaluations = 0;
  std::istringstream(text) >> wall_s >> evaluations >> best_J >> rss >> cpu_s;
  p->wall_s = p->wall_s > 0.0 ? std::min(p->wall_s, wall_s) : wall_s;
  p->cpu_s = p->cpu_s > 0.0 ? std::min(p->cpu_s, cpu_s) : cpu_s;
  p->peak_rss_mib = std::max(p->peak_rss_mib, rss);
  p->evaluations = evaluations;
  p->best_J = best_J;
}

}  // namespace

void ScalingOptions::Validate() const {
  RequireAllPositive(horizons_s, "horizons_s");
  RequireAllPositive(swarm_sizes, "swarm_sizes");
  RequireAllPositive(scenario_counts, "scenario_counts");
  RequireAllPositive(thread_counts, "thread_counts");
  Require(base_horizon_s > 0.0 && std::isfinite(base_horizon_s), "base_horizon_s",
          std::to_string(base_horizon_s), "must be > 0");
  Require(base_swarm_size > 0, "base_swarm_size", std::to_string(base_swarm_size), "must be > 0");
  Require(base_scenarios > 0, "base_scenarios", std::to_string(base_scenarios), "must be > 0");
  Require(base_threads > 0, "base_threads", std::to_string(base_threads), "must be > 0");
  Require(generations > 0, "generations", std::to_string(generations), "must be > 0");
  Require(repetitions > 0, "repetitions", std::to_string(repetitions), "must be > 0");
  Require(lanes > 0, "lanes", std::to_string(lanes), "must be > 0");
}

ScalingStudy MeasureScaling(const config::RunConfig& rc, const ScalingOptions& options,
                            const std::function<void(const ScalingPoint&)>& progress) {
  options.Validate();
  ScalingStudy study;
  std::string text;
  if (!CaptureChild([](int fd) { return WriteAll(fd, std::to_string(OwnPeakRssMib())) ? 0 : 1; },
                    &text))
    throw std::runtime_error("bench --scaling: the empty child failed");
  study.fork_rss_mib = std::atof(text.c_str());

  ScalingPoint base;
  base.horizon_s = options.base_horizon_s;
  base.swarm_size = options.base_swarm_size;
  base.scenarios = options.base_scenarios;
  base.threads = options.base_threads;
  // One factor moved at a time from the base point.
  std::vector<ScalingPoint> plan;
  const auto vary = [&](const char* factor, const auto& values, auto set) {
    for (const auto v : values) {
      ScalingPoint p = base;
      p.factor = factor;
      p.value = v;
      set(&p, v);
      plan.push_back(p);
    }
  };
  vary("horizon", options.horizons_s, [](ScalingPoint* p, double h) { p->horizon_s = h; });
  vary("swarm_size", options.swarm_sizes, [](ScalingPoint* p, int n) { p->swarm_size = n; });
  vary("scenarios", options.scenario_counts, [](ScalingPoint* p, int s) { p->scenarios = s; });
  vary("threads", options.thread_counts, [](ScalingPoint* p, int t) { p->threads = t; });
  const double dt = rc.scenario.simulation.time_step;
  for (ScalingPoint& p : plan) {
    for (int rep = 0; rep < options.repetitions; ++rep)
      MeasureOnce(rc, options.lanes, options.generations, &p);
    p.steps = static_cast<double>(p.evaluations) * p.scenarios * std::round(p.horizon_s / dt);
    study.points.push_back(p);
    if (progress) progress(p);
  }
  for (const char* factor : {"horizon", "swarm_size", "scenarios", "threads"}) {
    std::vector<double> x, t, c, m;
    for (const ScalingPoint& p : study.points)
      if (p.factor == factor) {
        x.push_back(p.value);
        t.push_back(p.wall_s);
        c.push_back(p.cpu_s);
        m.push_back(p.peak_rss_mib);
      }
    if (x.size() < 2) continue;
    study.fits.push_back({factor, FitLogLog(x, t), FitLogLog(x, c), FitLogLog(x, m)});
  }
  return study;
}

}  // namespace quadtune::bench
