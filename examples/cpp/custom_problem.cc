// A problem of one's own: quadtune's optimisers minimise anything that
// implements optim::Problem, quadrotor or not. Here the Rosenbrock valley
// shifted so that its minimum sits at x* = (1.5, -0.5), where f = 0:
//
//   f(x) = 100 (y1 - y0^2)^2 + (1 - y0)^2,   y = x - x* + (1, 1).
//
// A PSO run finds the valley; a Nelder-Mead run (NLopt, behind the same
// optim::Minimize) started from PSO's best point follows it to the bottom.
//
//   custom_problem            prints the best points and costs
#include <quadtune/optim/minimize.h>
#include <quadtune/optim/parallel_for.h>
#include <quadtune/optim/problem.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <span>

namespace {

namespace optim = quadtune::optim;

class ShiftedRosenbrock : public optim::Problem {
 public:
  int Dimension() const override { return 2; }
  Eigen::VectorXd LowerBounds() const override { return Eigen::VectorXd::Constant(2, -5.0); }
  Eigen::VectorXd UpperBounds() const override { return Eigen::VectorXd::Constant(2, 5.0); }

  // The whole batch at once, each result written at its own index: that is
  // what lets the optimiser spread a swarm over options.pool and still get
  // the same numbers at any thread count.
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override {
    optim::ParallelFor(options.pool, static_cast<int64_t>(xs.size()), [&](int64_t i) {
      const double f = Cost(xs[i]);
      out[i].cost = f;
      out[i].status =
          std::isfinite(f) ? optim::EvaluationStatus::kOk : optim::EvaluationStatus::kDiverged;
    });
  }

  static constexpr double kMinimum[2] = {1.5, -0.5};

 private:
  static double Cost(const Eigen::VectorXd& x) {
    const double y0 = x[0] - kMinimum[0] + 1.0;
    const double y1 = x[1] - kMinimum[1] + 1.0;
    return 100.0 * (y1 - y0 * y0) * (y1 - y0 * y0) + (1.0 - y0) * (1.0 - y0);
  }
};

void Print(const char* label, const optim::Result& r) {
  std::printf("%s: %s after %lld evaluations\n", label, optim::ToString(r.status).c_str(),
              static_cast<long long>(r.evaluations));
  std::printf("  best x = [%.10f, %.10f], f = %.6e\n", r.best_x[0], r.best_x[1], r.best_cost);
}

}  // namespace

int main() {
  try {
    const ShiftedRosenbrock problem;

    optim::OptimizerOptions pso;
    pso.optimizer = "pso";
    pso.seed = 7;  // every run is reproducible from its seed: there is no default
    pso.max_evaluations = 4000;
    pso.threads = 2;
    const optim::Result coarse = optim::Minimize(problem, pso);
    Print("pso", coarse);

    optim::OptimizerOptions polish;
    polish.optimizer = "nlopt:LN_NELDERMEAD";
    polish.seed = 7;
    polish.max_evaluations = 2000;
    polish.initial_points = {coarse.best_x};
    const optim::Result fine = optim::Minimize(problem, polish);
    Print("nelder-mead", fine);

    std::printf("minimum: x = [%.10f, %.10f] f = %.6e (exact: x* = [%.1f, %.1f], f = 0)\n",
                fine.best_x[0], fine.best_x[1], fine.best_cost, ShiftedRosenbrock::kMinimum[0],
                ShiftedRosenbrock::kMinimum[1]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_problem: %s\n", e.what());
    return 1;
  }
}
