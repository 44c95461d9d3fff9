// The Lyapunov bound on GAC's gain c (thesis 3.84-3.102, with the errors
// that docs/model.md section 8 lists corrected, and one more found here), as ONE
// function that both the reports and the tuner's constraint
// `c <= c_max(k_R, k_Omega)` call.
//
// On the domain D = {Psi < psi_bar < h1, r^T R^T v_i < beta_i < cos theta_i}
// (3.84) the adaptive law (3.94)-(3.95) makes V (3.96) non-increasing when
//
//   M = [[k_R c, -k_Omega c/2], [-k_Omega c/2, k_Omega - c lambda_M H]] > 0
//   <=>  0 < c < c_max_M = 4 k_R k_Omega / (k_Omega^2 + 4 k_R lambda_M H)   (3.102 corrected)
//
//   H = c_B ||E|| + 2 ||e_RA|| ||e_RB|| + c_A ||F||                        (3.93)
//   h1 = min(g_i + g_j), h2 = max((g_i - g_j)^2), h3 = max((g_i + g_j)^2)  (max, not min)
//   b1 = h1 / (h2 + h3),  ||e_RA|| <= sqrt(psi_bar / b1)                    (3.90)
//   ||E|| <= tr(G) / sqrt(2)                                                 (3.87)
//   ||e_RB|| <= sum_i sqrt(1 - beta_i^2) / (alpha (cos theta_i - beta_i))    (not sin theta_i)
//   ||F||  <= sum_i F_i, F_i = max(sqrt(P_i), S_i), where P_i is the printed
//             (3.89) with beta_i (it bounds ||F_i||^2, not ||F_i||) and
//             S_i = sqrt((c_i - beta_i)^2 + (1 - beta_i c_i)^2) / (alpha (c_i - beta_i)^2),
//             c_i = cos theta_i, the exact supremum of ||F_i||_F over x_i < beta_i.
//             sqrt(P_i) >= S_i whenever beta_i >= 0 (so F_i is docs/model.md's value
//             there); for beta_i < 0, (3.89) misses a cross term and is exceeded.
//   c_A = psi_bar,  c_B = 1 + sum_i -(1/alpha) ln((cos theta_i - beta_i) / (1 + cos theta_i))
//
// The second limit keeps V itself positive definite on D. With
// Psi >= b_Psi ||e_R||^2 on D, b_Psi = 1 / (sqrt(c_B / b1) + sqrt(c_A) ||e_RB||_max)^2
// (from ||e_R|| <= B ||e_RA|| + A ||e_RB||, ||e_RA||^2 <= A / b1, B >= 1),
//   V >= [||e_R|| ||e_Omega||] [[k_R b_Psi, -c lambda_M/2], [-c lambda_M/2, lambda_m/2]] [..]^T
// is positive definite iff c < c_max_V = sqrt(2 k_R b_Psi lambda_m) / lambda_M.
//
// What it certifies: only trajectories that stay inside D. A report must
// check that (GacMetrics does) before calling a positive margin a certificate.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "quadtune/core/gac_attitude_error.h"
#include "quadtune/core/linalg.h"

namespace quadtune {

// The domain (3.84): Psi < psi_bar and r^T R^T v_i < beta_i.
struct GacDomain {
  double psi_bar = 0.0;      // must lie in (0, h1)
  std::vector<double> beta;  // one per cone, each in (-1, cos theta_i)

  // beta_i = cos(theta_i + margin_i): the domain stops margin_i short of cone i.
  static GacDomain FromMargins(double psi_bar, std::span<const GacCone> cones,
                               const std::vector<double>& margins_rad);
};

struct GacBoundOptions {
  // Include c_max_V (V positive definite) in c_max and the margin. The
  // thesis states only (3.102); the journal adds this second limit.
  bool include_positivity_limit = true;
};

// Every constant of the bound, for reports and for the tuner.
struct GacLyapunovBound {
  // Echoed inputs.
  double k_R = 0.0, k_Omega = 0.0, c = 0.0;
  double lambda_M = 0.0, lambda_m = 0.0;  // largest and smallest eigenvalue of J
  double psi_bar = 0.0;
  std::vector<double> beta;
  // The corrected constants.
  double h1 = 0.0, h2 = 0.0, h3 = 0.0, b1 = 0.0;
  double E_bound = 0.0;     // ||E|| <= tr(G)/sqrt(2)
  double e_RA_bound = 0.0;  // sqrt(psi_bar / b1)
  std::vector<double> e_RB_bound_per_cone, F_bound_per_cone;
  double e_RB_bound = 0.0;  // sum of the per-cone bounds
  double F_bound = 0.0;
  double c_A = 0.0, c_B = 0.0;
  double H = 0.0;        // (3.93)
  double c_max_M = 0.0;  // M positive definite (3.102, corrected)
  double b_Psi = 0.0;    // Psi >= b_Psi ||e_R||^2 on D
  double c_max_V = 0.0;  // V positive definite
  double c_max = 0.0;    // the smallest of the included limits
  double margin = 0.0;   // c_max - c: > 0 means c satisfies every included limit
  std::vector<std::string> limits_included;  // names of the limits in c_max

  bool Satisfied() const { return margin > 0.0; }
  // Re-checks that every constant is finite and has its sign; throws
  // std::invalid_argument naming the first that is not.
  void Validate() const;
};

// Computes the bound for gains (k_R, k_Omega, c), the inertia J (symmetric
// positive definite; lambda_M, lambda_m are its extreme eigenvalues), diag(G),
// the cones, alpha and the domain. Throws std::invalid_argument for
// non-positive gains, psi_bar outside (0, h1), a beta_i outside
// (-1, cos theta_i), or a beta count that differs from the cone count.
GacLyapunovBound ComputeGacLyapunovBound(double k_R, double k_Omega, double c,
                                         const Mat3<double>& inertia, const Vec3<double>& G,
                                         std::span<const GacCone> cones, double alpha,
                                         const GacDomain& domain,
                                         const GacBoundOptions& options = {});

}  // namespace quadtune
