// ROAC through its configs: the thesis scenarios (configs/roac_*.yaml) on the
// full plant, the metrics, and the config rules for `controller.roac`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/run_config.h"
#include "quadtune/problems/controller_metrics.h"
#include "quadtune/problems/simulate_scenario.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using config::LoadRunConfig;
using config::ParseRunConfig;
using config::RunConfig;

std::string ConfigPath(const std::string& name) {
  return std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name;
}

double Value(const Trajectory& tr, const std::vector<double>& row, const std::string& column) {
  const int c = tr.Column(column);
  EXPECT_GE(c, 0) << column;
  return row[c];
}

// Max |y - y_ref| over rows with t in [t0, t1).
double MaxError(const Trajectory& tr, const std::string& output, double t0, double t1) {
  double worst = 0.0;
  for (const auto& row : tr.rows) {
    const double t = Value(tr, row, "t");
    if (t >= t0 && t < t1)
      worst = std::max(worst, std::fabs(Value(tr, row, output) - Value(tr, row, output + "_ref")));
  }
  return worst;
}

// Thesis 4.2.1 with bounds tight enough that the projection acts: the mass
// estimate overshoots the truth after the steps (it reaches 3.2 kg after the
// 30 s step with the config's bounds), so an upper bound of 4.2 x nominal
// (the truth reaches 4 x) and a lower bound of 0.8 x nominal are both met.
TEST(RoacUncertaintyConfig,
     ProjectionKeepsEstimatesInsideTheBoundsAndTrackingRecoversAfterEachStep) {
  const config::RunConfig rc = config::LoadRunConfig(
      ConfigPath("roac_uncertainty.yaml"), {"controller.roac.projection.upper_factor=4.2",
                                            "controller.roac.projection.lower_factor=0.8"});
  const SimulationResult r = SimulateScenario(rc.scenario, rc.controller);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const Trajectory& tr = r.trajectory;
  const VehicleParams& nominal = rc.scenario.model;
  const double values[4] = {nominal.mass, nominal.Ixx, nominal.Iyy, nominal.Izz};
  const char* names[4] = {"m_hat", "Ixx_hat", "Iyy_hat", "Izz_hat"};
  int rows_at_upper = 0, rows_at_lower = 0;
  for (const auto& row : tr.rows) {
    for (int i = 0; i < 4; ++i) {
      const double lo = 0.8 * values[i], hi = 4.2 * values[i], v = Value(tr, row, names[i]);
      ASSERT_GE(v, lo) << names[i] << " at t = " << Value(tr, row, "t");
      ASSERT_LE(v, hi) << names[i] << " at t = " << Value(tr, row, "t");
    }
    rows_at_upper += Value(tr, row, "m_hat") >= 4.2 * nominal.mass - 1e-12;
    rows_at_lower += Value(tr, row, "m_hat") <= 0.8 * nominal.mass + 1e-12;
  }
  // The projection really acted, at both ends.
  EXPECT_GT(rows_at_upper, 0);
  EXPECT_GT(rows_at_lower, 0);
  // The integrator state itself never winds up past a bound: it is put
  // back on the bound after every step (tests/core/roac_projection_test.cc
  // checks every step; here the state the run ends with).
  const double m_state =
      r.final_state[QuadrotorPlant::kStateSize + RoacController<double>::kEstimates];
  EXPECT_LE(m_state, 4.2 * nominal.mass);
  EXPECT_GE(m_state, 0.8 * nominal.mass);

  // Tracking recovers after each step (at 10, 20, 30 s): over the last 3 s
  // before the next step (or the end) the altitude error is below 1 cm and
  // a fifth of its peak in the 2 s after the step (measured: 2, 7 and 2 mm
  // after peaks of 63, 65 and 94 mm); the angles stay within 1e-3 rad
  // (0.06 deg) of their 10 deg sinusoids.
  for (double step : {10.0, 20.0, 30.0}) {
    const double peak = MaxError(tr, "z", step, step + 2.0),
                 late = MaxError(tr, "z", step + 7.0, step + 10.0);
    EXPECT_LT(late, 0.01) << "after the step at " << step << " s";
    EXPECT_LT(late, 0.2 * peak) << "after the step at " << step << " s";
    for (const char* angle : {"phi", "theta", "psi"})
      EXPECT_LT(MaxError(tr, angle, step + 7.0, step + 10.0), 1e-3)
          << angle << " after the step at " << step;
  }
}

struct NdoRun {
  config::RunConfig rc;
  SimulationResult result;
  RunMetrics metrics;  // MeasureRoac
};

NdoRun RunConfigFile(const std::string& name, const std::vector<std::string>& overrides = {}) {
  NdoRun run{config::LoadRunConfig(ConfigPath(name), overrides), {}, {}};
  StepStatistics stats = MetricsStatistics(run.rc.scenario, run.rc.controller);
  run.result =
      SimulateScenario(run.rc.scenario, run.rc.controller, run.rc.scenario.simulation, &stats);
  run.metrics =
      MeasureRoac(run.rc.scenario, std::get<RoacSpec>(run.rc.controller), run.result, stats);
  return run;
}

// The thesis's claim for section 4.2.2, on the full plant: with the observer
// the tracking RMS (while the disturbance acts, [0, 7.5] s) is at most half
// of what it is without. Measured (docs/roac.md): z 0.89 vs 6.2 mm, phi 5.8e-6
// vs 3.2e-4 rad, theta 1.1e-6 vs 8.5e-5 rad, psi 6.8e-7 vs 1.7e-4 rad.
TEST(RoacNdoConfigs, ObserverAtLeastHalvesTheTrackingRmsOfEveryOutput) {
  const NdoRun on = RunConfigFile("roac_ndo.yaml"), off = RunConfigFile("roac_ndo_off.yaml");
  ASSERT_FALSE(on.result.diverged);
  ASSERT_FALSE(off.result.diverged);
  for (const std::string& name : AltitudeAttitudeOutputNames()) {
    // value_or(NAN): a missing number fails the comparison.
    const double rms_on = on.metrics.Number("rms_tracking_error." + name).value_or(NAN);
    const double rms_off = off.metrics.Number("rms_tracking_error." + name).value_or(NAN);
    EXPECT_LE(rms_on, 0.5 * rms_off) << name;
    std::cout << name << ": rms with NDO " << rms_on << ", without " << rms_off << " (ratio "
              << rms_on / rms_off << ")\n";
  }
  // The off run really is without the observer, with the adaptive D_hat.
  EXPECT_EQ(on.result.trajectory.Column("D1_hat"), -1);
  EXPECT_GE(on.result.trajectory.Column("d4_hat"), 0);
  EXPECT_EQ(off.result.trajectory.Column("d1_hat"), -1);
  EXPECT_GE(off.result.trajectory.Column("D1_hat"), 0);
  EXPECT_EQ(off.metrics.Find("rms_disturbance_estimate_error"), nullptr);
}

// metrics.json's keys, recomputed independently from a trajectory recorded
// at every step: the windowed metrics are over the steps that start in the
// half-open window [0, 7.5) s, each step's start value held over the step.
TEST(RoacMetrics, ReportTrackingAndDisturbanceErrorsOverTheConfiguredWindow) {
  const NdoRun run = RunConfigFile("roac_ndo.yaml", {"simulation.record_every=1"});
  const Trajectory& tr = run.result.trajectory;
  for (const char* c : {"m_hat", "Ixx_hat", "Iyy_hat", "Izz_hat", "s1", "s2", "s3", "s4", "d1",
                        "d4", "d1_hat", "d4_hat"})
    EXPECT_GE(tr.Column(c), 0) << c;
  EXPECT_EQ(run.metrics.Number("metrics_window_s.0"), 0.0);
  EXPECT_EQ(run.metrics.Number("metrics_window_s.1"), 7.5);
  double sum_z = 0.0, sum_d1 = 0.0, max_z = 0.0;
  int n = 0;
  for (const auto& row : tr.rows) {
    const double t = Value(tr, row, "t");
    if (t >= 7.5 - 1e-9) continue;  // half-open: the step starting at 7.5 s is outside
    const double e = Value(tr, row, "z") - Value(tr, row, "z_ref");
    sum_z += e * e;
    max_z = std::max(max_z, std::fabs(e));
    // The simulator's d1 column is the true acceleration (kind: acceleration).
    const double ed = Value(tr, row, "d1_hat") - Value(tr, row, "d1");
    sum_d1 += ed * ed;
    ++n;
  }
  EXPECT_EQ(n, 7500);  // steps starting at 0, 1 ms, ..., 7.499 s
  EXPECT_NEAR(run.metrics.Number("rms_tracking_error.z").value_or(NAN), std::sqrt(sum_z / n),
              1e-15);
  EXPECT_NEAR(run.metrics.Number("max_abs_tracking_error.z").value_or(NAN), max_z, 0.0);
  EXPECT_NEAR(run.metrics.Number("rms_disturbance_estimate_error.d1").value_or(NAN),
              std::sqrt(sum_d1 / n), 1e-12);
  // The observer, fast against the disturbance, explains most of it: an RMS
  // error well under the RMS of d1 itself (2 / sqrt 2 = 1.41 m/s^2).
  EXPECT_LT(run.metrics.Number("rms_disturbance_estimate_error.d1").value_or(NAN), 0.2);
}

TEST(RoacSetpointConfig, RunsOnTheFullPlantWithLimitsDisturbanceAndUncertainty) {
  const NdoRun run = RunConfigFile("roac_setpoint.yaml");
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  EXPECT_GT(run.result.Integral("saturated_time"), 0.0);  // the rotor limits do act
  EXPECT_DOUBLE_EQ(run.rc.scenario.plant.mass, 1.25 * run.rc.scenario.model.mass);
  // The set point is reached: z within 5 cm and the angles within 0.1 deg
  // over the last second.
  EXPECT_LT(MaxError(run.result.trajectory, "z", 9.0, 10.1), 0.05);
  for (const char* angle : {"phi", "theta", "psi"})
    EXPECT_LT(MaxError(run.result.trajectory, angle, 9.0, 10.1), 1.75e-3);
}

TEST(RoacOnDesignPlant, RunsFromTheConfigAndRejectsTheRigidBody) {
  const config::RunConfig design =
      config::LoadRunConfig(ConfigPath("roac_ndo.yaml"), {"plant.model=design"});
  const SimulationResult r = SimulateScenario(design.scenario, design.controller);
  ASSERT_FALSE(r.diverged);
  const config::RunConfig rigid =
      config::LoadRunConfig(ConfigPath("roac_ndo.yaml"), {"plant.model=rigid_body"});
  EXPECT_THROW_MESSAGE(SimulateScenario(rigid.scenario, rigid.controller),
                       "full or the design plant");
}

// The ROAC section's reader rules are tests/config/roac_config_test.cc.

}  // namespace
}  // namespace quadtune
