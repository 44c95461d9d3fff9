#include "quadtune/jobs/robustness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

#include "quadtune/jobs/numbers.h"
#include "quadtune/optim/parallel_for.h"

namespace quadtune::jobs {
namespace {

double Relative(double j, double best) { return (j - best) / std::max(std::fabs(best), 1e-300); }

}  // namespace

std::string Percent(double relative) {
  std::ostringstream os;
  os.precision(3);
  os << relative * 100.0;
  return os.str();
}

double Robustness::RelativeToBest(double j) const { return Relative(j, best_J); }

// The fragility warnings: the J of the printed gains, and the worst J of each
// perturbation level, where one exceeds the best by more than
// kFragileRelative. `number` writes the values: in full in result.json and
// gains.md, to kSummaryDigits on the terminal.
std::vector<std::string> FragilityFlags(double best_J, double j_printed,
                                        const std::vector<double>& levels,
                                        const std::vector<double>& worst,
                                        const std::function<std::string(double)>& number) {
  std::vector<std::string> flags;
  const double limit = best_J + kFragileRelative * std::fabs(best_J);
  if (!(j_printed <= limit))
    flags.push_back("J at the gains as printed (" + std::to_string(kPrintedDigits) +
                    " significant digits) is " + number(j_printed) + ", " +
                    Percent(Relative(j_printed, best_J)) +
                    " % above the best: the optimum sits on a cliff; use the full-precision "
                    "gains of result.json");
  for (size_t l = 0; l < levels.size(); ++l) {
    const double w = worst[l];
    if (w <= limit) continue;
    flags.push_back("the worst J with every gain moved by +-" + Percent(levels[l]) + " % is " +
                    number(w) + ", " + Percent(Relative(w, best_J)) + " % above the best");
  }
  return flags;
}

std::string AtBound(const TunedGain& gain, double x) {
  auto scale = [&](double v) { return gain.log_scale ? std::log10(v) : v; };
  const double lo = scale(gain.lower), hi = scale(gain.upper), s = scale(x);
  const double band = kAtBoundFraction * (hi - lo);
  if (!(hi > lo) || !std::isfinite(s)) return "";
  if (s - lo <= band) return "lower";
  if (hi - s <= band) return "upper";
  return "";
}

std::string AtBoundWarning(const std::string& gain, const std::string& side) {
  return "gain " + gain + " is at its " + side +
         " bound (within 1 % of the box on its search scale): the box, not the cost, chose it; "
         "widen tuning.gains' " +
         side + " for " + gain + " and tune again";
}

double RoundSignificant(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::strtod(buf, nullptr);
}

std::vector<Eigen::VectorXd> PerturbationSigns(int d) {
  std::vector<Eigen::VectorXd> signs;
  if (d <= 0) return signs;
  if (d < 31 && (1 << d) <= kMaxDirections) {
    for (int corner = 0; corner < (1 << d); ++corner) {
      Eigen::VectorXd s(d);
      for (int i = 0; i < d; ++i) s[i] = (corner >> i) & 1 ? 1.0 : -1.0;
      signs.push_back(s);
    }
    return signs;
  }
  // Too many corners: a fixed seed keeps the directions (and so the report)
  // the same for every run of the same dimension.
  std::mt19937_64 rng(kDirectionSeed);
  for (int k = 0; k < kMaxDirections; ++k) {
    Eigen::VectorXd s(d);
    for (int i = 0; i < d; ++i) s[i] = (rng() >> 63) ? 1.0 : -1.0;
    signs.push_back(s);
  }
  return signs;
}

void RecordingProblem::EvaluateBatch(std::span<const Eigen::VectorXd> xs,
                                     std::span<optim::Evaluation> out,
                                     const optim::EvaluateOptions& options) const {
  inner_.EvaluateBatch(xs, out, options);
  Batch b;
  for (size_t i = 0; i < xs.size(); ++i) {
    b.x.push_back(xs[i]);
    const bool ok = out[i].status == optim::EvaluationStatus::kOk &&
                    optim::TotalViolation(out[i].constraints) <= tolerance_ &&
                    std::isfinite(out[i].cost);
    b.cost.push_back(ok ? out[i].cost : std::numeric_limits<double>::infinity());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  batches_.push_back(std::move(b));
}

void RecordingProblem::RecordPersonalBests(const optim::PsoState& state) {
  Batch b;
  for (size_t i = 0; i < state.personal_best_positions.size() && i < state.personal_best.size();
       ++i) {
    const optim::Evaluation& e = state.personal_best[i];
    const bool ok = e.status == optim::EvaluationStatus::kOk &&
                    optim::TotalViolation(e.constraints) <= tolerance_ && std::isfinite(e.cost);
    b.x.push_back(state.personal_best_positions[i]);
    b.cost.push_back(ok ? e.cost : std::numeric_limits<double>::infinity());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  batches_.push_back(std::move(b));
}

std::vector<Eigen::VectorXd> CandidateOptima(const RecordingProblem& recorder, int swarm,
                                             int count) {
  std::vector<std::pair<double, Eigen::VectorXd>> pool;
  if (swarm > 0) {
    std::vector<double> best(swarm, std::numeric_limits<double>::infinity());
    std::vector<Eigen::VectorXd> at(swarm);
    for (const auto& b : recorder.batches()) {
      if (static_cast<int>(b.x.size()) != swarm) continue;
      for (int i = 0; i < swarm; ++i)
        if (b.cost[i] < best[i]) best[i] = b.cost[i], at[i] = b.x[i];
    }
    for (int i = 0; i < swarm; ++i)
      if (std::isfinite(best[i])) pool.emplace_back(best[i], at[i]);
  } else {
    for (const auto& b : recorder.batches())
      for (size_t i = 0; i < b.x.size(); ++i)
        if (std::isfinite(b.cost[i])) pool.emplace_back(b.cost[i], b.x[i]);
  }
  std::stable_sort(pool.begin(), pool.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::VectorXd> out;
  // Not a structured binding: clang 14 (the fuzzer's compiler) cannot
  // capture one in a lambda.
  for (const auto& entry : pool) {
    const Eigen::VectorXd& x = entry.second;
    if (static_cast<int>(out.size()) >= count) break;
    if (std::any_of(out.begin(), out.end(), [&](const Eigen::VectorXd& y) { return y == x; }))
      continue;
    out.push_back(x);
  }
  return out;
}

Robustness MeasureRobustness(const TuningProblem& problem, const Eigen::VectorXd& best,
                             double best_J, const std::vector<Eigen::VectorXd>& candidates_in,
                             const std::string& candidate_source, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<TunedGain>& gains = problem.gains();
  const int d = problem.Dimension();
  std::vector<Eigen::VectorXd> candidates = {best};
  for (const Eigen::VectorXd& c : candidates_in)
    if (c != best && static_cast<int>(candidates.size()) < kMaxCandidates) candidates.push_back(c);
  const std::vector<double> levels = {1e-3, 1e-2};
  const std::vector<Eigen::VectorXd> signs = PerturbationSigns(d);

  // One batch: the printed gains, then per candidate its own point and its
  // perturbations, level by level.
  std::vector<Eigen::VectorXd> xs;
  Eigen::VectorXd printed(d);
  for (int i = 0; i < d; ++i) printed[i] = RoundSignificant(best[i], kPrintedDigits);
  xs.push_back(printed);
  for (const Eigen::VectorXd& c : candidates) {
    xs.push_back(c);
    for (double level : levels)
      for (const Eigen::VectorXd& s : signs)
        xs.push_back(c.cwiseProduct((1.0 + level * s.array()).matrix()));
  }
  std::vector<optim::Evaluation> out(xs.size());
  optim::ThreadPool pool(std::max(1, threads));
  optim::EvaluateOptions options;
  options.pool = &pool;
  problem.EvaluateBatch(xs, out, options);
  auto cost = [&](size_t k) {
    return out[k].status == optim::EvaluationStatus::kOk ? out[k].cost : INFINITY;
  };

  struct Scored {
    double nominal = NAN, worst = -INFINITY;
    std::vector<double> worst_at;     // per level
    std::vector<size_t> worst_index;  // per level, into xs
  };
  std::vector<Scored> scored(candidates.size());
  size_t k = 1;
  for (Scored& s : scored) {
    s.nominal = cost(k++);
    s.worst = s.nominal;
    for (size_t l = 0; l < levels.size(); ++l) {
      double w = -INFINITY;
      size_t wi = k;
      for (size_t m = 0; m < signs.size(); ++m, ++k)
        if (!(cost(k) <= w)) w = cost(k), wi = k;
      s.worst_at.push_back(w);
      s.worst_index.push_back(wi);
      s.worst = std::max(s.worst, w);
    }
  }
  // The flattest candidate: the lowest worst J; ties go to the better nominal rank.
  size_t robust = 0;
  for (size_t c = 1; c < scored.size(); ++c)
    if (scored[c].worst < scored[robust].worst) robust = c;

  Robustness r;
  r.printed_digits = kPrintedDigits;
  r.printed_gains = printed;
  r.J_printed = cost(0);
  r.best_J = best_J;
  std::ostringstream dirs;
  if (d < 31 && (1 << d) <= kMaxDirections)
    dirs << "all " << signs.size() << " corners (1 + s_i level), s_i = +-1";
  else
    dirs << signs.size() << " sign vectors s in {-1, +1}^" << d << " drawn from seed "
         << kDirectionSeed;
  r.directions = dirs.str();
  for (size_t l = 0; l < levels.size(); ++l)
    r.perturbations.push_back({levels[l], scored[0].worst_at[l], xs[scored[0].worst_index[l]]});
  r.flags = FragilityFlags(best_J, r.J_printed, levels, scored[0].worst_at,
                           [](double v) { return FormatDouble(v); });
  r.best_worst_J = scored[0].worst;
  r.candidates = candidates.size();
  r.candidate_source = candidate_source;
  r.robust_gains = candidates[robust];
  r.robust_J = scored[robust].nominal;
  r.robust_worst_J = scored[robust].worst;
  r.robust_rank = robust;
  r.evaluations = xs.size();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Robustness TuneRobustness(const TuningProblem& problem, const optim::ParameterTransform& transform,
                          const RecordingProblem& recorder, const optim::OptimizerOptions& options,
                          const Eigen::VectorXd& best, double best_J) {
  const bool pso = options.optimizer == "pso";
  std::vector<Eigen::VectorXd> candidates;
  for (const Eigen::VectorXd& x :
       CandidateOptima(recorder, pso ? options.pso.swarm_size : 0, kMaxCandidates))
    candidates.push_back(transform.ToNatural(x));
  const std::string source =
      pso ? "the swarm's personal bests, best first" : "the best distinct points evaluated";
  return MeasureRobustness(problem, best, best_J, candidates, source, options.threads);
}

}  // namespace quadtune::jobs
