#include "quadtune/problems/controller_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "quadtune/problems/simulate_controllers.h"

namespace quadtune {

namespace {

// MetricsStatistics' windowed quantities for ROAC, in this order: the
// tracking error y - y_ref of each output (AltitudeAttitudeOutputNames),
// then, with the observer, d_hat_k - d_k for k = 1..4.
constexpr int kTrackingIds = 0;
constexpr int kDisturbanceIds = 4;

// Radians per degree (GAC's angle metrics are reported in degrees).
constexpr double kDeg = M_PI / 180.0;

}  // namespace

StepStatistics MetricsStatistics(const Scenario& scenario, const ControllerSpec& controller) {
  StepStatistics stats;
  const auto* spec = std::get_if<RoacSpec>(&controller);
  if (spec == nullptr) return stats;  // GAC and the baseline read whole-run summaries only
  const double start = spec->metrics_start;
  const double end =
      spec->metrics_end > spec->metrics_start ? spec->metrics_end : scenario.simulation.horizon;
  stats.SetWindow(start, end);
  for (const std::string& name : AltitudeAttitudeOutputNames())
    stats.AddWindowed({name, name + "_ref"},
                      [](double, std::span<const double> v) { return v[0] - v[1]; });
  if (spec->observer.enabled) {
    const Scenario& s = scenario;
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

RunMetrics ControllerMetrics(const Scenario& scenario, const ControllerSpec& controller,
                             const SimulationResult& result, const StepStatistics& stats) {
  if (const auto* roac = std::get_if<RoacSpec>(&controller))
    return MeasureRoac(scenario, *roac, result, stats);
  if (const auto* gac = std::get_if<GacSpec>(&controller))
    return MeasureGac(scenario, *gac, result, stats);
  return RunMetrics::Record();
}

// The windowed metrics are over the steps that start in the half-open
// window [metrics_start, metrics_end) (StepStatistics): the RMS is the root
// of the time average of e^2 (each step's start value held over the step),
// the maximum over the same step starts. A disturbance that switches off at
// metrics_end is thus averaged while it acts and not at the instant it stops.
RunMetrics MeasureRoac(const Scenario& scenario, const RoacSpec& spec, const SimulationResult& r,
                       const StepStatistics& stats) {
  using M = RunMetrics;
  M m = M::Record();
  const double start = spec.metrics_start;
  const double end = spec.metrics_end > spec.metrics_start ? spec.metrics_end : r.horizon;
  m.Set("metrics_window_s", M::OfNumbers({start, end}));

  M rms = M::Record(), max_abs = rms;
  int id = kTrackingIds;
  for (const std::string& name : AltitudeAttitudeOutputNames()) {
    rms.Set(name, M::OfNumber(stats.Rms(id)));
    max_abs.Set(name, M::OfNumber(stats.MaxAbs(id)));
    ++id;
  }
  m.Set("rms_tracking_error", std::move(rms));
  m.Set("max_abs_tracking_error", std::move(max_abs));

  if (spec.observer.enabled) {
    M d_rms = M::Record();
    for (int k = 0; k < 4; ++k)
      d_rms.Set("d" + std::to_string(k + 1), M::OfNumber(stats.Rms(kDisturbanceIds + k)));
    m.Set("rms_disturbance_estimate_error", std::move(d_rms));
  }

  // The estimates at the last sample (the final time, or the last good
  // state of a diverged run) beside the true values at the final time.
  const MassProperties truth = scenario.schedule.At(scenario.plant, r.final_time);
  const double true_values[4] = {truth.mass, truth.inertia[0], truth.inertia[1], truth.inertia[2]};
  M est = M::Record(), tru = est;
  static const char* kParams[4] = {"m", "Ixx", "Iyy", "Izz"};
  for (int i = 0; i < 4; ++i) {
    StepStatistics::Summary s;
    est.Set(kParams[i],
            stats.Find(std::string(kParams[i]) + "_hat", &s) ? M::OfNumber(s.last) : M());
    tru.Set(kParams[i], M::OfNumber(true_values[i]));
  }
  m.Set("final_parameter_estimates", std::move(est));
  m.Set("final_true_parameters", std::move(tru));
  return m;
}

// Every value here is over the samples StepStatistics takes at each step
// start and at the final time, whatever simulation.record_every is: Psi0 the
// first, final_Psi and final_disturbance_estimate the last (the final time,
// or a diverged run's last good state), max_Psi and the minimum constraint
// angles over all of them.
RunMetrics MeasureGac(const Scenario& scenario, const GacSpec& spec, const SimulationResult& r,
                      const StepStatistics& stats) {
  using M = RunMetrics;
  M m = M::Record();
  const int n = spec.settings.geometry.num_cones;
  StepStatistics::Summary psi;
  const bool have = stats.Find("Psi", &psi);

  double psi0 = NAN, max_psi = NAN, final_psi = NAN;
  std::vector<double> min_angle(n, INFINITY);
  double min_margin_deg = INFINITY;
  M estimate;  // null without a Psi column
  if (have) {
    psi0 = psi.first;
    final_psi = psi.last;
    max_psi = psi.max;
    for (int i = 0; i < n; ++i) {
      StepStatistics::Summary angle;
      if (stats.Find("constraint_angle_deg_" + std::to_string(i + 1), &angle))
        min_angle[i] = angle.min;
    }
    for (int i = 0; i < n; ++i)
      min_margin_deg =
          std::fmin(min_margin_deg, min_angle[i] - spec.settings.geometry.cones[i].theta / kDeg);
    estimate = M::List();
    for (int i = 1; i <= 3; ++i) {
      StepStatistics::Summary d;
      estimate.Append(stats.Find("Delta_bar" + std::to_string(i), &d) ? M::OfNumber(d.last) : M());
    }
  }
  m.Set("final_Psi", M::OfNumber(final_psi));
  m.Set("min_constraint_angle_deg", M::OfNumbers(min_angle));
  m.Set("min_constraint_margin_deg", M::OfNumber(min_margin_deg));
  m.Set("final_disturbance_estimate", std::move(estimate));

  // The Lyapunov bound with the controller's nominal inertia (the tuner's view).
  M ly = M::Record();
  const Mat3<double> inertia = DiagonalInertia(scenario.model);
  GacSpec resolved = spec;  // c_fraction, if used, resolved into c
  resolved.gains = spec.ResolvedGains(inertia);
  resolved.c_fraction.reset();
  const GacLyapunovBound b = resolved.LyapunovBound(inertia);
  std::vector<double> max_cos(n, NAN);
  bool in_domain = have && !r.diverged && psi0 < b.psi_bar && max_psi < b.psi_bar;
  for (int i = 0; i < n; ++i) {
    max_cos[i] = std::cos(min_angle[i] * kDeg);
    in_domain = in_domain && max_cos[i] < b.beta[i];
  }
  ly.Set("H", M::OfNumber(b.H));
  ly.Set("c_max", M::OfNumber(b.c_max));
  ly.Set("c", M::OfNumber(b.c));
  ly.Set("margin", M::OfNumber(b.margin));
  ly.Set("psi_bar", M::OfNumber(b.psi_bar));
  ly.Set("beta", M::OfNumbers(b.beta));
  ly.Set("Psi0", M::OfNumber(psi0));
  ly.Set("max_Psi", M::OfNumber(max_psi));
  ly.Set("max_cos_to_constraint", M::OfNumbers(max_cos));
  ly.Set("in_domain", M::OfBool(in_domain));
  ly.Set("certificate", M::OfBool(in_domain && b.Satisfied()));
  ly.Set("limits_included", M::OfTexts(b.limits_included));
  ly.Set(
      "note",
      M::OfText(in_domain
                    ? (b.Satisfied()
                           ? "the trajectory (every step) stays in D and c < c_max: the margin "
                             "certifies it"
                           : "the trajectory (every step) stays in D but c >= c_max: not certified")
                    : "the trajectory leaves D: the margin is NOT a certificate"));
  ly.Set("c_max_M", M::OfNumber(b.c_max_M));
  ly.Set("c_max_V", M::OfNumber(b.c_max_V));
  M k = M::Record();
  k.Set("h1", M::OfNumber(b.h1));
  k.Set("h2", M::OfNumber(b.h2));
  k.Set("h3", M::OfNumber(b.h3));
  k.Set("b1", M::OfNumber(b.b1));
  k.Set("lambda_M", M::OfNumber(b.lambda_M));
  k.Set("lambda_m", M::OfNumber(b.lambda_m));
  k.Set("E_bound", M::OfNumber(b.E_bound));
  k.Set("e_RA_bound", M::OfNumber(b.e_RA_bound));
  k.Set("e_RB_bound", M::OfNumber(b.e_RB_bound));
  k.Set("e_RB_bound_per_constraint", M::OfNumbers(b.e_RB_bound_per_cone));
  k.Set("F_bound", M::OfNumber(b.F_bound));
  k.Set("F_bound_per_constraint", M::OfNumbers(b.F_bound_per_cone));
  k.Set("c_A", M::OfNumber(b.c_A));
  k.Set("c_B", M::OfNumber(b.c_B));
  k.Set("b_Psi", M::OfNumber(b.b_Psi));
  ly.Set("constants", std::move(k));
  m.Set("lyapunov", std::move(ly));
  return m;
}

}  // namespace quadtune
