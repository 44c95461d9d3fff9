// compare's writers (cli/io/compare_report.h) over small hand-built reports:
// every file against the text written out by hand.
#include "cli/io/compare_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

namespace quadtune::cli {
namespace {

std::map<std::string, std::string> Files(const jobs::CompareReport& r) {
  std::map<std::string, std::string> out;
  for (const auto& f : RenderCompareReport(r).files) out[f.first] = f.second;
  return out;
}

// pso reached the target once and pressed on a bound; random found no
// feasible point but has a constraint margin.
jobs::OptimizerComparisonReport Optimizers() {
  jobs::OptimizerComparisonReport r;
  r.source = "c.yaml";
  r.budget = 20;
  r.seeds = 2;
  r.cost_kind = "thesis";
  r.target_relative = 0.01;
  r.best_J = 2.0;
  r.target_J = 2.02;
  r.optimizers = {"pso", "random"};
  jobs::OptimizerSummary pso;
  pso.optimizer = "pso";
  pso.runs = 2;
  pso.median_J = 2.5, pso.ci_low = 2.0, pso.ci_high = 3.0, pso.min_J = 2.0, pso.max_J = 3.0;
  pso.reached_target = 1;
  pso.median_evals_to_target = 10.0;
  pso.median_wall_time_s = 0.123456;
  pso.runs_at_bound = 1;
  pso.bound_gains = {"K=upper"};
  jobs::OptimizerSummary random;
  random.optimizer = "random";
  random.runs = 2;
  random.median_wall_time_s = 0.5;
  random.min_constraint_margin = -0.25;
  r.summaries = {pso, random};
  r.evaluations = {10, 20};
  r.reached_share = {{0.5, 0.0}, {0.5, 0.0}};
  r.median_best_J = {{2.5, NAN}, {2.5, 4.0}};
  return r;
}

TEST(CompareReport, OptimizerFiles) {
  const auto files = Files(Optimizers());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files.at("compare.csv"),
            "optimizer,runs,median_J,min_J,max_J,median_ci_low,median_ci_high,reached_target,"
            "median_evals_to_target,median_wall_time_s,min_constraint_margin,runs_at_bound\n"
            "pso,2,2.5,2,3,2,3,1,10,0.123456,,1\n"
            "random,2,,,,,,0,,0.5,-0.25,0\n");
  const std::string md =
      "# Optimiser comparison: c.yaml\n\n"
      "Budget 20 evaluations per run, 2 seeds, thesis cost. Target J = 2.02 (best J of any run 2 "
      "+ 1 %). NLopt evaluates one point at a time (serially), so its wall times are not "
      "comparable with the batch-parallel PSO and Ipopt gradients.\n\n"
      "| optimizer | runs | median J [95 % CI] | min J | max J | reached target | median evals "
      "to target | median wall s | min margin | runs at a bound |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n"
      "| pso | 2 | 2.5 [2, 3] | 2 | 3 | 1/2 | 10 | 0.123 | n/a | 1/2 (K=upper)\\* |\n"
      "| random | 2 | n/a [n/a, n/a] | n/a | n/a | 0/2 | n/a | 0.5 | -0.25 | 0/2 |\n"
      "\n\\* runs whose best has a gain within 1 % of a bound of its box (on its search scale): "
      "the box, not the cost, chose it.\n";
  EXPECT_EQ(files.at("compare.md"), md);
  EXPECT_EQ(files.at("data_profile.csv"), "evaluations,pso,random\n10,0.5,0\n20,0.5,0\n");
  EXPECT_EQ(files.at("convergence.csv"), "evaluations,pso,random\n10,2.5,\n20,2.5,4\n");
  std::ostringstream summary;
  PrintCompareSummary(Optimizers(), summary);
  EXPECT_EQ(summary.str(), md);
}

jobs::ControllerMeasurement Measured(double att_settle, double att_over, double alt_settle,
                                     double alt_over, double J, double SIVCL, double SST,
                                     double SLRS, double run_ms) {
  jobs::ControllerMeasurement m;
  m.att_settle = att_settle, m.att_over = att_over, m.alt_settle = alt_settle;
  m.alt_over = alt_over, m.J = J, m.SIVCL = SIVCL, m.SST = SST, m.SLRS = SLRS, m.run_ms = run_ms;
  return m;
}

// One controller tuned with two seeds (the first the best, with kp at its
// upper bound; the second's altitude never settles), and its config's gains.
jobs::ControllerComparisonReport Controllers() {
  jobs::ControllerComparisonReport r;
  r.source = "cc.yaml";
  r.repetitions = 3;
  r.tune.present = true;
  r.tune.seeds = {1, 2};
  r.tune.max_evaluations = 20;
  jobs::TunedControllerRun a, b;
  a.seed = 1;
  a.measured = Measured(1.25, 2.5, NAN, 0.0, 10.5, 1.0, 2.0, 3.0, 0.5);
  a.best_J = 10.5;
  a.gains = {{"kp", 2.0}, {"kd", 0.5}};
  a.at_bound = {{"kp", "upper"}, {"kd", ""}};
  b.seed = 2;
  b.measured = Measured(1.75, 1.5, 2.0, 1.0, 12.0, 1.5, 2.5, 3.5, 0.75);
  b.best_J = 12.0;
  b.gains = {{"kp", 1.5}, {"kd", 0.25}};
  b.at_bound = {{"kp", ""}, {"kd", ""}};
  jobs::TunedController pd;
  pd.name = "PD";
  pd.runs = {a, b};
  pd.best_run = 0;
  r.tuned = {pd};
  jobs::PublishedController published;
  published.name = "PD";
  published.measured = Measured(NAN, 3.0, 1.5, 0.5, 20.0, 2.0, 3.0, 4.0, 0.5);
  published.gains = {{"kp", 1.0}, {"kd", 0.125}};
  r.published = {published};
  r.names = {"PD"};
  jobs::ControllerOverlay tuned;
  tuned.t = {0.0, 0.5};
  tuned.z = {{1.0, 1.25}};
  tuned.attitude_error_deg = {{0.5}};  // ended a row early
  r.tuned_overlay = tuned;
  r.published_overlay.t = {0.0};
  r.published_overlay.z = {{}};  // no z column
  r.published_overlay.attitude_error_deg = {{}};
  return r;
}

TEST(CompareReport, ControllerFiles) {
  const auto files = Files(Controllers());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files.at("controllers.csv"),
            "block,controller,seed,attitude_settling_time_s,altitude_settling_time_s,"
            "attitude_overshoot_pct,altitude_overshoot_pct,J,SIVCL,SST,SLRS,diverged,run_time_ms,"
            "gains,at_bound\n"
            "tuned,PD,1,1.25,,2.5,0,10.5,1,2,3,false,0.5,kp=2;kd=0.5,kp=upper\n"
            "tuned,PD,2,1.75,2,1.5,1,12,1.5,2.5,3.5,false,0.75,kp=1.5;kd=0.25,\n"
            "published,PD,,,1.5,3,0.5,20,2,3,4,false,0.5,kp=1;kd=0.125,\n");
  const std::string header =
      "| controller | attitude settling s | attitude overshoot % | altitude settling s | "
      "altitude overshoot % | J | SIVCL | SST | SLRS | run time ms | gains |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::string md =
      "# Controller comparison: cc.yaml\n\n"
      "Settling (response) time: the last exit from the 2 % band (relative 0.02 of the step, at "
      "least 0.01 m or 0.5 deg), measured at every simulation step in the same way for every "
      "controller; attitude = the slowest of phi, theta, psi; overshoot past the reference in % "
      "of the step (the largest of the three angles). J, SIVCL, SST, SLRS: each controller's own "
      "cost (ROAC regulates z, phi, theta, psi; GAC its attitude error angle), so J compares "
      "tunings of one controller, not the two controllers. Run time: median wall time of one "
      "simulation over 3 repetitions (this machine, C++; the thesis reports MATLAB seconds).\n\n"
      "## Tuned: pso, 20 evaluations, seeds 1 2, thesis cost\n\n"
      "Median [min, max] over the seeds; gains of the seed with the lowest J.\n\n" +
      header +
      "| PD | 1.5 [1.25, 1.75] | 2 [1.5, 2.5] | 2 [2, 2] (1 never) | 0.5 [0, 1] | 11.25 [10.5, "
      "12] | 1.25 [1, 1.5] | 2.25 [2, 2.5] | 3.25 [3, 3.5] | 0.625 [0.5, 0.75] | kp 2\\*, kd 0.5 "
      "|\n"
      "\n\\* at a bound of its box (within 1 % of the box on its search scale): the box, not the "
      "cost, chose it.\n"
      "\n## Published gains (each config's own)\n\n" +
      header + "| PD | never | 3 | 1.5 | 0.5 | 20 | 2 | 3 | 4 | 0.5 | kp 1, kd 0.125 |\n";
  EXPECT_EQ(files.at("controllers.md"), md);
  EXPECT_EQ(files.at("overlay.csv"), "t,PD_z,PD_attitude_error_deg\n0,1,0.5\n0.5,1.25,\n");
  EXPECT_EQ(files.at("overlay_published.csv"), "t,PD_z,PD_attitude_error_deg\n0,,\n");
  std::ostringstream summary;
  PrintCompareSummary(Controllers(), summary);
  EXPECT_EQ(summary.str(), md);
}

TEST(CompareReport, ControllersWithoutTuningWriteOnlyThePublishedTable) {
  jobs::ControllerComparisonReport r = Controllers();
  r.tune.present = false;
  r.tuned.clear();
  r.tuned_overlay.reset();
  const auto files = Files(r);
  EXPECT_EQ(files.count("overlay.csv"), 0u);
  const std::string& md = files.at("controllers.md");
  EXPECT_EQ(md.find("## "), std::string::npos) << md;
  EXPECT_EQ(md.substr(md.find("seconds).\n\n") + std::string("seconds).\n\n").size()),
            "| controller | attitude settling s | attitude overshoot % | altitude settling s | "
            "altitude overshoot % | J | SIVCL | SST | SLRS | run time ms | gains |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|\n"
            "| PD | never | 3 | 1.5 | 0.5 | 20 | 2 | 3 | 4 | 0.5 | kp 1, kd 0.125 |\n");
  EXPECT_EQ(files.at("controllers.csv").find("tuned,"), std::string::npos);
}

}  // namespace
}  // namespace quadtune::cli
