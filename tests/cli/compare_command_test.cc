#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands/compare.h"
#include "cli/commands/simulate.h"
#include "quadtune/jobs/compare.h"
#include "tests/testing/capture.h"
#include "tests/testing/files.h"

namespace quadtune::cli {
namespace {

using quadtune::testing::Captured;
using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

namespace fs = std::filesystem;

std::vector<std::string> Lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

nlohmann::json Json(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

TEST(CompareCommand, OptimizerComparisonWritesARowPerOptimizerAndADataProfile) {
  const fs::path dir = FreshDir("compare");
  CompareArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/tests/data/compare_tiny.yaml";
  args.out = dir.string();
  args.quiet = true;
  ASSERT_EQ(RunCompare(args), 0);
  const auto csv = Lines(dir / "compare.csv");
  ASSERT_EQ(csv.size(), 4u);  // header + pso, random, nlopt:LN_COBYLA
  EXPECT_EQ(csv[1].rfind("pso,2,", 0), 0u);
  EXPECT_EQ(csv[3].rfind("nlopt:LN_COBYLA,2,", 0), 0u);
  const auto profile = Lines(dir / "data_profile.csv");
  EXPECT_EQ(profile[0], "evaluations,pso,random,nlopt:LN_COBYLA");
  // The best run of all reaches the target by definition, so some optimiser's
  // final share is positive.
  EXPECT_NE(profile.back().find_first_of("123456789", profile.back().find(',')), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "runs" / "pso-seed1" / "result.json"));
  // runs_at_bound counts the runs whose result.json flags a gain at a bound.
  int bounded = 0;
  for (int seed = 1; seed <= 2; ++seed) {
    const auto r = Json(dir / "runs" / ("pso-seed" + std::to_string(seed)) / "result.json");
    bool any = false;
    for (const auto& [name, side] : r["best"]["at_bound"].items()) any = any || side.is_string();
    bounded += any;
  }
  EXPECT_EQ(csv[0].substr(csv[0].rfind(',') + 1), "runs_at_bound");
  EXPECT_EQ(csv[1].substr(csv[1].rfind(',') + 1), std::to_string(bounded));
  fs::remove_all(dir);
}

fs::path WriteCompareConfig(const fs::path& dir, const std::string& tune,
                            const std::string& horizon = "2") {
  const std::string configs = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";
  fs::create_directories(dir);
  const fs::path p = dir / "compare.yaml";
  std::ofstream(p) << "compare:\n  repetitions: 1\n  set: [\"simulation.horizon=" << horizon
                   << "\"]\n"
                   << tune << "  controllers:\n    - {name: ROAC, config: " << configs
                   << "roac_setpoint.yaml}\n"
                   << "    - {name: GAC, config: " << configs << "gac_setpoint_tune.yaml}\n";
  return p;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

TEST(CompareCommand, ControllerComparisonAtPublishedGainsMatchesSimulate) {
  const fs::path dir = FreshDir("compare_ctrl");
  CompareArgs args;
  args.config = WriteCompareConfig(dir / "cfg", "").string();
  args.out = (dir / "out").string();
  args.quiet = true;
  const int status = Captured([&] { return RunCompare(args); });
  SimulateArgs sim;
  sim.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/gac_setpoint.yaml";
  sim.out = (dir / "sim").string();
  sim.overrides = {"simulation.horizon=2"};
  const int sim_status = Captured([&] { return RunSimulate(sim); });
  SimulateArgs sim_roac = sim;
  sim_roac.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml";
  sim_roac.out = (dir / "sim_roac").string();
  const int sim_roac_status = Captured([&] { return RunSimulate(sim_roac); });
  ASSERT_EQ(status, 0);
  ASSERT_EQ(sim_status, 0);
  ASSERT_EQ(sim_roac_status, 0);
  const auto csv = Lines(dir / "out" / "controllers.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[1].rfind("published,ROAC,,", 0), 0u);
  EXPECT_EQ(csv[2].rfind("published,GAC,,", 0), 0u);
  // J is the one `simulate` gives for the config (column 8).
  EXPECT_EQ(std::stod(Split(csv[2])[7]), Json(dir / "sim" / "metrics.json")["J"].get<double>());
  // Settling and overshoot are defined as metrics.json defines them. ROAC
  // regulates z, phi, theta and psi, and the compare config's band (the
  // default) is roac_setpoint.yaml's cost band, so its row is simulate's
  // settling_time_s and overshoot_pct to the last bit (the band entry
  // interpolated between steps), "attitude" the slowest of the three angles
  // and empty unless all three settled.
  {
    const auto roac = Split(csv[1]);
    const auto m = Json(dir / "sim_roac" / "metrics.json");
    double settle = 0.0, over = 0.0;
    bool settled = true;
    for (const char* a : {"phi", "theta", "psi"}) {
      settled = settled && m["settled"][a].get<bool>();
      settle = std::max(settle, m["settling_time_s"][a].get<double>());
      over = std::max(over, m["overshoot_pct"][a].get<double>());
    }
    ASSERT_TRUE(settled) << "the published attitude settles within the 2 s horizon";
    EXPECT_EQ(std::stod(roac[3]), settle);
    EXPECT_EQ(std::stod(roac[5]), over);
    if (m["settled"]["z"].get<bool>()) {
      EXPECT_EQ(std::stod(roac[4]), m["settling_time_s"]["z"].get<double>());
    } else {
      EXPECT_EQ(roac[4], "");
    }
    EXPECT_EQ(std::stod(roac[6]), m["overshoot_pct"]["z"].get<double>());
  }
  // The overlay starts at the initial attitude error: R(10, 10, 10 deg) ZYX
  // against level, composed here as quaternions q = qz qy qx.
  const auto overlay = Lines(dir / "out" / "overlay_published.csv");
  ASSERT_GT(overlay.size(), 100u);
  EXPECT_EQ(overlay[0], "t,ROAC_z,ROAC_attitude_error_deg,GAC_z,GAC_attitude_error_deg");
  const double h = 5.0 * M_PI / 180.0, c = std::cos(h), s = std::sin(h);
  // qz qy qx = (c,0,0,s)(c,0,s,0)(c,s,0,0): scalar part c^3 + s^3.
  const double angle = 2.0 * std::acos(c * c * c + s * s * s) * 180.0 / M_PI;
  for (int k : {2, 4}) EXPECT_NEAR(std::stod(Split(overlay[1])[k]), angle, 1e-9);
  fs::remove_all(dir);
}

TEST(CompareCommand, FairComparisonTunesEveryControllerOnTheSameSeedsAndBudget) {
  const fs::path dir = FreshDir("compare_fair");
  CompareArgs args;
  // Two generations of 3 on a 1 s horizon: the assertions are about which runs
  // were made and what each row reports, not about how far they got. A small
  // swarm keeps each run's robustness check small (32 simulations a particle).
  args.config =
      WriteCompareConfig(dir / "cfg",
                         "  tune: {seeds: [1, 2], max_evaluations: 6, swarm_size: 3}\n", "1")
          .string();
  args.out = (dir / "out").string();
  args.quiet = true;
  std::string md;
  const int status = Captured([&] { return RunCompare(args); }, &md);
  ASSERT_EQ(status, 0);
  const auto csv = Lines(dir / "out" / "controllers.csv");
  ASSERT_EQ(csv.size(), 7u);  // header, 2 seeds x 2 controllers, 2 published
  const char* names[2] = {"ROAC", "GAC"};
  for (int c = 0; c < 2; ++c) {
    for (int seed = 1; seed <= 2; ++seed) {
      const auto row = Split(csv[1 + 2 * c + (seed - 1)]);
      EXPECT_EQ(row[0], "tuned");
      EXPECT_EQ(row[1], names[c]);
      EXPECT_EQ(row[2], std::to_string(seed));
      // The tuned row's J is the J its tuning reported, simulated again.
      const auto r = Json(dir / "out" / "runs" /
                          (std::string(names[c]) + "-seed" + std::to_string(seed)) / "result.json");
      EXPECT_EQ(r["evaluations"].get<int>(), 6);
      EXPECT_EQ(r["seed"].get<int>(), seed);
      EXPECT_EQ(std::stod(row[7]), r["best"]["J"].get<double>()) << csv[1 + 2 * c + (seed - 1)];
    }
  }
  EXPECT_EQ(csv[5].rfind("published,ROAC,", 0), 0u);
  EXPECT_NE(md.find("## Tuned: pso, 6 evaluations, seeds 1 2"), std::string::npos) << md;
  EXPECT_NE(md.find("## Published gains"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "out" / "overlay.csv"));
  fs::remove_all(dir);
}

TEST(BootstrapMedianInterval, CoversTheSampleMedianAndShrinksWithMoreData) {
  std::vector<double> small = {1, 2, 3, 4, 5}, large;
  for (int i = 0; i < 200; ++i) large.push_back(1 + 4.0 * i / 199.0);
  const auto [lo_s, hi_s] = jobs::BootstrapMedianInterval(small, 2000, 0.95, 1);
  const auto [lo_l, hi_l] = jobs::BootstrapMedianInterval(large, 2000, 0.95, 1);
  EXPECT_LE(lo_s, 3.0);
  EXPECT_GE(hi_s, 3.0);
  EXPECT_LE(lo_l, 3.0);
  EXPECT_GE(hi_l, 3.0);
  // The median's standard error falls like 1/sqrt(n): 40x the data, a much narrower interval.
  EXPECT_LT(hi_l - lo_l, 0.5 * (hi_s - lo_s));
}

}  // namespace
}  // namespace quadtune::cli
