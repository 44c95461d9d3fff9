// A constrained test problem with an analytic optimum, shared by the PSO,
// NLopt, Ipopt and Minimize tests:
//
//   minimise ||x - a||^2  subject to  n^T x <= b,   a outside the half-space,
//
// whose optimum is the projection x* = a - (n^T a - b) / ||n||^2 n. The
// constraint normal is oblique to every axis so coordinate-wise methods get
// no shortcut. a sits 0.1 outside the boundary: a small multiplier, which
// widens the wedge of feasible improvements population methods rely on.
#pragma once

#include <Eigen/Core>

#include "quadtune/optim/problem.h"

namespace quadtune::optim {

struct HalfSpaceProblem {
  Eigen::Vector3d n{1.0, 2.0, -1.0};
  double b = -1.0;
  // (1, -1, 0) is on the boundary: 1 - 2 - 0 = -1 = b.
  Eigen::Vector3d a = Eigen::Vector3d(1.0, -1.0, 0.0) + 0.1 * n.normalized();

  Eigen::VectorXd Optimum() const { return a - (n.dot(a) - b) / n.squaredNorm() * n; }
  double OptimalCost() const { return (Optimum() - a).squaredNorm(); }

  FunctionProblem Make() const {
    FunctionProblem p(Eigen::VectorXd::Constant(3, -5.0), Eigen::VectorXd::Constant(3, 5.0),
                      [a = a](const Eigen::VectorXd& x) { return (x - a).squaredNorm(); });
    p.AddConstraint("half_space",
                    [n = n, b = b](const Eigen::VectorXd& x) { return n.dot(x) - b; });
    return p;
  }
};

}  // namespace quadtune::optim
