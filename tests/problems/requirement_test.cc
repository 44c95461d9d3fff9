// Requirements (problems/requirement.h) and their constraints in a
// TuningProblem, against independent truths: the normalised constraint is
// the bound's arithmetic, the hover metrics are the eigenvalues' damping
// computed here from a matrix whose modes are known in closed form, a cost
// requirement reads the scalar run's own cost breakdown (the batch runs on
// SIMD lanes), a run requirement the observed scalar run, and over a
// scenario set the worst member counts.
#include "quadtune/problems/requirement.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "quadtune/core/cost.h"
#include "quadtune/core/linearize.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using ::testing::Contains;

Requirement Bound(std::string metric, Requirement::Bound bound, double limit,
                  Requirement::Source source) {
  Requirement r;
  r.metric = std::move(metric);
  r.bound = bound;
  r.limit = limit;
  r.source = source;
  return r;
}

constexpr auto kMin = Requirement::Bound::kMin;
constexpr auto kMax = Requirement::Bound::kMax;
constexpr auto kHover = Requirement::Source::kHover;
constexpr auto kCost = Requirement::Source::kCost;
constexpr auto kRun = Requirement::Source::kRun;

// --- The bound's arithmetic ---------------------------------------------------

TEST(Requirement, TheConstraintIsTheMissRelativeToTheLimit) {
  const Requirement damping = Bound("hover.min_damping", kMin, 0.3, kHover);
  EXPECT_DOUBLE_EQ(damping.Constraint(0.24), 0.2);  // 20 % short of 0.3
  EXPECT_DOUBLE_EQ(damping.Constraint(0.45), -0.5);
  EXPECT_DOUBLE_EQ(damping.Margin(0.45), 0.15);
  const Requirement overshoot = Bound("overshoot_pct.z", kMax, 5.0, kCost);
  EXPECT_DOUBLE_EQ(overshoot.Constraint(6.0), 0.2);  // 20 % above 5
  EXPECT_DOUBLE_EQ(overshoot.Margin(6.0), -1.0);
  // A limit of 0 has no scale of its own: the miss in the metric's units.
  const Requirement unstable = Bound("hover.unstable_modes", kMax, 0.0, kHover);
  EXPECT_DOUBLE_EQ(unstable.Constraint(2.0), 2.0);
  EXPECT_DOUBLE_EQ(Bound("x", kMin, -0.5, kRun).Constraint(-1.0), 1.0);
  // A value that does not exist never meets a requirement.
  EXPECT_EQ(damping.Constraint(std::nullopt), kUnmeasurableViolation);
  EXPECT_EQ(damping.Constraint(std::numeric_limits<double>::quiet_NaN()), kUnmeasurableViolation);
  EXPECT_EQ(damping.Name(), "hover.min_damping >= 0.3");
  EXPECT_EQ(overshoot.Name(), "overshoot_pct.z <= 5");
}

TEST(Requirement, TheWorseOfTwoValuesDependsOnTheBound) {
  EXPECT_EQ(Bound("a", kMin, 0.3, kHover).Worse(0.4, 0.2), 0.2);
  EXPECT_EQ(Bound("a", kMax, 5.0, kCost).Worse(4.0, 7.0), 7.0);
  EXPECT_EQ(Bound("a", kMax, 5.0, kCost).Worse(4.0, std::nullopt), std::nullopt);
}

// --- Hover metrics from modes known in closed form ----------------------------

// Block-diagonal A: a mode pair -1 +- 2i (damping 1 / sqrt 5), a real mode
// -3, an oscillation 0 +- 4i when `undamped`, and two zero eigenvalues (the
// integrators a closed loop at hover has).
Eigen::MatrixXd KnownModes(bool undamped) {
  const int n = undamped ? 7 : 5;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a(0, 0) = -1.0, a(0, 1) = 2.0, a(1, 0) = -2.0, a(1, 1) = -1.0;
  a(2, 2) = -3.0;
  if (undamped) a(5, 6) = 4.0, a(6, 5) = -4.0;
  return a;
}

TEST(HoverMetrics, MinDampingIsTheLeastDampedModeIntegratorsLeftOut) {
  const RunMetrics m = HoverMetrics(SummarizeModes(KnownModes(false)));
  EXPECT_NEAR(*m.Number("hover.min_damping"), 1.0 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(*m.Number("hover.slowest_real_part"), -1.0, 1e-12);
  EXPECT_EQ(*m.Number("hover.unstable_modes"), 0.0);
  // An undamped oscillation is a mode of damping 0, not an integrator.
  const RunMetrics u = HoverMetrics(SummarizeModes(KnownModes(true)));
  EXPECT_NEAR(*u.Number("hover.min_damping"), 0.0, 1e-12);
  EXPECT_NEAR(*u.Number("hover.slowest_real_part"), 0.0, 1e-12);
}

TEST(HoverMetrics, AnUnstableModeHasNegativeDampingAndAPositiveRealPart) {
  Eigen::MatrixXd a = KnownModes(false);
  a(0, 0) = a(1, 1) = 0.5;  // 0.5 +- 2i
  const RunMetrics m = HoverMetrics(SummarizeModes(a));
  EXPECT_NEAR(*m.Number("hover.min_damping"), -0.5 / std::sqrt(4.25), 1e-12);
  EXPECT_NEAR(*m.Number("hover.slowest_real_part"), 0.5, 1e-12);
  EXPECT_EQ(*m.Number("hover.unstable_modes"), 2.0);
}

// --- Requirements in a tuning problem -------------------------------------------

// The baseline PD on a short climb (full plant).
Scenario ShortClimb() {
  Scenario s;
  s.name = "climb";
  s.references[0] = Signal::Constant(1.0);
  s.initial.euler = {0.17, 0.17, 0.17};
  s.simulation.horizon = 0.6;
  s.simulation.settling_bands = {{0.02, 0.01}, {0.02, 0.0087}, {0.02, 0.0087}, {0.02, 0.0087}};
  return s;
}

TunedGain Gain(std::string name, double lower, double upper) {
  TunedGain g;
  g.name = std::move(name);
  g.lower = lower;
  g.upper = upper;
  return g;
}

std::vector<TunedGain> ZGains() { return {Gain("kp_z", 0.5, 50.0), Gain("kd_z", 0.5, 50.0)}; }

// The least damping of the modes of `a` with |lambda| > 1e-3, from the
// eigenvalues directly.
double MinDamping(const Eigen::MatrixXd& a) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  double least = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
    const std::complex<double> l = solver.eigenvalues()[i];
    if (std::abs(l) > 1e-3) least = std::min(least, -l.real() / std::abs(l));
  }
  return least;
}

TEST(TuningProblemRequirements, AHoverRequirementIsTheLinearisationsDampingAndSkipsTheRun) {
  const CostEvaluator evaluator({ShortClimb()}, CostOptions{}, AggregationOptions{});
  const TuningProblem problem(evaluator, BaselineSpec{}, ZGains(),
                              {Bound("hover.min_damping", kMin, 0.6, kHover)});
  ASSERT_EQ(problem.NumConstraints(), 1);
  EXPECT_THAT(problem.ConstraintNames(), Contains("hover.min_damping >= 0.6"));
  // The z loop m z'' = -kd z' - kp z: a light kd gives a lightly damped pair.
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(20.0, 1.0), Eigen::Vector2d(4.0, 8.0)}) {
    const double truth = MinDamping(LinearizeAtHover(evaluator.scenarios()[0], problem.SpecFor(x)));
    const std::vector<double> g = problem.EvaluateConstraints(x);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_NEAR(g[0], (0.6 - truth) / 0.6, 1e-12) << x.transpose();
    EXPECT_NEAR(*problem.RequirementValues(x)[0], truth, 1e-12);
  }
  optim::EvaluateOptions skip;
  skip.skip_cost_when_infeasible = true;
  const optim::Evaluation light = problem.Evaluate(Eigen::Vector2d(20.0, 1.0), skip);
  EXPECT_EQ(light.status, optim::EvaluationStatus::kSkippedInfeasible);
  EXPECT_GT(light.constraints[0], 0.0);
  const optim::Evaluation damped = problem.Evaluate(Eigen::Vector2d(4.0, 8.0), skip);
  EXPECT_EQ(damped.status, optim::EvaluationStatus::kOk);
  EXPECT_LT(damped.constraints[0], 0.0);
}

TEST(TuningProblemRequirements, CostAndRunRequirementsReadTheScalarRunOfEveryScenario) {
  // Three scenarios: the climb to 1 m, 1.5 m and 0.5 m; a pack of candidates
  // on lanes, and the worst member's value must be each requirement's.
  std::vector<Scenario> set = {ShortClimb(), ShortClimb(), ShortClimb()};
  set[1].references[0] = Signal::Constant(1.5);
  set[2].references[0] = Signal::Constant(0.5);
  const CostEvaluator evaluator(set, CostOptions{}, AggregationOptions{});
  const std::vector<Requirement> requirements = {Bound("overshoot_pct.z", kMax, 5.0, kCost),
                                                 Bound("peak_rotor_speed", kMax, 900.0, kCost),
                                                 Bound("steps", kMin, 1.0, kRun)};
  const TuningProblem problem(evaluator, BaselineSpec{}, ZGains(), requirements);
  std::vector<Eigen::VectorXd> xs = {Eigen::Vector2d(20.0, 2.0), Eigen::Vector2d(6.0, 5.0),
                                     Eigen::Vector2d(40.0, 3.0)};
  std::vector<optim::Evaluation> out(xs.size());
  optim::ThreadPool pool(2);
  optim::EvaluateOptions options;
  options.pool = &pool;
  problem.EvaluateBatch(xs, out, options);
  for (size_t i = 0; i < xs.size(); ++i) {
    double overshoot = -1.0, peak = -1.0, steps = 1e300;
    for (const Scenario& s : set) {
      const SimulationResult run = SimulateScenario(s, problem.SpecFor(xs[i]));
      const CostBreakdown cost = EvaluateCost(run, CostOptions{});
      overshoot = std::max(overshoot, cost.overshoot_pct[0]);
      peak = std::max(peak, cost.peak_rotor_speed);
      steps = std::min(steps, static_cast<double>(run.steps));
    }
    ASSERT_EQ(out[i].constraints.size(), 3u);
    EXPECT_EQ(out[i].constraints[0], (overshoot - 5.0) / 5.0) << i;
    EXPECT_EQ(out[i].constraints[1], (peak - 900.0) / 900.0) << i;
    EXPECT_EQ(out[i].constraints[2], (1.0 - steps) / 1.0) << i;
    const std::vector<std::optional<double>> v = problem.RequirementValues(xs[i]);
    EXPECT_EQ(*v[0], overshoot);
    EXPECT_EQ(*v[1], peak);
  }
}

// --- What a requirement may bound -----------------------------------------------

TEST(NotARequirementBecause, RefusesTheWallTimeAndNothingElseARunReports) {
  const MetricCatalog catalog = MetricCatalog::Probe(ShortClimb(), BaselineSpec{}, CostOptions{});
  for (const std::string& key : catalog.keys) {
    if (key == "wall_time_s")
      EXPECT_NE(NotARequirementBecause(key).find("wall-clock time is not a result of the config"),
                std::string::npos);
    else
      EXPECT_EQ(NotARequirementBecause(key), "") << key;
  }
  // The same seed would tune differently: refused by the problem itself too.
  const CostEvaluator evaluator({ShortClimb()}, CostOptions{}, AggregationOptions{});
  EXPECT_THROW(
      TuningProblem(evaluator, BaselineSpec{}, ZGains(), {Bound("wall_time_s", kMax, 0.01, kRun)}),
      std::invalid_argument);
}

// Stiff attitude gains behind a 100-step (0.1 s) measurement delay: the run
// diverges, while the continuous linearisation at hover, which has no delay
// line, finds no unstable mode; so a hover requirement would count as met.
TEST(HoverModelMismatch, ADelayOf100StepsDivergesWhereTheLinearisationSeesNoUnstableMode) {
  Scenario delayed = ShortClimb();
  delayed.simulation.horizon = 1.0;
  delayed.measurement.delay_steps = 100;
  BaselineSpec stiff;
  stiff.gains.kp_attitude = {400.0, 400.0, 400.0};
  stiff.gains.kd_attitude = {40.0, 40.0, 40.0};
  EXPECT_TRUE(SimulateScenario(delayed, stiff).diverged);
  EXPECT_EQ(HoverModes(delayed, stiff).unstable_modes, 0);
  EXPECT_NE(HoverModelMismatch(delayed).find("measurement.delay_steps = 100"), std::string::npos);
  const CostEvaluator evaluator({ShortClimb(), delayed}, CostOptions{}, AggregationOptions{});
  EXPECT_THROW_MESSAGE(
      TuningProblem(evaluator, stiff, ZGains(), {Bound("hover.unstable_modes", kMax, 0.0, kHover)}),
      "^TuningProblem requirement 'hover\\.unstable_modes': scenario 'climb': the controller "
      "reads states delayed by measurement\\.delay_steps = 100 steps");
  // A requirement on the run sees the divergence: z never settles, and is
  // charged the horizon and the penalty, so a settling time of at most
  // 0.9 s is not met.
  const TuningProblem run(evaluator, stiff, ZGains(),
                          {Bound("settling_time_s.z", kMax, 0.9, kCost)});
  const Eigen::Vector2d x(stiff.gains.kp_z, stiff.gains.kd_z);
  EXPECT_GE(*run.RequirementValues(x)[0], delayed.simulation.horizon);
  EXPECT_GT(run.Evaluate(x).constraints.back(), 0.0);
  // A sampled controller is a zero-order hold the linearisation leaves out.
  Scenario sampled = ShortClimb();
  sampled.simulation.control_mode = ControlMode::kSampled;
  sampled.simulation.control_rate_hz = 100.0;
  EXPECT_NE(HoverModelMismatch(sampled).find("sampled"), std::string::npos);
  EXPECT_EQ(HoverModelMismatch(ShortClimb()), "");
}

TEST(MetricCatalog, HoldsMetricsJsonsNumbersWithTheirSourcesAndTheHoverKeys) {
  const Scenario s = ShortClimb();
  const MetricCatalog catalog = MetricCatalog::Probe(s, BaselineSpec{}, CostOptions{});
  EXPECT_EQ(catalog.SourceOf("overshoot_pct.z"), kCost);
  EXPECT_EQ(catalog.SourceOf("saturation_fraction"), kCost);
  EXPECT_EQ(catalog.SourceOf("J"), kCost);
  EXPECT_EQ(catalog.SourceOf("steps"), kRun);
  // Both sections hold it; metrics.json keeps the cost's.
  EXPECT_EQ(catalog.SourceOf("peak_rotor_speed"), kCost);
  EXPECT_EQ(catalog.SourceOf("hover.min_damping"), kHover);
  EXPECT_EQ(catalog.SourceOf("hover.unstable_modes"), kHover);
  EXPECT_EQ(catalog.SourceOf("overshoot_pct"), std::nullopt);  // a record, not a number
  EXPECT_EQ(catalog.SourceOf("cost_kind"), std::nullopt);      // a text
  EXPECT_EQ(catalog.SourceOf("overshot_pct.z"), std::nullopt);
}

}  // namespace
}  // namespace quadtune
