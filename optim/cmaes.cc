#include "quadtune/optim/cmaes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "quadtune/core/check.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/random.h"
#include "quadtune/optim/run_tracker.h"

namespace quadtune::optim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Boundary::kResample: redraws of a sample outside the box before it is
// clipped (the `cmaes` Python library's default, n_max_resampling).
constexpr int kMaxResamples = 100;

// Standard normal draws by Box-Muller from the run's engine, both values of
// each pair used in turn, so the sequence is a function of the seed alone.
class NormalSource {
 public:
  explicit NormalSource(std::mt19937_64& rng) : rng_(rng) {}
  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform01(rng_);  // (0, 1]: the log is finite
    const double u2 = Uniform01(rng_);
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64& rng_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// Mirrors u into [0, 1] (periodically, so any overshoot lands inside).
double Reflect(double u) {
  if (u >= 0.0 && u <= 1.0) return u;
  const double v = u - 2.0 * std::floor(u / 2.0);  // [0, 2)
  return std::clamp(v <= 1.0 ? v : 2.0 - v, 0.0, 1.0);
}

// The strategy parameters of Hansen's Table 1 for n and lambda.
struct Parameters {
  int lambda = 0;
  int mu = 0;
  Eigen::VectorXd weights;  // lambda entries; positive ones sum to 1
  double weight_sum = 0.0;  // sum of all weights (1 without negative ones)
  double mu_eff = 0.0;
  double c_sigma = 0.0, d_sigma = 0.0, c_c = 0.0, c_1 = 0.0, c_mu = 0.0;
  double chi_n = 0.0;  // E|N(0, I)|
  int eigen_interval = 1;

  Parameters(int n, int lambda_, bool active) : lambda(lambda_), mu(lambda_ / 2) {
    Eigen::VectorXd raw(lambda);
    for (int i = 0; i < lambda; ++i) raw[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
    const double positive = raw.head(mu).sum();
    mu_eff = positive * positive / raw.head(mu).squaredNorm();
    const double nd = n;
    c_sigma = (mu_eff + 2.0) / (nd + mu_eff + 5.0);
    d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (nd + 1.0)) - 1.0) + c_sigma;
    c_c = (4.0 + mu_eff / nd) / (nd + 4.0 + 2.0 * mu_eff / nd);
    constexpr double kAlphaCov = 2.0;
    c_1 = kAlphaCov / ((nd + 1.3) * (nd + 1.3) + mu_eff);
    c_mu = std::min(1.0 - c_1, kAlphaCov * (mu_eff - 2.0 + 1.0 / mu_eff) /
                                   ((nd + 2.0) * (nd + 2.0) + kAlphaCov * mu_eff / 2.0));
    chi_n = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
    weights = Eigen::VectorXd::Zero(lambda);
    for (int i = 0; i < mu; ++i) weights[i] = raw[i] / positive;
    // Ranks past mu (odd lambda: the middle rank's raw weight is 0 too).
    const int tail = lambda - mu;
    if (active && tail > 0 && c_mu > 0.0) {
      const double negative = -raw.tail(tail).sum();  // sum |w'_j| over negative ones
      if (negative > 0.0) {
        const double mu_eff_minus = negative * negative / raw.tail(tail).squaredNorm();
        const double alpha = std::min({1.0 + c_1 / c_mu, 1.0 + 2.0 * mu_eff_minus / (mu_eff + 2.0),
                                       (1.0 - c_1 - c_mu) / (nd * c_mu)});
        for (int i = mu; i < lambda; ++i) weights[i] = alpha * raw[i] / negative;
      }
    }
    weight_sum = weights.sum();
    // Generations between decompositions (the tutorial's 1 / (10 n (c_1 +
    // c_mu)), at least 1).
    const double interval = 1.0 / ((c_1 + c_mu) * nd * 10.0);
    eigen_interval = std::max(1, static_cast<int>(std::floor(interval)));
  }
};

// Where a candidate ranks under Deb's rules: feasible by cost, then
// infeasible by violation, then not evaluated; NaNs count as +inf so that
// the order is a strict weak one.
struct RankKey {
  int group = 0;
  double value = 0.0;
};

RankKey KeyOf(const Evaluation& e, double tolerance) {
  if (e.status == EvaluationStatus::kNotEvaluated) return {2, 0.0};
  const double v = TotalViolation(e.constraints);
  if (!(v <= tolerance)) return {1, std::isnan(v) ? INFINITY : v};
  const double c = e.status == EvaluationStatus::kOk && !std::isnan(e.cost) ? e.cost : INFINITY;
  return {0, c};
}

// One run of the strategy (a restart begins a new one).
struct Strategy {
  Parameters p;
  Eigen::VectorXd mean;
  double sigma;
  Eigen::MatrixXd C, B, inv_sqrt_C;
  Eigen::VectorXd D;  // square roots of C's eigenvalues
  Eigen::VectorXd p_sigma, p_c;
  int64_t generation = 0;     // generations of this run done
  int64_t eigen_at = 0;       // generation of the last decomposition
  std::deque<double> recent;  // best cost of the last generations (TolFun)
  size_t tol_fun_window = 0;

  Strategy(int n, int lambda, bool active, Eigen::VectorXd m, double sigma0)
      : p(n, lambda, active),
        mean(std::move(m)),
        sigma(sigma0),
        C(Eigen::MatrixXd::Identity(n, n)),
        B(Eigen::MatrixXd::Identity(n, n)),
        inv_sqrt_C(Eigen::MatrixXd::Identity(n, n)),
        D(Eigen::VectorXd::Ones(n)),
        p_sigma(Eigen::VectorXd::Zero(n)),
        p_c(Eigen::VectorXd::Zero(n)) {
    tol_fun_window = 10 + static_cast<size_t>(std::ceil(30.0 * n / lambda));
  }

  // C = B D^2 B^T, C symmetrised first (the update keeps it so up to
  // rounding). Eigenvalues below 0 from rounding are clipped to 0.
  void Decompose() {
    C = 0.5 * (C + C.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(C);
    B = solver.eigenvectors();
    D = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Eigen::VectorXd inv = D.unaryExpr([](double d) { return d > 0.0 ? 1.0 / d : 0.0; });
    inv_sqrt_C = B * inv.asDiagonal() * B.transpose();
    eigen_at = generation;
  }
};

}  // namespace

void CmaesOptions::Validate() const {
  constexpr const char* kStruct = "CmaesOptions";
  CheckThat(population == 0 || population >= 2, kStruct, "population", population,
            "must be 0 (default) or >= 2");
  CheckIn(kStruct, "initial_sigma", initial_sigma, 0.0, 1.0, Ends::kOpenClosed);
  CheckThat(restarts >= 0, kStruct, "restarts", restarts, "must be >= 0 (0 = off)");
  CheckNonNegative(kStruct, "tol_fun", tol_fun);
  CheckNonNegative(kStruct, "tol_x", tol_x);
  CheckGt(kStruct, "max_condition", max_condition, 1.0);
}

int CmaesOptions::PopulationFor(int dimension) const {
  if (population > 0) return population;
  return 4 + static_cast<int>(std::floor(3.0 * std::log(std::max(dimension, 1))));
}

Result MinimizeCmaes(const Problem& problem, const RunOptions& run, const CmaesOptions& options,
                     const std::string& optimizer_name) {
  run.Validate(problem);
  options.Validate();
  const int n = problem.Dimension();
  int64_t lambda = options.PopulationFor(n);
  if (run.max_evaluations < lambda) {
    throw std::invalid_argument(
        "Invalid RunOptions::max_evaluations = " + std::to_string(run.max_evaluations) +
        ": must be >= the CMA-ES population = " + std::to_string(lambda));
  }
  if (run.initial_points.size() > static_cast<size_t>(options.restarts) + 1) {
    throw std::invalid_argument(
        "Invalid RunOptions::initial_points: " + std::to_string(run.initial_points.size()) +
        " points exceed the CmaesOptions::restarts + 1 = " + std::to_string(options.restarts + 1) +
        " runs that start from them");
  }

  const Eigen::VectorXd lower = problem.LowerBounds();
  const Eigen::VectorXd upper = problem.UpperBounds();
  const Eigen::VectorXd width = upper - lower;
  const double tol = run.constraint_tolerance;
  auto to_unit = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd u(n);
    for (int d = 0; d < n; ++d) u[d] = width[d] > 0.0 ? (x[d] - lower[d]) / width[d] : 0.5;
    return u;
  };

  const bool resample = options.boundary == CmaesOptions::Boundary::kResample;
  ThreadPool pool(run.threads);
  EvaluateOptions evaluate_options;
  evaluate_options.skip_cost_when_infeasible = problem.NumConstraints() > 0;
  evaluate_options.constraint_tolerance = tol;
  evaluate_options.pool = &pool;
  // No thresholds (see the header): evaluate_options.thresholds stays empty.
  RunTracker tracker(problem, run, optimizer_name);
  std::mt19937_64 rng(*run.seed);
  NormalSource normal(rng);

  auto start_mean = [&](size_t k) {
    if (k < run.initial_points.size()) return to_unit(run.initial_points[k]);
    if (k == 0) return Eigen::VectorXd::Constant(n, 0.5).eval();
    Eigen::VectorXd u(n);
    for (int d = 0; d < n; ++d) u[d] = Uniform01(rng);
    return u;
  };

  int restarts_done = 0;
  Strategy s(n, static_cast<int>(lambda), options.active, start_mean(0), options.initial_sigma);
  std::vector<Eigen::VectorXd> z, y, u, x;
  std::vector<Evaluation> evaluations;
  std::vector<int> order;
  std::vector<RankKey> keys;
  std::optional<Status> stop;
  std::string converged_why;

  while (!stop) {
    const int L = s.p.lambda;
    z.assign(L, Eigen::VectorXd(n));
    y.assign(L, Eigen::VectorXd(n));
    u.assign(L, Eigen::VectorXd(n));
    x.assign(L, Eigen::VectorXd(n));
    for (int k = 0; k < L; ++k) {
      for (int d = 0; d < n; ++d) z[k][d] = normal.Next();
      y[k] = s.B * s.D.cwiseProduct(z[k]);
      u[k] = s.mean + s.sigma * y[k];
      if (resample) {
        // Redraw until inside, then clip; the update learns from the
        // point evaluated (see the header).
        auto inside = [&] { return (u[k].array() >= 0.0).all() && (u[k].array() <= 1.0).all(); };
        for (int t = 0; t < kMaxResamples && !inside(); ++t) {
          for (int d = 0; d < n; ++d) z[k][d] = normal.Next();
          y[k] = s.B * s.D.cwiseProduct(z[k]);
          u[k] = s.mean + s.sigma * y[k];
        }
        u[k] = u[k].cwiseMax(0.0).cwiseMin(1.0);
        y[k] = (u[k] - s.mean) / s.sigma;
      }
      // Reflect: the update learns from y_k, the sample as drawn; only the
      // point evaluated is mirrored into the box (see the header).
      for (int d = 0; d < n; ++d)
        x[k][d] = std::clamp(lower[d] + Reflect(u[k][d]) * width[d], lower[d], upper[d]);
    }
    evaluations.assign(L, Evaluation{});
    problem.EvaluateBatch(x, evaluations, evaluate_options);
    for (int k = 0; k < L; ++k) tracker.Record(x[k], evaluations[k]);

    keys.resize(L);
    for (int k = 0; k < L; ++k) keys[k] = KeyOf(evaluations[k], tol);
    order.resize(L);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (keys[a].group != keys[b].group) return keys[a].group < keys[b].group;
      return keys[a].value < keys[b].value;
    });

    // Mean and evolution paths.
    Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < s.p.mu; ++i) y_w += s.p.weights[i] * y[order[i]];
    s.mean += s.sigma * y_w;
    const double cs = s.p.c_sigma;
    s.p_sigma =
        (1.0 - cs) * s.p_sigma + std::sqrt(cs * (2.0 - cs) * s.p.mu_eff) * s.inv_sqrt_C * y_w;
    const double ps_norm = s.p_sigma.norm();
    const double decay = 1.0 - std::pow(1.0 - cs, 2.0 * static_cast<double>(s.generation + 1));
    const bool h_sigma = ps_norm / std::sqrt(decay) < (1.4 + 2.0 / (n + 1.0)) * s.p.chi_n;
    const double cc = s.p.c_c;
    s.p_c = (1.0 - cc) * s.p_c;
    if (h_sigma) s.p_c += std::sqrt(cc * (2.0 - cc) * s.p.mu_eff) * y_w;

    // Covariance: rank-one and rank-mu (with `active`, negative weights
    // rescaled by n / |C^{-1/2} y|^2 so they cannot break definiteness).
    Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < L; ++i) {
      double w = s.p.weights[i];
      if (w == 0.0) continue;
      const Eigen::VectorXd& yi = y[order[i]];
      if (w < 0.0) {
        const double q = (s.inv_sqrt_C * yi).squaredNorm();
        w = q > 0.0 ? w * n / q : 0.0;
      }
      rank_mu.noalias() += w * yi * yi.transpose();
    }
    const double c1 = s.p.c_1, cmu = s.p.c_mu;
    const double lost = h_sigma ? 0.0 : c1 * cc * (2.0 - cc);
    s.C = (1.0 + lost - c1 - cmu * s.p.weight_sum) * s.C + c1 * s.p_c * s.p_c.transpose() +
          cmu * rank_mu;
    s.sigma *= std::exp((cs / s.p.d_sigma) * (ps_norm / s.p.chi_n - 1.0));
    ++s.generation;
    if (s.generation - s.eigen_at >= s.p.eigen_interval) s.Decompose();

    // Stop criteria of this run.
    std::string why;
    {
      const RankKey& best = keys[order[0]];
      s.recent.push_back(best.group == 0 ? best.value : INFINITY);
      if (s.recent.size() > s.tol_fun_window) s.recent.pop_front();
      if (options.tol_fun > 0.0 && s.recent.size() == s.tol_fun_window) {
        double lo = INFINITY, hi = -INFINITY;
        for (double f : s.recent) lo = std::min(lo, f), hi = std::max(hi, f);
        for (int k = 0; k < L; ++k) {
          const double f = keys[k].group == 0 ? keys[k].value : INFINITY;
          lo = std::min(lo, f), hi = std::max(hi, f);
        }
        if (std::isfinite(hi) && hi - lo < options.tol_fun) {
          std::ostringstream os;
          os << "TolFun: costs within " << options.tol_fun << " over the last " << s.tol_fun_window
             << " generations";
          why = os.str();
        }
      }
      if (why.empty() && options.tol_x > 0.0) {
        const double spread = s.sigma * s.C.diagonal().cwiseMax(0.0).cwiseSqrt().maxCoeff();
        const double path = s.sigma * s.p_c.cwiseAbs().maxCoeff();
        if (spread < options.tol_x && path < options.tol_x) {
          std::ostringstream os;
          os << "TolX: step size below " << options.tol_x << " of the box";
          why = os.str();
        }
      }
      if (why.empty()) {
        const double dmin = s.D.minCoeff(), dmax = s.D.maxCoeff();
        if (!(dmin > 0.0) || dmax * dmax > options.max_condition * dmin * dmin) {
          std::ostringstream os;
          os << "ConditionCov: condition number of C above " << options.max_condition;
          why = os.str();
        }
      }
      if (why.empty() && !(std::isfinite(s.sigma) && s.sigma > 0.0))
        why = "step size no longer a positive finite number";
    }

    int64_t next_lambda = L;
    const bool restart = !why.empty() && restarts_done < options.restarts;
    if (restart) next_lambda = 2 * static_cast<int64_t>(L);
    // A population past int is past any budget a run could spend on it.
    if (next_lambda > std::numeric_limits<int>::max())
      next_lambda = std::numeric_limits<int64_t>::max();
    // Converged for good: only an empty budget (or target, callback) outranks it.
    stop = tracker.EndIteration(!why.empty() && !restart ? 1 : next_lambda);
    if (stop) break;
    if (!why.empty() && !restart) {
      stop = Status::kConverged;
      converged_why = why;
      break;
    }
    if (restart) {
      ++restarts_done;
      s = Strategy(n, static_cast<int>(next_lambda), options.active,
                   start_mean(static_cast<size_t>(restarts_done)), options.initial_sigma);
    }
  }

  std::string message = StopMessage(*stop, tracker);
  if (*stop == Status::kConverged) {
    std::ostringstream os;
    os << converged_why << " (best cost " << tracker.BestFeasibleCost() << ", " << restarts_done
       << " restarts)";
    message = os.str();
  }
  return tracker.Finish(*stop, message);
}

}  // namespace quadtune::optim
