#include "quadtune/optim/pso.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/random.h"
#include "quadtune/optim/run_tracker.h"

namespace quadtune::optim {
namespace {

// True when `after` improves on `before` by more than the stall tolerance,
// in the same ordering as DebBetter.
bool SignificantImprovement(const Evaluation& before, const Evaluation& after, double tolerance,
                            double relative) {
  if (before.status == EvaluationStatus::kNotEvaluated) return true;
  const double vb = TotalViolation(before.constraints);
  const double va = TotalViolation(after.constraints);
  const bool fb = vb <= tolerance;
  const bool fa = va <= tolerance;
  if (fa != fb) return fa;
  if (!fa) return va < vb - relative * vb;
  const double cb = before.status == EvaluationStatus::kOk ? before.cost : INFINITY;
  const double ca = after.status == EvaluationStatus::kOk ? after.cost : INFINITY;
  if (std::isinf(cb)) return ca < cb;
  return ca < cb - relative * std::abs(cb);
}

}  // namespace

double ConstrictionFactor(double phi) {
  return 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
}

void PsoOptions::Validate() const {
  constexpr const char* kStruct = "PsoOptions";
  CheckGt(kStruct, "swarm_size", swarm_size, 0);
  CheckThat(swarm_size >= 2, kStruct, "swarm_size", swarm_size,
            "must be >= 2 for particles to interact");
  CheckNonNegative(kStruct, "cognitive", cognitive);
  CheckNonNegative(kStruct, "social", social);
  if (velocity_rule == VelocityRule::kConstriction && !(cognitive + social > 4.0))
    CheckFail(kStruct, "cognitive + social", CheckValueText(cognitive + social),
              "must be > 4 for the constriction rule");
  if (velocity_rule == VelocityRule::kInertia) {
    CheckIn(kStruct, "inertia_start", inertia_start, 0.0, 1.0, Ends::kClosedOpen);
    CheckIn(kStruct, "inertia_end", inertia_end, 0.0, 1.0, Ends::kClosedOpen);
  }
  if (topology == Topology::kRing) CheckGe(kStruct, "ring_neighbours", ring_neighbours, 1);
  CheckIn(kStruct, "max_velocity_fraction", max_velocity_fraction, 0.0, 1.0, Ends::kOpenClosed);
  CheckThat(stall_iterations >= 0, kStruct, "stall_iterations", stall_iterations,
            "must be >= 0 (0 = off)");
  CheckGe(kStruct, "stall_relative_tolerance", stall_relative_tolerance, 0.0);
  CheckThat(checkpoint_every >= 0, kStruct, "checkpoint_every", checkpoint_every,
            "must be >= 0 (0 = off)");
  if (checkpoint_every > 0 && !checkpoint_callback)
    CheckFail(kStruct, "checkpoint_callback", "empty", "must be set when checkpoint_every > 0");
}

Result MinimizePso(const Problem& problem, const RunOptions& run, const PsoOptions& options,
                   const std::string& optimizer_name) {
  run.Validate(problem);
  options.Validate();
  const int n = problem.Dimension();
  const int swarm = options.swarm_size;
  if (run.max_evaluations < swarm) {
    throw std::invalid_argument(
        "Invalid RunOptions::max_evaluations = " + std::to_string(run.max_evaluations) +
        ": must be >= PsoOptions::swarm_size = " + std::to_string(swarm));
  }
  if (run.initial_points.size() > static_cast<size_t>(swarm)) {
    throw std::invalid_argument(
        "Invalid RunOptions::initial_points: " + std::to_string(run.initial_points.size()) +
        " points exceed PsoOptions::swarm_size = " + std::to_string(swarm));
  }

  const Eigen::VectorXd lower = problem.LowerBounds();
  const Eigen::VectorXd upper = problem.UpperBounds();
  const Eigen::VectorXd width = upper - lower;
  const Eigen::VectorXd max_velocity = options.max_velocity_fraction * width;
  // Generations the budget allows, for the inertia schedule's end point.
  int64_t generations = run.max_evaluations / swarm;
  if (run.max_iterations > 0) generations = std::min(generations, run.max_iterations);
  const double chi = ConstrictionFactor(options.cognitive + options.social);
  const double tol = run.constraint_tolerance;

  ThreadPool pool(run.threads);
  EvaluateOptions evaluate_options;
  evaluate_options.skip_cost_when_infeasible = problem.NumConstraints() > 0;
  evaluate_options.constraint_tolerance = tol;
  evaluate_options.pool = &pool;
  RunTracker tracker(problem, run, optimizer_name);
  std::mt19937_64 rng(*run.seed);

  std::vector<Eigen::VectorXd> x(swarm, Eigen::VectorXd(n));
  std::vector<Eigen::VectorXd> v(swarm, Eigen::VectorXd(n));
  std::vector<Eigen::VectorXd> pbest_x;
  std::vector<Evaluation> pbest;
  std::vector<Evaluation> evaluations(swarm);
  int64_t stall = 0;
  std::optional<Status> stop;

  // Early stopping: a particle's new position replaces its personal best
  // only if DebBetter, and when that best is feasible no cost >= its cost
  // can be (whatever the new point's feasibility), so it is the threshold.
  // An infeasible personal best loses to any feasible point, whatever its
  // cost: no threshold. The first generation has no personal bests.
  std::vector<double> thresholds;
  auto evaluate_swarm = [&] {
    thresholds.clear();
    if (run.early_stop && pbest.size() == static_cast<size_t>(swarm)) {
      thresholds.assign(swarm, INFINITY);
      for (int i = 0; i < swarm; ++i)
        if (pbest[i].status == EvaluationStatus::kOk && TotalViolation(pbest[i].constraints) <= tol)
          thresholds[i] = pbest[i].cost;
    }
    evaluate_options.thresholds = thresholds;
    problem.EvaluateBatch(x, evaluations, evaluate_options);
    for (int i = 0; i < swarm; ++i) tracker.Record(x[i], evaluations[i]);
  };

  if (options.resume_from.has_value()) {
    const PsoState& s = *options.resume_from;
    auto shaped = [&](const std::vector<Eigen::VectorXd>& vs) {
      return vs.size() == static_cast<size_t>(swarm) &&
             std::all_of(vs.begin(), vs.end(), [&](const auto& e) { return e.size() == n; });
    };
    if (!shaped(s.positions) || !shaped(s.velocities) || !shaped(s.personal_best_positions) ||
        s.personal_best.size() != static_cast<size_t>(swarm) || s.best_position.size() != n) {
      throw std::invalid_argument(
          "Invalid PsoOptions::resume_from: state does not match swarm_size = " +
          std::to_string(swarm) + " and dimension " + std::to_string(n));
    }
    std::istringstream rng_in(s.rng_state);
    rng_in >> rng;
    if (!rng_in)
      throw std::invalid_argument("Invalid PsoOptions::resume_from.rng_state: unreadable");
    x = s.positions;
    v = s.velocities;
    pbest_x = s.personal_best_positions;
    pbest = s.personal_best;
    stall = s.stall_iterations;
    tracker.Restore(s.best_position, s.best, s.history, s.evaluations, s.iteration);
  } else {
    if (options.initialization == PsoOptions::Initialization::kLatinHypercube) {
      std::vector<int> strata(swarm);
      for (int d = 0; d < n; ++d) {
        std::iota(strata.begin(), strata.end(), 0);
        for (int i = swarm - 1; i > 0; --i) std::swap(strata[i], strata[UniformIndex(rng, i + 1)]);
        for (int i = 0; i < swarm; ++i) {
          x[i][d] = lower[d] + width[d] * (strata[i] + Uniform01(rng)) / swarm;
        }
      }
    } else {
      for (int i = 0; i < swarm; ++i) x[i] = UniformInBox(rng, lower, upper);
    }
    for (size_t k = 0; k < run.initial_points.size(); ++k) x[k] = run.initial_points[k];
    for (int i = 0; i < swarm; ++i) {
      for (int d = 0; d < n; ++d) v[i][d] = max_velocity[d] * (2.0 * Uniform01(rng) - 1.0);
    }
    evaluate_swarm();
    pbest_x = x;
    pbest = evaluations;
    stop = tracker.EndIteration(swarm);
  }

  bool first_pass = true;
  std::vector<int> leader(swarm);
  while (!stop) {
    if (options.checkpoint_every > 0 && tracker.iterations() % options.checkpoint_every == 0 &&
        !(first_pass && options.resume_from.has_value())) {
      PsoState s;
      s.iteration = tracker.iterations();
      s.evaluations = tracker.evaluations();
      s.positions = x;
      s.velocities = v;
      s.personal_best_positions = pbest_x;
      s.personal_best = pbest;
      s.best_position = tracker.best_x();
      s.best = tracker.best();
      s.history = tracker.history();
      s.stall_iterations = stall;
      std::ostringstream rng_out;
      rng_out << rng;
      s.rng_state = rng_out.str();
      options.checkpoint_callback(s);
    }
    first_pass = false;

    // Leaders: the best personal best in each particle's neighbourhood.
    if (options.topology == PsoOptions::Topology::kGlobal ||
        2 * options.ring_neighbours + 1 >= swarm) {
      int best = 0;
      for (int i = 1; i < swarm; ++i) {
        if (DebBetter(pbest[i], pbest[best], tol)) best = i;
      }
      std::fill(leader.begin(), leader.end(), best);
    } else {
      const int k = options.ring_neighbours;
      for (int i = 0; i < swarm; ++i) {
        int best = i;
        for (int j = -k; j <= k; ++j) {
          const int m = ((i + j) % swarm + swarm) % swarm;
          if (DebBetter(pbest[m], pbest[best], tol)) best = m;
        }
        leader[i] = best;
      }
    }

    // Inertia schedule: the t-th velocity update (t = 0, 1, ...) of at most
    // generations - 1.
    const int64_t t = tracker.iterations() - 1;
    const double progress =
        generations > 2 ? std::min(1.0, static_cast<double>(t) / (generations - 2)) : 1.0;
    const double w =
        options.inertia_start + (options.inertia_end - options.inertia_start) * progress;

    for (int i = 0; i < swarm; ++i) {
      const Eigen::VectorXd& p = pbest_x[i];
      const Eigen::VectorXd& l = pbest_x[leader[i]];
      for (int d = 0; d < n; ++d) {
        const double r1 = Uniform01(rng);
        const double r2 = Uniform01(rng);
        const double pull =
            options.cognitive * r1 * (p[d] - x[i][d]) + options.social * r2 * (l[d] - x[i][d]);
        double vd = options.velocity_rule == PsoOptions::VelocityRule::kConstriction
                        ? chi * (v[i][d] + pull)
                        : w * v[i][d] + pull;
        vd = std::clamp(vd, -max_velocity[d], max_velocity[d]);
        double xd = x[i][d] + vd;
        if (xd < lower[d] || xd > upper[d]) {
          if (options.boundary == PsoOptions::Boundary::kReflect) {
            // |v| <= width, so one mirror image lands inside up to rounding.
            xd = xd < lower[d] ? lower[d] + (lower[d] - xd) : upper[d] - (xd - upper[d]);
            vd = -vd;
          } else {
            vd = 0.0;
          }
          xd = std::clamp(xd, lower[d], upper[d]);
        }
        x[i][d] = xd;
        v[i][d] = vd;
      }
    }

    const Evaluation before = tracker.best();
    evaluate_swarm();
    for (int i = 0; i < swarm; ++i) {
      if (DebBetter(evaluations[i], pbest[i], tol)) {
        pbest[i] = evaluations[i];
        pbest_x[i] = x[i];
      }
    }
    stall = SignificantImprovement(before, tracker.best(), tol, options.stall_relative_tolerance)
                ? 0
                : stall + 1;
    stop = tracker.EndIteration(swarm);
    if (!stop && options.stall_iterations > 0 && stall >= options.stall_iterations) {
      stop = Status::kStalled;
    }
  }

  std::string message = StopMessage(*stop, tracker);
  if (*stop == Status::kStalled) {
    std::ostringstream os;
    os << "no improvement beyond relative " << options.stall_relative_tolerance << " for "
       << options.stall_iterations << " generations (best cost " << tracker.BestFeasibleCost()
       << ")";
    message = os.str();
  }
  return tracker.Finish(*stop, message);
}

}  // namespace quadtune::optim
