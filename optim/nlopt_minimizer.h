// Options of the NLopt adapter and its entry point. NLopt's own types stay
// in nlopt_minimizer.cc; this header never includes nlopt.h.
//
// NLopt evaluates one point at a time: every objective call is a batch of
// one (no parallelism inside a start), and each evaluation is one iteration
// for RunOptions::max_iterations and the progress callback.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

struct NloptOptions {
  // NLopt's algorithm name without the NLOPT_ prefix: "LN_COBYLA",
  // "LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD", "GN_DIRECT_L", "GN_CRS2_LM",
  // "GN_ISRES", "GN_ESCH", "G_MLSL_LDS", ... Minimize fills it from
  // "nlopt:<ALG>". Gradient-based algorithms (LD_*, GD_*) are rejected:
  // problems here give no derivatives.
  std::string algorithm = "LN_COBYLA";
  // Local optimiser for algorithms that need one (G_MLSL, G_MLSL_LDS,
  // AUGLAG): a derivative-free local algorithm name.
  std::string local_algorithm = "LN_BOBYQA";
  // Independent starts of the algorithm, sharing the evaluation budget
  // (start k gets remaining / (starts - k) evaluations). Start points are
  // RunOptions::initial_points first, then uniform draws from the run's seed.
  // Global algorithms ignore the start point but each start reseeds NLopt.
  int starts = 1;
  // Relative tolerance on x (NLopt xtol_rel) and on f (ftol_rel) for the main
  // and local optimisers; 0 disables one. Small, so that budgets and targets
  // usually decide and local methods polish to ~1e-8.
  double x_relative_tolerance = 1e-10;
  double f_relative_tolerance = 1e-14;
  // Initial step of local methods as a fraction of each box width; 0 leaves
  // NLopt's own choice.
  double initial_step_fraction = 0.1;
  // Population of CRS2, ISRES, ESCH and MLSL; 0 leaves NLopt's default.
  int population = 0;

  // Throws std::invalid_argument naming the first invalid field; an unknown
  // algorithm name lists the valid ones.
  void Validate() const;
  // As Validate, and refuses more starts than max_evaluations (a start with
  // no evaluation would run nothing).
  void Validate(int64_t max_evaluations) const;
  // As Validate(max_evaluations), and refuses an algorithm that cannot take
  // the problem's constraints (MLSL: neither itself nor as AUGLAG's
  // subsidiary). The one place that rule lives: MinimizeNlopt calls it, and
  // a caller that must refuse before it starts (a command, before it makes
  // its output folder) calls it through OptimizerOptions::Validate(problem).
  void Validate(int64_t max_evaluations, const Problem& problem) const;
};

// Every NLopt algorithm name this adapter accepts (derivative-free ones).
std::vector<std::string> NloptAlgorithmNames();

// Runs NLopt. The evaluation budget is hard: start k gets remaining /
// (starts - k) evaluations (NLopt's maxeval), and the run-wide budget is
// checked after every evaluation, so no algorithm (population methods, MLSL's
// local searches, AUGLAG's subproblems) can exceed it. Inequality constraints go to the algorithm
// when it supports them (LN_COBYLA, GN_ISRES, GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, GN_AGS), otherwise
// through AUGLAG with the algorithm as its subsidiary optimiser; MLSL cannot take constraints
// either way and throws std::invalid_argument. An exception thrown by the problem stops NLopt and
// is rethrown here. NLopt's random generator (global to the process) is reseeded for each start
// from the run's seed, so concurrent NLopt runs are not reproducible.
Result MinimizeNlopt(const Problem& problem, const RunOptions& run, const NloptOptions& options,
                     const std::string& optimizer_name = "");

}  // namespace quadtune::optim
