// Classic test functions for optimisers, as Problems with a movable optimum.
//
// With s the shift (the optimum's position for all but Rosenbrock, whose
// optimum is s + 1) and z = x - s, n the dimension:
//   sphere      f = sum z_i^2                                   box [-5.12, 5.12]^n
//   Rosenbrock  f = sum_{i<n-1} 100 (z_{i+1} - z_i^2)^2 + (1 - z_i)^2,  box [-5, 10]^n
//   Rastrigin   f = 10 n + sum z_i^2 - 10 cos(2 pi z_i)          box [-5.12, 5.12]^n
//   Ackley      f = -20 exp(-0.2 sqrt(mean z_i^2)) - exp(mean cos(2 pi z_i)) + 20 + e
//                                                               box [-32.768, 32.768]^n
//   Griewank    f = 1 + sum z_i^2 / 4000 - prod cos(z_i / sqrt(i + 1))   box [-600, 600]^n
// Every minimum value is 0. The box does not move with the shift, so a
// shifted optimum catches optimisers biased towards the box centre.
#pragma once

#include <Eigen/Core>
#include <string>

#include "quadtune/optim/problem.h"

namespace quadtune::optim {

enum class BenchmarkFunction { kSphere, kRosenbrock, kRastrigin, kAckley, kGriewank };
std::string ToString(BenchmarkFunction function);

// The unshifted functions themselves (minimum 0 at z = 0; Rosenbrock at z = 1).
double Sphere(const Eigen::VectorXd& z);
double Rosenbrock(const Eigen::VectorXd& z);
double Rastrigin(const Eigen::VectorXd& z);
double Ackley(const Eigen::VectorXd& z);
double Griewank(const Eigen::VectorXd& z);

class BenchmarkProblem : public FunctionProblem {
 public:
  // shift: empty for none, else one entry per dimension. Throws
  // std::invalid_argument if dimension < 1 (Rosenbrock: < 2), the shift has
  // the wrong size, or the shifted optimum leaves the box.
  BenchmarkProblem(BenchmarkFunction function, int dimension,
                   Eigen::VectorXd shift = Eigen::VectorXd());

  BenchmarkFunction function() const { return function_; }
  // Where the minimum (value 0) is.
  const Eigen::VectorXd& Optimum() const { return optimum_; }

 private:
  BenchmarkFunction function_;
  Eigen::VectorXd optimum_;
};

}  // namespace quadtune::optim
