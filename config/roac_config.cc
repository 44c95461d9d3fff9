// Reading the 'roac' controller section, and its extra metrics.
//
//   controller:
//     type: roac
//     roac:
//       lambda: 1.5364          # number (times identity) or [z, phi, theta, psi], each > 0, 1/s
//       gamma1: 1.2805          # number or [m, Ixx, Iyy, Izz], each > 0
//       k_d: 1.2092             # number or [z, phi, theta, psi], each > 0
//       gamma2: 0.5             # number or 4, each > 0 (adaptive D_hat)
//       adapt_parameters: true  # false: Gamma1 = 0, a_hat stays at the nominal model
//       adapt_disturbance: ...  # default: true with the observer off, false with it on
//                               # (then Gamma2 = 0: the NDO's compensation replaces D_hat)
//       adaptation:
//         normalised: false     # true: Gamma1 on relative errors, a_i = a_nom_i (1 + delta_i)
//       anti_windup: true
//       min_tilt_cosine: 0.2    # guard of u1 = v1 / (c_phi c_theta)
//       projection:
//         lower_factor: 0.25    # a_hat >= factor * nominal (number or 4)
//         upper_factor: 5.0     # a_hat <= factor * nominal (number or 4)
//         d_max: [3, 0.5, 0.5, 0.1]   # |D_hat_i| bound, N and N m (number or 4)
//       observer:
//         enabled: false
//         model: nominal              # H in f, g1 and U_c = U - H d_hat: nominal | estimates
//         frequencies: [2, 3, 2, 1]   # exosystem w_j, rad/s
//         poles: [-10, -15]           # real, < 0: one pair for every block, or 8 values
//         gains: [l11, l12, ..., l42] # instead of poles (8 values)
//       metrics_window: [t0, t1]      # s; default: the second half of the horizon
#include <algorithm>
#include <cmath>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/internal/validate_at.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune::config {
namespace {

Vec4<double> ToVec4(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }
std::vector<double> FromVec4(const Vec4<double>& v) { return {v.begin(), v.end()}; }

// The rule every gain entry obeys in a config: strictly positive (the
// Lyapunov requirement); switching an adaptation off has its own key.
const Range kGainRange = Range::Positive();

RoacObserverOptions ReadObserver(ConfigMap m) {
  RoacObserverOptions o;
  o.enabled = m.Bool("enabled", false);
  o.use_estimates = m.Choice("model", "nominal", {"nominal", "estimates"}) == "estimates";
  o.frequency = ToVec4(m.NumberOrNumbers("frequencies", FromVec4(o.frequency), 4));
  // RoacObserverOptions::Validate's range for the frequencies (the default
  // error gains are stable; the given ones are checked below).
  ValidateAt(m, {{"frequency", &m, "frequencies"}}, [&o] { o.Validate(); });
  if (m.Has("poles") && m.Has("gains"))
    m.Fail("gains", "give either observer.poles or observer.gains, not both");
  if (m.Has("gains")) {
    m.Ignore("poles");
    const std::vector<double> g = m.Numbers("gains", {}, 8);
    for (int j = 0; j < 4; ++j) o.l1[j] = g[2 * j], o.l2[j] = g[2 * j + 1];
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      m.Fail("gains", std::string("the error dynamics must be stable: ") + e.what());
    }
  } else {
    m.Ignore("gains");
    const Range negative{-std::numeric_limits<double>::infinity(), 0.0, true, false};
    const std::vector<double> p = m.Numbers("poles", {-10.0, -15.0}, 0, negative);
    if (p.size() != 2 && p.size() != 8)
      m.Fail("poles",
             "must be a list of 2 (the same pair for every block) or 8 numbers (a pair per block)");
    std::array<double, 8> poles;
    for (int k = 0; k < 8; ++k) poles[k] = p.size() == 2 ? p[k % 2] : p[k];
    o.SetPoles(poles);
  }
  m.Finish();
  // Checked as given, but a switched-off observer's settings do not apply:
  // the resolved form leaves them out (config_tree.h).
  if (!o.enabled)
    for (const char* key : {"model", "frequencies", "poles", "gains"}) m.Drop(key);
  return o;
}

}  // namespace

RoacSpec ReadRoacSpec(ConfigMap map, const Scenario& scenario) {
  RoacSpec spec;
  spec.observer = ReadObserver(map.Map("observer"));
  const bool observer = spec.observer.enabled;

  RoacGains<double>& g = spec.gains;
  g.lambda = ToVec4(map.NumberOrNumbers("lambda", FromVec4(g.lambda), 4, kGainRange));
  g.gamma1 = ToVec4(map.NumberOrNumbers("gamma1", FromVec4(g.gamma1), 4, kGainRange));
  g.k_d = ToVec4(map.NumberOrNumbers("k_d", FromVec4(g.k_d), 4, kGainRange));
  const bool gamma2_given = map.Has("gamma2");
  g.gamma2 = ToVec4(map.NumberOrNumbers("gamma2", {0.5, 0.5, 0.5, 0.5}, 4, kGainRange));
  if (!map.Bool("adapt_parameters", true)) {
    g.gamma1.fill(0.0);
    map.Drop("gamma1");  // does not apply (config_tree.h); reads back as the default, zeroed
  }
  const bool adapt_disturbance = map.Bool("adapt_disturbance", !observer || gamma2_given);
  if (!adapt_disturbance) {
    if (gamma2_given && map.Has("adapt_disturbance"))
      map.Fail("gamma2", "is set, but adapt_disturbance is false: remove one of them");
    g.gamma2.fill(0.0);
    // Not in the resolved form, which states adapt_disturbance: false and so
    // must not state a gamma2 as well (the rule above).
    map.Drop("gamma2");
  }

  {
    // Normalised adaptation (docs/roac.md): Gamma1 acts on relative errors.
    ConfigMap adaptation = map.Map("adaptation");
    spec.normalised_adaptation = adaptation.Bool("normalised", false);
    adaptation.Finish();
  }
  spec.anti_windup = map.Bool("anti_windup", spec.anti_windup);
  spec.min_tilt_cosine = map.Number("min_tilt_cosine", spec.min_tilt_cosine);

  ConfigMap proj = map.Map("projection");
  spec.lower_factor = ToVec4(
      proj.NumberOrNumbers("lower_factor", FromVec4(spec.lower_factor), 4, Range::Positive()));
  spec.upper_factor = ToVec4(
      proj.NumberOrNumbers("upper_factor", FromVec4(spec.upper_factor), 4, Range::Positive()));
  spec.d_max = ToVec4(proj.NumberOrNumbers("d_max", FromVec4(spec.d_max), 4));
  static const char* kParams[4] = {"m", "Ixx", "Iyy", "Izz"};
  for (int i = 0; i < 4; ++i) {
    if (!(spec.lower_factor[i] <= 1.0 && spec.upper_factor[i] >= 1.0))
      proj.Fail(
          "lower_factor",
          std::string("the bounds of ") + kParams[i] +
              " must contain the nominal value a_hat(0): need lower_factor <= 1 <= upper_factor");
  }
  {
    // RoacOptions::Validate's ranges (min_tilt_cosine, d_max), on the options
    // the controller is built with. The factors are the reader's: the
    // options hold only their products with the nominal model.
    RoacOptions options;
    options.bounds = spec.Bounds(scenario.model);
    options.observer = spec.observer;
    options.min_tilt_cosine = spec.min_tilt_cosine;
    ValidateAt(map, {{"min_tilt_cosine", &map, "min_tilt_cosine"}, {"d_max", &proj, "d_max"}},
               [&options] { options.Validate(); });
  }
  try {
    CheckRoacBoundsContainTruth(scenario, spec);
  } catch (const std::invalid_argument& e) {
    proj.Fail("upper_factor",
              std::string("the projection bounds must contain the true values: ") + e.what());
  }
  proj.Finish();

  const double horizon = scenario.simulation.horizon;
  const std::vector<double> window =
      map.Numbers("metrics_window", {0.5 * horizon, horizon}, 2, Range::NonNegative());
  if (!(window[0] < window[1])) map.Fail("metrics_window", "must be [start, end] with start < end");
  if (window[1] > horizon + 1e-12)
    map.Fail("metrics_window", "must end at or before simulation.horizon");
  spec.metrics_start = window[0];
  spec.metrics_end = window[1];
  map.Finish();
  return spec;
}

}  // namespace quadtune::config
