// pagmo2's cmaes for bench/cmaes_peer.cc, in a translation unit of its own
// compiled for the generic x86-64 that Debian's libpagmo was built for:
// pagmo::cmaes holds Eigen members, and Eigen's allocation alignment depends
// on the instruction set (-march=native's AVX-512 asks for 64 bytes), so an
// object built inline here under quadtune's flags would be freed by the
// library under another alignment rule. Only plain types cross this file's
// interface.
#include "bench/cmaes_peer_pagmo.h"

#include <cstdlib>
#include <iostream>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace {

const PeerObjective* g_objective = nullptr;

struct Udp {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {g_objective->f(x.data(), static_cast<int>(x.size()), g_objective->context)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(g_objective->n, -g_objective->box),
            pagmo::vector_double(g_objective->n, g_objective->box)};
  }
};

}  // namespace

double PagmoCmaesBest(const PeerObjective& objective, int lambda, double sigma0, long long budget,
                      unsigned seed) {
  g_objective = &objective;
  pagmo::problem problem{Udp{}};
  // The first mean is the best of the population: lambda copies of the
  // centre put it there, and count in the budget.
  pagmo::population pop(problem, 0u, seed);
  for (int i = 0; i < lambda; ++i) pop.push_back(pagmo::vector_double(objective.n, 0.0));
  const unsigned generations = static_cast<unsigned>(budget / lambda - 1);
  // gen, cc, cs, c1, cmu (-1: the defaults), sigma0 (of the box width),
  // ftol = xtol = 0 (off), memory off, force_bounds on, seed.
  pagmo::algorithm algo{
      pagmo::cmaes(generations, -1, -1, -1, -1, sigma0, 0.0, 0.0, false, true, seed)};
  pop = algo.evolve(pop);
  // The same budget as quadtune's, counted by pagmo itself.
  const unsigned long long expected =
      (generations + 1ull) * static_cast<unsigned long long>(lambda);
  if (pop.get_problem().get_fevals() != expected) {
    std::cerr << "pagmo evaluated " << pop.get_problem().get_fevals() << " points, not " << expected
              << "\n";
    std::exit(1);
  }
  return pop.champion_f()[0];
}
