// CMA-ES: the (mu/mu_w, lambda) covariance matrix adaptation evolution
// strategy with cumulative step-size adaptation, written from the equations
// and default parameters of
//
//   N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772
//   (2016), Table 1 (defaults) and Fig. 6 / Appendix A (the update),
//
// with optional IPOP restarts (A. Auger and N. Hansen, "A Restart CMA
// Evolution Strategy With Increasing Population Size", CEC 2005).
//
// Coordinates. The strategy works in the box normalised to [0, 1]^n,
// u = (x - lower) / (upper - lower), so one sigma means the same fraction of
// every parameter's range (quadtune's log-scale gains arrive already as
// log10 through optim::TransformedProblem). The first mean is
// RunOptions::initial_points[0] when given, else the box centre; sigma starts
// at initial_sigma (a fraction of the box width, 0.3 by default), C = I.
//
// One generation, with lambda = population (default 4 + floor(3 ln n)),
// mu = floor(lambda / 2) and z_k ~ N(0, I) drawn in a fixed order:
//
//   y_k = B D z_k,  u_k = m + sigma y_k,  x_k = u_k brought into the box
//                                          (Bounds below)
//   all lambda x_k evaluated in ONE Problem::EvaluateBatch call
//   ranked best first (see Ranking below): y_{1:lambda}, ..., y_{lambda:lambda}
//   y_w = sum_{i<=mu} w_i y_{i:lambda},  m <- m + sigma y_w
//   p_s <- (1 - c_s) p_s + sqrt(c_s (2 - c_s) mu_eff) C^{-1/2} y_w
//   h_s = [ |p_s| / sqrt(1 - (1 - c_s)^(2 (g + 1))) < (1.4 + 2 / (n + 1)) E|N(0, I)| ]
//   p_c <- (1 - c_c) p_c + h_s sqrt(c_c (2 - c_c) mu_eff) y_w
//   C <- (1 + c_1 (1 - h_s) c_c (2 - c_c) - c_1 - c_mu sum_j w_j) C
//        + c_1 p_c p_c^T + c_mu sum_i w'_i y_{i:lambda} y_{i:lambda}^T
//   sigma <- sigma exp((c_s / d_s) (|p_s| / E|N(0, I)| - 1))
//
// with the tutorial's defaults: w_i proportional to ln((lambda + 1) / 2) -
// ln i, positive for i <= mu and summing to 1; mu_eff = 1 / sum w_i^2;
// c_s = (mu_eff + 2) / (n + mu_eff + 5); d_s = 1 + 2 max(0, sqrt((mu_eff -
// 1) / (n + 1)) - 1) + c_s; c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n);
// c_1 = 2 / ((n + 1.3)^2 + mu_eff); c_mu = min(1 - c_1, 2 (mu_eff - 2 +
// 1 / mu_eff) / ((n + 2)^2 + mu_eff)); E|N(0, I)| ~ sqrt(n) (1 - 1 / (4 n) +
// 1 / (21 n^2)). By default the weights of ranks > mu are 0 (the classic
// (mu/mu_w, lambda) strategy, w'_i = w_i); with `active` they are the
// tutorial's negative weights (scaled by min(1 + c_1 / c_mu, 1 + 2 mu_eff^- /
// (mu_eff + 2), (1 - c_1 - c_mu) / (n c_mu)) over their sum) and w'_i = w_i n
// / |C^{-1/2} y_i|^2 for them. B and D (C = B D^2 B^T) are recomputed every
// max(1, floor(1 / (10 n (c_1 + c_mu)))) generations, the tutorial's lazy
// update, which keeps the cost O(n^2) a sample for large n.
//
// Bounds, two methods (`boundary`):
//
// kReflect (default): every coordinate of u_k outside [0, 1] is mirrored
// back into it (periodic reflection, so any overshoot lands inside) and the
// mirrored point is evaluated; the update uses the sample y_k as drawn. The
// strategy is then plain CMA-ES on f(Reflect(u)), a function on all of R^n
// whose minima are exactly the mirror images of f's minima in the box: an
// optimum on or beyond a bound becomes the tip of a V, which CMA-ES
// converges on, and step size and covariance see unbiased Gaussian steps.
// The mean may leave the box (no point outside it is ever evaluated). Its
// weakness: where the mean crosses a face, the mirrored landscape has a
// crease (a sharp ridge for a rotated, ill-conditioned f), which slows the
// strategy (results/cmaes_peer/: rotated ellipsoids with sigma0 = 0.3).
//
// kResample: a sample outside the box is redrawn up to 100 times, then
// clipped, and the update uses the evaluated point, y_k = (u_k - m) /
// sigma (the `cmaes` Python library's method; pagmo2 clips). The mean stays
// in the box, and on optima inside it this is faster on rotated functions;
// but with an optimum on or beyond a bound the repaired steps all point
// inwards, the path p_s grows, sigma inflates while C shrinks, and the run
// stalls short of the bound (measured: 0.02 to 0.4 of the box after 4000
// evaluations in 4-D, where kReflect gets within 1e-6).
//
// (Updating with the unrepaired sample and a penalised cost instead would
// need a penalty weight tuned per problem.)
//
// Ranking: Deb's rules, as PSO uses them (DebBetter in optim/run_tracker.h):
// feasible points (total violation <= constraint_tolerance) first, by cost
// (a diverged cost is +inf); then infeasible ones by total violation alone,
// their costs never computed (EvaluateOptions::skip_cost_when_infeasible).
// Ties keep the sampling order, so the ranking is a function of the values.
//
// Early stopping: none; the strategy passes no thresholds. The update uses
// the order of the mu best points of the generation (and with `active`, of
// all lambda), and the threshold of a point would have to be a cost that
// provably keeps it out of the mu best of its own generation, whose values
// are unknown when the batch is sent: any finite threshold t could be met by
// a generation in which fewer than mu points cost less than t, and the point
// stopped at t would then have been selected, with an unknown cost and rank.
// The best-so-far is such a t (a generation need not improve on it). The
// only exact thresholds are +inf, so none are passed.
//
// Stopping, per run (each off at 0): TolFun, the range of the best costs of
// the last 10 + ceil(30 n / lambda) generations and of every cost of the
// current one is below tol_fun (only when all of them are feasible and
// finite); TolX, sigma sqrt(C_ii) and sigma |p_c,i| are below tol_x for every
// i (in box widths); ConditionCov, the condition number of C exceeds
// max_condition; and a step size that is no longer a positive finite number.
// With restarts = 0 (the default: one run, as the peer libraries do) such a
// stop ends the run with Status::kConverged. With restarts = N, the first N
// such stops start a fresh strategy (IPOP) with twice the population, the
// mean at the next of RunOptions::initial_points or else drawn uniformly in
// the box, sigma = initial_sigma, C = I. The budget is hard, as for PSO: a
// generation that would exceed max_evaluations is never started (the run
// ends with kMaxEvaluations), also when a restart's doubled population does
// not fit in what is left.
//
// Each generation is one Problem::EvaluateBatch call. All random numbers
// come from one std::mt19937_64 seeded with the run's seed, drawn on the
// calling thread in a fixed order (optim/random.h's portable draws, normals
// by Box-Muller), and every update runs on the calling thread, so a seed
// gives the same history at any thread count.
#pragma once

#include <cstdint>
#include <string>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

struct CmaesOptions {
  // lambda, points per generation and per batch evaluation; 0 takes the
  // tutorial's default 4 + floor(3 ln n). At least 2 (mu = lambda / 2 >= 1).
  int population = 0;
  // Initial step size sigma as a fraction of the box width, in (0, 1].
  // 0.3 puts the 2-sigma range (95% of the first samples per coordinate)
  // at +-0.6 of the box from the centre: a broad first search.
  double initial_sigma = 0.3;
  // Negative weights for the lambda - mu worst points ("active" CMA, the
  // tutorial's 2016 default). Off: the classic (mu/mu_w, lambda) strategy,
  // which learns only from the selected points.
  bool active = false;
  enum class Boundary {
    kReflect,   // mirror into the box, update with the drawn sample
    kResample,  // redraw (then clip), update with the evaluated point
  };
  // How samples outside the box are handled (see the file comment).
  Boundary boundary = Boundary::kReflect;
  // IPOP restarts after a stop criterion fires, each with twice the
  // previous population; 0: one run.
  int restarts = 0;
  // TolFun: absolute range of recent costs (see the file comment); 0: off.
  double tol_fun = 1e-12;
  // TolX: in box widths (normalised coordinates); 0: off.
  double tol_x = 1e-12;
  // ConditionCov: largest over smallest eigenvalue of C; +inf: off.
  double max_condition = 1e14;

  // Throws std::invalid_argument naming the first invalid field, e.g.
  // "Invalid CmaesOptions::population = 1: must be 0 (default) or >= 2".
  void Validate() const;
  // The first run's lambda for an n-dimensional problem.
  int PopulationFor(int dimension) const;
};

// Minimises `problem` with CMA-ES. Throws std::invalid_argument for invalid
// options (including max_evaluations < the first population, more
// initial_points than runs) and rethrows whatever the problem throws.
Result MinimizeCmaes(const Problem& problem, const RunOptions& run, const CmaesOptions& options,
                     const std::string& optimizer_name = "cmaes");

}  // namespace quadtune::optim
