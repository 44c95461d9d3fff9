#include "quadtune/optim/ipopt_minimizer.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/random.h"
#include "quadtune/optim/run_tracker.h"

namespace quadtune::optim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// One start's TNLP. Every callback catches what the problem throws into
// `error`, then returns false so Ipopt stops; MinimizeIpopt rethrows it.
class Adapter : public Ipopt::TNLP {
 public:
  Adapter(const Problem& problem, RunTracker& tracker, const EvaluateOptions& evaluate_options,
          Eigen::VectorXd start, double relative_step, int64_t evaluation_limit)
      : problem_(problem),
        tracker_(tracker),
        evaluate_options_(evaluate_options),
        start_(std::move(start)),
        lower_(problem.LowerBounds()),
        upper_(problem.UpperBounds()),
        n_(problem.Dimension()),
        m_(problem.NumConstraints()),
        relative_step_(relative_step),
        evaluation_limit_(evaluation_limit) {}

  std::exception_ptr error() const { return error_; }
  // Why we asked Ipopt to stop (kMaxEvaluations for this start's share of
  // the budget, or a run-wide reason from RunTracker::EndIteration).
  std::optional<Status> stop() const { return stop_; }
  bool run_wide_stop() const { return run_wide_stop_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = n_ * m_;  // dense: finite differences give every entry
    nnz_h_lag = 0;        // limited-memory Hessian approximation
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lower_[i];
      x_u[i] = upper_[i];
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = -2e19;  // below Ipopt's nlp_lower_bound_inf (-1e19): no lower bound
      g_u[j] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // we never ask for warm starts
    if (init_x) std::copy(start_.data(), start_.data() + n, x);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    return Guard([&] {
      const Evaluation* e = AtPoint(x, n);
      if (e == nullptr || e->status != EvaluationStatus::kOk) return false;
      obj_value = e->cost;
      return true;
    });
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return Guard([&] {
      const Evaluation* e = AtPoint(x, n);
      if (e == nullptr || static_cast<Index>(e->constraints.size()) != m) return false;
      std::copy(e->constraints.begin(), e->constraints.end(), g);
      return true;
    });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    return Guard([&] {
      if (!Differentiate(x, n)) return false;
      std::copy(gradient_.data(), gradient_.data() + n, grad_f);
      return true;
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    return Guard([&] {
      if (values == nullptr) {  // structure: dense, row-major
        for (Index j = 0, k = 0; j < m; ++j) {
          for (Index i = 0; i < n; ++i, ++k) {
            i_row[k] = j;
            j_col[k] = i;
          }
        }
        return true;
      }
      if (!Differentiate(x, n)) return false;
      for (Index j = 0, k = 0; j < m; ++j) {
        for (Index i = 0; i < n; ++i, ++k) values[k] = jacobian_(j, i);
      }
      return true;
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (error_ || stop_) return false;
    // Budget for the next iteration: at least one gradient (2n points) and one point.
    const int64_t next = 2 * static_cast<int64_t>(n_) + 1;
    if (std::optional<Status> stop = tracker_.EndIteration(next)) {
      stop_ = stop;
      run_wide_stop_ = true;
      return false;
    }
    if (tracker_.evaluations() + next > evaluation_limit_) {
      stop_ = Status::kMaxEvaluations;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

 private:
  template <typename F>
  bool Guard(F&& body) {
    // Once stopped (an error, or the budget spent inside an iteration) every
    // further callback fails at once, so Ipopt unwinds without evaluating.
    if (error_ || stop_) return false;
    try {
      return body();
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  // Ipopt may step up to its bound relaxation outside the box; the problem
  // only ever sees points inside it.
  Eigen::VectorXd Clamped(const Number* x, Index n) const {
    Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(x, n);
    return p.cwiseMax(lower_).cwiseMin(upper_);
  }

  // True when `count` more evaluations fit in this start's share. When they
  // do not, the start stops here (kMaxEvaluations): one iteration's line
  // search may try many points, so the budget is enforced on every
  // evaluation, not only between iterations.
  bool Affordable(int64_t count) {
    if (tracker_.evaluations() + count <= evaluation_limit_) return true;
    stop_ = Status::kMaxEvaluations;
    run_wide_stop_ = tracker_.RemainingEvaluations() < count;
    return false;
  }

  // The full evaluation at x, computed once per distinct x; null when the
  // budget has no room for it.
  const Evaluation* AtPoint(const Number* x, Index n) {
    const Eigen::VectorXd p = Clamped(x, n);
    if (!has_point_ || p != point_) {
      if (!Affordable(1)) return nullptr;
      point_ = p;
      evaluation_ = problem_.Evaluate(p, evaluate_options_);
      tracker_.Record(p, evaluation_);
      has_point_ = true;
    }
    return &evaluation_;
  }

  // Central differences of f and g at x, all 2n points in ONE batch, once
  // per distinct x. Returns false when a stencil cost is not finite.
  bool Differentiate(const Number* x, Index n) {
    const Eigen::VectorXd p = Clamped(x, n);
    if (has_gradient_ && p == gradient_point_) return gradient_ok_;
    if (!Affordable(2 * static_cast<int64_t>(n))) return false;
    std::vector<Eigen::VectorXd> stencil(2 * n, p);
    Eigen::VectorXd width(n);
    for (Index i = 0; i < n; ++i) {
      const double h = relative_step_ * std::max(std::abs(p[i]), 1.0);
      stencil[2 * i][i] = std::min(p[i] + h, upper_[i]);
      stencil[2 * i + 1][i] = std::max(p[i] - h, lower_[i]);
      width[i] = stencil[2 * i][i] - stencil[2 * i + 1][i];
    }
    std::vector<Evaluation> out(stencil.size());
    problem_.EvaluateBatch(stencil, out, evaluate_options_);
    for (size_t k = 0; k < stencil.size(); ++k) tracker_.Record(stencil[k], out[k]);
    gradient_.resize(n);
    jacobian_.resize(m_, n);
    gradient_ok_ = true;
    for (Index i = 0; i < n; ++i) {
      const Evaluation& plus = out[2 * i];
      const Evaluation& minus = out[2 * i + 1];
      if (plus.status != EvaluationStatus::kOk || minus.status != EvaluationStatus::kOk ||
          width[i] <= 0.0) {
        gradient_ok_ = false;
        break;
      }
      gradient_[i] = (plus.cost - minus.cost) / width[i];
      for (Index j = 0; j < m_; ++j) {
        jacobian_(j, i) = (plus.constraints[j] - minus.constraints[j]) / width[i];
      }
    }
    gradient_point_ = p;
    has_gradient_ = true;
    return gradient_ok_;
  }

  const Problem& problem_;
  RunTracker& tracker_;
  EvaluateOptions evaluate_options_;
  Eigen::VectorXd start_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  Index n_;
  Index m_;
  double relative_step_;
  int64_t evaluation_limit_;

  bool has_point_ = false;
  Eigen::VectorXd point_;
  Evaluation evaluation_;
  bool has_gradient_ = false;
  bool gradient_ok_ = false;
  Eigen::VectorXd gradient_point_;
  Eigen::VectorXd gradient_;
  Eigen::MatrixXd jacobian_;

  std::exception_ptr error_;
  std::optional<Status> stop_;
  bool run_wide_stop_ = false;
};

Status MapStatus(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found: return Status::kConverged;
    case Ipopt::Infeasible_Problem_Detected: return Status::kInfeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small: return Status::kStalled;
    case Ipopt::Maximum_Iterations_Exceeded: return Status::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::User_Requested_Stop: return Status::kInterrupted;
    default: return Status::kFailure;
  }
}

std::string StatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown(" + std::to_string(static_cast<int>(status)) + ")";
}

void SetOption(Ipopt::OptionsList& list, const std::string& key,
               const std::variant<std::string, int, double>& value) {
  const bool ok = std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
          return list.SetStringValue(key, v);
        else if constexpr (std::is_same_v<T, int>)
          return list.SetIntegerValue(key, v);
        else
          return list.SetNumericValue(key, v);
      },
      value);
  if (!ok) {
    throw std::invalid_argument("Invalid IpoptOptions::ipopt_options['" + key +
                                "']: Ipopt rejected it (unknown option or wrong type/value)");
  }
}

}  // namespace

void IpoptOptions::Validate() const {
  CheckGe("IpoptOptions", "starts", starts, 1);
  CheckIn("IpoptOptions", "finite_difference_relative_step", finite_difference_relative_step, 0.0,
          1.0, Ends::kOpen);
  CheckPositive("IpoptOptions", "tolerance", tolerance);
}

void IpoptOptions::Validate(int64_t max_evaluations, int dimension) const {
  Validate();
  // One start needs one point and one central-difference gradient (2 n
  // points) before it can take a step; fewer would run nothing at all.
  const int64_t per_start = 2 * static_cast<int64_t>(dimension) + 1;
  if (max_evaluations < per_start) {
    CheckFail("RunOptions", "max_evaluations", CheckValueText(max_evaluations),
              "Ipopt needs >= 2 n + 1 = " + std::to_string(per_start) + " for n = " +
                  std::to_string(dimension) + " (one point and one finite-difference gradient)");
  }
  if (static_cast<int64_t>(starts) * per_start > max_evaluations) {
    CheckFail("IpoptOptions", "starts", CheckValueText(starts),
              std::to_string(starts) + " starts need at least starts * (2 n + 1) = " +
                  std::to_string(starts) + " * " + std::to_string(per_start) + " = " +
                  std::to_string(static_cast<int64_t>(starts) * per_start) +
                  " evaluations for n = " + std::to_string(dimension) +
                  ", more than max_evaluations = " + std::to_string(max_evaluations) +
                  "; lower starts to at most " + std::to_string(max_evaluations / per_start) +
                  " or raise max_evaluations");
  }
}

Result MinimizeIpopt(const Problem& problem, const RunOptions& run, const IpoptOptions& options,
                     const std::string& optimizer_name) {
  run.Validate(problem);
  const int n = problem.Dimension();
  options.Validate(run.max_evaluations, n);
  ThreadPool pool(run.threads);
  EvaluateOptions evaluate_options;
  evaluate_options.constraint_tolerance = run.constraint_tolerance;
  evaluate_options.pool = &pool;
  RunTracker tracker(problem, run, optimizer_name);
  std::mt19937_64 rng(*run.seed);
  const std::vector<Eigen::VectorXd> starts = DrawStartPoints(
      rng, run.initial_points, options.starts, problem.LowerBounds(), problem.UpperBounds());

  std::optional<Status> run_wide;
  Status last = Status::kFailure;
  std::ostringstream log;
  for (int k = 0; k < options.starts && !run_wide; ++k) {
    const int64_t share = tracker.RemainingEvaluations() / (options.starts - k);
    if (share < 2 * n + 1) break;
    Ipopt::SmartPtr<Adapter> adapter =
        new Adapter(problem, tracker, evaluate_options, starts[k],
                    options.finite_difference_relative_step, tracker.evaluations() + share);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    Ipopt::OptionsList& list = *app->Options();
    SetOption(list, "print_level", 0);
    SetOption(list, "sb", std::string("yes"));
    SetOption(list, "hessian_approximation", std::string("limited-memory"));
    SetOption(list, "tol", options.tolerance);
    // No relaxation of the bounds: g <= 0 must hold to our feasibility
    // tolerance at Ipopt's answer, not to Ipopt's 1e-8 relaxation of it.
    SetOption(list, "bound_relax_factor", 0.0);
    for (const auto& [key, value] : options.ipopt_options) SetOption(list, key, value);
    const Ipopt::ApplicationReturnStatus init = app->Initialize();
    if (init != Ipopt::Solve_Succeeded) {
      throw std::runtime_error("Ipopt failed to initialise: " + StatusName(init));
    }
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
    if (adapter->error()) std::rethrow_exception(adapter->error());
    if (adapter->run_wide_stop()) run_wide = adapter->stop();
    last = adapter->stop() ? *adapter->stop() : MapStatus(status);
    log << (k ? "; " : "") << "start " << k << ": ";
    if (adapter->stop() == Status::kMaxEvaluations) {
      log << "its share of " << share << " evaluations spent";
    } else {
      log << StatusName(status);
    }
  }

  std::string message;
  if (run_wide) {
    message = StopMessage(*run_wide, tracker);
  } else {
    std::ostringstream os;
    os << "Ipopt (" << options.starts << " start(s), " << tracker.evaluations()
       << " evaluations): " << log.str();
    message = os.str();
  }
  return tracker.Finish(run_wide ? *run_wide : last, message);
}

}  // namespace quadtune::optim
