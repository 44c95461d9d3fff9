#include "bench/stop_limit.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <utility>

#include "quadtune/config/cost_references.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/scenario_set.h"
#include "quadtune/core/simulator.h"
#include "quadtune/jobs/tuning_setup.h"
#include "quadtune/optim/minimize.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/cost_evaluator.h"
#include "quadtune/problems/simulate_scenario.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::bench {

namespace {

// One batch as the evaluator saw it: the simulated points in natural units,
// in order, and their thresholds (empty: none).
struct RecordedBatch {
  std::vector<Eigen::VectorXd> points;
  std::vector<double> thresholds;
};

// Forwards everything to `inner` and keeps each batch.
class RecordingProblem : public optim::ForwardingProblem {
 public:
  explicit RecordingProblem(const optim::Problem& inner) : ForwardingProblem(inner) {}
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override {
    inner_.EvaluateBatch(xs, out, options);
    // The points that were simulated: an infeasible one whose cost was
    // skipped never reached the evaluator.
    RecordedBatch batch;
    for (size_t i = 0; i < xs.size(); ++i) {
      if (out[i].status == optim::EvaluationStatus::kSkippedInfeasible) continue;
      batch.points.push_back(xs[i]);
      if (!options.thresholds.empty()) batch.thresholds.push_back(options.thresholds[i]);
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    batches_.push_back(std::move(batch));
  }
  std::vector<RecordedBatch> TakeBatches() { return std::move(batches_); }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<RecordedBatch> batches_;
};

// Never stops; logs (step, bound) at every check of every lane. Its cutoff
// of -inf makes the simulator hand it every lane at every check.
class TraceRule : public EarlyStopRule {
 public:
  TraceRule(const CostOptions& cost, double dt, int lanes) : cost_(cost), dt_(dt), log_(lanes) {}
  const CostOptions& cost() const override { return cost_; }
  double cutoff(int) const override { return -std::numeric_limits<double>::infinity(); }
  bool ShouldStop(int lane, double t, double bound) override {
    log_[static_cast<size_t>(lane)].push_back({std::lround(t / dt_), bound});
    return false;
  }
  const std::vector<std::pair<long, double>>& log(int lane) const {
    return log_[static_cast<size_t>(lane)];
  }

 private:
  const CostOptions& cost_;
  double dt_;
  std::vector<std::vector<std::pair<long, double>>> log_;
};

// The cost with only one term's weights left: its bound is that term so far.
CostOptions OnlyTerm(CostOptions o, int term) {
  auto zero = [](double* w, std::vector<double>* channels) {
    *w = 0.0;
    std::fill(channels->begin(), channels->end(), 0.0);
  };
  if (term != 0) zero(&o.sivcl_weight, &o.sivcl_channel_weights);
  if (term != 1) zero(&o.sst_weight, &o.sst_channel_weights);
  if (term != 2) zero(&o.slrs_weight, &o.slrs_channel_weights);
  return o;
}

// What one candidate's traced runs say.
struct Trace {
  long full_steps = 0;  // without stopping (the horizon, or the divergence)
  bool diverged = false;
  double J = 0.0;
  double final_term[3] = {0.0, 0.0, 0.0};  // SIVCL, SST, SLRS as J has them
  std::vector<long> check_step;
  std::vector<double> bound;    // the full bound at each check
  std::vector<double> term[3];  // each term's bound at each check
};

constexpr int kRules = 6;
const char* const kRuleNames[kRules] = {
    "none", "bound", "bound+final_sivcl", "bound+final_sst", "bound+final_slrs", "clairvoyant"};

// The step candidate `t` ends at under rule `r`, with threshold `c`.
long EndStep(const Trace& t, double c, int r) {
  if (r == 0 || !(c < std::numeric_limits<double>::infinity())) return t.full_steps;
  if (r == 5) return t.J >= c ? 0 : t.full_steps;
  const int term = r - 2;  // r = 2, 3, 4: SIVCL, SST, SLRS known
  for (size_t k = 0; k < t.bound.size(); ++k) {
    double b = t.bound[k];
    if (r >= 2 && !t.diverged) b += t.final_term[term] - t.term[term][k];
    if (b >= c) return t.check_step[k];
  }
  return t.full_steps;
}

long Schedule(std::span<const long> durations, int workers) {
  std::priority_queue<long, std::vector<long>, std::greater<long>> free_at;
  for (int w = 0; w < workers; ++w) free_at.push(0);
  long end = 0;
  for (long d : durations) {
    const long start = free_at.top();
    free_at.pop();
    free_at.push(start + d);
    end = std::max(end, start + d);
  }
  return end;
}

}  // namespace

long LockStepWall(std::span<const long> pack_steps, int threads) {
  return Schedule(pack_steps, threads);
}

long RefillWall(std::span<const long> steps, int lanes, int threads) {
  return Schedule(steps, lanes * threads);
}

StopLimitFigures MeasureStopLimit(const config::RunConfig& rc_in, int lanes, int threads) {
  // The tuning as `tune` runs it (cli/commands/tune.cc): its cost kind, its
  // threads unless given, early stopping (PSO's alone).
  config::RunConfig rc = rc_in;
  if (rc.tuning.optimizer.optimizer != "pso")
    throw std::invalid_argument("bench --stop-limit: the config must tune with pso (it has " +
                                rc.tuning.optimizer.optimizer + "): only PSO stops early");
  if (threads > 0) rc.tuning.optimizer.threads = threads;
  // The recorder sees the problem in natural gains, under the transform.
  std::unique_ptr<RecordingProblem> recording;
  jobs::TuningSetupOptions wrapped{lanes};
  wrapped.wrap = [&recording](const TuningProblem& p) -> const optim::Problem& {
    recording = std::make_unique<RecordingProblem>(p);
    return *recording;
  };
  const jobs::TuningSetup setup(rc, wrapped);
  const CostEvaluator& evaluator = setup.evaluator();
  const TuningProblem& problem = setup.problem();
  optim::OptimizerOptions options = setup.options();
  // The replay's stop test is the bound against the threshold, which is the
  // evaluator's exactly for one scenario with share 1 (StopState).
  if (evaluator.scenarios().size() != 1)
    throw std::invalid_argument(
        "bench --stop-limit: the config must have one scenario (no sampling:), it has " +
        std::to_string(evaluator.scenarios().size()));
  if (AggregationShares({0.0}, rc.aggregation)[0] != 1.0)
    throw std::invalid_argument(
        "bench --stop-limit: the one scenario's aggregation share must be 1");
  if (evaluator.scenarios()[0].simulation.integrator != IntegratorKind::kRk4)
    throw std::invalid_argument("bench --stop-limit: the config must integrate with RK4");
  options.early_stop = true;
  evaluator.ResetCounts();
  const optim::Result result = optim::Minimize(setup.search(), options);

  StopLimitFigures f;
  f.lanes = lanes;
  f.threads = options.threads;
  f.best_J = result.best_cost;
  const SimulationCounts counts = evaluator.counts();
  f.measured_lane_steps = counts.lane_steps;
  f.measured_pack_steps = counts.pack_steps;
  for (int r = 0; r < kRules; ++r) f.rules.push_back({kRuleNames[r]});

  // The runs as the tuning took them: recording nothing, the error
  // integrals only where the cost reads them.
  const Scenario& scenario = evaluator.scenarios()[0];
  SimulationOptions sim = scenario.simulation;
  sim.record_every = 0;
  sim.error_integrals = problem.ReadsErrorIntegrals() || ReadsErrorIntegrals(evaluator.cost());
  const CostOptions& cost = evaluator.cost();
  const CostOptions term_cost[3] = {OnlyTerm(cost, 0), OnlyTerm(cost, 1), OnlyTerm(cost, 2)};
  optim::ThreadPool pool(options.threads);

  const std::vector<RecordedBatch> batches = recording->TakeBatches();
  f.batches = static_cast<long>(batches.size());
  for (const RecordedBatch& batch : batches) {
    const size_t n = batch.points.size();
    std::vector<double> threshold(n, std::numeric_limits<double>::infinity());
    if (!batch.thresholds.empty()) threshold = batch.thresholds;
    bool any = false;
    for (double c : threshold) any = any || c < std::numeric_limits<double>::infinity();
    std::vector<ControllerSpec> specs;
    for (const Eigen::VectorXd& x : batch.points) specs.push_back(problem.SpecFor(x));
    const std::vector<LanePack> packs = CutIntoLanePacks(specs, lanes);  // the evaluator's
    std::vector<Trace> traces(n);
    // Variant 0: the full bound (and the run's own cost); 1-3: one term
    // each, needed only where a threshold can stop something.
    for (int v = 0; v < (any ? 4 : 1); ++v) {
      const CostOptions& bound_cost = v == 0 ? cost : term_cost[v - 1];
      optim::ParallelFor(&pool, static_cast<int64_t>(packs.size()), [&](int64_t p) {
        const auto [begin, end] = packs[static_cast<size_t>(p)];
        TraceRule rule(bound_cost, sim.time_step, lanes);
        const ScopedEarlyStop scope(&rule);
        std::vector<SimulationResult> runs;
        if (end - begin == 1) {
          runs.push_back(SimulateScenario(scenario, specs[begin], sim));
        } else {
          std::vector<const ControllerSpec*> members;
          for (size_t i = begin; i < end; ++i) members.push_back(&specs[i]);
          runs = SimulateScenarioLanes(scenario, members, sim, lanes);
        }
        for (size_t i = begin; i < end; ++i) {
          Trace& t = traces[i];
          // A scalar run's rule sees lane 0 for each run in turn.
          const int lane = end - begin == 1 ? 0 : static_cast<int>(i - begin);
          const auto& log = rule.log(lane);
          if (v == 0) {
            const SimulationResult& r = runs[i - begin];
            const CostBreakdown c = EvaluateCost(r, cost);
            t.full_steps = r.steps;
            t.diverged = r.diverged;
            t.J = c.J;
            t.final_term[0] = c.SIVCL;
            t.final_term[1] = c.SST;
            t.final_term[2] = c.SLRS;
            for (const auto& [step, b] : log) {
              t.check_step.push_back(step);
              t.bound.push_back(b);
            }
          } else {
            for (const auto& e : log) t.term[v - 1].push_back(e.second);
          }
        }
      });
    }
    if (any)
      for (const Trace& t : traces)
        for (const auto& term : t.term)
          if (term.size() != t.bound.size())
            throw std::logic_error("bench --stop-limit: the traced runs checked at other steps");
    for (int r = 0; r < kRules; ++r) {
      std::vector<long> end_step(n);
      for (size_t i = 0; i < n; ++i) end_step[i] = EndStep(traces[i], threshold[i], any ? r : 0);
      StopRuleSteps& s = f.rules[static_cast<size_t>(r)];
      std::vector<long> pack_longest;
      for (const auto& [begin, end] : packs) {
        long longest = 0;
        for (size_t i = begin; i < end; ++i) {
          s.candidate_steps += end_step[i];
          longest = std::max(longest, end_step[i]);
        }
        s.pack_steps += end - begin == 1 ? longest : longest * lanes;
        pack_longest.push_back(longest);
      }
      s.wall_lockstep += LockStepWall(pack_longest, options.threads);
      s.wall_refill += RefillWall(end_step, lanes, options.threads);
    }
    if (any) {
      for (size_t i = 0; i < n; ++i) {
        if (!(threshold[i] < std::numeric_limits<double>::infinity())) continue;
        ++f.candidates;
        if (traces[i].J >= threshold[i]) ++f.candidates_at_or_above;
      }
    }
  }
  return f;
}

}  // namespace quadtune::bench
