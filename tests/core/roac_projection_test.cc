// ROAC's projection as its Lyapunov argument needs it (docs/model.md section 7):
// the rate of an estimate on a bound is stopped only while it points
// outward, decided on the integrated state, and the state is put back on the
// bound after every step. Then along a design-model run with constant true
// parameters and no disturbance, V of (3.7)/(3.17) never rises while an
// estimate reaches its bound, sits there and leaves it, and no estimate ever
// lies outside its bounds. The same for the normalised law (a_i = a_nom_i
// (1 + delta_i), Gamma1 on delta), whose V has Gamma1 a_nom^2 in place of
// Gamma1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "quadtune/core/design_model_plant.h"
#include "quadtune/core/roac_controller.h"
#include "quadtune/core/simulator.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

// RoacController whose trajectory columns are the raw integrated controller
// state at each step's start (the state the simulator carries from step to
// step), not the clamped estimates in force: an independent view of where
// the integrator put a_hat and D_hat.
class StateRecordingRoac : public RoacController<double> {
 public:
  using RoacController<double>::RoacController;
  std::vector<std::string> ColumnNames() const {
    std::vector<std::string> c = RoacController<double>::ColumnNames();
    for (const char* n : {"m_state", "Ixx_state", "Iyy_state", "Izz_state", "D1_state", "D2_state",
                          "D3_state", "D4_state"})
      c.push_back(n);
    return c;
  }
  void Columns(const Measurement<double>& y, const ReferenceSample& r, const double* xc,
               const Evaluation& ev, std::vector<double>* out) const {
    RoacController<double>::Columns(y, r, xc, ev, out);
    for (int i = 0; i < 8; ++i) out->push_back(xc[kEstimates + i]);
  }
};

VehicleParams Nominal() {
  VehicleParams p;
  p.w_min = 0.0;
  p.w_max = 1e5;  // rotor limits never active: no anti-windup, no clipping
  return p;
}

// The plant: mass x1.3, inertias x(1.2, 0.9, 1.1), no disturbance.
VehicleParams Truth() {
  VehicleParams t = Nominal();
  t.mass *= 1.3;
  t.Ixx *= 1.2;
  t.Iyy *= 0.9;
  t.Izz *= 1.1;
  return t;
}

// Gains no config uses; Gamma1 large on the mass, so that m_hat (starting
// at the nominal 0.65 kg, below the true 0.845 kg) is first driven down by
// the start above the set point onto its lower bound (0.9 x nominal), and
// released later when the vehicle sags below the set point.
RoacGains<double> PropertyGains(bool normalised) {
  RoacGains<double> g;
  g.lambda = {2.0, 3.0, 3.0, 2.5};
  g.k_d = {1.5, 0.9, 0.9, 0.8};
  g.gamma2 = {0.4, 2e-3, 2e-3, 2e-3};  // D = 0: D_hat adapts from 0 and back
  if (normalised) {
    // Relative errors: 8 on the mass is 8 x 0.65^2 = 3.4 in kg^2 units.
    g.gamma1 = {8.0, 20.0, 20.0, 20.0};
  } else {
    g.gamma1 = {3.0, 2e-3, 2e-3, 2e-3};
  }
  return g;
}

RoacOptions PropertyOptions(bool normalised) {
  RoacOptions o;
  const VehicleParams n = Nominal();
  const Vec4<double> a = {n.mass, n.Ixx, n.Iyy, n.Izz};
  for (int i = 0; i < 4; ++i) {
    o.bounds.a_min[i] = 0.9 * a[i];
    o.bounds.a_max[i] = 1.6 * a[i];
  }
  o.bounds.d_max = {0.05, 2e-3, 2e-3, 2e-3};  // tight: D_hat reaches these too
  o.normalised_adaptation = normalised;
  return o;
}

std::array<Signal, 4> PropertyReferences() {
  std::array<Signal, 4> refs;
  refs[0] = Signal{1.0, {}, {{0.3, 1.5, 0.0}}};
  refs[1] = Signal{0.0, {}, {{0.1, 2.0, 0.0}}};
  refs[2] = Signal{0.0, {}, {{0.08, 1.5, 0.5}}};
  refs[3] = Signal{0.0, {}, {{0.2, 0.7, 0.0}}};
  return refs;
}

InitialCondition PropertyInitial() {
  InitialCondition ic;
  ic.position.z = 1.4;  // above the set point: s_z > 0 drives m_hat down
  ic.euler = {0.05, -0.05, 0.1};
  return ic;
}

struct PropertyRun {
  SimulationResult result;
  Vec4<double> gamma_a;  // the Gamma1 of V in kg^2 units: Gamma1 (a_nom^2 if normalised)
};

PropertyRun RunProperty(bool normalised) {
  const DesignModelPlant plant(Truth(), {}, {});
  const RoacGains<double> gains = PropertyGains(normalised);
  const StateRecordingRoac controller(Nominal(), gains, PropertyOptions(normalised));
  SimulationOptions o;
  o.horizon = 6.0;
  o.time_step = 5e-4;
  o.record_every = 1;  // every step
  PropertyRun run;
  run.result = Simulate(plant, controller, PropertyReferences(), PropertyInitial(), o);
  const VehicleParams n = Nominal();
  const Vec4<double> a = {n.mass, n.Ixx, n.Iyy, n.Izz};
  for (int i = 0; i < 4; ++i) run.gamma_a[i] = gains.gamma1[i] * (normalised ? a[i] * a[i] : 1.0);
  return run;
}

void ExpectLyapunovNonIncreasingAndStatesInBounds(bool normalised) {
  const PropertyRun run = RunProperty(normalised);
  const SimulationResult& r = run.result;
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_EQ(r.Integral("saturated_time"), 0.0);  // no rotor limit acted
  const Trajectory& tr = r.trajectory;
  const RoacOptions opt = PropertyOptions(normalised);
  const VehicleParams truth = Truth();
  const Vec4<double> a = {truth.mass, truth.Ixx, truth.Iyy, truth.Izz};
  RoacGains<double> v_gains = PropertyGains(normalised);
  v_gains.gamma1 = run.gamma_a;
  auto col = [&](const std::vector<double>& row, const std::string& name) {
    const int c = tr.Column(name);
    EXPECT_GE(c, 0) << name;
    return row[c];
  };
  const char* a_names[4] = {"m", "Ixx", "Iyy", "Izz"};
  double v_prev = 0.0, v0 = 0.0, worst_rise = 0.0, total_rise = 0.0;
  int rows_on_lower = 0, released_rows = 0, rising = 0, longest_rising = 0, rows_outside = 0;
  bool was_on_lower = false;
  for (size_t k = 0; k < tr.rows.size(); ++k) {
    const auto& row = tr.rows[k];
    Vec4<double> s, a_hat, d_hat;
    for (int i = 0; i < 4; ++i) {
      s[i] = col(row, "s" + std::to_string(i + 1));
      a_hat[i] = col(row, std::string(a_names[i]) + "_hat");
      d_hat[i] = col(row, "D" + std::to_string(i + 1) + "_hat");
      // The integrated state itself never leaves the box (exactly: it is put
      // back on the bound after each step).
      const double as = col(row, std::string(a_names[i]) + "_state");
      const double ds = col(row, "D" + std::to_string(i + 1) + "_state");
      const bool outside = !(as >= opt.bounds.a_min[i] && as <= opt.bounds.a_max[i]) ||
                           !(std::fabs(ds) <= opt.bounds.d_max[i]);
      if (outside && rows_outside++ == 0)
        ADD_FAILURE() << "estimate " << i << " outside its bounds at t = " << col(row, "t")
                      << ": a state " << as << ", D state " << ds;
    }
    const bool on_lower = a_hat[0] == opt.bounds.a_min[0];
    rows_on_lower += on_lower;
    if (was_on_lower && !on_lower) ++released_rows;
    was_on_lower = on_lower;
    const double v = RoacLyapunov(s, a, a_hat, {0, 0, 0, 0}, d_hat, v_gains);
    if (k == 0) {
      v0 = v;
    } else {
      const double rise = v - v_prev;
      if (rise > 0.0) {
        total_rise += rise;
        longest_rising = std::max(longest_rising, ++rising);
      } else {
        rising = 0;
      }
      worst_rise = std::max(worst_rise, rise);
    }
    v_prev = v;
  }
  EXPECT_EQ(rows_outside, 0) << "values outside the box";
  // The scenario does what it is for: m_hat sits on its lower bound for a
  // while and leaves it.
  EXPECT_GT(rows_on_lower, 20);
  EXPECT_GE(released_rows, 1);
  EXPECT_GT(v0, 0.05);  // measured 0.060: the run starts away from equilibrium
  // V' = -s^T K_D s + (projection terms <= 0): between samples V may rise
  // only by the integration error (RK4 at 0.5 ms, ~1e-13 of V(0) per step).
  EXPECT_LE(worst_rise, 1e-10 * v0) << "V rose; total rise " << total_rise << " over up to "
                                    << longest_rising << " consecutive samples";
  std::cout << (normalised ? "normalised" : "default") << ": V(0) = " << v0
            << ", rows with m_hat on its lower bound " << rows_on_lower << ", releases "
            << released_rows << ", rows outside the box " << rows_outside << ", worst rise "
            << worst_rise << ", total rise " << total_rise << ", longest rising run "
            << longest_rising << "\n";
}

TEST(RoacProjectionOnState, LyapunovNeverRisesAndEstimatesStayInTheBox) {
  ExpectLyapunovNonIncreasingAndStatesInBounds(false);
}

TEST(RoacNormalisedAdaptation, LyapunovNeverRisesAndEstimatesStayInTheBox) {
  ExpectLyapunovNonIncreasingAndStatesInBounds(true);
}

}  // namespace
}  // namespace quadtune
