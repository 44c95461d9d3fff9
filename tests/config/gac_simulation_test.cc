// GAC's shipped configs in closed loop: the published case's acceptance
// facts (docs/model.md section 8), the tune case's certificate checked along
// its trajectory, and the metrics (problems/controller_metrics.h). The
// Lyapunov function on the bare rigid body is tests/core/gac_closed_loop_test.cc.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <vector>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/linearize.h"
#include "quadtune/problems/controller_metrics.h"
#include "quadtune/problems/simulate_scenario.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

std::string Config(const std::string& name) {
  return std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name;
}

double Column(const Trajectory& tr, const std::vector<double>& row, const std::string& name) {
  const int c = tr.Column(name);
  EXPECT_GE(c, 0) << name;
  return row.at(c);
}

struct ConfigRun {
  config::RunConfig rc;
  SimulationResult result;
  StepStatistics stats;  // what GacMetrics reads, sampled at every step
};

ConfigRun RunConfigFile(const std::string& name, const std::vector<std::string>& overrides = {},
                        int record_every = 10) {
  ConfigRun run{config::LoadRunConfig(Config(name), overrides), {}, {}};
  SimulationOptions o = run.rc.scenario.simulation;
  o.record_every = record_every;
  run.stats = MetricsStatistics(run.rc.scenario, run.rc.controller);
  run.result = SimulateScenario(run.rc.scenario, run.rc.controller, o, &run.stats);
  return run;
}

TEST(GacPublishedCase, AvoidsEveryConeConvergesAndEstimatesTheDisturbance) {
  const ConfigRun run = RunConfigFile("gac_published.yaml");
  const SimulationResult& r = run.result;
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const Trajectory& tr = r.trajectory;
  const double theta[4] = {40, 40, 40, 20};
  double min_margin = INFINITY;
  int closest = -1;
  for (const auto& row : tr.rows)
    for (int i = 0; i < 4; ++i) {
      const double m = Column(tr, row, "constraint_angle_deg_" + std::to_string(i + 1)) - theta[i];
      if (m < min_margin) min_margin = m, closest = i;
    }
  EXPECT_GT(min_margin, 0.0);  // the sensor never enters a cone (recorded every 10 ms)
  EXPECT_EQ(closest, 0);       // docs/model.md: the smallest margin is to the first cone
  const auto& last = tr.rows.back();
  EXPECT_LT(Column(tr, last, "Psi"), 1e-4);
  for (int i = 1; i <= 3; ++i)
    EXPECT_NEAR(Column(tr, last, "Delta_bar" + std::to_string(i)), 0.2, 0.002);  // 1 %
  std::cout << "  published: min margin " << min_margin << " deg (cone " << closest + 1
            << "), Psi(10) " << Column(tr, last, "Psi") << ", Delta_bar(10) ["
            << Column(tr, last, "Delta_bar1") << ", " << Column(tr, last, "Delta_bar2") << ", "
            << Column(tr, last, "Delta_bar3") << "]\n";

  // The report: the start is outside D (Psi0 = 2.25 > h1), so no certificate.
  const RunMetrics metrics =
      MeasureGac(run.rc.scenario, std::get<GacSpec>(run.rc.controller), r, run.stats);
  // value_or(NAN): a missing number fails every comparison below.
  EXPECT_NEAR(metrics.Number("lyapunov.Psi0").value_or(NAN), 2.25, 0.01);
  EXPECT_EQ(metrics.Bool("lyapunov.in_domain"), false);
  EXPECT_EQ(metrics.Bool("lyapunov.certificate"), false);
  const RunMetrics* angles = metrics.Find("min_constraint_angle_deg");
  ASSERT_NE(angles, nullptr);
  EXPECT_EQ(angles->size(), 4u);
  // The metric is over every step, the recomputation above over the rows
  // recorded every 10 steps: a superset, so a margin as small or smaller,
  // and (the path being smooth) by little.
  const double every_step = metrics.Number("min_constraint_margin_deg").value_or(NAN);
  EXPECT_LE(every_step, min_margin);
  EXPECT_GT(every_step, min_margin - 1e-2);
  // Recorded at every step, the rows give the metric exactly.
  const ConfigRun fine = RunConfigFile("gac_published.yaml", {"simulation.record_every=1"}, 1);
  double fine_margin = INFINITY;
  for (const auto& row : fine.result.trajectory.rows)
    for (int i = 0; i < 4; ++i)
      fine_margin = std::min(fine_margin, Column(fine.result.trajectory, row,
                                                 "constraint_angle_deg_" + std::to_string(i + 1)) -
                                              theta[i]);
  EXPECT_NEAR(every_step, fine_margin, 1e-12);
}

TEST(GacPublishedCase, WithoutAdaptationTheErrorSettlesAtDeltaOverKR) {
  // At rest u = -k_R e_R balances Delta (W = I): e_R = Delta / k_R = 0.5 each.
  // By 10 s (the published horizon) ||e_R|| is at docs/model.md's 0.866 = sqrt(3)/2
  // to 1e-3; the residual then decays with the slow closed-loop mode
  // (~k_R / k_Omega = 1.35 1/s, a factor 4 per second), so at 20 s e_R equals
  // Delta / k_R to 1e-6.
  {
    const ConfigRun run = RunConfigFile("gac_no_adapt.yaml");
    ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
    const Trajectory& tr = run.result.trajectory;
    const auto& last = tr.rows.back();
    Eigen::Vector3d e_r(Column(tr, last, "eR1"), Column(tr, last, "eR2"), Column(tr, last, "eR3"));
    EXPECT_NEAR(e_r.norm(), 0.866, 1e-3);
    EXPECT_GT(Column(tr, last, "Psi"), 0.1);  // Psi does not go to zero
    std::cout << "  no adaptation, 10 s: e_R = " << e_r.transpose() << ", ||e_R|| = " << e_r.norm()
              << "\n";
  }
  const ConfigRun run = RunConfigFile("gac_no_adapt.yaml", {"simulation.horizon=20"});
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  const Trajectory& tr = run.result.trajectory;
  const auto& last = tr.rows.back();
  Eigen::Vector3d e_r(Column(tr, last, "eR1"), Column(tr, last, "eR2"), Column(tr, last, "eR3"));
  EXPECT_TRUE(quadtune::testing::CompareMatrices(e_r, Eigen::Vector3d(0.5, 0.5, 0.5), 1e-6));
}

TEST(GacTuneCase, StartsAndStaysInsideTheBoundsDomain) {
  const ConfigRun run = RunConfigFile("gac_tune.yaml");
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  const RunMetrics metrics =
      MeasureGac(run.rc.scenario, std::get<GacSpec>(run.rc.controller), run.result, run.stats);
  EXPECT_LT(metrics.Number("lyapunov.Psi0").value_or(NAN),
            metrics.Number("lyapunov.psi_bar").value_or(NAN));
  EXPECT_EQ(metrics.Bool("lyapunov.in_domain"), true);
  EXPECT_GT(metrics.Number("min_constraint_margin_deg").value_or(NAN), 0.0);
  std::cout << "  tune: min margin " << metrics.Number("min_constraint_margin_deg").value_or(NAN)
            << " deg, Lyapunov margin " << metrics.Number("lyapunov.margin").value_or(NAN)
            << ", Psi0 " << metrics.Number("lyapunov.Psi0").value_or(NAN) << "\n";
}

TEST(GacTuneCase, CertifiedGainsMakeTheAdaptiveLyapunovFunctionNonIncreasing) {
  // What the certificate promises, checked along the simulated trajectory:
  // with c below c_max and the run inside D, V (3.96) = 1/2 Omega^T J Omega +
  // k_R Psi + c e_R^T J Omega + |Delta - Delta_bar|^2 / (2 k_Delta) does not
  // increase (V' <= -xi^T M xi <= 0).
  ConfigRun run{config::LoadRunConfig(Config("gac_tune.yaml"), {"controller.gac.c=0.5"}), {}, {}};
  SimulationOptions o = run.rc.scenario.simulation;
  o.record_every = 1;
  run.stats = MetricsStatistics(run.rc.scenario, run.rc.controller);
  run.result = SimulateScenario(run.rc.scenario, run.rc.controller, o, &run.stats);
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  const GacSpec& spec = std::get<GacSpec>(run.rc.controller);
  const RunMetrics metrics = MeasureGac(run.rc.scenario, spec, run.result, run.stats);
  ASSERT_EQ(metrics.Bool("lyapunov.certificate"), true)
      << "in_domain " << metrics.Bool("lyapunov.in_domain").value_or(false) << ", margin "
      << metrics.Number("lyapunov.margin").value_or(NAN);
  const Trajectory& tr = run.result.trajectory;
  const VehicleParams& p = run.rc.scenario.model;
  const double j[3] = {p.Ixx, p.Iyy, p.Izz};
  double previous = INFINITY, v0 = 0.0, largest_rise = -INFINITY;
  for (const auto& row : tr.rows) {
    double v = spec.gains.k_R * Column(tr, row, "Psi");
    for (int i = 0; i < 3; ++i) {
      const std::string k = std::to_string(i + 1);
      const double w = Column(tr, row, "eOmega" + k), e = Column(tr, row, "eR" + k);
      const double e_delta = 0.2 - Column(tr, row, "Delta_bar" + k);
      v += 0.5 * j[i] * w * w + spec.gains.c * e * j[i] * w +
           e_delta * e_delta / (2.0 * spec.gains.k_Delta);
    }
    if (previous == INFINITY) v0 = v;
    largest_rise = std::max(largest_rise, v - previous);
    previous = v;
  }
  // As above: 1e-10 of V(0) per step is far beyond RK4's error at 1 ms.
  EXPECT_LE(largest_rise, 1e-10 * v0);
  EXPECT_LT(previous, 1e-2 * v0);
}

TEST(GacPublishedCase, TrajectoryAndMetricsCarryTheColumnsAndKeysOfTheIssue) {
  const ConfigRun run = RunConfigFile("gac_published.yaml");
  const std::vector<std::string>& c = run.result.trajectory.columns;
  const std::vector<std::string> expected = {"Psi",
                                             "A",
                                             "B",
                                             "eR1",
                                             "eR2",
                                             "eR3",
                                             "eOmega1",
                                             "eOmega2",
                                             "eOmega3",
                                             "Delta_bar1",
                                             "Delta_bar2",
                                             "Delta_bar3",
                                             "constraint_angle_deg_1",
                                             "constraint_angle_deg_2",
                                             "constraint_angle_deg_3",
                                             "constraint_angle_deg_4",
                                             "sensor_x",
                                             "sensor_y",
                                             "sensor_z"};
  ASSERT_GE(c.size(), expected.size());
  EXPECT_EQ(std::vector<std::string>(c.end() - expected.size(), c.end()), expected);
  // The sensor path lies on the unit sphere.
  for (const auto& row : run.result.trajectory.rows) {
    const double x = row[run.result.trajectory.Column("sensor_x")],
                 y = row[run.result.trajectory.Column("sensor_y")],
                 z = row[run.result.trajectory.Column("sensor_z")];
    EXPECT_NEAR(x * x + y * y + z * z, 1.0, 1e-9);  // R stays on SO(3) to ~1e-12
  }
  const RunMetrics m =
      MeasureGac(run.rc.scenario, std::get<GacSpec>(run.rc.controller), run.result, run.stats);
  for (const char* key : {"final_Psi", "min_constraint_angle_deg", "min_constraint_margin_deg",
                          "final_disturbance_estimate", "lyapunov"})
    EXPECT_NE(m.Find(key), nullptr) << key;
  for (const char* key : {"H", "c_max", "c", "margin", "psi_bar", "beta", "Psi0", "max_Psi",
                          "max_cos_to_constraint", "in_domain", "certificate", "limits_included"})
    EXPECT_NE(m.Find(std::string("lyapunov.") + key), nullptr) << key;
}

TEST(GacThesisCase, RunsInsideTheFullPlantWithoutEnteringACone) {
  const ConfigRun run = RunConfigFile("gac_thesis.yaml");
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  const RunMetrics metrics =
      MeasureGac(run.rc.scenario, std::get<GacSpec>(run.rc.controller), run.result, run.stats);
  EXPECT_GT(metrics.Number("min_constraint_margin_deg").value_or(NAN), 0.0);
  std::cout << "  thesis (full plant): min margin "
            << metrics.Number("min_constraint_margin_deg").value_or(NAN) << " deg, final_Psi "
            << metrics.Number("final_Psi").value_or(NAN) << "\n";
}

// ---------------------------------------------------------------------------
// The altitude loop inside the full plant (core/gac_controller.h):
//   u1 = m (g + z_d'' + kp_z e + kd_z e' + xi) / max(R_33, tilt_guard),  xi' = ki_z e,
// e = z_d - z, m the model's (nominal) mass. On a plant of mass f m, level and
// unsaturated, z'' = (g + kp_z e + kd_z e' + xi) / f - g exactly.

// gac_setpoint.yaml without its disturbance, started level (R = R_d = I, so
// the attitude loop makes no torque and R_33 stays 1).
config::RunConfig AltitudeCase(std::vector<std::string> overrides) {
  for (const char* d : {"d1", "d2", "d3", "d4"})
    overrides.push_back(std::string("disturbance.") + d + "=0");
  overrides.push_back("initial.euler_deg=[0, 0, 0]");
  return config::LoadRunConfig(Config("gac_setpoint.yaml"), overrides);
}

SimulationResult RunEveryStep(const config::RunConfig& rc) {
  SimulationOptions o = rc.scenario.simulation;
  o.record_every = 1;
  return SimulateScenario(rc.scenario, rc.controller, o);
}

double FinalColumn(const SimulationResult& r, const std::string& name) {
  return Column(r.trajectory, r.trajectory.rows.back(), name);
}

TEST(GacAltitudeLoop, OnTheHeavierPlantThePdSettlesAtTheAnalyticOffsetAndTheIntegralRemovesIt) {
  // f = 1.25 (plant.mass_factor). Without the integral the equilibrium is
  // g + kp_z e = f g: e = (f - 1) g / kp_z = 0.613 m at kp_z = 4.
  const double f = 1.25;
  {
    const config::RunConfig rc = AltitudeCase({"simulation.horizon=20"});
    const SimulationResult r = RunEveryStep(rc);
    ASSERT_FALSE(r.diverged) << r.divergence_reason;
    const double g = rc.scenario.model.g, kp = std::get<GacSpec>(rc.controller).gains.kp_z;
    EXPECT_NEAR(FinalColumn(r, "z"), 1.0 - (f - 1.0) * g / kp, 1e-9);
    EXPECT_EQ(r.trajectory.Column("altitude_integral"), -1);  // no integral state at ki_z = 0
  }
  // With ki_z > 0 the steady error is zero and xi holds (f - 1) g.
  const config::RunConfig rc =
      AltitudeCase({"simulation.horizon=40", "controller.gac.altitude.ki_z=2"});
  const SimulationResult r = RunEveryStep(rc);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_NEAR(FinalColumn(r, "z"), 1.0, 1e-6);
  EXPECT_NEAR(FinalColumn(r, "altitude_integral"), (f - 1.0) * rc.scenario.model.g, 1e-5);
}

TEST(GacAltitudeLoop, TheStepResponseIsTheThirdOrderClosedFormAndItsModesTheCubicsRoots) {
  // The nominal plant (f = 1): e''' + kd e'' + kp e' + ki e = 0 with e(0) = 1,
  // e'(0) = 0, e''(0) = -kp (z'' = kp e at t = 0), so e(t) = sum_i c_i exp(r_i t)
  // over the roots r_i of s^3 + kd s^2 + kp s + ki, with V c = [1, 0, -kp]
  // (V the Vandermonde matrix of the roots).
  const double kp = 4.0, kd = 3.6, ki = 2.5;
  const config::RunConfig rc =
      AltitudeCase({"plant.mass_factor=1", "plant.inertia_factor=1", "simulation.horizon=8",
                    "controller.gac.altitude.ki_z=2.5"});
  const GacSpec& spec = std::get<GacSpec>(rc.controller);
  ASSERT_EQ(spec.gains.kp_z, kp);
  ASSERT_EQ(spec.gains.kd_z, kd);
  Eigen::Matrix3d companion;
  companion << -kd, -kp, -ki, 1, 0, 0, 0, 1, 0;
  const Eigen::Vector3cd roots = companion.eigenvalues();
  Eigen::Matrix3cd v;
  for (int i = 0; i < 3; ++i) {
    v(0, i) = 1.0;
    v(1, i) = roots[i];
    v(2, i) = roots[i] * roots[i];
  }
  const Eigen::Vector3cd c = v.fullPivLu().solve(Eigen::Vector3cd(1.0, 0.0, -kp));
  const SimulationResult r = RunEveryStep(rc);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const Trajectory& tr = r.trajectory;
  double worst = 0.0, worst_pd = 0.0;
  const double w = std::sqrt(kp - kd * kd / 4.0);
  for (const auto& row : tr.rows) {
    const double t = row.at(0), z = Column(tr, row, "z");
    std::complex<double> e = 0.0;
    for (int i = 0; i < 3; ++i) e += c[i] * std::exp(roots[i] * t);
    worst = std::max(worst, std::abs(z - (1.0 - e.real())));
    // The PD's own closed form (ki = 0), for scale.
    const double e_pd = std::exp(-kd / 2 * t) * (std::cos(w * t) + kd / 2 / w * std::sin(w * t));
    worst_pd = std::max(worst_pd, std::abs(z - (1.0 - e_pd)));
  }
  EXPECT_LT(worst, 1e-9);    // RK4 at 1 ms on poles of order 1/s
  EXPECT_GT(worst_pd, 0.1);  // the integral changes the response by far more
  // The closed loop linearised at hover has the cubic's roots among its modes.
  const ModalSummary modes = SummarizeModes(LinearizeAtHover(rc.scenario, rc.controller));
  for (int i = 0; i < 3; ++i) {
    double nearest = INFINITY;
    for (const auto& l : modes.eigenvalues) nearest = std::min(nearest, std::abs(l - roots[i]));
    EXPECT_LT(nearest, 1e-6) << "root " << roots[i];
  }
}

TEST(GacAltitudeLoop, AntiWindupHoldsTheIntegralAtItsLimitAndLeavesTheAnalyticOffset) {
  // integral_limit 1 m/s^2 < (f - 1) g = 2.45 m/s^2: xi saturates at 1 and
  // the PD makes up the rest, e = ((f - 1) g - 1) / kp_z.
  const double f = 1.25, limit = 1.0;
  const config::RunConfig rc =
      AltitudeCase({"simulation.horizon=30", "controller.gac.altitude.ki_z=4",
                    "controller.gac.altitude.integral_limit=1"});
  const SimulationResult r = RunEveryStep(rc);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  double largest = 0.0;
  for (const auto& row : r.trajectory.rows)
    largest = std::max(largest, std::abs(Column(r.trajectory, row, "altitude_integral")));
  EXPECT_EQ(largest, limit);  // reached, never passed (checked at every step)
  EXPECT_EQ(FinalColumn(r, "altitude_integral"), limit);
  const double g = rc.scenario.model.g, kp = std::get<GacSpec>(rc.controller).gains.kp_z;
  EXPECT_NEAR(FinalColumn(r, "z"), 1.0 - ((f - 1.0) * g - limit) / kp, 1e-9);
}

TEST(GacAltitudeLoop, RegulatingZAddsItsSettlingTimeToTheCostAndChangesNothingElse) {
  const config::RunConfig integral =
      config::LoadRunConfig(Config("gac_setpoint.yaml"), {"controller.gac.altitude.ki_z=2"});
  const config::RunConfig regulated = config::LoadRunConfig(
      Config("gac_setpoint.yaml"),
      {"controller.gac.altitude.ki_z=2", "controller.gac.altitude.regulate_z=true"});
  const SimulationResult a =
      SimulateScenario(integral.scenario, integral.controller, integral.scenario.simulation);
  const SimulationResult b =
      SimulateScenario(regulated.scenario, regulated.controller, regulated.scenario.simulation);
  EXPECT_EQ(a.output_names, (std::vector<std::string>{"attitude_error"}));
  EXPECT_EQ(b.output_names, (std::vector<std::string>{"attitude_error", "z"}));
  const CostBreakdown ca = EvaluateCost(a, integral.cost), cb = EvaluateCost(b, regulated.cost);
  ASSERT_EQ(cb.settling_time_s.size(), 2u);
  EXPECT_EQ(ca.SIVCL, cb.SIVCL);  // the same flight
  EXPECT_EQ(ca.SLRS, cb.SLRS);
  EXPECT_EQ(ca.settling_time_s[0], cb.settling_time_s[0]);
  EXPECT_EQ(cb.SST, ca.SST + cb.settling_time_s[1]);
  EXPECT_GT(cb.settling_time_s[1], 0.0);
}

// ki_z = 0 (the default) leaves GAC's numbers as they were before the
// altitude integral existed: J of gac_setpoint_tune.yaml at the published
// gains and at the first tuned GAC seed of results/table_4_4, as that table
// recorded them (its controllers.csv before the integral existed).
TEST(GacAltitudeLoop, WithoutTheIntegralTheTable44NumbersKeepTheirBits) {
  struct Case {
    std::vector<std::string> gains;
    double J;
  };
  const Case cases[] = {
      {{}, 13.14181353691761},
      {{"controller.gac.k_R=1.9733343559948964", "controller.gac.k_Omega=0.24563462112840678",
        "controller.gac.c=0.0360320867866723", "controller.gac.k_Delta=0.050215827395676364"},
       9.520329955398983},
  };
  for (const Case& k : cases) {
    const config::RunConfig rc = config::LoadRunConfig(Config("gac_setpoint_tune.yaml"), k.gains);
    EXPECT_EQ(EvaluateCost(RunEveryStep(rc), rc.cost).J, k.J);
  }
}

// The GAC section's reader rules are tests/config/gac_config_test.cc.

}  // namespace
}  // namespace quadtune
