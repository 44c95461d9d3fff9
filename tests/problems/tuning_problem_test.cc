// TuningProblem (problems/tuning_problem.h) against independent truths: the
// spec a parameter vector maps to is the one built by hand, the bounds and
// scales are the TunedGain list's, the starting point reads the base spec,
// a batch costs what CostEvaluator gives for the hand-built specs (bit for
// bit), the GAC constraint is the Lyapunov-bound function's value, and
// diverged candidates are counted. Specs are built in C++ (no config).
#include "quadtune/problems/tuning_problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/core/cost.h"
#include "quadtune/core/gac_lyapunov_bound.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/transform.h"

namespace quadtune {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// --- Fixtures ---------------------------------------------------------------

// A short step for the baseline and ROAC (full plant): 1 m climb, tilted
// start, a disturbance pulse in roll.
Scenario ShortStep() {
  Scenario s;
  s.name = "step";
  s.references[0] = Signal::Constant(1.0);
  s.initial.euler = {0.17, 0.17, 0.17};
  s.disturbance.channels[1] = Signal{0.0, {}, {{0.25, 3.0, 1.0}}};
  s.simulation.horizon = 0.5;
  s.simulation.settling_bands = {{0.02, 0.01}, {0.02, 0.0087}, {0.02, 0.0087}, {0.02, 0.0087}};
  return s;
}

// GAC on the attitude-only rigid body, from a tilted start back to R_d = I.
Scenario GacStep() {
  Scenario s;
  s.name = "gac_step";
  s.plant_model = PlantModel::kRigidBody;
  s.initial.euler = {0.2, -0.1, 0.3};
  s.simulation.horizon = 0.5;
  s.simulation.envelope.max_tilt_deg = 180.0;
  s.simulation.settling_bands = {{0.02, 0.0087}};
  return s;
}

// One cone, 90 degrees from the sensor; psi_bar inside (0, h1 = 1.9).
GacSpec BaseGac() {
  GacSpec s;
  s.settings.geometry.AddCone({{0.0, 1.0, 0.0}, 30.0 * M_PI / 180.0});
  s.domain = GacDomain::FromMargins(1.2, s.settings.geometry.Cones(), {5.0 * M_PI / 180.0});
  return s;
}

TunedGain Gain(std::string name, double lower, double upper, bool log_scale = false,
               std::optional<double> initial = std::nullopt) {
  TunedGain g;
  g.name = std::move(name);
  g.lower = lower;
  g.upper = upper;
  g.log_scale = log_scale;
  g.initial = initial;
  return g;
}

CostEvaluator BaselineEvaluator() {
  return CostEvaluator({ShortStep()}, CostOptions{}, AggregationOptions{});
}

// The baseline problem most tests use: a scalar gain, an attitude gain that
// sets three axes, and a per-axis gain.
std::vector<TunedGain> BaselineGains() {
  return {Gain("kp_z", 0.5, 50.0, true), Gain("kd_attitude", 0.5, 60.0, true),
          Gain("kp_theta", 1.0, 400.0)};
}

// What SpecFor must give for BaselineGains() at x, written out field by field.
BaselineSpec BaselineByHand(const BaselineSpec& base, const Eigen::VectorXd& x) {
  BaselineSpec b = base;
  b.gains.kp_z = x[0];
  b.gains.kd_attitude = {x[1], x[1], x[1]};
  b.gains.kp_attitude[1] = x[2];
  return b;
}

void ExpectSameCost(const optim::Evaluation& e, const AggregatedCost& truth) {
  EXPECT_EQ(e.status, optim::EvaluationStatus::kOk);
  // Bitwise: the optimiser must see exactly the evaluator's numbers.
  EXPECT_EQ(e.cost, truth.J);
  EXPECT_THAT(e.components, ElementsAre(truth.SIVCL, truth.SST, truth.SLRS));
}

// --- The layout: dimension, names, bounds, scales -----------------------------

TEST(TuningProblem, DimensionNamesAndBoundsAreTheTunedGainList) {
  const CostEvaluator evaluator = BaselineEvaluator();
  const TuningProblem problem(evaluator, BaselineSpec{}, BaselineGains());
  EXPECT_EQ(problem.Dimension(), 3);
  EXPECT_THAT(problem.ParameterNames(), ElementsAre("kp_z", "kd_attitude", "kp_theta"));
  EXPECT_EQ(problem.LowerBounds(), Eigen::Vector3d(0.5, 0.5, 1.0));
  EXPECT_EQ(problem.UpperBounds(), Eigen::Vector3d(50.0, 60.0, 400.0));
  EXPECT_THAT(problem.ComponentNames(), ElementsAre("SIVCL", "SST", "SLRS"));
  EXPECT_EQ(problem.NumConstraints(), 0);
  EXPECT_TRUE(problem.ConstraintNames().empty());
  ASSERT_EQ(problem.gains().size(), 3u);
  const std::vector<TunedGain> given = BaselineGains();
  for (size_t i = 0; i < given.size(); ++i) {
    EXPECT_EQ(problem.gains()[i].name, given[i].name);
    EXPECT_EQ(problem.gains()[i].log_scale, given[i].log_scale) << given[i].name;
  }
  EXPECT_EQ(&problem.evaluator(), &evaluator);
  EXPECT_NO_THROW(optim::ValidateProblem(problem));
}

TEST(TuningProblem, LogScaleGainsSearchTheLogarithmOfTheirBounds) {
  // As the tune command searches it: the scales from the TunedGain list.
  const CostEvaluator evaluator = BaselineEvaluator();
  const TuningProblem problem(evaluator, BaselineSpec{}, BaselineGains());
  std::vector<optim::Scale> scales;
  for (const TunedGain& g : problem.gains())
    scales.push_back(g.log_scale ? optim::Scale::kLog10 : optim::Scale::kLinear);
  const optim::TransformedProblem search(problem, scales);
  EXPECT_EQ(search.LowerBounds(), Eigen::Vector3d(std::log10(0.5), std::log10(0.5), 1.0));
  EXPECT_EQ(search.UpperBounds(), Eigen::Vector3d(std::log10(50.0), std::log10(60.0), 400.0));
}

TEST(TuningProblem, RefusesGainListsItCannotSearch) {
  const CostEvaluator evaluator = BaselineEvaluator();
  auto refusal = [&](std::vector<TunedGain> gains) {
    return [&evaluator, gains] { TuningProblem(evaluator, BaselineSpec{}, gains); };
  };
  using Invalid = std::invalid_argument;
  EXPECT_THAT(refusal({}), ThrowsMessage<Invalid>(HasSubstr("no gains to tune")));
  EXPECT_THAT(refusal({Gain("kp_x", 1, 2)}),
              ThrowsMessage<Invalid>(HasSubstr("unknown baseline gain 'kp_x'; known gains: kp_z")));
  EXPECT_THAT(refusal({Gain("kp_z", 1, 2), Gain("kp_z", 1, 3)}),
              ThrowsMessage<Invalid>(HasSubstr("gain 'kp_z': listed twice")));
  for (const auto& [lower, upper] : std::vector<std::pair<double, double>>{
           {2.0, 1.0}, {1.0, 1.0}, {-INFINITY, 1.0}, {0.0, NAN}}) {
    EXPECT_THAT(refusal({Gain("kd_z", lower, upper)}),
                ThrowsMessage<Invalid>(
                    HasSubstr("gain 'kd_z': lower bound must be finite and below the upper bound")))
        << lower << ", " << upper;
  }
  EXPECT_THAT(refusal({Gain("kd_z", 0.0, 1.0, true)}),
              ThrowsMessage<Invalid>(HasSubstr("gain 'kd_z': a log-scale gain needs lower > 0")));
  EXPECT_THAT(refusal({Gain("kd_z", 1.0, 2.0, false, 2.5)}),
              ThrowsMessage<Invalid>(HasSubstr("initial value lies outside [lower, upper]")));
  // A ROAC name is not a baseline gain.
  EXPECT_THAT(refusal({Gain("Lambda", 1, 2)}),
              ThrowsMessage<Invalid>(HasSubstr("unknown baseline gain 'Lambda'")));
}

// --- SpecFor and InitialPoint ------------------------------------------------

TEST(TuningProblem, SpecForSetsExactlyTheNamedBaselineFields) {
  const CostEvaluator evaluator = BaselineEvaluator();
  BaselineSpec base;
  base.gains.kp_attitude = {14.0, 15.0, 16.0};
  base.gains.kd_z = 3.25;
  const TuningProblem problem(evaluator, base, BaselineGains());
  const Eigen::Vector3d x(2.5, 4.75, 33.0);
  const BaselineSpec got = std::get<BaselineSpec>(problem.SpecFor(x));
  const BaselineSpec want = BaselineByHand(base, x);
  EXPECT_EQ(got.gains.kp_z, want.gains.kp_z);
  EXPECT_EQ(got.gains.kd_z, 3.25);  // not tuned: the base value
  EXPECT_EQ(got.gains.kp_attitude, (std::array<double, 3>{14.0, 33.0, 16.0}));
  EXPECT_EQ(got.gains.kd_attitude, (std::array<double, 3>{4.75, 4.75, 4.75}));
  // The base spec itself is unchanged.
  EXPECT_EQ(std::get<BaselineSpec>(problem.base()).gains.kp_attitude[1], 15.0);
}

TEST(TuningProblem, SpecForSetsRoacMatricesScalarOrPerAxis) {
  const CostEvaluator evaluator = BaselineEvaluator();
  RoacSpec base;
  base.gains.lambda = {1.0, 2.0, 3.0, 4.0};
  base.gains.k_d = {5.0, 6.0, 7.0, 8.0};
  base.gains.gamma1 = {9.0, 10.0, 11.0, 12.0};
  const TuningProblem problem(
      evaluator, base,
      {Gain("Lambda", 0.1, 10.0), Gain("K_D_phi", 0.1, 10.0), Gain("Gamma1_psi", 0.01, 20.0)});
  const RoacSpec got = std::get<RoacSpec>(problem.SpecFor(Eigen::Vector3d(0.5, 0.25, 0.125)));
  EXPECT_EQ(got.gains.lambda, (Vec4<double>{0.5, 0.5, 0.5, 0.5}));
  EXPECT_EQ(got.gains.k_d, (Vec4<double>{5.0, 0.25, 7.0, 8.0}));
  EXPECT_EQ(got.gains.gamma1, (Vec4<double>{9.0, 10.0, 11.0, 0.125}));
  EXPECT_EQ(got.gains.gamma2, base.gains.gamma2);
}

TEST(TuningProblem, InitialPointIsTheGivenValueElseTheBaseValueClampedIntoTheBox) {
  const CostEvaluator evaluator = BaselineEvaluator();
  BaselineSpec base;
  base.gains.kp_z = 4.0;                        // inside [1, 10]
  base.gains.kd_z = 3.6;                        // below [5, 9]
  base.gains.kp_attitude = {16.0, 17.0, 18.0};  // kp_theta = 17 above [1, 12]
  base.gains.kd_attitude = {7.25, 7.0, 7.0};    // kd_attitude reads the roll entry
  const TuningProblem problem(
      evaluator, base,
      {Gain("kp_z", 1.0, 10.0), Gain("kd_z", 5.0, 9.0), Gain("kp_theta", 1.0, 12.0),
       Gain("kd_attitude", 1.0, 20.0), Gain("kd_psi", 1.0, 20.0, true, 2.5)});
  const Eigen::VectorXd x0 = problem.InitialPoint();
  ASSERT_EQ(x0.size(), 5);
  EXPECT_EQ(x0[0], 4.0);
  EXPECT_EQ(x0[1], 5.0);
  EXPECT_EQ(x0[2], 12.0);
  EXPECT_EQ(x0[3], 7.25);
  EXPECT_EQ(x0[4], 2.5);  // `initial` wins over the base value
}

TEST(TuningProblem, InitialPointOfCFractionIsTheMiddleWhenTheSpecLeavesItUnset) {
  const CostEvaluator evaluator({GacStep()}, CostOptions{}, AggregationOptions{});
  GacSpec base = BaseGac();
  base.gains.k_R = 0.45;
  const TuningProblem problem(evaluator, base,
                              {Gain("k_R", 0.05, 5.0, true), Gain("c_fraction", 0.01, 0.99)});
  EXPECT_EQ(problem.InitialPoint(), Eigen::Vector2d(0.45, 0.5));
}

// --- EvaluateBatch against CostEvaluator --------------------------------------

TEST(TuningProblem, ABatchCostsWhatTheEvaluatorGivesForTheSpecsBuiltByHand) {
  const CostEvaluator evaluator = BaselineEvaluator();
  const BaselineSpec base;
  const TuningProblem problem(evaluator, base, BaselineGains());
  const std::vector<Eigen::VectorXd> xs = {
      Eigen::Vector3d(4.0, 7.2, 16.0), Eigen::Vector3d(9.0, 3.0, 40.0),
      Eigen::Vector3d(1.5, 12.0, 120.0), Eigen::Vector3d(20.0, 1.0, 5.0)};
  std::vector<ControllerSpec> by_hand;
  for (const Eigen::VectorXd& x : xs) by_hand.push_back(BaselineByHand(base, x));
  std::vector<AggregatedCost> truth(by_hand.size());
  evaluator.Evaluate(by_hand, truth, nullptr);
  // Inline and on a pool of two: the same numbers.
  optim::ThreadPool pool(2);
  for (optim::ThreadPool* p : {static_cast<optim::ThreadPool*>(nullptr), &pool}) {
    std::vector<optim::Evaluation> out(xs.size());
    optim::EvaluateOptions options;
    options.pool = p;
    problem.EvaluateBatch(xs, out, options);
    for (size_t i = 0; i < xs.size(); ++i) {
      SCOPED_TRACE(i);
      ExpectSameCost(out[i], truth[i]);
      EXPECT_TRUE(out[i].constraints.empty());
      // One spec at a time gives the same numbers as the batch.
      EXPECT_EQ(out[i].cost, evaluator.Evaluate(by_hand[i]).J);
    }
  }
  // The single-point convenience goes through the same path.
  ExpectSameCost(problem.Evaluate(xs[1]), truth[1]);
  EXPECT_EQ(problem.diverged_candidates(), 0);
}

TEST(TuningProblem, ABatchAndItsOutputMustHaveTheSameSize) {
  const CostEvaluator evaluator = BaselineEvaluator();
  const TuningProblem problem(evaluator, BaselineSpec{}, BaselineGains());
  const std::vector<Eigen::VectorXd> xs(2, Eigen::Vector3d(4.0, 7.2, 16.0));
  std::vector<optim::Evaluation> out(3);
  EXPECT_THAT([&] { problem.EvaluateBatch(xs, out, {}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("size mismatch")));
}

// --- GAC: the constraint and the skipped points --------------------------------

// c - c_max(k_R, k_Omega) straight from the bound function, with the
// controller's nominal inertia diag(Ixx, Iyy, Izz).
double LyapunovG(const GacSpec& s, const VehicleParams& model) {
  Mat3<double> inertia;
  inertia(0, 0) = model.Ixx;
  inertia(1, 1) = model.Iyy;
  inertia(2, 2) = model.Izz;
  const GacLyapunovBound b = ComputeGacLyapunovBound(
      s.gains.k_R, s.gains.k_Omega, s.gains.c, inertia, s.settings.geometry.G,
      s.settings.geometry.Cones(), s.settings.geometry.alpha, s.domain, s.bound_options);
  return s.gains.c - b.c_max;
}

TEST(TuningProblem, TheGacConstraintIsTheLyapunovBoundsValue) {
  Scenario scenario = GacStep();
  // The bound must use the scenario's model; this one's spread inertia
  // makes the positivity limit bind at (0.5, 0.4).
  scenario.model.Ixx = 1e-3;
  scenario.model.Izz = 4e-2;
  const CostEvaluator evaluator({scenario}, CostOptions{}, AggregationOptions{});
  const GacSpec base = BaseGac();
  const TuningProblem problem(
      evaluator, base,
      {Gain("k_R", 0.05, 5.0, true), Gain("k_Omega", 0.05, 5.0, true), Gain("c", 0.01, 2.0, true)});
  EXPECT_EQ(problem.NumConstraints(), 1);
  EXPECT_THAT(problem.ConstraintNames(), ElementsAre("lyapunov_c"));
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(0.4, 0.296, 1.0), Eigen::Vector3d(0.5, 0.4, 0.2),
        Eigen::Vector3d(2.0, 1.5, 0.05), Eigen::Vector3d(0.05, 0.05, 1.9)}) {
    GacSpec s = base;
    s.gains.k_R = x[0];
    s.gains.k_Omega = x[1];
    s.gains.c = x[2];
    const double g = LyapunovG(s, scenario.model);
    EXPECT_THAT(problem.EvaluateConstraints(x), ElementsAre(g)) << x.transpose();
    const std::vector<GainConstraintValue> d = problem.ConstraintDetails(x);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].value, x[2]);
    EXPECT_EQ(d[0].g(), g);
  }
}

TEST(TuningProblem, InfeasibleGacPointsAreSkippedOnlyWhenAskedAndFeasibleOnesCostTheTruth) {
  const CostEvaluator evaluator({GacStep()}, CostOptions{}, AggregationOptions{});
  const GacSpec base = BaseGac();
  const TuningProblem problem(
      evaluator, base,
      {Gain("k_R", 0.05, 5.0, true), Gain("k_Omega", 0.05, 5.0, true), Gain("c", 0.01, 2.0, true)});
  // The published k_R, k_Omega with c = 1.9, above this domain's c_max
  // (about 1.05), and with a small c well inside.
  const std::vector<Eigen::VectorXd> xs = {Eigen::Vector3d(0.4, 0.296, 1.9),
                                           Eigen::Vector3d(0.4, 0.296, 0.05)};
  std::vector<ControllerSpec> by_hand;
  for (const Eigen::VectorXd& x : xs) {
    GacSpec s = base;
    s.gains.k_R = x[0];
    s.gains.k_Omega = x[1];
    s.gains.c = x[2];
    by_hand.push_back(s);
  }
  const double g0 = LyapunovG(std::get<GacSpec>(by_hand[0]), GacStep().model);
  const double g1 = LyapunovG(std::get<GacSpec>(by_hand[1]), GacStep().model);
  ASSERT_GT(g0, 0.0);
  ASSERT_LT(g1, 0.0);

  optim::EvaluateOptions skip;
  skip.skip_cost_when_infeasible = true;
  std::vector<optim::Evaluation> out(2);
  problem.EvaluateBatch(xs, out, skip);
  EXPECT_EQ(out[0].status, optim::EvaluationStatus::kSkippedInfeasible);
  EXPECT_TRUE(std::isinf(out[0].cost));
  EXPECT_TRUE(out[0].components.empty());
  EXPECT_THAT(out[0].constraints, ElementsAre(g0));
  ExpectSameCost(out[1], evaluator.Evaluate(by_hand[1]));
  EXPECT_THAT(out[1].constraints, ElementsAre(g1));

  // A tolerance above the violation lets the point through.
  skip.constraint_tolerance = 2.0 * g0;
  problem.EvaluateBatch(xs, out, skip);
  ExpectSameCost(out[0], evaluator.Evaluate(by_hand[0]));

  // Without skipping, every point is simulated and keeps its constraint values.
  problem.EvaluateBatch(xs, out, {});
  for (size_t i = 0; i < xs.size(); ++i) ExpectSameCost(out[i], evaluator.Evaluate(by_hand[i]));
  EXPECT_THAT(out[0].constraints, ElementsAre(g0));
}

// --- Diverged candidates --------------------------------------------------------

TEST(TuningProblem, DivergedCandidatesAreCountedAndKeepAFiniteRankingCost) {
  const CostEvaluator evaluator = BaselineEvaluator();
  const TuningProblem problem(
      evaluator, BaselineSpec{},
      {Gain("kp_attitude", 1.0, 1e308, true), Gain("kd_attitude", 1.0, 1e308, true)});
  // kp and kd near the largest double: the commanded torques overflow to
  // +-inf and their differences to NaN in the first stage (as in
  // cost_evaluator_test.cc); 16 and 7.2 are the well-damped defaults.
  const std::vector<Eigen::VectorXd> xs = {
      Eigen::Vector2d(1e308, 1e308), Eigen::Vector2d(16.0, 7.2), Eigen::Vector2d(1e308, 1e308)};
  std::vector<optim::Evaluation> out(xs.size());
  problem.EvaluateBatch(xs, out, {});
  EXPECT_EQ(problem.diverged_candidates(), 2);
  for (size_t i : {0u, 2u}) {
    EXPECT_EQ(out[i].status, optim::EvaluationStatus::kOk) << i;
    EXPECT_TRUE(std::isfinite(out[i].cost)) << i;
    EXPECT_GE(out[i].cost, kDivergedCostBase) << i;  // worse than any finished run
  }
  EXPECT_LT(out[1].cost, kFinishedCostCap);
  // The count is cumulative over batches.
  problem.EvaluateBatch(std::span<const Eigen::VectorXd>(xs.data(), 1),
                        std::span<optim::Evaluation>(out.data(), 1), {});
  EXPECT_EQ(problem.diverged_candidates(), 3);
}

TEST(TuningProblem, SkippedPointsAreNotCountedAsDiverged) {
  const CostEvaluator evaluator({GacStep()}, CostOptions{}, AggregationOptions{});
  const TuningProblem problem(evaluator, BaseGac(), {Gain("c", 0.01, 2.0, true)});
  optim::EvaluateOptions skip;
  skip.skip_cost_when_infeasible = true;
  const optim::Evaluation e = problem.Evaluate(Eigen::VectorXd::Constant(1, 1.9), skip);
  EXPECT_EQ(e.status, optim::EvaluationStatus::kSkippedInfeasible);
  EXPECT_EQ(problem.diverged_candidates(), 0);
}

}  // namespace
}  // namespace quadtune
