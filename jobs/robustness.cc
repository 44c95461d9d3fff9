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

nlohmann::ordered_json GainsJson(const std::vector<TunedGain>& gains, const Eigen::VectorXd& x) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (size_t i = 0; i < gains.size(); ++i) g[gains[i].name] = x[static_cast<Eigen::Index>(i)];
  return g;
}

std::string Percent(double relative) {
  std::ostringstream os;
  os.precision(3);
  os << relative * 100.0;
  return os.str();
}

double Relative(double j, double best) { return (j - best) / std::max(std::fabs(best), 1e-300); }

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

}  // namespace

std::string AtBound(const TunedGain& gain, double x) {
  auto scale = [&](double v) { return gain.log_scale ? std::log10(v) : v; };
  const double lo = scale(gain.lower), hi = scale(gain.upper), s = scale(x);
  const double band = kAtBoundFraction * (hi - lo);
  if (!(hi > lo) || !std::isfinite(s)) return "";
  if (s - lo <= band) return "lower";
  if (hi - s <= band) return "upper";
  return "";
}

nlohmann::ordered_json AtBoundJson(const std::vector<TunedGain>& gains, const Eigen::VectorXd& x) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (size_t i = 0; i < gains.size(); ++i) {
    const std::string side = AtBound(gains[i], x[static_cast<Eigen::Index>(i)]);
    j[gains[i].name] = side.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(side);
  }
  return j;
}

std::vector<std::string> AtBoundWarnings(const nlohmann::ordered_json& at_bound) {
  std::vector<std::string> w;
  for (const auto& [name, side] : at_bound.items()) {
    if (side.is_null()) continue;
    const std::string s = side.get<std::string>();
    w.push_back("gain " + name + " is at its " + s +
                " bound (within 1 % of the box on its search scale): the box, " +
                "not the cost, chose it; widen tuning.gains' " + s + " for " + name +
                " and tune again");
  }
  return w;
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
  // The robust best: the lowest worst J; ties go to the better nominal rank.
  size_t robust = 0;
  for (size_t c = 1; c < scored.size(); ++c)
    if (scored[c].worst < scored[robust].worst) robust = c;

  Robustness r;
  nlohmann::ordered_json& j = r.json;
  const double j_printed = cost(0);
  j["printed_digits"] = kPrintedDigits;
  j["printed_gains"] = GainsJson(gains, printed);
  j["J_printed"] =
      std::isfinite(j_printed) ? nlohmann::ordered_json(j_printed) : nlohmann::ordered_json();
  j["J_printed_relative"] = Relative(j_printed, best_J);
  std::ostringstream dirs;
  if (d < 31 && (1 << d) <= kMaxDirections)
    dirs << "all " << signs.size() << " corners (1 + s_i level), s_i = +-1";
  else
    dirs << signs.size() << " sign vectors s in {-1, +1}^" << d << " drawn from seed "
         << kDirectionSeed;
  j["directions"] = dirs.str();
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (size_t l = 0; l < levels.size(); ++l) {
    const double w = scored[0].worst_at[l];
    per.push_back(
        {{"relative", levels[l]},
         {"worst_J", std::isfinite(w) ? nlohmann::ordered_json(w) : nlohmann::ordered_json()},
         {"worst_relative", Relative(w, best_J)},
         {"worst_gains", GainsJson(gains, xs[scored[0].worst_index[l]])}});
  }
  j["perturbations"] = per;
  r.flags = FragilityFlags(best_J, j_printed, levels, scored[0].worst_at,
                           [](double v) { return FormatDouble(v); });
  const bool fragile = !r.flags.empty();
  j["fragile"] = fragile;
  j["fragile_above_relative"] = kFragileRelative;
  j["candidates"] = candidates.size();
  j["candidate_source"] = candidate_source;
  j["nominal_best"] = {{"J", best_J}, {"worst_J", scored[0].worst}};
  r.robust_best = candidates[robust];
  j["robust_best"] = {{"gains", GainsJson(gains, candidates[robust])},
                      {"J", scored[robust].nominal},
                      {"worst_J", scored[robust].worst},
                      {"rank", robust},
                      {"same_as_best", robust == 0},
                      {"at_bound", AtBoundJson(gains, candidates[robust])}};
  j["evaluations"] = xs.size();
  j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace quadtune::jobs

namespace quadtune::jobs {

nlohmann::ordered_json TuneRobustness(const TuningProblem& problem,
                                      const optim::ParameterTransform& transform,
                                      const RecordingProblem& recorder,
                                      const optim::OptimizerOptions& options,
                                      const Eigen::VectorXd& best, double best_J,
                                      Eigen::VectorXd* robust_natural) {
  const bool pso = options.optimizer == "pso";
  std::vector<Eigen::VectorXd> candidates;
  for (const Eigen::VectorXd& x :
       CandidateOptima(recorder, pso ? options.pso.swarm_size : 0, kMaxCandidates))
    candidates.push_back(transform.ToNatural(x));
  const std::string source =
      pso ? "the swarm's personal bests, best first" : "the best distinct points evaluated";
  Robustness r = MeasureRobustness(problem, best, best_J, candidates, source, options.threads);
  r.json["flags"] = r.flags;
  *robust_natural = r.robust_best;
  return r.json;
}

namespace {

std::vector<std::string> ReportLines(const nlohmann::ordered_json& j, bool markdown) {
  std::vector<std::string> lines;
  if (j.contains("best") && j["best"].contains("at_bound"))
    for (const std::string& w : AtBoundWarnings(j["best"]["at_bound"]))
      lines.push_back("warning: " + w);
  if (!j.contains("robustness") || j["robustness"].is_null()) return lines;
  const auto& r = j["robustness"];
  // gains.md (a file) keeps full precision; the terminal, kSummaryDigits.
  auto text = [markdown](double v) { return markdown ? FormatDouble(v) : Significant(v); };
  auto num = [&text](const nlohmann::ordered_json& v) {
    return v.is_number() ? text(v.get<double>()) : "-";
  };
  std::ostringstream printed;
  printed << "J at the gains as printed (" << r["printed_digits"].get<int>()
          << " digits): " << num(r["J_printed"]);
  std::ostringstream worst;
  worst << "worst J with the gains moved by";
  bool first = true;
  for (const auto& p : r["perturbations"]) {
    worst << (first ? " +-" : "; +-") << Percent(p["relative"].get<double>())
          << " %: " << num(p["worst_J"]);
    first = false;
  }
  worst << " (" << r["directions"].get<std::string>() << ")";
  std::ostringstream robust;
  const auto& rb = r["robust_best"];
  if (rb["same_as_best"].get<bool>()) {
    robust << "robust best: the best itself (lowest worst J, " << num(rb["worst_J"]) << ", of "
           << r["candidates"].get<int>()
           << " candidates: " << r["candidate_source"].get<std::string>() << ")";
  } else {
    robust << "robust best (lowest worst J of " << r["candidates"].get<int>() << " candidates, "
           << r["candidate_source"].get<std::string>() << "): J " << num(rb["J"]) << ", worst J "
           << num(rb["worst_J"]) << " (the best's worst J: " << num(r["nominal_best"]["worst_J"])
           << "); gains";
    for (const auto& [name, v] : rb["gains"].items())
      robust << " " << name << " " << text(v.get<double>());
  }
  lines.push_back(printed.str());
  lines.push_back(worst.str());
  lines.push_back(robust.str());
  // gains.md repeats result.json's flags; the terminal writes them anew from
  // the same figures, to its 6 digits.
  if (markdown) {
    for (const auto& f : r["flags"]) lines.push_back("warning: " + f.get<std::string>());
  } else if (j.contains("best") && j["best"]["J"].is_number()) {
    auto value = [](const nlohmann::ordered_json& v) {
      return v.is_number() ? v.get<double>() : std::nan("");
    };
    std::vector<double> levels, worst;
    for (const auto& p : r["perturbations"]) {
      levels.push_back(p["relative"].get<double>());
      worst.push_back(value(p["worst_J"]));
    }
    for (const std::string& f :
         FragilityFlags(j["best"]["J"].get<double>(), value(r["J_printed"]), levels, worst, text))
      lines.push_back("warning: " + f);
  }
  return lines;
}

}  // namespace

void PrintTuneReport(const nlohmann::ordered_json& result, std::ostream& os) {
  for (const std::string& l : ReportLines(result, false)) os << "  " << l << "\n";
}

std::string TuneReportMarkdown(const nlohmann::ordered_json& result) {
  std::string md;
  for (const std::string& l : ReportLines(result, true)) md += "\n" + l + "\n";
  return md;
}

}  // namespace quadtune::jobs
