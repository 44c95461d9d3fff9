// quadtune's CMA-ES against pagmo2's cmaes at equal settings on shifted and
// rotated test functions; scripts/cmaes_peer.py adds the `cmaes` Python
// library (its numpy functions checked against the values printed here) and
// writes results/cmaes_peer/. Built only where find_package(Pagmo) succeeds.
//
//   cmaes_peer SEEDS
//
// prints one JSON object: for every function and dimension, its shift and
// rotation (so that other implementations can rebuild it), f at a few check
// points, and the final best f of SEEDS runs (seeds 1..SEEDS) of
//   quadtune:        optim::MinimizeCmaes, classic weights (active = false),
//                    boundary: reflect (the default);
//   quadtune_active: the same with the tutorial's negative weights;
//   quadtune_resample, quadtune_active_resample: both with boundary: resample;
//   pagmo:           pagmo::cmaes (classic weights, force_bounds).
// Equal settings: lambda = 4 + floor(3 ln n), sigma0 = 0.3 of the box width,
// the first mean at the box centre, the same budget of evaluations, the box
// [-5, 5]^n, stop criteria off (the budget ends every run). pagmo's mean
// starts at the best of its initial population, so that population is
// lambda copies of the centre, evaluated and counted in its budget: pagmo
// runs budget / lambda - 1 generations after it.
#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "bench/cmaes_peer_pagmo.h"
#include "quadtune/optim/benchmark_functions.h"
#include "quadtune/optim/cmaes.h"

namespace {

using quadtune::optim::CmaesOptions;
using quadtune::optim::FunctionProblem;
using quadtune::optim::RunOptions;

constexpr double kBox = 5.0;

struct TestFunction {
  std::string name;
  int n = 0;
  Eigen::VectorXd shift;     // the optimum (all f_min = 0)
  Eigen::MatrixXd rotation;  // identity when not rotated
  int64_t budget = 0;
  // f of z = R (x - shift)
  std::function<double(const Eigen::VectorXd&)> of_z;

  double operator()(const Eigen::VectorXd& x) const { return of_z(rotation * (x - shift)); }
};

double Ellipsoid(const Eigen::VectorXd& z) {
  const int n = static_cast<int>(z.size());
  double f = 0.0;
  for (int i = 0; i < n; ++i) f += std::pow(10.0, 6.0 * i / (n - 1)) * z[i] * z[i];
  return f;
}

std::vector<TestFunction> Functions() {
  std::vector<TestFunction> out;
  for (int n : {5, 10}) {
    std::mt19937_64 rng(1000 + n);  // std:: distributions: the values are printed
    std::uniform_real_distribution<double> uniform(-3.0, 3.0);
    std::normal_distribution<double> normal;
    Eigen::VectorXd shift(n);
    for (int i = 0; i < n; ++i) shift[i] = uniform(rng);
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
    const Eigen::MatrixXd rotation = Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ();
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
    const int64_t budget = 500 * n;
    out.push_back({"sphere", n, shift, identity, budget, quadtune::optim::Sphere});
    out.push_back({"rotated_ellipsoid", n, shift, rotation, budget, Ellipsoid});
    // Rosenbrock's optimum is at z = 1: shift - 1 puts it at `shift`.
    out.push_back({"rosenbrock", n, shift - Eigen::VectorXd::Ones(n), identity, budget,
                   quadtune::optim::Rosenbrock});
    out.push_back({"rotated_rastrigin", n, shift, rotation, budget, quadtune::optim::Rastrigin});
  }
  return out;
}

int Lambda(int n) { return CmaesOptions{}.PopulationFor(n); }

double RunQuadtune(const TestFunction& f, uint64_t seed, bool active, bool resample) {
  const FunctionProblem problem(Eigen::VectorXd::Constant(f.n, -kBox),
                                Eigen::VectorXd::Constant(f.n, kBox), f);
  RunOptions run;
  run.seed = seed;
  run.max_evaluations = f.budget;
  CmaesOptions o;
  o.active = active;
  o.boundary = resample ? CmaesOptions::Boundary::kResample : CmaesOptions::Boundary::kReflect;
  o.initial_sigma = 0.3;
  o.tol_fun = o.tol_x = 0.0;
  o.max_condition = INFINITY;
  return quadtune::optim::MinimizeCmaes(problem, run, o).best_cost;
}

double Call(const double* x, int n, void* context) {
  return (*static_cast<const TestFunction*>(context))(Eigen::Map<const Eigen::VectorXd>(x, n));
}

double RunPagmo(const TestFunction& f, uint64_t seed) {
  const PeerObjective objective{f.n, kBox, Call, const_cast<TestFunction*>(&f)};
  return PagmoCmaesBest(objective, Lambda(f.n), 0.3, f.budget, static_cast<unsigned>(seed));
}

void PrintVector(const Eigen::VectorXd& v) {
  std::printf("[");
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf("%s%.17g", i ? ", " : "", v[i]);
  std::printf("]");
}

void PrintRuns(const char* name, const std::vector<double>& values, bool last = false) {
  std::printf("      \"%s\": [", name);
  for (size_t i = 0; i < values.size(); ++i) std::printf("%s%.17g", i ? ", " : "", values[i]);
  std::printf("]%s\n", last ? "" : ",");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: cmaes_peer SEEDS\n";
    return 2;
  }
  const int seeds = std::stoi(argv[1]);
  const std::vector<TestFunction> functions = Functions();
  std::printf("{\n  \"box\": %.17g,\n  \"sigma0\": 0.3,\n  \"seeds\": %d,\n  \"functions\": [\n",
              kBox, seeds);
  for (size_t k = 0; k < functions.size(); ++k) {
    const TestFunction& f = functions[k];
    std::printf("    {\n      \"name\": \"%s\", \"n\": %d, \"lambda\": %d, \"budget\": %lld,\n",
                f.name.c_str(), f.n, Lambda(f.n), static_cast<long long>(f.budget));
    std::printf("      \"shift\": ");
    PrintVector(f.shift);
    std::printf(",\n      \"rotation\": [");
    for (int i = 0; i < f.n; ++i) {
      std::printf("%s", i ? ", " : "");
      PrintVector(f.rotation.row(i).transpose());
    }
    std::printf("],\n      \"check_points\": [");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> uniform(-kBox, kBox);
    std::vector<double> check_values;
    for (int p = 0; p < 3; ++p) {
      Eigen::VectorXd x(f.n);
      for (int i = 0; i < f.n; ++i) x[i] = uniform(rng);
      std::printf("%s", p ? ", " : "");
      PrintVector(x);
      check_values.push_back(f(x));
    }
    std::printf("],\n");
    PrintRuns("check_values", check_values);
    std::vector<double> ours, ours_active, ours_resample, ours_active_resample, pagmo;
    for (int s = 1; s <= seeds; ++s) {
      ours.push_back(RunQuadtune(f, s, false, false));
      ours_active.push_back(RunQuadtune(f, s, true, false));
      ours_resample.push_back(RunQuadtune(f, s, false, true));
      ours_active_resample.push_back(RunQuadtune(f, s, true, true));
      pagmo.push_back(RunPagmo(f, s));
    }
    PrintRuns("quadtune", ours);
    PrintRuns("quadtune_active", ours_active);
    PrintRuns("quadtune_resample", ours_resample);
    PrintRuns("quadtune_active_resample", ours_active_resample);
    PrintRuns("pagmo", pagmo, true);
    std::printf("    }%s\n", k + 1 < functions.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
