// GAC's keys of metrics.json: the attitude error Psi, the constraint angles,
// the disturbance estimate.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cli/io/controller_metrics.h"
#include "cli/io/numbers.h"
#include "problems/simulate_controllers.h"

namespace quadtune::cli {

namespace {

// Radians per degree (the angle metrics are reported in degrees).
constexpr double kDeg = M_PI / 180.0;

}  // namespace

// Every value here is over the samples StepStatistics takes at each step
// start and at the final time, whatever simulation.record_every is: Psi0 the
// first, final_Psi and final_disturbance_estimate the last (the final time,
// or a diverged run's last good state), max_Psi and the minimum constraint
// angles over all of them.
nlohmann::ordered_json GacMetrics(const config::RunConfig& rc, const GacSpec& spec,
                                  const SimulationResult& r, const StepStatistics& stats) {
  nlohmann::ordered_json j;
  const int n = spec.settings.geometry.num_cones;
  StepStatistics::Summary psi;
  const bool have = stats.Find("Psi", &psi);

  double psi0 = NAN, max_psi = NAN, final_psi = NAN;
  std::vector<double> min_angle(n, INFINITY);
  double min_margin_deg = INFINITY;
  nlohmann::ordered_json estimate = nullptr;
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
    estimate = nlohmann::ordered_json::array();
    for (int i = 1; i <= 3; ++i) {
      StepStatistics::Summary d;
      estimate.push_back(stats.Find("Delta_bar" + std::to_string(i), &d)
                             ? JsonNumber(d.last)
                             : nlohmann::ordered_json(nullptr));
    }
  }
  j["final_Psi"] = JsonNumber(final_psi);
  nlohmann::ordered_json angles = nlohmann::ordered_json::array();
  for (double a : min_angle) angles.push_back(JsonNumber(a));
  j["min_constraint_angle_deg"] = angles;
  j["min_constraint_margin_deg"] = JsonNumber(min_margin_deg);
  j["final_disturbance_estimate"] = estimate;

  // The Lyapunov bound with the controller's nominal inertia (the tuner's view).
  nlohmann::ordered_json ly;
  const Mat3<double> inertia = DiagonalInertia(rc.scenario.model);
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
  ly["H"] = JsonNumber(b.H);
  ly["c_max"] = JsonNumber(b.c_max);
  ly["c"] = b.c;
  ly["margin"] = JsonNumber(b.margin);
  ly["psi_bar"] = b.psi_bar;
  ly["beta"] = b.beta;
  ly["Psi0"] = JsonNumber(psi0);
  ly["max_Psi"] = JsonNumber(max_psi);
  nlohmann::ordered_json mc = nlohmann::ordered_json::array();
  for (double x : max_cos) mc.push_back(JsonNumber(x));
  ly["max_cos_to_constraint"] = mc;
  ly["in_domain"] = in_domain;
  ly["certificate"] = in_domain && b.Satisfied();
  ly["limits_included"] = b.limits_included;
  ly["note"] =
      in_domain
          ? (b.Satisfied()
                 ? "the trajectory (every step) stays in D and c < c_max: the margin certifies it"
                 : "the trajectory (every step) stays in D but c >= c_max: not certified")
          : "the trajectory leaves D: the margin is NOT a certificate";
  ly["c_max_M"] = JsonNumber(b.c_max_M);
  ly["c_max_V"] = JsonNumber(b.c_max_V);
  nlohmann::ordered_json k;
  k["h1"] = b.h1;
  k["h2"] = b.h2;
  k["h3"] = b.h3;
  k["b1"] = b.b1;
  k["lambda_M"] = b.lambda_M;
  k["lambda_m"] = b.lambda_m;
  k["E_bound"] = b.E_bound;
  k["e_RA_bound"] = b.e_RA_bound;
  k["e_RB_bound"] = b.e_RB_bound;
  k["e_RB_bound_per_constraint"] = b.e_RB_bound_per_cone;
  k["F_bound"] = b.F_bound;
  k["F_bound_per_constraint"] = b.F_bound_per_cone;
  k["c_A"] = b.c_A;
  k["c_B"] = b.c_B;
  k["b_Psi"] = b.b_Psi;
  ly["constants"] = k;
  j["lyapunov"] = ly;
  return j;
}

}  // namespace quadtune::cli
