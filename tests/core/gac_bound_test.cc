// The Lyapunov bound on c against sampling: every bound that enters H must
// dominate at least 1e5 attitudes drawn from its domain D, the thesis's
// printed constants must not, and c_max must agree with a direct test of the
// matrices M (V' <= 0) and W1 (V > 0) on random gains.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <iostream>

#include "quadtune/core/gac_lyapunov_bound.h"
#include "tests/core/gac_testing.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

using quadtune::testing::InDomain;
using quadtune::testing::PublishedGeometry;
using quadtune::testing::RandomRotation;
using quadtune::testing::RandomUnitVector;
using quadtune::testing::WithSensorAngle;

constexpr double kDeg = M_PI / 180.0;

Mat3<double> ThesisInertia() {
  Mat3<double> j;
  j(0, 0) = 7.5e-3;
  j(1, 1) = 7.5e-3;
  j(2, 2) = 1.3e-2;
  return j;
}

// The largest values over the sampled attitudes in D.
struct Sup {
  long accepted = 0;
  double E = 0, e_RA = 0, e_RB = 0, F = 0, A = 0, B = 0, N = 0;
  double e_RA2_over_A = 0;               // sup ||e_RA||^2 / A  (1 / b1 must dominate)
  double e_R2_over_Psi = 0;              // sup ||e_R||^2 / Psi (1 / b_Psi must dominate)
  double min_Psi_over_eRJeR = INFINITY;  // inf Psi / (e_R^T J e_R): the exact V > 0 limit
};

// Draws attitudes until `wanted` lie in D: a third uniform on SO(3), a third
// with the sensor just outside a random cone's beta-edge (where the barrier
// bounds are tight: gaps from 1e-6 to 1e-1 rad), a third near R_d (where
// ||e_RA||^2 / A reaches its supremum).
Sup SampleDomain(const GacGeometry& g, const GacDomain& d, long wanted, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Vec3<double> jd{7.5e-3, 7.5e-3, 1.3e-2};
  Sup s;
  while (s.accepted < wanted) {
    Mat3<double> r = RandomRotation(&rng);
    const double mode = u01(rng);
    if (mode < 1.0 / 3.0 && g.num_cones > 0) {
      const int i = std::min(g.num_cones - 1, static_cast<int>(u01(rng) * g.num_cones));
      const double gap = std::pow(10.0, -1.0 - 5.0 * u01(rng));
      r = WithSensorAngle(r, g.sensor, g.cones[i].v, std::acos(d.beta[i]) + gap);
    } else if (mode < 2.0 / 3.0) {
      r = g.R_d * Exp(std::pow(10.0, -3.0 * u01(rng)) * 1.5 * RandomUnitVector(&rng));
    }
    const GacAttitudeError<double> e = EvaluateGacAttitudeError(g, r);
    if (!InDomain(e, d, g.num_cones)) continue;
    ++s.accepted;
    const Mat3<double> em = GacErrorMatrixE(g, r), fm = GacErrorMatrixF(g, r);
    // (3.92): d/dt e_R = N Omega with N = B E + e_RA e_RB^T + e_RB e_RA^T + A F.
    Mat3<double> n = e.B * em + e.A * fm;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) n(a, b) += e.e_RA[a] * e.e_RB[b] + e.e_RB[a] * e.e_RA[b];
    // Frobenius norms: they bound the spectral norms the proof needs, so
    // domination in Frobenius is the stronger statement.
    s.E = std::max(s.E, FrobeniusNorm(em));
    s.F = std::max(s.F, FrobeniusNorm(fm));
    s.N = std::max(s.N, FrobeniusNorm(n));
    s.e_RA = std::max(s.e_RA, Norm(e.e_RA));
    s.e_RB = std::max(s.e_RB, Norm(e.e_RB));
    s.A = std::max(s.A, e.A);
    s.B = std::max(s.B, e.B);
    if (e.A > 1e-12) s.e_RA2_over_A = std::max(s.e_RA2_over_A, SquaredNorm(e.e_RA) / e.A);
    if (e.Psi > 1e-12) {
      s.e_R2_over_Psi = std::max(s.e_R2_over_Psi, SquaredNorm(e.e_R) / e.Psi);
      s.min_Psi_over_eRJeR =
          std::min(s.min_Psi_over_eRJeR, e.Psi / Dot(e.e_R, CwiseProduct(jd, e.e_R)));
    }
  }
  return s;
}

void ExpectBoundsDominate(const GacLyapunovBound& b, const Sup& s) {
  EXPECT_GE(s.accepted, 100000);
  EXPECT_LE(s.E, b.E_bound);
  EXPECT_LE(s.e_RA, b.e_RA_bound);
  EXPECT_LE(s.e_RB, b.e_RB_bound);
  EXPECT_LE(s.F, b.F_bound);
  EXPECT_LE(s.A, b.c_A);
  EXPECT_LE(s.B, b.c_B);
  EXPECT_LE(s.N, b.H);  // ||e_R'|| <= H ||Omega|| (3.92)
  EXPECT_LE(s.e_RA2_over_A, 1.0 / b.b1);
  EXPECT_LE(s.e_R2_over_Psi, 1.0 / b.b_Psi);
  std::cout << "  sampled sup / bound: ||E|| " << s.E << " / " << b.E_bound << ", ||e_RA|| "
            << s.e_RA << " / " << b.e_RA_bound << ", ||e_RB|| " << s.e_RB << " / " << b.e_RB_bound
            << ", ||F|| " << s.F << " / " << b.F_bound << ", A " << s.A << " / " << b.c_A << ", B "
            << s.B << " / " << b.c_B << ", ||N|| " << s.N << " / H " << b.H << ", |e_RA|^2/A "
            << s.e_RA2_over_A << " / " << 1.0 / b.b1 << "\n";
}

GacGeometry OneCone(const Vec3<double>& v, double theta_deg) {
  GacGeometry g;
  g.AddCone({(1.0 / Norm(v)) * v, theta_deg * kDeg});
  return g;
}

TEST(GacLyapunovBound, EveryBoundDominatesSampledAttitudesOfThePublishedDomain) {
  const GacGeometry g = PublishedGeometry();
  const GacDomain d = GacDomain::FromMargins(1.85, g.Cones(), std::vector<double>(4, 2.0 * kDeg));
  const GacLyapunovBound b =
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
  ExpectBoundsDominate(b, SampleDomain(g, d, 100000, 1));
}

TEST(GacLyapunovBound, EveryBoundDominatesSampledAttitudesOfATightOneConeDomain) {
  // One 40 degree cone, D stopping 5 degrees short of it: here the e_RB and F
  // suprema are approached (the sensor gets within 1e-6 rad of the beta edge).
  const GacGeometry g = OneCone({0.2, 1.0, 0.3}, 40.0);
  const GacDomain d = GacDomain::FromMargins(1.8, g.Cones(), {5.0 * kDeg});
  const GacLyapunovBound b =
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
  const Sup s = SampleDomain(g, d, 100000, 2);
  ExpectBoundsDominate(b, s);
  // The per-cone e_RB and F bounds are suprema: the samples come within 0.1 %.
  EXPECT_GT(s.e_RB, 0.999 * b.e_RB_bound);
}

TEST(GacLyapunovBound, FBoundHoldsWhereBetaIsNegative) {
  // A 90 degree cone (a hemisphere) with beta = -0.1: here the printed (3.89)
  // misses its cross term -2 x (1 - x^2) (cos theta - x) and its square root
  // (docs/model.md's bound) is exceeded; the exact supremum used instead holds.
  const GacGeometry g = OneCone({-1.0, 0.0, 0.0}, 90.0);
  GacDomain d;
  d.psi_bar = 1.8;
  d.beta = {-0.1};
  const GacLyapunovBound b =
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
  const Sup s = SampleDomain(g, d, 100000, 3);
  ExpectBoundsDominate(b, s);
  const double beta = -0.1, gap = 0.0 - beta;
  const double printed = ((beta * beta + 1) * gap * gap + 1 + beta * beta * (beta * beta - 2)) /
                         (g.alpha * g.alpha * std::pow(gap, 4));
  EXPECT_GT(
      s.F, std::sqrt(printed));  // sqrt of (3.89) fails: sampled 1.0049 vs 0.9951 (x 1/(alpha d^2))
}

// The thesis's printed constants, for the failures below.
double ThesisInvB1(const Vec3<double>& G) {
  const double s[3] = {G.x + G.y, G.y + G.z, G.z + G.x}, m[3] = {G.x - G.y, G.y - G.z, G.z - G.x};
  const double h1 = std::min({s[0], s[1], s[2]});
  const double h2 = std::min({m[0] * m[0], m[1] * m[1], m[2] * m[2]});  // printed: min
  const double h3 = std::min({s[0] * s[0], s[1] * s[1], s[2] * s[2]});  // printed: min
  return (h2 + h3) / h1;
}

TEST(GacLyapunovBound, ThesisPrintedConstantsAreExceededBySampledAttitudes) {
  // (3.66) with min: 1/b1 = 1.905 for G = diag(0.9, 1.1, 1.0), below the
  // sampled sup ||e_RA||^2 / A = 2.100 (= max(g_i + g_j), reached near R_d).
  {
    GacGeometry g;  // no cones: D = {A < psi_bar}
    GacDomain d;
    d.psi_bar = 1.85;
    const Sup s = SampleDomain(g, d, 100000, 4);
    EXPECT_NEAR(ThesisInvB1(g.G), 1.905, 1e-3);
    EXPECT_GT(s.e_RA2_over_A, ThesisInvB1(g.G));
    EXPECT_NEAR(s.e_RA2_over_A, 2.1, 1e-3);  // the analytic sup, approached near R_d
    // ||e_RA|| <= sqrt(psi_bar * 1.905) fails too.
    const GacLyapunovBound b =
        ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
    EXPECT_NEAR(1.0 / b.b1, 2.342, 1e-3);  // the corrected max
  }
  // (3.91) with sin(theta): exceeded by sqrt(1 - beta^2) / sin(theta) = 1.10 here.
  {
    const GacGeometry g = OneCone({0.2, 1.0, 0.3}, 40.0);
    const GacDomain d = GacDomain::FromMargins(1.8, g.Cones(), {5.0 * kDeg});
    const Sup s = SampleDomain(g, d, 100000, 5);
    const double thesis = std::sin(40.0 * kDeg) / (g.alpha * (std::cos(40.0 * kDeg) - d.beta[0]));
    EXPECT_GT(s.e_RB, 1.05 * thesis);
  }
  // (3.89) as a bound on ||F|| (it bounds ||F||^2): with a wide domain its
  // value is below 1 and far below the sampled ||F||.
  {
    const GacGeometry g = OneCone({0.2, 1.0, 0.3}, 40.0);
    GacDomain d;
    d.psi_bar = 1.8;
    d.beta = {0.0};
    const Sup s = SampleDomain(g, d, 100000, 6);
    const double c = std::cos(40.0 * kDeg);
    const double printed = ((0 + 1) * c * c + 1) / (g.alpha * g.alpha * std::pow(c, 4));
    EXPECT_GT(s.F, 5.0 * printed);  // 0.143 sampled vs 0.0205 printed
  }
}

TEST(GacLyapunovBound, CMaxMatchesADirectTestOfMOnRandomGains) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const GacGeometry g = PublishedGeometry();
  const GacDomain d = GacDomain::FromMargins(1.85, g.Cones(), std::vector<double>(4, 2.0 * kDeg));
  int below = 0, above = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const double k_r = std::pow(10.0, -2.0 + 3.0 * u01(rng)),
                 k_w = std::pow(10.0, -2.0 + 3.0 * u01(rng));
    const double c_probe = 1.0;
    const GacLyapunovBound b0 =
        ComputeGacLyapunovBound(k_r, k_w, c_probe, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
    const double c = b0.c_max_M * 2.0 * u01(rng);
    if (std::abs(c / b0.c_max_M - 1.0) < 1e-9 || c <= 0.0)
      continue;  // on the boundary M is singular
    Eigen::Matrix2d m;
    m << k_r * c, -k_w * c / 2, -k_w * c / 2, k_w - c * b0.lambda_M * b0.H;  // (3.101)
    const bool positive_definite =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m).eigenvalues().minCoeff() > 0.0;
    EXPECT_EQ(positive_definite, c < b0.c_max_M)
        << "k_R " << k_r << " k_Omega " << k_w << " c " << c;
    (c < b0.c_max_M ? below : above)++;
    // The same for W1, the lower bound of V: positive definite iff c < c_max_V.
    Eigen::Matrix2d w1;
    w1 << k_r * b0.b_Psi, -c * b0.lambda_M / 2, -c * b0.lambda_M / 2, b0.lambda_m / 2;
    const double cv = c / b0.c_max_M * b0.c_max_V;  // probe around c_max_V as well
    w1(0, 1) = w1(1, 0) = -cv * b0.lambda_M / 2;
    if (std::abs(cv / b0.c_max_V - 1.0) > 1e-9) {
      EXPECT_EQ(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(w1).eigenvalues().minCoeff() > 0.0,
                cv < b0.c_max_V);
    }
    // c_max is the smaller limit, and the margin is c_max - c.
    const GacLyapunovBound b =
        ComputeGacLyapunovBound(k_r, k_w, c, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
    EXPECT_DOUBLE_EQ(b.c_max, std::min(b.c_max_M, b.c_max_V));
    EXPECT_DOUBLE_EQ(b.margin, b.c_max - c);
  }
  EXPECT_GT(below, 1000);  // both sides of the limit were probed
  EXPECT_GT(above, 1000);
}

TEST(GacLyapunovBound, PositivityLimitKeepsTheLyapunovFunctionPositiveOnSampledAttitudes) {
  // min over Omega of V - k_R Psi = -c^2 e_R^T J e_R / 2, so V > 0 on D for
  // every Omega iff c^2 < 2 k_R Psi / (e_R^T J e_R) at every R in D: c_max_V
  // must lie below the sampled infimum of that exact limit.
  const GacGeometry g = PublishedGeometry();
  const GacDomain d = GacDomain::FromMargins(1.85, g.Cones(), std::vector<double>(4, 2.0 * kDeg));
  const Sup s = SampleDomain(g, d, 100000, 9);
  for (double k_r : {0.05, 0.4, 3.0}) {
    const GacLyapunovBound b =
        ComputeGacLyapunovBound(k_r, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
    const double exact = std::sqrt(2.0 * k_r * s.min_Psi_over_eRJeR);
    EXPECT_LT(b.c_max_V, exact);
    std::cout << "  k_R " << k_r << ": c_max_V " << b.c_max_V << " < sampled exact limit " << exact
              << "\n";
  }
}

TEST(GacLyapunovBound, PublishedCaseFiguresAndLimitNames) {
  const GacGeometry g = PublishedGeometry();
  const GacDomain d = GacDomain::FromMargins(1.85, g.Cones(), std::vector<double>(4, 2.0 * kDeg));
  const GacLyapunovBound b =
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d);
  EXPECT_DOUBLE_EQ(b.h1, 1.9);
  EXPECT_NEAR(b.h2, 0.04, 1e-12);  // max (g_i - g_j)^2 = 0.2^2
  EXPECT_NEAR(b.h3, 4.41, 1e-12);  // max (g_i + g_j)^2 = 2.1^2
  EXPECT_DOUBLE_EQ(b.lambda_M, 1.3e-2);
  EXPECT_DOUBLE_EQ(b.lambda_m, 7.5e-3);
  // docs/model.md: with domain margins of a few degrees c_max falls to about
  // 0.1-0.9, so the published c = 1 is not certified (with 2 degrees it is
  // lower still: ||F|| grows like 1 / (cos theta - beta)^2).
  EXPECT_LT(b.c_max_M, 0.1);
  EXPECT_LT(b.margin, 0.0);
  for (double margin_deg : {3.0, 5.0, 10.0}) {
    const GacDomain dm =
        GacDomain::FromMargins(1.85, g.Cones(), std::vector<double>(4, margin_deg * kDeg));
    const GacLyapunovBound bm =
        ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, dm);
    EXPECT_GT(bm.c_max, 0.1) << margin_deg;
    EXPECT_LT(bm.c_max, 0.9) << margin_deg;
    std::cout << "  published, margins " << margin_deg << " deg: H " << bm.H << ", c_max_M "
              << bm.c_max_M << ", c_max_V " << bm.c_max_V << "\n";
  }
  EXPECT_EQ(b.limits_included,
            (std::vector<std::string>{"M_positive_definite", "V_positive_definite"}));
  GacBoundOptions only_m;
  only_m.include_positivity_limit = false;
  const GacLyapunovBound bm =
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d, only_m);
  EXPECT_DOUBLE_EQ(bm.c_max, bm.c_max_M);
  EXPECT_EQ(bm.limits_included, (std::vector<std::string>{"M_positive_definite"}));
  std::cout << "  published, margins 2 deg, psi_bar 1.85: H " << b.H << ", c_max_M " << b.c_max_M
            << ", c_max_V " << b.c_max_V << "\n";
}

TEST(GacLyapunovBound, RejectsDomainsOutsideTheirAdmissibleRanges) {
  const GacGeometry g = PublishedGeometry();
  GacDomain d = GacDomain::FromMargins(1.85, g.Cones(), std::vector<double>(4, 2.0 * kDeg));
  GacDomain high = d;
  high.psi_bar = 1.9;  // = h1
  EXPECT_THROW_MESSAGE(
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, high),
      "psi_bar = 1.9: must be in \\(0, h1\\)");
  GacDomain edge = d;
  edge.beta[3] = std::cos(20.0 * kDeg);  // = cos theta_4
  EXPECT_THROW_MESSAGE(
      ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, edge),
      "beta\\[3\\] = .*: must be in \\(-1, cos theta_i\\)");
  GacDomain short_list = d;
  short_list.beta.pop_back();
  EXPECT_THROW_MESSAGE(ComputeGacLyapunovBound(0.4, 0.296, 1.0, ThesisInertia(), g.G, g.Cones(),
                                               g.alpha, short_list),
                       "beta \\(count\\) = 3");
  EXPECT_THROW_MESSAGE(
      ComputeGacLyapunovBound(0.4, -1.0, 1.0, ThesisInertia(), g.G, g.Cones(), g.alpha, d),
      "k_Omega = -1: must be > 0");
}

}  // namespace
}  // namespace quadtune
