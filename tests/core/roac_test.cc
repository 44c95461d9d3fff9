// Tests of ROAC (core/roac_controller.h) and the design-model plant
// (core/design_model_plant.h) against independent truths: direct evaluation
// of the model, analytic solutions, the observer's predicted poles, the
// Lyapunov function (3.7).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "quadtune/core/concepts.h"
#include "quadtune/core/design_model_plant.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/roac_controller.h"
#include "quadtune/core/simulator.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using quadtune::testing::CompareMatrices;

Eigen::Matrix4d ToEigen4(const Mat4<double>& m) {
  Eigen::Matrix4d r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = m[4 * i + j];
  return r;
}
Eigen::Vector4d ToEigen4(const Vec4<double>& v) { return {v[0], v[1], v[2], v[3]}; }

Vec4<double> RandomVec4(std::mt19937* rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(*rng), u(*rng), u(*rng), u(*rng)};
}

// C_J(eta') v = -S(J eta') v = v x (J eta') on the angular part, evaluated
// with Eigen's cross product (independent of RoacRegressor's expansion).
Eigen::Vector4d DirectDesignModelLeftSide(const Vec4<double>& a, const Vec4<double>& eta_dot,
                                          const Vec4<double>& eta_r_dot,
                                          const Vec4<double>& eta_r_ddot, double g) {
  const Eigen::Vector3d j(a[1], a[2], a[3]);
  const Eigen::Vector3d w(eta_dot[1], eta_dot[2], eta_dot[3]);
  const Eigen::Vector3d v(eta_r_dot[1], eta_r_dot[2], eta_r_dot[3]);
  const Eigen::Vector3d jw = j.cwiseProduct(w);
  const Eigen::Vector3d angular =
      j.cwiseProduct(Eigen::Vector3d(eta_r_ddot[1], eta_r_ddot[2], eta_r_ddot[3])) -
      jw.cross(v);  // -S(J eta') v = -(J eta') x v
  return {a[0] * eta_r_ddot[0] + a[0] * g, angular.x(), angular.y(), angular.z()};
}

TEST(RoacRegressor, TimesTheParametersEqualsTheDirectEvaluationOnRandomStates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> positive(0.1, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec4<double> a = {positive(rng), 1e-2 * positive(rng), 1e-2 * positive(rng),
                            1e-2 * positive(rng)};
    const Vec4<double> eta_dot = RandomVec4(&rng, 3.0), eta_r_dot = RandomVec4(&rng, 3.0),
                       eta_r_ddot = RandomVec4(&rng, 10.0);
    const Eigen::Vector4d ya =
        ToEigen4(RoacRegressor(eta_dot, eta_r_dot, eta_r_ddot, 9.81)) * ToEigen4(a);
    // 1e-12 relative: both sides are a handful of products of O(1) numbers.
    EXPECT_TRUE(CompareMatrices(
        ya, DirectDesignModelLeftSide(a, eta_dot, eta_r_dot, eta_r_ddot, 9.81), 1e-15, 1e-12));
  }
}

TEST(RoacCoriolisMatrix, IsSkewSymmetricOnRandomStates) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec4<double> a = {0.65, 7.5e-3, 8e-3, 1.3e-2};
    const Eigen::Matrix4d c =
        ToEigen4(RoacCoriolisMatrix(a, RandomVec4(&rng, 5.0), 0.03 * (trial - 100)));
    EXPECT_TRUE(CompareMatrices(c + c.transpose(), Eigen::Matrix4d::Zero(),
                                0.0));  // exactly: entries are negated copies
    EXPECT_TRUE(c.row(0).isZero(0.0) && c.col(0).isZero(0.0));
  }
}

// The rewrite of docs/model.md section 7 reproduces (3.2) row by row: the
// design-model plant integrates (3.2) as printed, and H eta'' + C eta' + g
// must equal [c_phi c_theta u1, u2, u3, u4] + H d on any state.
TEST(DesignModelPlant, SatisfiesTheRewrittenFormWithConstantHAndSkewC) {
  std::mt19937 rng(3);
  VehicleParams p;
  p.Ixx = 6e-3;  // Ixx != Iyy: the case where the thesis's own form is not skew
  p.w_max = 1e4;
  Disturbance dist;
  for (int k = 0; k < 4; ++k) dist.channels[k] = Signal::Constant(0.1 * (k + 1));
  const DesignModelPlant plant(p, {}, dist);
  const MassProperties mp = plant.MassPropertiesAt(0.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::array<double, DesignModelPlant::kStateSize> x{}, xdot{};
    const Vec4<double> eta = RandomVec4(&rng, 0.6), eta_dot = RandomVec4(&rng, 3.0);
    for (int k = 0; k < 4; ++k) x[2 * k] = eta[k], x[2 * k + 1] = eta_dot[k];
    const Wrench<double> u = {6.0 + trial * 0.01, 0.1, -0.05, 0.02};
    const Actuation<double> act = plant.Actuate(u);
    PlantDerivative(plant, 0.0, x.data(), act, mp, xdot.data());
    double omega_r = 0.0;
    for (int i = 0; i < 4; ++i) omega_r += p.spin[i] * std::sqrt(act.w2_applied[i]);
    const Vec4<double> a = {p.mass, p.Ixx, p.Iyy, p.Izz};
    const Eigen::Vector4d eta_ddot(xdot[1], xdot[3], xdot[5], xdot[7]);
    const Eigen::Vector4d lhs =
        ToEigen4(a).cwiseProduct(eta_ddot) +
        ToEigen4(RoacCoriolisMatrix(a, eta_dot, p.Jr * omega_r)) * ToEigen4(eta_dot) +
        Eigen::Vector4d(p.mass * p.g, 0, 0, 0);
    const Eigen::Vector4d rhs =
        Eigen::Vector4d(std::cos(eta[1]) * std::cos(eta[2]) * act.applied[0], act.applied[1],
                        act.applied[2], act.applied[3]) +
        ToEigen4(a).cwiseProduct(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
    EXPECT_TRUE(CompareMatrices(lhs, rhs, 1e-14, 1e-12));  // rounding of O(10) sums
  }
}

// --- Closed-loop runs on the design model ----------------------------------

SimulationOptions Options(double horizon, int record_every = 10) {
  SimulationOptions o;
  o.horizon = horizon;
  o.time_step = 1e-3;
  o.record_every = record_every;
  return o;
}

RoacOptions WideOptions() {
  RoacOptions o;
  o.bounds.a_min = {1e-3, 1e-5, 1e-5, 1e-5};
  o.bounds.a_max = {100.0, 10.0, 10.0, 10.0};
  o.bounds.d_max = {1e3, 1e3, 1e3, 1e3};
  return o;
}

VehicleParams UnlimitedRotors() {
  VehicleParams p;
  p.w_min = 0.0;
  p.w_max = 1e5;  // limits never active
  return p;
}

std::vector<double> ColumnOf(const Trajectory& tr, const std::string& name) {
  const int c = tr.Column(name);
  EXPECT_GE(c, 0) << name;
  std::vector<double> v;
  for (const auto& row : tr.rows) v.push_back(row[c]);
  return v;
}

// With the exact parameters, Gamma1 = Gamma2 = 0 and level attitude, the
// altitude loop is m s' = -K_D s with e' = -Lambda e + s, so
//   e(t) = e0 exp(-Lambda t) + s0 (exp(-k t) - exp(-Lambda t)) / (Lambda - k),  k = K_D / m.
TEST(RoacOnDesignModel, AltitudeErrorFollowsTheAnalyticSolution) {
  const VehicleParams p = UnlimitedRotors();
  const DesignModelPlant plant(p, {}, {});
  RoacGains<double> gains;  // Table 4.2: Lambda = 1.5364, K_D = 1.2092
  gains.gamma1.fill(0.0);
  gains.gamma2.fill(0.0);
  const RoacController<double> controller(p, gains, WideOptions());
  std::array<Signal, 4> refs;
  refs[0] = Signal{1.0, {}, {{0.3, 1.0, 0.4}}};  // z_d = 1 + 0.3 sin(t + 0.4)
  InitialCondition ic;
  ic.position.z = 0.2;
  ic.velocity.z = -0.5;
  const SimulationResult r = Simulate(plant, controller, refs, ic, Options(8.0));
  ASSERT_FALSE(r.diverged) << r.divergence_reason;

  const double lambda = gains.lambda[0], k = gains.k_d[0] / p.mass;
  const SignalSample ref0 = refs[0].Evaluate(0.0);
  const double e0 = ic.position.z - ref0.value, s0 = (ic.velocity.z - ref0.rate) + lambda * e0;
  const std::vector<double> t = ColumnOf(r.trajectory, "t"), z = ColumnOf(r.trajectory, "z");
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double analytic = e0 * std::exp(-lambda * t[i]) +
                            s0 * (std::exp(-k * t[i]) - std::exp(-lambda * t[i])) / (lambda - k);
    worst = std::max(worst, std::fabs((z[i] - refs[0].Value(t[i])) - analytic));
  }
  // The issue's bound; RK4 at 1 ms on time constants of 0.5 s errs ~1e-12.
  EXPECT_LT(worst, 1e-6);
  // The attitude stayed level exactly (nothing excites it).
  for (const char* angle : {"phi", "theta", "psi"})
    for (double v : ColumnOf(r.trajectory, angle)) ASSERT_EQ(v, 0.0);
}

// 2x2 exponential for distinct eigenvalues p1 != p2 (Sylvester's formula).
Eigen::Matrix2d Exp2(const Eigen::Matrix2d& m, std::complex<double> p1, std::complex<double> p2,
                     double t) {
  const Eigen::Matrix2cd mc = m.cast<std::complex<double>>();
  const Eigen::Matrix2cd i = Eigen::Matrix2cd::Identity();
  const Eigen::Matrix2cd e =
      (std::exp(p1 * t) * (mc - p2 * i) - std::exp(p2 * t) * (mc - p1 * i)) / (p1 - p2);
  return e.real();
}

// The observer on the design model with the exact parameters: block j's
// estimation error chi_j - chi_hat_j obeys e' = M_j e, M_j = [[-l1, 1],
// [-(w^2 + l2), 0]], from e(0) = chi_j(0) (chi_hat(0) = 0), whatever the
// controller does. Poles are placed per block at four different pairs.
TEST(RoacObserverOnDesignModel, ErrorDecaysAsTheConfiguredPolesPredict) {
  const VehicleParams p = UnlimitedRotors();
  Disturbance dist;  // (3.28), acting throughout
  dist.channels[0].sinusoids = {{2.0, 2.0, 1.0}};
  dist.channels[1].sinusoids = {{0.25, 3.0, 1.0}};
  dist.channels[2].sinusoids = {{0.05, 2.0, 1.0}};
  dist.channels[3].sinusoids = {{0.05, 1.0, 0.0}};
  const DesignModelPlant plant(p, {}, dist);
  RoacOptions o = WideOptions();
  o.observer.enabled = true;
  o.observer.SetPoles({-3.0, -5.0, -4.0, -9.0, -6.0, -7.0, -2.0, -8.0});
  RoacGains<double> gains;
  gains.gamma1.fill(0.0);  // exact parameters: the observer's model is the plant
  const RoacController<double> controller(p, gains, o);
  std::array<Signal, 4> refs;
  refs[0] = Signal::Constant(1.0);
  InitialCondition ic;
  ic.position.z = 1.0;
  const SimulationResult r = Simulate(plant, controller, refs, ic, Options(5.0, 5));
  ASSERT_FALSE(r.diverged) << r.divergence_reason;

  const std::vector<double> t = ColumnOf(r.trajectory, "t");
  const double amplitude[4] = {2.0, 0.25, 0.05, 0.05};
  const double w[4] = {2.0, 3.0, 2.0, 1.0};
  const Eigen::Vector2d chi0[4] = {{2 * std::sin(1.0), 4 * std::cos(1.0)},
                                   {0.25 * std::sin(1.0), 0.75 * std::cos(1.0)},
                                   {0.05 * std::sin(1.0), 0.1 * std::cos(1.0)},
                                   {0.0, 0.05}};
  for (int j = 0; j < 4; ++j) {
    const std::vector<double> d_hat = ColumnOf(r.trajectory, "d" + std::to_string(j + 1) + "_hat");
    const std::vector<double> d_true = ColumnOf(r.trajectory, "d" + std::to_string(j + 1));
    Eigen::Matrix2d m;
    m << -o.observer.l1[j], 1.0, -(w[j] * w[j] + o.observer.l2[j]), 0.0;
    const auto poles = o.observer.Poles(j);
    const double sigma = std::max(poles[0].real(), poles[1].real());  // slowest decay rate
    // Envelope |e_1(t)| <= K exp(sigma t) |e(0)| with K = cond(V) of M's
    // eigenvectors, the factor the issue allows.
    Eigen::EigenSolver<Eigen::Matrix2d> eig(m);
    const Eigen::Matrix2cd v = eig.eigenvectors();
    const double cond = v.norm() * v.inverse().norm();
    // Predicted time to 1 % of the amplitude: the last time the analytic
    // error is above it.
    double t_pred = 0.0, worst_vs_analytic = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      const double analytic = (Exp2(m, poles[0], poles[1], t[i]) * chi0[j])(0);
      if (std::fabs(analytic) > 0.01 * amplitude[j]) t_pred = t[i];
      const double err = d_true[i] - d_hat[i];
      worst_vs_analytic = std::max(worst_vs_analytic, std::fabs(err - analytic));
      EXPECT_LE(std::fabs(err), cond * std::exp(sigma * t[i]) * chi0[j].norm() * (1 + 1e-9))
          << "block " << j << " t " << t[i];
    }
    // The simulated error is the analytic one to integration accuracy
    // (RK4 at 1 ms on poles up to 9 rad/s: ~1e-9 of the amplitude).
    EXPECT_LT(worst_vs_analytic, 1e-6 * amplitude[j]) << "block " << j;
    // ... so it reaches 1 % of the amplitude by the predicted time (one
    // recorded row, 5 ms, of slack) and stays below it.
    ASSERT_LT(t_pred, 4.0) << "block " << j << ": the horizon must show the decay";
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] > t_pred + 0.005)
        EXPECT_LT(std::fabs(d_true[i] - d_hat[i]), 0.01 * amplitude[j]) << "block " << j;
    std::cout << "block " << j + 1 << ": poles " << poles[0] << " " << poles[1]
              << ", 1 % of amplitude by " << t_pred << " s\n";
  }
}

// (3.7) evaluated with the true parameters along a design-model run with
// constant parameters (the true ones differ from the nominal a_hat(0)), a
// constant disturbance, Gamma1, Gamma2 > 0, observer off, limits and
// projection inactive: V' = -s^T K_D s, so V never rises and
// V(t) - V(0) = -int_0^t s^T K_D s.
TEST(RoacOnDesignModel, LyapunovFunctionDoesNotIncrease) {
  VehicleParams nominal = UnlimitedRotors();
  VehicleParams truth = nominal;
  truth.mass *= 1.3;
  truth.Ixx *= 0.8;
  truth.Iyy *= 1.2;
  truth.Izz *= 1.1;
  Disturbance dist;
  const Vec4<double> d = {0.8, 0.3, -0.2, 0.1};  // m/s^2, rad/s^2
  for (int k = 0; k < 4; ++k) dist.channels[k] = Signal::Constant(d[k]);
  const DesignModelPlant plant(truth, {}, dist);
  RoacGains<double> gains;
  gains.gamma1 = {0.5, 2e-4, 2e-4, 2e-4};
  gains.gamma2 = {0.5, 5e-3, 5e-3, 5e-3};
  const RoacController<double> controller(nominal, gains, WideOptions());
  std::array<Signal, 4> refs;
  refs[0] = Signal{1.0, {}, {{0.5, 1.0, 0.0}}};
  refs[1] = Signal{0.0, {}, {{0.15, 2.0, 0.0}}};
  refs[2] = Signal{0.0, {}, {{0.1, 1.5, 0.5}}};
  refs[3] = Signal{0.0, {}, {{0.3, 0.7, 0.0}}};
  InitialCondition ic;
  ic.position.z = 0.8;
  ic.euler = {0.05, -0.05, 0.1};
  ic.body_rates = {0.1, -0.1, 0.05};
  // A fine step, recorded at every step: the attitude's s decays with
  // K_D / Ixx ~ 160 1/s, and the quadrature of int s^T K s below needs
  // steps well under that time constant.
  SimulationOptions options = Options(6.0, 1);
  options.time_step = 2e-4;
  const SimulationResult r = Simulate(plant, controller, refs, ic, options);
  ASSERT_FALSE(r.diverged) << r.divergence_reason;

  const Trajectory& tr = r.trajectory;
  const Vec4<double> a = {truth.mass, truth.Ixx, truth.Iyy, truth.Izz};
  const Vec4<double> big_d = {a[0] * d[0], a[1] * d[1], a[2] * d[2], a[3] * d[3]};  // D = H d
  auto at = [&](size_t i, const char* prefix, const char* suffix) {
    Vec4<double> v;
    for (int k = 0; k < 4; ++k)
      v[k] = tr.rows[i][tr.Column(prefix + std::to_string(k + 1) + suffix)];
    return v;
  };
  const std::vector<double> t = ColumnOf(tr, "t");
  double integral = 0.0, prev_dissipation = 0.0, v0 = 0.0, v_end = 0.0, worst_rise = 0.0,
         running_min = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const Vec4<double> s = at(i, "s", "");
    const Vec4<double> a_hat = {tr.rows[i][tr.Column("m_hat")], tr.rows[i][tr.Column("Ixx_hat")],
                                tr.rows[i][tr.Column("Iyy_hat")], tr.rows[i][tr.Column("Izz_hat")]};
    const double v = RoacLyapunov(s, a, a_hat, big_d, at(i, "D", "_hat"), gains);
    double dissipation = 0.0;
    for (int k = 0; k < 4; ++k) dissipation += gains.k_d[k] * s[k] * s[k];
    if (i == 0) {
      v0 = v;
    } else {
      integral += 0.5 * (dissipation + prev_dissipation) * (t[i] - t[i - 1]);
      worst_rise = std::max(worst_rise, v - running_min);
    }
    running_min = i == 0 ? v : std::min(running_min, v);
    prev_dissipation = dissipation;
    v_end = v;
    if (i + 1 == t.size()) {
      // Measured 2e-7 of V(0): the trapezoid rule on the 0.2 ms grid and the
      // one-step-old Omega_r in C_gyro eta_r'. 1e-5 leaves a factor 40.
      EXPECT_NEAR(v - v0, -integral, 1e-5 * v0);
    }
  }
  EXPECT_GT(v0, 0.1);  // the run starts far from equilibrium
  // "Limits inactive": no rotor was ever clipped (w_min = 0 is a limit too).
  EXPECT_EQ(r.Integral("saturated_time"), 0.0);
  EXPECT_LE(worst_rise, 1e-9 * v0) << "V rose above its running minimum";
  std::cout << "V(0) = " << v0 << ", V(T) = " << v_end
            << ", V(T) - V(0) + int s^T K_D s = " << (v_end - v0 + integral) << ", worst rise "
            << worst_rise << "\n";
}

// --- Projection and anti-windup ------------------------------------------

TEST(RoacProjection, PassesOnlyInwardRatesAtABound) {
  EXPECT_EQ(ProjectRate(2.0, 1.0, 0.0, 2.0), 0.0);
  EXPECT_EQ(ProjectRate(2.0, -1.0, 0.0, 2.0), -1.0);
  EXPECT_EQ(ProjectRate(2.1, 3.0, 0.0, 2.0), 0.0);  // past the bound: no further out
  EXPECT_EQ(ProjectRate(0.0, -1.0, 0.0, 2.0), 0.0);
  EXPECT_EQ(ProjectRate(-0.1, 1.0, 0.0, 2.0), 1.0);
  EXPECT_EQ(ProjectRate(1.0, -5.0, 0.0, 2.0), -5.0);  // inside: untouched
  // The Lyapunov property: (a_hat - a) (proj - rate) <= 0 for any true a inside.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 3.0), in(0.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double a_hat = u(rng), rate = u(rng) - 1.0, a = in(rng);
    EXPECT_LE((a_hat - a) * (ProjectRate(a_hat, rate, 0.0, 2.0) - rate), 0.0);
  }
}

TEST(RoacAntiWindup, StopsTheMassEstimateFromDeepeningASaturatedThrust) {
  VehicleParams p;  // w_max = 400 rad/s
  RoacGains<double> gains;
  const RoacController<double> controller(p, gains, RoacOptions{});
  Measurement<double> y;
  y.rotation = Mat3<double>::Identity();
  ReferenceSample r;
  r.channel[0].value =
      5.0;  // far below the reference: s_z < 0, so a_hat' = -Gamma1 Y^T s > 0 for m
  std::array<double, 16> xc{}, rate{};
  controller.SetInitialState(xc.data());
  const auto ev = controller.Evaluate(0.0, y, r, xc.data());
  ASSERT_LT(ev.s[0], 0.0);
  // Inside the limits the mass estimate grows...
  Actuation<double> free = RotorModel(p).Apply(Wrench<double>{p.mass * p.g, 0, 0, 0});
  controller.Derivative(0.0, y, r, xc.data(), ev, free, rate.data());
  EXPECT_GT(rate[RoacController<double>::kEstimates], 0.0);
  // ... but with every rotor clipped at w_max it would ask for more thrust
  // still: stopped. The inertia estimates (no thrust effect here) go on.
  Actuation<double> clipped = RotorModel(p).Apply(Wrench<double>{40.0, 0, 0, 0});
  ASSERT_GT(clipped.w2_commanded[0], clipped.w2_applied[0]);
  controller.Derivative(0.0, y, r, xc.data(), ev, clipped, rate.data());
  EXPECT_EQ(rate[RoacController<double>::kEstimates], 0.0);
  // Clipped at w_min instead (the command below the limits), the growth
  // leads out of saturation and is kept.
  Actuation<double> low = RotorModel(p).Apply(Wrench<double>{-1.0, 0, 0, 0});
  controller.Derivative(0.0, y, r, xc.data(), ev, low, rate.data());
  EXPECT_GT(rate[RoacController<double>::kEstimates], 0.0);
}

TEST(RoacGains, RejectsNonPositiveEntriesWithTheFieldAndValue) {
  RoacGains<double> g;
  g.lambda[1] = -1.0;
  EXPECT_THROW_MESSAGE(g.Validate(), R"(Invalid RoacGains::lambda\[1\] = -1: must be > 0)");
  g = RoacGains<double>{};
  g.k_d[3] = 0.0;
  EXPECT_THROW_MESSAGE(g.Validate(), R"(Invalid RoacGains::k_d\[3\] = 0: must be > 0)");
  g = RoacGains<double>{};
  g.gamma1[0] = -0.5;
  EXPECT_THROW_MESSAGE(g.Validate(), R"(Invalid RoacGains::gamma1\[0\] = -0.5: must be >= 0)");
  EXPECT_THROW_MESSAGE(RoacController<double>(VehicleParams{}, g, RoacOptions{}), "gamma1");
}

TEST(RoacObserverOptions, PlacesPolesAndRejectsUnstableGains) {
  RoacObserverOptions o;
  o.SetPoles({-1.0, -2.0, -3.0, -4.0, -5.0, -6.0, -0.5, -20.0});
  const double expected[4][2] = {{-1, -2}, {-3, -4}, {-5, -6}, {-0.5, -20}};
  for (int j = 0; j < 4; ++j) {
    const auto poles = o.Poles(j);
    const double hi = std::max(poles[0].real(), poles[1].real()),
                 lo = std::min(poles[0].real(), poles[1].real());
    EXPECT_NEAR(hi, std::max(expected[j][0], expected[j][1]),
                1e-9);  // quadratic roots: ~1e-15 relative
    EXPECT_NEAR(lo, std::min(expected[j][0], expected[j][1]), 1e-9);
  }
  o.l1[2] = -1.0;
  EXPECT_THROW_MESSAGE(o.Validate(), R"(RoacObserverOptions::l1\[2\] = -1: must be > 0)");
}

}  // namespace
}  // namespace quadtune
