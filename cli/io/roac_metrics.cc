// ROAC's keys of metrics.json: tracking errors over the metrics window, the
// disturbance estimate's error, the final parameter estimates.
#include <cmath>
#include <string>

#include "cli/io/controller_metrics.h"
#include "cli/io/numbers.h"
#include "problems/simulate_controllers.h"

namespace quadtune::cli {

namespace {

// MetricsStatistics' windowed quantities for ROAC, in this order: the
// tracking error y - y_ref of each output (AltitudeAttitudeOutputNames),
// then, with the observer, d_hat_k - d_k for k = 1..4.
constexpr int kTrackingIds = 0;
constexpr int kDisturbanceIds = 4;

}  // namespace

StepStatistics MetricsStatistics(const config::RunConfig& rc) {
  StepStatistics stats;
  const auto* spec = std::get_if<RoacSpec>(&rc.controller);
  if (spec == nullptr) return stats;  // GAC and the baseline read whole-run summaries only
  const double start = spec->metrics_start;
  const double end =
      spec->metrics_end > spec->metrics_start ? spec->metrics_end : rc.scenario.simulation.horizon;
  stats.SetWindow(start, end);
  for (const std::string& name : AltitudeAttitudeOutputNames())
    stats.AddWindowed({name, name + "_ref"},
                      [](double, std::span<const double> v) { return v[0] - v[1]; });
  if (spec->observer.enabled) {
    const Scenario& s = rc.scenario;
    for (int k = 0; k < 4; ++k) {
      stats.AddWindowed({"d" + std::to_string(k + 1) + "_hat"},
                        [&s, k](double t, std::span<const double> v) {
                          // The true disturbance in accelerations (m/s^2, rad/s^2), as d_hat is.
                          double d = s.disturbance.Evaluate(t)[k];
                          if (s.disturbance.kind == DisturbanceKind::kForceTorque) {
                            const MassProperties mp = s.schedule.At(s.plant, t);
                            d /= k == 0 ? mp.mass : mp.inertia[k - 1];
                          }
                          return v[0] - d;
                        });
    }
  }
  return stats;
}

// The windowed metrics are over the steps that start in the half-open
// window [metrics_start, metrics_end) (StepStatistics): the RMS is the root
// of the time average of e^2 (each step's start value held over the step),
// the maximum over the same step starts. A disturbance that switches off at
// metrics_end is thus averaged while it acts and not at the instant it stops.
nlohmann::ordered_json RoacMetrics(const config::RunConfig& rc, const RoacSpec& spec,
                                   const SimulationResult& r, const StepStatistics& stats) {
  nlohmann::ordered_json j;
  const double start = spec.metrics_start;
  const double end = spec.metrics_end > spec.metrics_start ? spec.metrics_end : r.horizon;
  j["metrics_window_s"] = {start, end};

  nlohmann::ordered_json rms = nlohmann::ordered_json::object(), max_abs = rms;
  int id = kTrackingIds;
  for (const std::string& name : AltitudeAttitudeOutputNames()) {
    rms[name] = JsonNumber(stats.Rms(id));
    max_abs[name] = JsonNumber(stats.MaxAbs(id));
    ++id;
  }
  j["rms_tracking_error"] = rms;
  j["max_abs_tracking_error"] = max_abs;

  if (spec.observer.enabled) {
    nlohmann::ordered_json d_rms = nlohmann::ordered_json::object();
    for (int k = 0; k < 4; ++k)
      d_rms["d" + std::to_string(k + 1)] = JsonNumber(stats.Rms(kDisturbanceIds + k));
    j["rms_disturbance_estimate_error"] = d_rms;
  }

  // The estimates at the last sample (the final time, or the last good
  // state of a diverged run) beside the true values at the final time.
  const MassProperties truth = rc.scenario.schedule.At(rc.scenario.plant, r.final_time);
  const double true_values[4] = {truth.mass, truth.inertia[0], truth.inertia[1], truth.inertia[2]};
  nlohmann::ordered_json est = nlohmann::ordered_json::object(), tru = est;
  static const char* kParams[4] = {"m", "Ixx", "Iyy", "Izz"};
  for (int i = 0; i < 4; ++i) {
    StepStatistics::Summary s;
    est[kParams[i]] = stats.Find(std::string(kParams[i]) + "_hat", &s)
                          ? JsonNumber(s.last)
                          : nlohmann::ordered_json(nullptr);
    tru[kParams[i]] = true_values[i];
  }
  j["final_parameter_estimates"] = est;
  j["final_true_parameters"] = tru;
  return j;
}

}  // namespace quadtune::cli
