// pagmo2's cmaes behind plain types (see bench/cmaes_peer_pagmo.cc for why).
#pragma once

// f(x, n, context) on the box [-box, box]^n.
struct PeerObjective {
  int n = 0;
  double box = 0.0;
  double (*f)(const double* x, int n, void* context) = nullptr;
  void* context = nullptr;
};

// The best f of one pagmo::cmaes run: lambda points a generation, sigma0 of
// the box width, the first mean at the box centre, `budget` evaluations in
// all (the first lambda at the centre), clipping at the bounds.
double PagmoCmaesBest(const PeerObjective& objective, int lambda, double sigma0, long long budget,
                      unsigned seed);
