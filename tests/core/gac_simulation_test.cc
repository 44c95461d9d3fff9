// GAC in closed loop: the Lyapunov function (3.82) along simulated
// trajectories, the published case's acceptance facts (docs/model.md section 8),
// the configs, their reader's rules and the metrics.
#include <gtest/gtest.h>

#include <sstream>

#include "cli/io/controller_metrics.h"
#include "config/controller_configs.h"
#include "config/run_config.h"
#include "core/gac_controller.h"
#include "core/rigid_body_plant.h"
#include "core/simulator.h"
#include "problems/simulate_scenario.h"
#include "tests/core/gac_testing.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using quadtune::testing::PublishedGeometry;

std::string Config(const std::string& name) {
  return std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name;
}

double Column(const Trajectory& tr, const std::vector<double>& row, const std::string& name) {
  const int c = tr.Column(name);
  EXPECT_GE(c, 0) << name;
  return row.at(c);
}

TEST(GacController, LyapunovFunctionDoesNotIncreaseWithoutDisturbanceOrAdaptation) {
  // (3.81)-(3.83): V = 1/2 Omega^T J Omega + k_R Psi, V' = -k_Omega ||Omega||^2.
  // The published manoeuvre, Delta = 0, k_Delta = 0, recorded every step.
  VehicleParams p;
  const RigidBodyPlant plant(p, {}, {});
  GacGains<double> gains;
  gains.k_Delta = 0.0;
  GacSettings settings;
  settings.geometry = PublishedGeometry();
  const GacController<double> controller(p, gains, settings);
  InitialCondition ic;
  ic.euler = {0.0, 0.0, 225.0 * M_PI / 180.0};
  SimulationOptions o;
  o.horizon = 10.0;
  o.time_step = 1e-3;
  o.record_every = 1;
  o.envelope.max_tilt_deg = 180.0;
  const SimulationResult r = Simulate(plant, controller, std::array<Signal, 4>{}, ic, o);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const Trajectory& tr = r.trajectory;
  double previous = INFINITY, v0 = 0.0, largest_rise = 0.0;
  for (const auto& row : tr.rows) {
    const double wx = Column(tr, row, "p"), wy = Column(tr, row, "q"), wz = Column(tr, row, "r");
    const double v = 0.5 * (p.Ixx * wx * wx + p.Iyy * wy * wy + p.Izz * wz * wz) +
                     gains.k_R * Column(tr, row, "Psi");
    if (previous == INFINITY) v0 = v;
    largest_rise = std::max(largest_rise, v - previous);
    previous = v;
  }
  // RK4 at 1 ms: the local error of V is O(dt^5) ~ 1e-15 relative per step;
  // 1e-10 of V(0) per step is integration error, any real increase is not.
  EXPECT_LE(largest_rise, 1e-10 * v0);
  EXPECT_LT(previous, 1e-3 * v0);  // and it decays: the manoeuvre completes
}

struct ConfigRun {
  config::RunConfig rc;
  SimulationResult result;
  cli::StepStatistics stats;  // what GacMetrics reads, sampled at every step
};

ConfigRun RunConfigFile(const std::string& name, const std::vector<std::string>& overrides = {},
                        int record_every = 10) {
  ConfigRun run{config::LoadRunConfig(Config(name), overrides), {}, {}};
  SimulationOptions o = run.rc.scenario.simulation;
  o.record_every = record_every;
  run.stats = cli::MetricsStatistics(run.rc);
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
  const auto metrics = cli::GacMetrics(run.rc, std::get<GacSpec>(run.rc.controller), r, run.stats);
  const auto& ly = metrics.at("lyapunov");
  EXPECT_NEAR(ly.at("Psi0").get<double>(), 2.25, 0.01);
  EXPECT_FALSE(ly.at("in_domain").get<bool>());
  EXPECT_FALSE(ly.at("certificate").get<bool>());
  EXPECT_EQ(metrics.at("min_constraint_angle_deg").size(), 4u);
  // The metric is over every step, the recomputation above over the rows
  // recorded every 10 steps: a superset, so a margin as small or smaller,
  // and (the path being smooth) by little.
  const double every_step = metrics.at("min_constraint_margin_deg").get<double>();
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
  const auto metrics =
      cli::GacMetrics(run.rc, std::get<GacSpec>(run.rc.controller), run.result, run.stats);
  const auto& ly = metrics.at("lyapunov");
  EXPECT_LT(ly.at("Psi0").get<double>(), ly.at("psi_bar").get<double>());
  EXPECT_TRUE(ly.at("in_domain").get<bool>());
  EXPECT_GT(metrics.at("min_constraint_margin_deg").get<double>(), 0.0);
  std::cout << "  tune: " << metrics.dump() << "\n";
}

TEST(GacTuneCase, CertifiedGainsMakeTheAdaptiveLyapunovFunctionNonIncreasing) {
  // What the certificate promises, checked along the simulated trajectory:
  // with c below c_max and the run inside D, V (3.96) = 1/2 Omega^T J Omega +
  // k_R Psi + c e_R^T J Omega + |Delta - Delta_bar|^2 / (2 k_Delta) does not
  // increase (V' <= -xi^T M xi <= 0).
  ConfigRun run{config::LoadRunConfig(Config("gac_tune.yaml"), {"controller.gac.c=0.5"}), {}, {}};
  SimulationOptions o = run.rc.scenario.simulation;
  o.record_every = 1;
  run.stats = cli::MetricsStatistics(run.rc);
  run.result = SimulateScenario(run.rc.scenario, run.rc.controller, o, &run.stats);
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  const GacSpec& spec = std::get<GacSpec>(run.rc.controller);
  const auto metrics = cli::GacMetrics(run.rc, spec, run.result, run.stats);
  ASSERT_TRUE(metrics.at("lyapunov").at("certificate").get<bool>()) << metrics.dump(1);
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
  const auto m =
      cli::GacMetrics(run.rc, std::get<GacSpec>(run.rc.controller), run.result, run.stats);
  for (const char* key : {"final_Psi", "min_constraint_angle_deg", "min_constraint_margin_deg",
                          "final_disturbance_estimate", "lyapunov"})
    EXPECT_TRUE(m.contains(key)) << key;
  for (const char* key : {"H", "c_max", "c", "margin", "psi_bar", "beta", "Psi0", "max_Psi",
                          "max_cos_to_constraint", "in_domain", "certificate", "limits_included"})
    EXPECT_TRUE(m.at("lyapunov").contains(key)) << key;
}

TEST(GacThesisCase, RunsInsideTheFullPlantWithoutEnteringACone) {
  const ConfigRun run = RunConfigFile("gac_thesis.yaml");
  ASSERT_FALSE(run.result.diverged) << run.result.divergence_reason;
  const auto metrics =
      cli::GacMetrics(run.rc, std::get<GacSpec>(run.rc.controller), run.result, run.stats);
  EXPECT_GT(metrics.at("min_constraint_margin_deg").get<double>(), 0.0);
  std::cout << "  thesis (full plant): min margin " << metrics.at("min_constraint_margin_deg")
            << " deg, final_Psi " << metrics.at("final_Psi") << "\n";
}

// The GAC section's reader rules are tests/config/gac_config_test.cc.

}  // namespace
}  // namespace quadtune
