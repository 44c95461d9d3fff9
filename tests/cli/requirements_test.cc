// tuning.requirements end to end: the config refuses what it cannot measure
// (naming the key, with a did-you-mean), every optimiser that takes
// constraints returns gains that meet a requirement the unconstrained
// optimum breaks, checked on the returned gains by a linearisation made here,
// and result.json reports value, limit and margin.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cli/commands/tune.h"
#include "cli/io/tune_report.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/problems/simulate_scenario.h"
#include "tests/testing/matchers.h"

namespace quadtune::cli {
namespace {

using ::testing::HasSubstr;

std::string Config(const std::string& name) {
  return std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name;
}

// configs/baseline_tune.yaml made small: a 1 s climb and the attitude loop's
// two gains, whose cost optimum is a pair damped about 0.78 (kd / 2 sqrt(kp)):
// faster settling buys overshoot.
std::vector<std::string> SmallTuning(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"simulation.horizon=1", "tuning.max_evaluations=60",
                                "tuning.pso.swarm_size=6",
                                "tuning.gains=[{name: kp_attitude, lower: 1, upper: 400}, "
                                "{name: kd_attitude, lower: 0.5, upper: 60}]"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

std::string LoadError(const std::vector<std::string>& overrides) {
  try {
    config::LoadRunConfig(Config("baseline_tune.yaml"), SmallTuning(overrides));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RequirementsConfig, AnUnknownMetricIsRefusedAtItsKeyWithADidYouMean) {
  const std::string e = LoadError({"tuning.requirements=[{metric: overshot_pct.z, max: 5}]"});
  EXPECT_THAT(e, HasSubstr("tuning.requirements[0].metric"));
  EXPECT_THAT(e, HasSubstr("'overshot_pct.z' is not a metric of this run"));
  EXPECT_THAT(e, HasSubstr("did you mean 'overshoot_pct.z'?"));
  EXPECT_THAT(LoadError({"tuning.requirements=[{metric: hover.min_dampin, min: 0.3}]"}),
              HasSubstr("did you mean 'hover.min_damping'?"));
  // A record is not a number.
  EXPECT_THAT(LoadError({"tuning.requirements=[{metric: overshoot_pct, max: 5}]"}),
              HasSubstr("is not a metric of this run"));
}

TEST(RequirementsConfig, EachEntryHasOneMetricAndExactlyOneBound) {
  EXPECT_THAT(LoadError({"tuning.requirements=[{metric: J, min: 0, max: 5}]"}),
              HasSubstr("exactly one of min and max"));
  EXPECT_THAT(LoadError({"tuning.requirements=[{metric: J}]"}),
              HasSubstr("exactly one of min and max"));
  EXPECT_THAT(LoadError({"tuning.requirements=[{max: 5}]"}), HasSubstr("metric"));
  EXPECT_THAT(LoadError({"tuning.requirements=[{metric: J, max: .inf}]"}),
              HasSubstr("tuning.requirements[0].max"));
  EXPECT_THAT(LoadError({"tuning.requirements=[{metric: J, max: 5, maks: 3}]"}),
              HasSubstr("unknown key"));
  const config::RunConfig rc = config::LoadRunConfig(
      Config("baseline_tune.yaml"),
      SmallTuning({"tuning.requirements=[{metric: hover.min_damping, min: 0.3}, "
                   "{metric: overshoot_pct.z, max: 5}, {metric: steps, min: 1}]"}));
  ASSERT_EQ(rc.tuning.requirements.size(), 3u);
  EXPECT_EQ(rc.tuning.requirements[0].source, Requirement::Source::kHover);
  EXPECT_EQ(rc.tuning.requirements[1].source, Requirement::Source::kCost);
  EXPECT_EQ(rc.tuning.requirements[2].source, Requirement::Source::kRun);
  EXPECT_EQ(rc.tuning.requirements[1].bound, Requirement::Bound::kMax);
  EXPECT_EQ(rc.tuning.requirements[1].limit, 5.0);
}

// The least damping at hover of `spec`'s loop, from its eigenvalues.
double MinDampingAtHover(const config::RunConfig& rc, const ControllerSpec& spec) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(LinearizeAtHover(rc.scenario, spec), false);
  double least = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
    const std::complex<double> l = solver.eigenvalues()[i];
    if (std::abs(l) > 1e-3) least = std::min(least, -l.real() / std::abs(l));
  }
  return least;
}

ControllerSpec TunedSpec(const config::RunConfig& rc, const jobs::TuneReport& report) {
  ControllerSpec spec = rc.controller;
  for (const jobs::TunedGainReport& g : report.gains) SetGain(&spec, g.gain.name, g.best);
  return spec;
}

// Above the cost optimum's 0.78, below the untuned z loop's 0.9.
constexpr double kLimit = 0.85;

TEST(Requirements, TheUnconstrainedOptimumBreaksTheDampingRequirement) {
  // Without this, the suite below would prove nothing.
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(Config("baseline_tune.yaml"), SmallTuning());
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  EXPECT_LT(MinDampingAtHover(rc, TunedSpec(rc, report)), kLimit);
}

class EveryConstrainedOptimizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryConstrainedOptimizer, MeetsAHoverDampingRequirement) {
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(
      Config("baseline_tune.yaml"),
      SmallTuning({"tuning.optimizer=" + GetParam(),
                   "tuning.requirements=[{metric: hover.min_damping, min: 0.85}]"}));
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  EXPECT_TRUE(report.result.feasible) << report.result.message;
  const double truth = MinDampingAtHover(rc, TunedSpec(rc, report));
  EXPECT_GE(truth, kLimit * (1.0 - 1e-6));
  ASSERT_EQ(report.constraints.size(), 1u);
  const jobs::ConstraintReport& c = report.constraints[0];
  EXPECT_EQ(c.name, "hover.min_damping >= 0.85");
  EXPECT_NEAR(c.value, truth, 1e-12);
  EXPECT_EQ(c.limit, kLimit);
  EXPECT_NEAR(c.margin, truth - kLimit, 1e-12);
  const nlohmann::ordered_json j = RenderTuneReport(report).json["constraints"][0];
  EXPECT_EQ(j["metric"], "hover.min_damping");
  EXPECT_EQ(j["bound"], "min");
  EXPECT_EQ(j["met"], c.margin >= 0.0);
  EXPECT_EQ(j["margin"].get<double>(), c.margin);
}

INSTANTIATE_TEST_SUITE_P(Requirements, EveryConstrainedOptimizer,
                         ::testing::Values("pso", "cmaes", "random", "nlopt:LN_COBYLA",
                                           "nlopt:GN_ISRES", "nlopt:LN_BOBYQA", "ipopt"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (char ch : info.param)
                             name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

TEST(Requirements, CostRequirementsHoldOnTheReturnedGainsRunAgain) {
  // On a 2 s climb the cost optimum overshoots 1.7 % in roll with a rotor
  // at 385 rad/s.
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(
      Config("baseline_tune.yaml"),
      SmallTuning({"simulation.horizon=2", "tuning.max_evaluations=120", "tuning.pso.swarm_size=12",
                   "tuning.requirements=[{metric: overshoot_pct.phi, max: 0.2}, "
                   "{metric: peak_rotor_speed, max: 380}]"}));
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  ASSERT_TRUE(report.result.feasible) << report.result.message;
  const CostBreakdown truth =
      EvaluateCost(SimulateScenario(rc.scenario, TunedSpec(rc, report)), rc.cost);
  EXPECT_LE(truth.overshoot_pct[1], 0.2);
  EXPECT_LE(truth.peak_rotor_speed, 380.0);
  ASSERT_EQ(report.constraints.size(), 2u);
  EXPECT_EQ(report.constraints[0].value, truth.overshoot_pct[1]);
  EXPECT_EQ(report.constraints[1].value, truth.peak_rotor_speed);
}

TEST(Requirements, ANanoTuningMeetsItsDampingRequirementOrSaysItDidNot) {
  // configs/nano_tune.yaml, briefly: a 2 s horizon and 24 evaluations.
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(
      Config("nano_tune.yaml"),
      {"simulation.horizon=2", "tuning.max_evaluations=24", "tuning.pso.swarm_size=6"});
  ASSERT_EQ(rc.tuning.requirements.size(), 1u);
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  const nlohmann::ordered_json j = RenderTuneReport(report).json;
  ASSERT_EQ(j["constraints"].size(), 1u);
  const nlohmann::ordered_json& c = j["constraints"][0];
  EXPECT_EQ(c["metric"], "hover.min_damping");
  const double truth = MinDampingAtHover(rc, TunedSpec(rc, report));
  EXPECT_NEAR(c["value"].get<double>(), truth, 1e-12);
  EXPECT_NEAR(c["margin"].get<double>(), truth - 0.3, 1e-12);
  EXPECT_EQ(c["met"].get<bool>(), truth >= 0.3);
  // Feasible exactly when every requirement is met.
  EXPECT_EQ(report.result.feasible, truth >= 0.3);
}

TEST(Requirements, ARequirementNoGainsCanMeetIsReportedAsNotMet) {
  // Damping at most 0.05 and at least 0.9 at once: no gains meet both, so
  // the result must say which are not met.
  TuneArgs args;
  args.quiet = true;
  const config::RunConfig rc = config::LoadRunConfig(
      Config("baseline_tune.yaml"),
      SmallTuning({"tuning.max_evaluations=36",
                   "tuning.requirements=[{metric: hover.min_damping, max: 0.05}, "
                   "{metric: hover.min_damping, min: 0.9}]"}));
  const jobs::TuneReport report = RunTuningCommand(rc, args);
  EXPECT_FALSE(report.result.feasible);
  ASSERT_EQ(report.constraints.size(), 2u);
  const bool first = report.constraints[0].margin >= 0.0,
             second = report.constraints[1].margin >= 0.0;
  EXPECT_FALSE(first && second);
  const nlohmann::ordered_json j = RenderTuneReport(report).json;
  EXPECT_EQ(j["constraints"][0]["met"], first);
  EXPECT_EQ(j["constraints"][1]["met"], second);
}

}  // namespace
}  // namespace quadtune::cli
