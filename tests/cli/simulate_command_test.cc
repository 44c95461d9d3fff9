#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands/simulate.h"
#include "tests/testing/files.h"

namespace quadtune::cli {
namespace {

using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

namespace fs = std::filesystem;

TEST(SimulateCommand, HoverWritesTrajectoryMetricsAndResolvedConfig) {
  const fs::path dir = FreshDir("sim");
  SimulateArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/hover.yaml";
  args.out = dir.string();
  ASSERT_EQ(RunSimulate(args), 0);

  const std::string csv = ReadFile(dir / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r,u1,u2,u3,u4,w1,w2,w3,w4,", 0), 0u)
      << header;
  for (const char* ref : {"z_ref", "phi_ref", "theta_ref", "psi_ref"})
    EXPECT_NE(header.find(ref), std::string::npos) << ref;
  // 5 s at 1 ms recorded every 10 steps: rows at 0, 10 ms, ..., 5 s.
  const long rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_EQ(rows, 501);

  const nlohmann::json m = nlohmann::json::parse(ReadFile(dir / "metrics.json"));
  for (const char* key :
       {"diverged", "steps", "wall_time_s", "settling_time_s", "overshoot_pct", "rise_time_s"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_FALSE(m["diverged"].get<bool>());
  EXPECT_EQ(m["steps"].get<long>(), 5000);
  // The initial 10 deg roll is recovered: the baseline loop settles in about
  // 4 / (zeta omega_n) = 1.1 s.
  EXPECT_LT(m["settling_time_s"]["phi"].get<double>(), 2.0);

  const std::string resolved = ReadFile(dir / "config.resolved.yaml");
  EXPECT_NE(resolved.find("time_step: 0.001"), std::string::npos);
  EXPECT_NE(resolved.find("mass: 0.65"), std::string::npos);
  fs::remove_all(dir);
}

// The process contract: exit statuses and messages on stderr.
int RunBinary(const std::string& args, std::string* err) {
  const fs::path log = FreshDir("stderr");
  const std::string cmd =
      std::string(QUADTUNE_BINARY_DIR) + "/quadtune " + args + " >/dev/null 2>" + log.string();
  const int status = std::system(cmd.c_str());
  *err = ReadFile(log);
  fs::remove(log);
  return WEXITSTATUS(status);
}

TEST(SimulateCommand, MetricsNameTheAutoReferencesTheCostWasDividedBy) {
  // nano_setpoint.yaml has cost.references: auto: at its start each term is
  // its own reference, so each counts 1 (weights 1) and J = 3.
  const fs::path dir = FreshDir("sim_auto");
  SimulateArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/nano_setpoint.yaml";
  args.overrides = {"simulation.horizon=3"};
  args.out = dir.string();
  ASSERT_EQ(RunSimulate(args), 0);
  const nlohmann::json m = nlohmann::json::parse(ReadFile(dir / "metrics.json"));
  ASSERT_TRUE(m.contains("cost_references"));
  const nlohmann::json& r = m["cost_references"];
  for (const char* key : {"sivcl", "sst", "slrs"}) EXPECT_GT(r[key].get<double>(), 0.0) << key;
  EXPECT_TRUE(r["notes"].empty());  // every term measured at the start
  for (const char* term : {"SIVCL", "SST", "SLRS"})
    EXPECT_NEAR(m[term].get<double>(), 1.0, 1e-12) << term;
  EXPECT_NEAR(m["J"].get<double>(), 3.0, 1e-12);
  // Raw units: no such key.
  const fs::path raw = FreshDir("sim_raw");
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/hover.yaml";
  args.overrides = {};
  args.out = raw.string();
  ASSERT_EQ(RunSimulate(args), 0);
  EXPECT_FALSE(nlohmann::json::parse(ReadFile(raw / "metrics.json")).contains("cost_references"));
}

TEST(QuadtuneBinary, ExitStatusesFollowTheContract) {
  std::string err;
  const std::string hover = std::string(QUADTUNE_SOURCE_DIR) + "/configs/hover.yaml";
  EXPECT_EQ(RunBinary("check " + hover, &err), 0) << err;
  EXPECT_EQ(RunBinary("--version", &err), 0);
  EXPECT_EQ(RunBinary("simulate", &err), 2);  // missing CONFIG
  EXPECT_EQ(RunBinary("frobnicate", &err), 2);
  EXPECT_EQ(RunBinary("check " + hover + " --set simulation.horizon=-1", &err), 2);
  EXPECT_NE(err.find("simulation.horizon = -1: must be > 0"), std::string::npos) << err;
  EXPECT_EQ(RunBinary("check /nonexistent.yaml", &err), 2);
  EXPECT_NE(err.find("cannot read config file '/nonexistent.yaml'"), std::string::npos) << err;
}

}  // namespace
}  // namespace quadtune::cli
