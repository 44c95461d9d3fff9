#include "quadtune/core/cost.h"

#include <gtest/gtest.h>

#include "quadtune/core/baseline_controller.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/scenario_set.h"
#include "quadtune/core/simulator.h"
#include "tests/core/test_controllers.h"

namespace quadtune {
namespace {

using quadtune::testing::ConstantWrenchController;
using quadtune::testing::SinusoidalTorqueController;

SimulationOptions WideOptions(double horizon, double dt) {
  SimulationOptions o;
  o.horizon = horizon;
  o.time_step = dt;
  o.envelope.min_altitude = -1e6;
  o.envelope.max_altitude = 1e6;
  o.envelope.max_tilt_deg = 180.0;
  o.envelope.max_body_rate = 1e3;
  return o;
}

TEST(Cost, RotorCommandAboveItsLimitByAKnownAreaGivesThatSivcl) {
  VehicleParams p;
  p.w_max = 300.0;
  const QuadrotorPlant plant(p, {}, {});
  // Each rotor is asked for w^2 = w_max^2 + delta for the whole run.
  const double delta = 5000.0, horizon = 2.0;
  const ConstantWrenchController over(
      {4.0 * p.thrust_coeff * (p.w_max * p.w_max + delta), 0.0, 0.0, 0.0});
  const SimulationResult r =
      Simulate(plant, over, {}, InitialCondition{}, WideOptions(horizon, 1e-3));
  const CostBreakdown c = EvaluateCost(r, CostOptions{});
  // Area of the violation in thrust units: b * delta * T per rotor (N s).
  for (double v : c.sivcl_per_rotor) EXPECT_NEAR(v, p.thrust_coeff * delta * horizon, 1e-12);
  EXPECT_NEAR(c.SIVCL, 4.0 * p.thrust_coeff * delta * horizon, 1e-11);
  EXPECT_NEAR(c.saturation_fraction, 1.0, 1e-12);
}

TEST(Cost, SinusoidalTorqueGivesTheAnalyticSlrs) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  // The integral of |A sin(w t)| over n half periods is 2 n A / w. With
  // w = pi rad/s, half periods of 1 s end on step boundaries, so RK4
  // integrates each smooth arch to round-off.
  const double amplitude = 2e-3, w = M_PI, horizon = 3.0;
  const SinusoidalTorqueController c(p.mass * p.g, amplitude, w);
  const SimulationResult r = Simulate(plant, c, {}, InitialCondition{}, WideOptions(horizon, 1e-3));
  const CostBreakdown cost = EvaluateCost(r, CostOptions{});
  EXPECT_NEAR(cost.slrs_per_input[1], 2.0 * 3.0 * amplitude / w, 1e-12);
  EXPECT_NEAR(cost.slrs_per_input[0], 0.0, 1e-12);  // thrust at trim: no effort
  EXPECT_NEAR(cost.SLRS, 2.0 * 3.0 * amplitude / w, 1e-12);
}

TEST(Cost, RunningIntegralsConvergeAtFourthOrder) {
  // ISE of the roll angle for the baseline loop tracking a smooth reference:
  // a smooth integrand, integrated as an RK4 state.
  VehicleParams p;
  p.w_max = 2000.0;
  const QuadrotorPlant plant(p, {}, {});
  const BaselineController<double> controller(p, BaselineGains{});
  std::array<Signal, 4> refs;
  refs[1] = Signal{0.0, {}, {{0.2, 2.0, 0.0}}};
  InitialCondition ic;
  ic.euler = {0.2, 0.0, 0.0};
  auto ise = [&](double dt) {
    return Simulate(plant, controller, refs, ic, WideOptions(2.0, dt)).Integral("ise_phi");
  };
  const double truth = ise(0.00125);
  const double e1 = std::fabs(ise(0.04) - truth), e2 = std::fabs(ise(0.02) - truth),
               e3 = std::fabs(ise(0.01) - truth);
  // Fourth order: 16x per halving, within 12..20 at these coarse steps.
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 20.0);
  EXPECT_GT(e2 / e3, 12.0) << e2 << " " << e3;
  EXPECT_LT(e2 / e3, 20.0);
}

struct StepScenario {
  VehicleParams p;
  std::array<Signal, 4> refs;
  InitialCondition ic;
  StepScenario() {
    refs[0] = Signal::Constant(1.0);  // climb 1 m
    ic.euler = {0.17, 0.17, 0.17};    // 10 deg on each angle, as in thesis 4.2.3
  }
  SimulationResult Run(const BaselineGains& g, double horizon = 6.0) const {
    const QuadrotorPlant plant(p, {}, {});
    const BaselineController<double> c(p, g);
    SimulationOptions o;
    o.horizon = horizon;
    o.settling_bands = {{0.02, 0.01}, {0.02, 0.0087}, {0.02, 0.0087}, {0.02, 0.0087}};
    return Simulate(plant, c, refs, ic, o);
  }
};

TEST(Cost, JIsTheSumOfItsComponentsAndWeightsScaleTheirTerms) {
  const StepScenario s;
  const SimulationResult r = s.Run(BaselineGains{});
  CostOptions o;
  const CostBreakdown c = EvaluateCost(r, o);
  ASSERT_FALSE(c.diverged);
  EXPECT_DOUBLE_EQ(c.J, c.SIVCL + c.SST + c.SLRS);
  double st = 0.0;
  for (double v : c.settling_time_s) st += v;
  EXPECT_DOUBLE_EQ(c.SST, st);
  o.sst_weight = 2.0;
  o.slrs_reference = 0.5;
  const CostBreakdown c2 = EvaluateCost(r, o);
  EXPECT_DOUBLE_EQ(c2.SST, 2.0 * c.SST);
  EXPECT_DOUBLE_EQ(c2.SLRS, 2.0 * c.SLRS);
  o.sst_channel_weights = {1.0, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(EvaluateCost(r, o).SST, c.settling_time_s[0]);
}

TEST(Cost, UnsettledOutputIsChargedTheHorizonPlusThePenalty) {
  StepScenario s;
  BaselineGains slow;
  slow.kp_z = 0.05;  // altitude natural frequency 0.22 rad/s: far from settled in 3 s
  slow.kd_z = 0.4;
  const SimulationResult r = s.Run(slow, 3.0);
  CostOptions o;
  o.unsettled_penalty = 2.5;
  const CostBreakdown c = EvaluateCost(r, o);
  EXPECT_FALSE(c.settled[0]);
  EXPECT_DOUBLE_EQ(c.settling_time_s[0], 3.0 + 2.5);
}

TEST(Cost, DivergedRunRanksBelowEveryFinishedRunAndIsNeverNaN) {
  const StepScenario s;
  BaselineGains wild;
  wild.kd_attitude = {1e-3, 1e-3, 1e-3};        // nearly undamped attitude ...
  wild.kp_attitude = {4000.0, 4000.0, 4000.0};  // ... and a stiff loop: rotors saturate, it tumbles
  const SimulationResult bad = s.Run(wild);
  ASSERT_TRUE(bad.diverged) << "expected divergence";
  const CostBreakdown cb = EvaluateCost(bad, CostOptions{});
  EXPECT_TRUE(std::isfinite(cb.J));
  for (double v : {cb.SIVCL, cb.SST, cb.SLRS}) EXPECT_TRUE(std::isfinite(v));
  // Any finished run is capped below the divergence base.
  EXPECT_GT(cb.J, kFinishedCostCap);
  const CostBreakdown good = EvaluateCost(s.Run(BaselineGains{}), CostOptions{});
  EXPECT_LT(good.J, cb.J);
  // And earlier divergence costs more.
  SimulationResult earlier = bad;
  earlier.divergence_time = bad.divergence_time / 2.0;
  EXPECT_GT(EvaluateCost(earlier, CostOptions{}).J, cb.J);
}

// Max |J(k_{i+1}) - J(k_i)| over a grid of roll gains with spacing h.
double MaxJump(const StepScenario& s, CostKind kind, double lo, double hi, int n) {
  CostOptions o;
  o.kind = kind;
  double prev = 0.0, jump = 0.0;
  for (int i = 0; i <= n; ++i) {
    BaselineGains g;
    g.kp_attitude[0] = lo + (hi - lo) * i / n;
    const double j = EvaluateCost(s.Run(g, 4.0), o).J;
    if (i > 0) jump = std::max(jump, std::fabs(j - prev));
    prev = j;
  }
  return jump;
}

TEST(Cost, ItaeSurrogateIsContinuousInTheGains) {
  const StepScenario s;
  // Continuity (here Lipschitz): halving the grid spacing halves the largest
  // difference between neighbours; a jump would not shrink.
  const double coarse = MaxJump(s, CostKind::kItae, 8.0, 24.0, 8);
  const double fine = MaxJump(s, CostKind::kItae, 8.0, 24.0, 16);
  EXPECT_LT(fine, 0.6 * coarse) << coarse << " " << fine;
}

TEST(Cost, SettlingTermIsContinuousAwayFromBandTouchingEvents) {
  // Around the default gains the roll response crosses into its band once,
  // transversally, so small gain changes move the exit time continuously.
  const StepScenario s;
  const double coarse = MaxJump(s, CostKind::kThesis, 15.0, 17.0, 4);
  const double fine = MaxJump(s, CostKind::kThesis, 15.0, 17.0, 8);
  EXPECT_LT(fine, 0.6 * coarse) << coarse << " " << fine;
}

TEST(ScenarioSet, TheSameSeedGivesTheSameSamplesAndAnotherSeedOthers) {
  Scenario nominal;
  nominal.name = "n";
  nominal.disturbance.channels[1] = Signal{0.0, {}, {{0.25, 3.0, 1.0}}};
  ScenarioSampling s;
  s.samples = 5;
  s.seed = 42;
  s.mass_factor = {Distribution::Kind::kUniform, 0.8, 1.2};
  s.disturbance_phase = {Distribution::Kind::kNormal, 0.0, 0.5};
  s.initial_euler_offset = {Distribution::Kind::kUniform, -0.1, 0.1};
  const auto a = SampleScenarios(nominal, s), b = SampleScenarios(nominal, s);
  ASSERT_EQ(a.size(), 6u);  // nominal + 5
  EXPECT_EQ(a[0].plant.mass, nominal.plant.mass);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].plant.mass, b[i].plant.mass);
    EXPECT_EQ(a[i].disturbance.channels[1].sinusoids[0].phase,
              b[i].disturbance.channels[1].sinusoids[0].phase);
    EXPECT_EQ(a[i].initial.euler.y, b[i].initial.euler.y);
  }
  for (size_t i = 1; i < a.size(); ++i) {
    EXPECT_GE(a[i].plant.mass, 0.8 * nominal.plant.mass);
    EXPECT_LE(a[i].plant.mass, 1.2 * nominal.plant.mass);
  }
  s.seed = 43;
  const auto c = SampleScenarios(nominal, s);
  EXPECT_NE(c[1].plant.mass, a[1].plant.mass);
}

TEST(ScenarioSet, AggregationSharesFollowTheirDefinitions) {
  const std::vector<double> costs = {3.0, 9.0, 1.0, 7.0, 5.0};
  AggregationOptions o;
  auto agg = [&](const AggregationOptions& opt) {
    const auto w = AggregationShares(costs, opt);
    double v = 0.0;
    for (size_t i = 0; i < costs.size(); ++i) v += w[i] * costs[i];
    return v;
  };
  EXPECT_DOUBLE_EQ(agg(o), 5.0);  // mean
  o.rule = Aggregation::kMax;
  EXPECT_DOUBLE_EQ(agg(o), 9.0);
  o.rule = Aggregation::kCvar;
  o.cvar_level = 0.6;  // worst 40 % of 5 = 2 scenarios: (9 + 7) / 2
  EXPECT_DOUBLE_EQ(agg(o), 8.0);
  o.rule = Aggregation::kWeightedSum;
  o.weights = {1, 0, 0, 0, 2};
  EXPECT_DOUBLE_EQ(agg(o), 13.0);
}

TEST(MeasurementModel, DelayShowsTheStateOfDStepsBefore) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  const SinusoidalTorqueController c(p.mass * p.g, 5e-3, 2.0);
  SimulationOptions o = WideOptions(1.0, 1e-3);
  o.record_every = 1;
  MeasurementNoise delay;
  delay.delay_steps = 7;
  const SimulationResult r = Simulate(plant, c, {}, InitialCondition{}, o, delay);
  const int phi = r.trajectory.Column("phi"), seen = r.trajectory.Column("measured_phi");
  for (size_t k = 7; k + 1 < r.trajectory.rows.size(); ++k)
    EXPECT_NEAR(r.trajectory.rows[k][seen], r.trajectory.rows[k - 7][phi], 1e-15);
  // The identity model changes nothing at all.
  const SimulationResult plain = Simulate(plant, c, {}, InitialCondition{}, o);
  const SimulationResult identity =
      Simulate(plant, c, {}, InitialCondition{}, o, MeasurementNoise{});
  EXPECT_EQ(plain.final_state, identity.final_state);
}

TEST(MeasurementModel, NoiseHasTheConfiguredSpreadAndIsSeeded) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  const SinusoidalTorqueController c(p.mass * p.g, 0.0, 1.0);  // hover at rest
  SimulationOptions o = WideOptions(4.0, 1e-3);
  o.record_every = 1;
  MeasurementNoise noise;
  noise.attitude_std = 0.01;
  noise.seed = 9;
  const SimulationResult r = Simulate(plant, c, {}, InitialCondition{}, o, noise);
  const int seen = r.trajectory.Column("measured_phi");
  double sum2 = 0.0;
  for (const auto& row : r.trajectory.rows) sum2 += row[seen] * row[seen];
  const double std = std::sqrt(sum2 / r.trajectory.rows.size());
  // 4001 samples: the sample standard deviation is within ~3.5 % (3 sigma).
  EXPECT_NEAR(std, 0.01, 0.01 * 0.035);
  const SimulationResult again = Simulate(plant, c, {}, InitialCondition{}, o, noise);
  EXPECT_EQ(again.trajectory.rows[123][seen], r.trajectory.rows[123][seen]);
}

}  // namespace
}  // namespace quadtune
