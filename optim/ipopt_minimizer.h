// Options of the Ipopt adapter and its entry point. Ipopt's types stay in
// ipopt_minimizer.cc; this header never includes Ipopt headers.
//
// The problem's constraints g(x) <= 0 become Ipopt constraints with bounds
// [-inf, 0]. Gradients of f and g come from central finite differences, all
// 2n points of one gradient evaluated as ONE batch (so they run in
// parallel); the Hessian is Ipopt's limited-memory (L-BFGS) approximation.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

struct IpoptOptions {
  // Independent starts sharing the evaluation budget, drawn as for NLopt:
  // RunOptions::initial_points first, then uniform draws from the seed.
  int starts = 1;
  // Central-difference step for coordinate i: h_i = relative_step *
  // max(|x_i|, 1). 6e-6 ~ cbrt(machine epsilon) balances truncation
  // (O(h^2)) against rounding (O(eps / h)) error. Near a bound the stencil
  // is clipped to the box and the difference divided by the clipped width.
  double finite_difference_relative_step = 6e-6;
  // Ipopt's convergence tolerance (its option "tol").
  double tolerance = 1e-9;
  // Passed to Ipopt verbatim (strings, integers or reals), after our own
  // settings, so they override them: {"mu_strategy", "adaptive"}. Defaults
  // set here: print_level = 0, sb = yes (no banner), hessian_approximation =
  // limited-memory, tol, max_iter (from RunOptions::max_iterations).
  std::map<std::string, std::variant<std::string, int, double>> ipopt_options;

  // Throws std::invalid_argument naming the first invalid field.
  void Validate() const;
  // As Validate, and refuses a budget that cannot run every start: each
  // start needs 2 n + 1 evaluations (one point and one gradient) before its
  // first step, so starts * (2 n + 1) > max_evaluations is an error (the
  // starts are not cut to fit: the run does what was asked or nothing).
  void Validate(int64_t max_evaluations, int dimension) const;
};

// Runs Ipopt from each start. The evaluation budget is hard: start k gets
// remaining / (starts - k) evaluations, checked inside every evaluation
// callback (a line search may try many points in one iteration), and a start
// whose share is spent stops there with status kMaxEvaluations. Throws
// std::invalid_argument for invalid options, Validate(max_evaluations, n)
// included. An exception thrown by the problem stops Ipopt and is rethrown
// here.
Result MinimizeIpopt(const Problem& problem, const RunOptions& run, const IpoptOptions& options,
                     const std::string& optimizer_name = "ipopt");

}  // namespace quadtune::optim
