#include "quadtune/core/simulator.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "quadtune/core/baseline_controller.h"
#include "quadtune/core/quadrotor_plant.h"
#include "tests/core/test_controllers.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

// A smooth closed loop: the baseline controller tracking sinusoids from a
// tilted start, rotor limits far away so saturation never acts.
struct SmoothScenario {
  VehicleParams params;
  std::array<Signal, 4> refs;
  InitialCondition ic;
  SmoothScenario() {
    params.w_min = 0.0;
    params.w_max = 2000.0;
    refs[0] = Signal{1.0, {}, {{0.2, 1.0, 0.0}}};
    refs[1] = Signal{0.0, {}, {{0.1, 2.0, 0.3}}};
    refs[3] = Signal{0.0, {}, {{0.2, 0.5, 0.0}}};
    ic.euler = {0.15, -0.1, 0.2};
    ic.body_rates = {0.2, 0.1, -0.3};
  }
};

std::vector<double> PlantState(const SimulationResult& r) {
  return {r.final_state.begin(), r.final_state.begin() + 18};
}

double MaxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0.0, diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::fabs(b[i]));
    diff = std::max(diff, std::fabs(a[i] - b[i]));
  }
  return diff / scale;
}

SimulationResult RunScenario(const SmoothScenario& s, IntegratorKind kind, double dt,
                             double horizon, double cvode_rtol = 1e-10) {
  const QuadrotorPlant plant(s.params, {}, {});
  const BaselineController<double> controller(s.params, BaselineGains{});
  SimulationOptions o;
  o.integrator = kind;
  o.time_step = dt;
  o.horizon = horizon;
  o.cvode.relative_tolerance = cvode_rtol;
  o.cvode.absolute_tolerance = 1e-2 * cvode_rtol;
  return Simulate(plant, controller, s.refs, s.ic, o);
}

// HeldStates (core/rk4.h): states with a zero derivative held instead of
// integrated give the bits integration gives, and their derivative entries
// are never read (here NaN, which would poison any sum that read them).
TEST(Rk4Step, HeldStatesKeepTheBitsIntegrationGivesAndAreNotRead) {
  // x0' = -x0 + x1, x1' = cos(t) x0, x2..x4' = 0, x5' = x0 x1.
  auto f = [](double t, const std::array<double, 6>& x, std::array<double, 6>* xd, bool poison) {
    (*xd)[0] = -x[0] + x[1];
    (*xd)[1] = std::cos(t) * x[0];
    for (int i = 2; i < 5; ++i) (*xd)[i] = poison ? std::nan("") : 0.0;
    (*xd)[5] = x[0] * x[1];
  };
  // +0, nonzero finite values, and a huge one; -0 is the one value
  // integration changes (to +0), so it is not a held state's start.
  std::array<double, 6> integrated = {0.3, -1.2, 0.0, 2.5e-7, -1.0e300, 0.0};
  std::array<double, 6> held = integrated;
  for (int k = 0; k < 200; ++k) {
    const double t = k * 0.01;
    Rk4Step(t, 0.01, &integrated,
            [&](double ts, const std::array<double, 6>& x, std::array<double, 6>* xd, int) {
              f(ts, x, xd, false);
            });
    Rk4Step(
        t, 0.01, &held,
        [&](double ts, const std::array<double, 6>& x, std::array<double, 6>* xd, int) {
          f(ts, x, xd, true);
        },
        t + 0.01, HeldStates{2, 5});
  }
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(std::bit_cast<uint64_t>(held[i]), std::bit_cast<uint64_t>(integrated[i])) << i;
  EXPECT_NE(integrated[5], 0.0);  // the states after the held range moved
  // A range outside the state, or reversed, is refused before any write.
  auto zero = [](double, const std::array<double, 6>&, std::array<double, 6>* xd, int) {
    xd->fill(0.0);
  };
  EXPECT_THROW(Rk4Step(0.0, 0.01, &held, zero, 0.01, HeldStates{5, 7}), std::invalid_argument);
  EXPECT_THROW(Rk4Step(0.0, 0.01, &held, zero, 0.01, HeldStates{3, 2}), std::invalid_argument);
}

TEST(Simulator, Rk4AgreesWithCvodeOnASmoothClosedLoop) {
  const SmoothScenario s;
  const SimulationResult rk4 = RunScenario(s, IntegratorKind::kRk4, 1e-3, 5.0);
  const SimulationResult cvode = RunScenario(s, IntegratorKind::kCvode, 1e-3, 5.0);
  ASSERT_FALSE(rk4.diverged);
  ASSERT_FALSE(cvode.diverged);
  // The issue's bound: 1e-7 relative at CVODE rtol 1e-10.
  EXPECT_LT(MaxRelativeDifference(PlantState(rk4), PlantState(cvode)), 1e-7);
}

TEST(Simulator, Rk4ErrorShrinksSixteenfoldWhenTheStepHalves) {
  const SmoothScenario s;
  const double horizon = 2.0;
  // CVODE at rtol 1e-12 sits far below the RK4 errors measured here (>= 1e-9).
  const std::vector<double> truth =
      PlantState(RunScenario(s, IntegratorKind::kCvode, 0.01, horizon, 1e-12));
  auto error = [&](double dt) {
    return MaxRelativeDifference(PlantState(RunScenario(s, IntegratorKind::kRk4, dt, horizon)),
                                 truth);
  };
  const double e1 = error(0.04), e2 = error(0.02), e3 = error(0.01);
  // Fourth order: each halving divides the error by 2^4 = 16; allow 12..20
  // for the higher-order terms at these coarse steps.
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 20.0) << e1 << " " << e2;
  EXPECT_GT(e2 / e3, 12.0) << e2 << " " << e3;
  EXPECT_LT(e2 / e3, 20.0) << e2 << " " << e3;
}

TEST(Simulator, BaselineControllerRecoversFromATenDegreeTilt) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  const BaselineController<double> controller(p, BaselineGains{});
  std::array<Signal, 4> refs;
  refs[0] = Signal::Constant(1.0);
  InitialCondition ic;
  ic.position = {0.0, 0.0, 1.0};
  ic.euler = {10.0 * M_PI / 180.0, 0.0, 0.0};
  SimulationOptions o;
  o.horizon = 6.0;
  o.record_every = 10;
  const SimulationResult r = Simulate(plant, controller, refs, ic, o);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const auto& last = r.trajectory.rows.back();
  EXPECT_LT(std::fabs(last[r.trajectory.Column("phi")]), 0.1 * M_PI / 180.0);
  EXPECT_LT(std::fabs(last[r.trajectory.Column("z")] - 1.0), 0.01);
  // Second order with omega_n = 4 rad/s, zeta = 0.9: settles (2 % of 10 deg)
  // in about 4 / (zeta omega_n) = 1.1 s.
  const ResponseTracker& phi = r.responses[1];
  ASSERT_TRUE(phi.settling().settled());
  EXPECT_LT(phi.settling().settling_time(), 2.0);
}

TEST(Simulator, SampledDataModeTracksTheContinuousLoopAtAHighRate) {
  const SmoothScenario s;
  const QuadrotorPlant plant(s.params, {}, {});
  const BaselineController<double> controller(s.params, BaselineGains{});
  SimulationOptions o;
  o.horizon = 3.0;
  const SimulationResult cont = Simulate(plant, controller, s.refs, s.ic, o);
  o.control_mode = ControlMode::kSampled;
  o.control_rate_hz = 1000.0;  // hold of one step
  const SimulationResult fast = Simulate(plant, controller, s.refs, s.ic, o);
  o.control_rate_hz = 100.0;
  const SimulationResult slow = Simulate(plant, controller, s.refs, s.ic, o);
  const double e_fast = MaxRelativeDifference(PlantState(fast), PlantState(cont));
  const double e_slow = MaxRelativeDifference(PlantState(slow), PlantState(cont));
  // A zero-order hold delays the loop by half a period: the error is first
  // order in the period, so 10x the period gives roughly 10x the error.
  EXPECT_LT(e_fast, 1e-3);
  EXPECT_GT(e_slow, 3.0 * e_fast);
}

TEST(Simulator, StopsEarlyWhenLeavingTheEnvelope) {
  VehicleParams p;
  const QuadrotorPlant plant(p, {}, {});
  BaselineGains g;
  const BaselineController<double> controller(p, g);
  std::array<Signal, 4> refs;
  InitialCondition ic;
  ic.body_rates = {50.0, 0.0, 0.0};  // beyond max_body_rate = 40 rad/s
  SimulationOptions o;
  o.horizon = 2.0;
  const SimulationResult r = Simulate(plant, controller, refs, ic, o);
  EXPECT_TRUE(r.diverged);
  EXPECT_EQ(r.divergence_time, 0.0);
  EXPECT_NE(r.divergence_reason.find("body rate"), std::string::npos);
  for (double v : r.integrals) EXPECT_TRUE(std::isfinite(v));
}

// What the controller throws inside CVODE's right-hand side
// is an error with its own message, not a divergence.
TEST(Simulator, AnExceptionInsideCvodesRightHandSidePropagatesWithItsMessage) {
  const SmoothScenario s;
  const QuadrotorPlant plant(s.params, {}, {});
  const testing::ThrowingController<BaselineController<double>> controller(
      BaselineController<double>(s.params, BaselineGains{}), 0.05,
      "controller failed at its gain table");
  SimulationOptions o;
  o.horizon = 0.2;
  for (const IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    SCOPED_TRACE(ToString(kind));
    o.integrator = kind;
    EXPECT_THROW_MESSAGE(Simulate(plant, controller, s.refs, s.ic, o),
                         "controller failed at its gain table");
  }
}

// CVODE's own failure to integrate (here: too much work for one output
// step) stays a divergence, reported as such.
TEST(Simulator, CvodesOwnConvergenceFailureIsReportedAsDivergence) {
  const SmoothScenario s;
  const QuadrotorPlant plant(s.params, {}, {});
  const BaselineController<double> controller(s.params, BaselineGains{});
  SimulationOptions o;
  o.horizon = 0.2;
  o.integrator = IntegratorKind::kCvode;
  o.cvode.relative_tolerance = 1e-12;
  o.cvode.absolute_tolerance = 1e-14;
  o.cvode.max_steps_per_call = 1;
  const SimulationResult r = Simulate(plant, controller, s.refs, s.ic, o);
  EXPECT_TRUE(r.diverged);
  EXPECT_NE(r.divergence_reason.find("CVODE"), std::string::npos) << r.divergence_reason;
  for (double v : r.integrals) EXPECT_TRUE(std::isfinite(v));
}

TEST(SimulationOptions, RejectsAStepLongerThanTheHorizon) {
  SimulationOptions o;
  o.horizon = 0.5;
  o.time_step = 1.0;
  EXPECT_THROW_MESSAGE(o.Validate(), R"(time_step = 1: must not exceed horizon \(0.5\))");
  o.time_step = 0.0;
  EXPECT_THROW_MESSAGE(o.Validate(), "time_step = 0");
}

}  // namespace
}  // namespace quadtune
