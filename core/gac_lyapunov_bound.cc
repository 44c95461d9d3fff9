#include "quadtune/core/gac_lyapunov_bound.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {
namespace {

[[noreturn]] void Fail(const std::string& field, double value, const std::string& rule) {
  CheckFail("GacLyapunovBound", field, CheckValueText(value), rule);
}

}  // namespace

GacDomain GacDomain::FromMargins(double psi_bar, std::span<const GacCone> cones,
                                 const std::vector<double>& margins_rad) {
  if (margins_rad.size() != cones.size())
    Fail("beta margins (count)", static_cast<double>(margins_rad.size()),
         "must equal the number of cones");
  GacDomain d;
  d.psi_bar = psi_bar;
  for (size_t i = 0; i < cones.size(); ++i)
    d.beta.push_back(std::cos(cones[i].theta + margins_rad[i]));
  return d;
}

GacLyapunovBound ComputeGacLyapunovBound(double k_R, double k_Omega, double c,
                                         const Mat3<double>& inertia, const Vec3<double>& G,
                                         std::span<const GacCone> cones, double alpha,
                                         const GacDomain& domain, const GacBoundOptions& options) {
  if (!(k_R > 0.0)) Fail("k_R", k_R, "must be > 0");
  if (!(k_Omega > 0.0)) Fail("k_Omega", k_Omega, "must be > 0");
  if (!(c > 0.0)) Fail("c", c, "must be > 0");
  if (!(alpha > 0.0)) Fail("alpha", alpha, "must be > 0");
  for (int i = 0; i < 3; ++i)
    if (!(G[i] > 0.0)) Fail("G[" + std::to_string(i) + "]", G[i], "must be > 0");
  if (domain.beta.size() != cones.size())
    Fail("beta (count)", static_cast<double>(domain.beta.size()),
         "must equal the number of cones (" + std::to_string(cones.size()) + ")");

  GacLyapunovBound b;
  b.k_R = k_R;
  b.k_Omega = k_Omega;
  b.c = c;
  b.psi_bar = domain.psi_bar;
  b.beta = domain.beta;

  const Eigen::Matrix3d j = ToEigen(inertia);
  if (!((j - j.transpose()).norm() <= 1e-12 * j.norm()))
    Fail("inertia (asymmetry)", (j - j.transpose()).norm(), "must be symmetric");
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(j).eigenvalues();
  b.lambda_m = eig.minCoeff();
  b.lambda_M = eig.maxCoeff();
  if (!(b.lambda_m > 0.0)) Fail("lambda_m", b.lambda_m, "the inertia must be positive definite");

  // (3.66) with docs/model.md's correction: h2 and h3 take the max, so that
  // ||e_RA||^2 <= A / b1 holds (the thesis's min does not dominate).
  const double pairs_sum[3] = {G.x + G.y, G.y + G.z, G.z + G.x};
  const double pairs_diff[3] = {G.x - G.y, G.y - G.z, G.z - G.x};
  b.h1 = std::min({pairs_sum[0], pairs_sum[1], pairs_sum[2]});
  b.h2 = 0.0;
  b.h3 = 0.0;
  for (int k = 0; k < 3; ++k) {
    b.h2 = std::max(b.h2, pairs_diff[k] * pairs_diff[k]);
    b.h3 = std::max(b.h3, pairs_sum[k] * pairs_sum[k]);
  }
  b.b1 = b.h1 / (b.h2 + b.h3);
  // (3.84): the domain must exclude the other critical points of A, which
  // sit at A >= h1 (rotations by pi about the body axes).
  if (!(domain.psi_bar > 0.0 && domain.psi_bar < b.h1))
    Fail("psi_bar", domain.psi_bar,
         "must be in (0, h1) with h1 = min(g_i + g_j) = " + std::to_string(b.h1));

  b.E_bound = (G.x + G.y + G.z) / std::sqrt(2.0);   // (3.87)
  b.e_RA_bound = std::sqrt(domain.psi_bar / b.b1);  // (3.90)
  b.c_A = domain.psi_bar;                           // A <= Psi < psi_bar since B >= 1
  b.c_B = 1.0;
  for (size_t i = 0; i < cones.size(); ++i) {
    const double cos_theta = std::cos(cones[i].theta);
    const double beta = domain.beta[i];
    if (!(beta > -1.0 && beta < cos_theta))
      Fail("beta[" + std::to_string(i) + "]", beta,
           "must be in (-1, cos theta_i) with cos theta_i = " + std::to_string(cos_theta));
    const double d = cos_theta - beta;
    // ||(R^T v)^ r|| = sqrt(1 - x^2), and sqrt(1 - x^2) / (cos theta - x)
    // increases with x, so the supremum over x < beta is at beta.
    const double e_rb = std::sqrt(1.0 - beta * beta) / (alpha * d);
    // ||F_i||_F^2 = (d^2 + (1 - x cos theta)^2) / (alpha^2 d^4) exactly (docs/gac.md),
    // increasing in x; the printed (3.89) bounds the square and is exceeded for beta < 0.
    const double exact_f =
        std::sqrt(d * d + (1.0 - beta * cos_theta) * (1.0 - beta * cos_theta)) / (alpha * d * d);
    const double printed_f2 =
        ((beta * beta + 1.0) * d * d + 1.0 + beta * beta * (beta * beta - 2.0)) /
        (alpha * alpha * d * d * d * d);
    const double f = std::max(std::sqrt(printed_f2), exact_f);
    b.e_RB_bound_per_cone.push_back(e_rb);
    b.F_bound_per_cone.push_back(f);
    b.e_RB_bound += e_rb;
    b.F_bound += f;
    b.c_B += -(1.0 / alpha) * std::log(d / (1.0 + cos_theta));
  }
  b.H = b.c_B * b.E_bound + 2.0 * b.e_RA_bound * b.e_RB_bound + b.c_A * b.F_bound;  // (3.93)
  b.c_max_M = 4.0 * k_R * k_Omega / (k_Omega * k_Omega + 4.0 * k_R * b.lambda_M * b.H);
  const double root = std::sqrt(b.c_B / b.b1) + std::sqrt(b.c_A) * b.e_RB_bound;
  b.b_Psi = 1.0 / (root * root);
  b.c_max_V = std::sqrt(2.0 * k_R * b.b_Psi * b.lambda_m) / b.lambda_M;
  b.c_max = b.c_max_M;
  b.limits_included = {"M_positive_definite"};
  if (options.include_positivity_limit) {
    b.c_max = std::min(b.c_max, b.c_max_V);
    b.limits_included.push_back("V_positive_definite");
  }
  b.margin = b.c_max - c;
  b.Validate();
  return b;
}

void GacLyapunovBound::Validate() const {
  auto positive = [](const std::string& name, double v) {
    if (!(v > 0.0 && std::isfinite(v))) Fail(name, v, "must be finite and > 0");
  };
  positive("k_R", k_R);
  positive("k_Omega", k_Omega);
  positive("c", c);
  positive("lambda_m", lambda_m);
  if (!(lambda_M >= lambda_m)) Fail("lambda_M", lambda_M, "must be >= lambda_m");
  positive("h1", h1);
  positive("h3", h3);
  positive("b1", b1);
  if (!(psi_bar > 0.0 && psi_bar < h1)) Fail("psi_bar", psi_bar, "must be in (0, h1)");
  positive("E_bound", E_bound);
  positive("e_RA_bound", e_RA_bound);
  if (!(e_RB_bound >= 0.0 && std::isfinite(e_RB_bound)))
    Fail("e_RB_bound", e_RB_bound, "must be finite and >= 0");
  if (!(F_bound >= 0.0 && std::isfinite(F_bound)))
    Fail("F_bound", F_bound, "must be finite and >= 0");
  positive("c_A", c_A);
  if (!(c_B >= 1.0 && std::isfinite(c_B))) Fail("c_B", c_B, "must be finite and >= 1");
  positive("H", H);
  positive("c_max_M", c_max_M);
  positive("b_Psi", b_Psi);
  positive("c_max_V", c_max_V);
  positive("c_max", c_max);
  if (limits_included.empty()) Fail("limits_included (count)", 0, "must name at least one limit");
  if (!(std::abs(margin - (c_max - c)) <= 1e-12 * std::max(1.0, c_max)))
    Fail("margin", margin, "must equal c_max - c");
}

}  // namespace quadtune
