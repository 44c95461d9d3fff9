// The evaluation job's gain error (jobs/evaluate.h, gain_tolerance): the
// same gains draw the same errors however they are named (a result file,
// whose JSON names come sorted, or a list in the config's order), the
// error moves every held-out cost, and the held-out set is stated.
#include "quadtune/jobs/evaluate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "quadtune/problems/gains.h"

namespace quadtune::jobs {
namespace {

const std::string kConfigs = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";

TEST(EvaluateGainTolerance, TheSameGainsDrawTheSameErrorsFromAFileOrANamedList) {
  const config::RunConfig rc =
      config::LoadRunConfig(kConfigs + "roac_setpoint.yaml", {"simulation.horizon=1.0"});
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "quadtune_evaluate_gain_tolerance.json";
  {
    std::ofstream out(file);
    out << R"({"best": {"gains": {"Lambda": 2.5, "Gamma1": 0.3, "K_D": 1.7}}})";
  }
  EvaluateOptions from_file;
  from_file.gains = file.string();
  from_file.samples = 3;
  from_file.threads = 1;
  from_file.gain_tolerance = 0.05;
  const EvaluateReport a = EvaluateGains(rc, from_file);

  config::RunConfig with_gains = rc;
  SetGain(&with_gains.controller, "Lambda", 2.5);
  SetGain(&with_gains.controller, "Gamma1", 0.3);
  SetGain(&with_gains.controller, "K_D", 1.7);
  EvaluateOptions named = from_file;
  named.gains.clear();
  named.perturbed_gains = {"Lambda", "Gamma1", "K_D"};  // the config's order, not the file's
  const EvaluateReport b = EvaluateGains(with_gains, named);
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (size_t m = 0; m < a.modes.size(); ++m) EXPECT_EQ(a.modes[m].costs, b.modes[m].costs);
  EXPECT_EQ(a.perturbed_gains, (std::vector<std::string>{"Gamma1", "K_D", "Lambda"}));

  // The error is there: every sample's cost moves, and with T = 0 the
  // gains are flown as given.
  EvaluateOptions exact = from_file;
  exact.gain_tolerance = 0.0;
  const EvaluateReport c = EvaluateGains(rc, exact);
  for (size_t k = 0; k < c.modes[0].costs.size(); ++k)
    EXPECT_NE(a.modes[0].costs[k], c.modes[0].costs[k]) << k;
  EXPECT_TRUE(c.perturbed_gains.empty());
  // The held-out set says what it draws and what the factors multiply.
  ASSERT_FALSE(a.held_out.empty());
  EXPECT_EQ(a.held_out[0].first, "mass_factor");
  EXPECT_NE(a.factors_multiply.find("1.25 x vehicle.mass"), std::string::npos)
      << a.factors_multiply;
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace quadtune::jobs
