// One entry point for every optimiser: Minimize(problem, options) with the
// optimiser chosen by name.
//
//   "pso"          particle swarm (optim/pso.h)
//   "cmaes"        CMA-ES, optionally with IPOP restarts (optim/cmaes.h)
//   "random"       uniform random search, the baseline (optim/random_search.h)
//   "nlopt:<ALG>"  any derivative-free NLopt algorithm (optim/nlopt_minimizer.h)
//   "ipopt"        Ipopt with finite-difference gradients (optim/ipopt_minimizer.h)
#pragma once

#include <string>
#include <vector>

#include "quadtune/optim/cmaes.h"
#include "quadtune/optim/ipopt_minimizer.h"
#include "quadtune/optim/nlopt_minimizer.h"
#include "quadtune/optim/problem.h"
#include "quadtune/optim/pso.h"
#include "quadtune/optim/random_search.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

// The common RunOptions (seed, budgets, target, threads, callback, starts)
// plus each optimiser's own options; only the chosen one's are used.
struct OptimizerOptions : RunOptions {
  // Which optimiser; see the list at the top of this file.
  std::string optimizer = "pso";
  PsoOptions pso;
  CmaesOptions cmaes;
  RandomSearchOptions random;
  // nlopt.algorithm is overwritten from the "nlopt:<ALG>" name.
  NloptOptions nlopt;
  IpoptOptions ipopt;

  // Throws std::invalid_argument naming the first invalid field; an unknown
  // optimizer name lists the valid ones. Budget rules are checked too, so
  // that a run never starts that could not do what was asked: PSO's
  // swarm_size <= max_evaluations, CMA-ES's first population (which
  // depends on n) <= max_evaluations, NLopt's starts <= max_evaluations and
  // Ipopt's starts * (2 n + 1) <= max_evaluations. Validate() assumes the
  // smallest problem (n = 1); Validate(n) checks for the problem's dimension.
  void Validate() const;
  void Validate(int dimension) const;
  // Every check Minimize makes before it evaluates anything: Validate(n)
  // for the problem's dimension, the run options against the problem (the
  // start points inside its bounds) and what the chosen optimiser needs of
  // the problem (NLopt's MLSL takes no constraints).
  void Validate(const Problem& problem) const;
};

// The optimiser names Minimize accepts ("nlopt:<ALG>" expanded).
std::vector<std::string> OptimizerNames();

// Minimises `problem` with options.optimizer. Throws std::invalid_argument
// for invalid options or problems; rethrows what the problem throws.
Result Minimize(const Problem& problem, const OptimizerOptions& options);

}  // namespace quadtune::optim
