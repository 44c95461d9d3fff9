// GAC's error function against independent truths: central finite
// differences along R exp(eps hat(eta)), the properties of Psi, and the
// barrier's growth at a cone's edge. Also the rigid body plant's actuation.
#include <gtest/gtest.h>

#include <limits>

#include "quadtune/core/concepts.h"
#include "quadtune/core/gac_attitude_error.h"
#include "quadtune/core/rigid_body_plant.h"
#include "tests/core/gac_testing.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using quadtune::testing::PublishedGeometry;
using quadtune::testing::RandomRotation;
using quadtune::testing::RandomUnitVector;

// A feasible attitude at least 0.05 in cosine from every cone edge, so that
// the third derivatives stay moderate and a central difference with eps =
// 1e-5 is accurate far beyond 1e-6 relative (truncation ~ eps^2 f''' ~ 1e-9,
// round-off ~ 1e-16 / eps ~ 1e-11).
Mat3<double> FeasibleAttitude(const GacGeometry& g, std::mt19937_64* rng) {
  for (;;) {
    const Mat3<double> r = RandomRotation(rng);
    const GacAttitudeError<double> e = EvaluateGacAttitudeError(g, r);
    bool ok = true;
    for (int i = 0; i < g.num_cones; ++i)
      ok = ok && e.cos_to_cone[i] < std::cos(g.cones[i].theta) - 0.05;
    if (ok) return r;
  }
}

// ||a - b|| <= 1e-6 ||b|| + 1e-12: the issue's 1e-6 relative, on the vector's
// norm (single components can be zero); 1e-12 absorbs round-off at zero.
::testing::AssertionResult CloseRelative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double err = (a - b).norm(), tol = 1e-6 * b.norm() + 1e-12;
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "error " << err << " > " << tol << "\n fd = " << a.transpose()
         << "\n analytic = " << b.transpose();
}

Eigen::VectorXd V(const Vec3<double>& v) { return ToEigen(v); }

TEST(GacAttitudeError, GradientsAndDerivativeMatricesMatchCentralFiniteDifferences) {
  std::mt19937_64 rng(20240501);
  GacGeometry g = PublishedGeometry();
  const double eps = 1e-5;
  for (int trial = 0; trial < 200; ++trial) {
    // A random desired attitude too (feasible, as the controller requires).
    g.R_d = FeasibleAttitude(g, &rng);
    const Mat3<double> r = FeasibleAttitude(g, &rng);
    const Vec3<double> eta = RandomUnitVector(&rng);
    const Mat3<double> rp = r * Exp(eps * eta), rm = r * Exp(-eps * eta);
    const auto e = EvaluateGacAttitudeError(g, r);
    const auto ep = EvaluateGacAttitudeError(g, rp), em = EvaluateGacAttitudeError(g, rm);
    auto fd = [&](double plus, double minus) { return (plus - minus) / (2.0 * eps); };
    Eigen::VectorXd fd_scalars(3), an_scalars(3);
    // D_R A . R hat(eta) = eta . e_RA, the same for B with e_RB and Psi with e_R.
    fd_scalars << fd(ep.A, em.A), fd(ep.B, em.B), fd(ep.Psi, em.Psi);
    an_scalars << Dot(eta, e.e_RA), Dot(eta, e.e_RB), Dot(eta, e.e_R);
    EXPECT_TRUE(CloseRelative(fd_scalars, an_scalars)) << "trial " << trial;
    // Along R' = R hat(eta) (Omega = eta): d/dt e_RA = E eta, d/dt e_RB = F eta.
    const Vec3<double> fd_ra = (1.0 / (2.0 * eps)) * (ep.e_RA - em.e_RA);
    const Vec3<double> fd_rb = (1.0 / (2.0 * eps)) * (ep.e_RB - em.e_RB);
    EXPECT_TRUE(CloseRelative(V(fd_ra), V(GacErrorMatrixE(g, r) * eta))) << "E, trial " << trial;
    EXPECT_TRUE(CloseRelative(V(fd_rb), V(GacErrorMatrixF(g, r) * eta))) << "F, trial " << trial;
  }
}

TEST(GacAttitudeError, ErrorVectorIsTheFullGradientOfPsi) {
  // The gradient in all three directions at once: the finite-difference
  // gradient along e1, e2, e3 equals e_R.
  std::mt19937_64 rng(7);
  const GacGeometry g = PublishedGeometry();
  const double eps = 1e-5;
  for (int trial = 0; trial < 100; ++trial) {
    const Mat3<double> r = FeasibleAttitude(g, &rng);
    Vec3<double> grad;
    for (int k = 0; k < 3; ++k) {
      Vec3<double> eta{};
      eta[k] = 1.0;
      grad[k] = (EvaluateGacAttitudeError(g, r * Exp(eps * eta)).Psi -
                 EvaluateGacAttitudeError(g, r * Exp(-eps * eta)).Psi) /
                (2.0 * eps);
    }
    EXPECT_TRUE(CloseRelative(V(grad), V(EvaluateGacAttitudeError(g, r).e_R)));
  }
}

TEST(GacAttitudeError, PsiIsNonNegativeAndZeroOnlyAtTheDesiredAttitude) {
  std::mt19937_64 rng(11);
  GacGeometry g = PublishedGeometry();
  const auto at_rd = EvaluateGacAttitudeError(g, g.R_d);
  EXPECT_NEAR(at_rd.Psi, 0.0, 1e-15);  // A(R_d) = 0 exactly, up to round-off in the trace
  EXPECT_NEAR(Norm(at_rd.e_R), 0.0, 1e-15);
  int feasible = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Mat3<double> r = RandomRotation(&rng);
    const auto e = EvaluateGacAttitudeError(g, r);
    if (!std::isfinite(e.B)) continue;  // infeasible: B is not a number there
    ++feasible;
    EXPECT_GE(e.A, -1e-15);
    EXPECT_GE(e.B, 1.0);  // each B_i - 1 >= 0 since cos theta - x <= 1 + cos theta
    EXPECT_GE(e.Psi, -1e-15);
  }
  EXPECT_GT(feasible, 10000);  // most of SO(3) is feasible for these cones
}

TEST(GacAttitudeError, BarrierGrowsWithoutBoundAtAConeEdge) {
  const GacGeometry g = PublishedGeometry();
  std::mt19937_64 rng(3);
  const GacCone& cone = g.cones[1];
  Mat3<double> base = FeasibleAttitude(g, &rng);
  double previous = 0.0;
  for (double gap : {1e-1, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
    const Mat3<double> r =
        quadtune::testing::WithSensorAngle(base, g.sensor, cone.v, cone.theta + gap);
    const auto e = EvaluateGacAttitudeError(g, r);
    if (!std::isfinite(e.B)) continue;  // the rotation may have crossed another cone
    // B_2 alone: 1 - ln((cos th - cos(th + gap)) / (1 + cos th)) / alpha ~ -ln(gap sin th) / alpha.
    const double x = e.cos_to_cone[1];
    const double b2 =
        1.0 - std::log((std::cos(cone.theta) - x) / (1.0 + std::cos(cone.theta))) / g.alpha;
    EXPECT_GE(e.B, b2 - 1e-12);  // the other cones only add
    EXPECT_GT(b2, previous);
    previous = b2;
  }
  // At 1e-10 rad from the edge B_2 = 1 - ln(1e-10 sin 40 / (1 + cos 40)) / 15 = 2.60,
  // and it grows like -ln(gap) / alpha without bound.
  EXPECT_GT(previous, 2.55);
}

// B is computed as one logarithm of the product of the cones' arguments;
// the truth is (3.59) summed cone by cone with std::log.
TEST(GacAttitudeError, BarrierEqualsTheSumOfThePerConeTerms) {
  const GacGeometry g = PublishedGeometry();
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat3<double> r = FeasibleAttitude(g, &rng);
    const auto e = EvaluateGacAttitudeError(g, r);
    double b = 1.0;
    for (int i = 0; i < g.num_cones; ++i) {
      const double c = std::cos(g.cones[i].theta);
      b -= std::log((c - e.cos_to_cone[i]) / (1.0 + c)) / g.alpha;
    }
    EXPECT_NEAR(e.B, b, 1e-14 * b) << "trial " << trial;
  }
}

// Outside the feasible set B is not a number, also where two violated cones'
// negative arguments would make a positive product.
TEST(GacAttitudeError, BarrierIsNotANumberWhereAnyConeIsViolated) {
  // Two overlapping 40 deg cones 20 deg apart (the published cones are
  // disjoint, so no attitude violates two of them), and a third far away.
  GacGeometry g = PublishedGeometry();
  const double d = 20.0 * M_PI / 180.0, th = 40.0 * M_PI / 180.0;
  g.num_cones = 3;
  g.cones[0] = {{1.0, 0.0, 0.0}, th};
  g.cones[1] = {{std::cos(d), std::sin(d), 0.0}, th};
  g.cones[2] = {{0.0, 0.0, -1.0}, th};
  std::mt19937_64 rng(5);
  int seen[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 20000 && (seen[1] == 0 || seen[2] == 0); ++trial) {
    const Mat3<double> r = RandomRotation(&rng);
    const auto e = EvaluateGacAttitudeError(g, r);
    int violated = 0;
    for (int i = 0; i < g.num_cones; ++i) violated += e.cos_to_cone[i] > std::cos(g.cones[i].theta);
    ++seen[violated];
    if (violated == 0) {
      EXPECT_TRUE(std::isfinite(e.B));
    } else {
      EXPECT_TRUE(std::isnan(e.B)) << violated << " cones violated, B = " << e.B;
    }
  }
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[2], 0);  // the case a product could hide
}

TEST(GacAttitudeError, AttitudeAngleIsTheRotationAngleOfRdTransposeR) {
  GacGeometry g;
  g.R_d = Exp(Vec3<double>{0.0, 0.0, M_PI / 2});
  for (double angle : {0.0, 0.3, 1.5, 3.0, M_PI}) {
    const Mat3<double> r = g.R_d * Exp(angle * Vec3<double>{0.6, 0.0, 0.8});
    EXPECT_NEAR(GacAttitudeAngle(g, r), angle, 1e-12);
  }
}

TEST(GacGeometry, ValidateRejectsEqualGainsAndBadCones) {
  GacGeometry g = PublishedGeometry();
  EXPECT_NO_THROW(g.Validate());
  GacGeometry equal = g;
  equal.G = {1.0, 1.0, 0.9};
  EXPECT_THROW_MESSAGE(equal.Validate(), "GacGeometry::G .*distinct");
  GacGeometry wide = g;
  wide.cones[0].theta = 1.7;
  EXPECT_THROW_MESSAGE(wide.Validate(), "cones\\[0\\]\\.theta = 1\\.7.*\\(0, pi/2\\]");
}

TEST(RigidBodyPlant, ClampsTorquesIgnoresThrustAndHasNoRotorCost) {
  VehicleParams p;
  RigidBodyOptions opt;
  opt.torque_limit = {0.1, 0.2, std::numeric_limits<double>::infinity()};
  const RigidBodyPlant plant(p, {}, {}, opt);
  const Actuation<double> a = plant.Actuate(Wrench<double>{6.0, -0.5, 0.15, 7.0});
  EXPECT_EQ(a.applied[0], 0.0);
  EXPECT_EQ(a.applied[1], -0.1);
  EXPECT_EQ(a.applied[2], 0.15);
  EXPECT_EQ(a.applied[3], 7.0);
  EXPECT_EQ(a.commanded[1], -0.5);  // the cost sees what was asked for
  EXPECT_EQ(plant.ActuatorCost().thrust_coeff, 0.0);
  EXPECT_EQ(plant.TrimThrust(plant.MassPropertiesAt(0.0)), 0.0);
}

TEST(RigidBodyPlant, AppliesTorqueDisturbancesOrInertiaTimesAccelerations) {
  VehicleParams p;
  Disturbance torque;
  torque.kind = DisturbanceKind::kForceTorque;
  torque.channels[1] = Signal::Constant(0.2);
  Disturbance accel = torque;
  accel.kind = DisturbanceKind::kAcceleration;
  for (const Disturbance& d : {torque, accel}) {
    const RigidBodyPlant plant(p, {}, d);
    double x[RigidBodyPlant::kStateSize] = {}, xdot[RigidBodyPlant::kStateSize] = {};
    plant.SetInitialState(InitialCondition{}, x);
    PlantDerivative(plant, 0.0, x, plant.Actuate(Wrench<double>{}), plant.MassPropertiesAt(0.0),
                    xdot);
    // At rest: Omega_x' = tau / Ixx, with tau = 0.2 N m or Ixx * 0.2 rad/s^2.
    const double expected = d.kind == DisturbanceKind::kForceTorque ? 0.2 / p.Ixx : 0.2;
    EXPECT_NEAR(xdot[RigidBodyPlant::kBodyRates], expected, 1e-12);
  }
  Disturbance vertical;
  vertical.channels[0] = Signal::Constant(1.0);
  EXPECT_THROW_MESSAGE(RigidBodyPlant(p, {}, vertical), "d1: must be zero");
}

}  // namespace
}  // namespace quadtune
