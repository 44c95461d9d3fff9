#include "quadtune/optim/benchmark_functions.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace quadtune::optim {
namespace {

double HalfWidth(BenchmarkFunction f) {
  switch (f) {
    case BenchmarkFunction::kSphere:
    case BenchmarkFunction::kRastrigin: return 5.12;
    case BenchmarkFunction::kAckley: return 32.768;
    case BenchmarkFunction::kGriewank: return 600.0;
    case BenchmarkFunction::kRosenbrock: return 0.0;  // asymmetric box, handled below
  }
  return 0.0;
}

Eigen::VectorXd Lower(BenchmarkFunction f, int n) {
  return f == BenchmarkFunction::kRosenbrock ? Eigen::VectorXd::Constant(n, -5.0)
                                             : Eigen::VectorXd::Constant(n, -HalfWidth(f));
}
Eigen::VectorXd Upper(BenchmarkFunction f, int n) {
  return f == BenchmarkFunction::kRosenbrock ? Eigen::VectorXd::Constant(n, 10.0)
                                             : Eigen::VectorXd::Constant(n, HalfWidth(f));
}

double (*FunctionOf(BenchmarkFunction f))(const Eigen::VectorXd&) {
  switch (f) {
    case BenchmarkFunction::kSphere: return &Sphere;
    case BenchmarkFunction::kRosenbrock: return &Rosenbrock;
    case BenchmarkFunction::kRastrigin: return &Rastrigin;
    case BenchmarkFunction::kAckley: return &Ackley;
    case BenchmarkFunction::kGriewank: return &Griewank;
  }
  return &Sphere;
}

Eigen::VectorXd CheckedShift(BenchmarkFunction f, int n, Eigen::VectorXd shift) {
  if (n < 1 || (f == BenchmarkFunction::kRosenbrock && n < 2)) {
    throw std::invalid_argument(
        "Invalid BenchmarkProblem dimension = " + std::to_string(n) + " for " + ToString(f) +
        ": must be >= " + (f == BenchmarkFunction::kRosenbrock ? "2" : "1"));
  }
  if (shift.size() == 0) shift = Eigen::VectorXd::Zero(n);
  if (shift.size() != n) {
    throw std::invalid_argument("Invalid BenchmarkProblem shift: " + std::to_string(shift.size()) +
                                " entries for dimension " + std::to_string(n));
  }
  return shift;
}

}  // namespace

std::string ToString(BenchmarkFunction function) {
  switch (function) {
    case BenchmarkFunction::kSphere: return "sphere";
    case BenchmarkFunction::kRosenbrock: return "rosenbrock";
    case BenchmarkFunction::kRastrigin: return "rastrigin";
    case BenchmarkFunction::kAckley: return "ackley";
    case BenchmarkFunction::kGriewank: return "griewank";
  }
  return "unknown";
}

double Sphere(const Eigen::VectorXd& z) { return z.squaredNorm(); }

double Rosenbrock(const Eigen::VectorXd& z) {
  double f = 0.0;
  for (Eigen::Index i = 0; i + 1 < z.size(); ++i) {
    const double a = z[i + 1] - z[i] * z[i];
    const double b = 1.0 - z[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double Rastrigin(const Eigen::VectorXd& z) {
  double f = 10.0 * static_cast<double>(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    f += z[i] * z[i] - 10.0 * std::cos(2.0 * std::numbers::pi * z[i]);
  }
  return f;
}

double Ackley(const Eigen::VectorXd& z) {
  const double n = static_cast<double>(z.size());
  double cos_sum = 0.0;
  for (Eigen::Index i = 0; i < z.size(); ++i) cos_sum += std::cos(2.0 * std::numbers::pi * z[i]);
  return -20.0 * std::exp(-0.2 * std::sqrt(z.squaredNorm() / n)) - std::exp(cos_sum / n) + 20.0 +
         std::numbers::e;
}

double Griewank(const Eigen::VectorXd& z) {
  double product = 1.0;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    product *= std::cos(z[i] / std::sqrt(static_cast<double>(i + 1)));
  }
  return 1.0 + z.squaredNorm() / 4000.0 - product;
}

BenchmarkProblem::BenchmarkProblem(BenchmarkFunction function, int dimension, Eigen::VectorXd shift)
    : FunctionProblem(Lower(function, std::max(dimension, 1)),
                      Upper(function, std::max(dimension, 1)),
                      [f = FunctionOf(function), s = CheckedShift(function, dimension, shift)](
                          const Eigen::VectorXd& x) { return f(x - s); }),
      function_(function) {
  const Eigen::VectorXd s = CheckedShift(function, dimension, std::move(shift));
  optimum_ = function == BenchmarkFunction::kRosenbrock
                 ? Eigen::VectorXd(s + Eigen::VectorXd::Ones(dimension))
                 : s;
  const Eigen::VectorXd lower = LowerBounds();
  const Eigen::VectorXd upper = UpperBounds();
  for (int i = 0; i < dimension; ++i) {
    if (optimum_[i] < lower[i] || optimum_[i] > upper[i]) {
      std::ostringstream os;
      os << "Invalid BenchmarkProblem shift[" << i << "]: optimum " << optimum_[i]
         << " leaves the box [" << lower[i] << ", " << upper[i] << "]";
      throw std::invalid_argument(os.str());
    }
  }
}

}  // namespace quadtune::optim
