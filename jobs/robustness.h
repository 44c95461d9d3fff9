// What `tune` reports about its optimum beyond the number: which gains press
// on their bounds, and how fragile the optimum is.
//
// At a bound: a gain whose search coordinate (log10 of the gain for a
// log-scaled gain, the gain itself otherwise) lies within kAtBoundFraction of
// the box's width from a bound. The optimiser wanted to go further; the box,
// not the cost, chose that value.
//
// Robustness, in one batch of simulations after the run:
//   - J at the gains as printed (each rounded to kPrintedDigits significant
//     digits, what the summary and gains.md show to a reader);
//   - for each relative level (0.1 %, 1 %), the worst J over the gains
//     multiplied by (1 + s_i level), s_i = +-1: every corner of the cube when
//     2^d <= kMaxDirections, else kMaxDirections sign vectors drawn from a
//     fixed seed (deterministic). Perturbed gains may leave the box by the
//     level: they are what a user who types a slightly different gain gets;
//   - the same worst J for up to kMaxCandidates candidate optima (PSO: the
//     swarm's final personal bests; other optimisers: the best distinct
//     feasible points they evaluated), re-ranked by their worst J over both
//     levels: the flattest candidate is the one with the lowest worst J.
//     It re-ranks where the run ended (after a long PSO run, one basin), so
//     it is not a robust optimum: a tuning with a gain tolerance in its
//     objective (problems/gain_tolerance.h, tuning.robust) is.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quadtune/optim/minimize.h"
#include "quadtune/optim/problem.h"
#include "quadtune/optim/pso.h"
#include "quadtune/optim/transform.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune::jobs {

inline constexpr double kAtBoundFraction = 0.01;
inline constexpr int kPrintedDigits = 6;
inline constexpr int kMaxDirections = 16;
inline constexpr int kMaxCandidates = 10;
inline constexpr double kFragileRelative = 0.01;  // flagged above best J * (1 + this)
inline constexpr uint64_t kDirectionSeed = 20260415;

// "lower", "upper" or "" for gain i at natural value x.
std::string AtBound(const TunedGain& gain, double x);

// v rounded to `digits` significant digits, exactly as "%.{digits}g" prints it.
double RoundSignificant(double v, int digits);

// The sign vectors of the perturbations for dimension d (rows of +-1).
std::vector<Eigen::VectorXd> PerturbationSigns(int d);

// Records every point an optimiser evaluates (search coordinates) with its
// outcome, in batch order, so that the run's personal bests or best points
// can be read back afterwards without changing the optimiser.
class RecordingProblem : public optim::ForwardingProblem {
 public:
  using ForwardingProblem::ForwardingProblem;
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override;
  struct Batch {
    std::vector<Eigen::VectorXd> x;
    std::vector<double> cost;  // +inf unless evaluated and feasible
  };
  const std::vector<Batch>& batches() const { return batches_; }
  void set_constraint_tolerance(double t) { tolerance_ = t; }
  // A run resumed from a checkpoint: its personal bests stand for the
  // batches before it, so that the candidates (each particle's best) are
  // those of the uninterrupted run.
  void RecordPersonalBests(const optim::PsoState& state);

 private:
  mutable std::mutex mutex_;
  mutable std::vector<Batch> batches_;
  double tolerance_ = 0.0;
};

// Up to `count` candidate optima, best first, in search coordinates.
// `swarm` > 0 (PSO): element i of every batch of that size is particle i,
// and each particle's best feasible point is its personal best. Otherwise:
// the best distinct feasible points of any batch.
std::vector<Eigen::VectorXd> CandidateOptima(const RecordingProblem& recorder, int swarm,
                                             int count);

// One perturbation level's worst case at the best.
struct PerturbationLevel {
  double relative = 0.0;        // the level: gains times (1 + s_i relative)
  double worst_J = INFINITY;    // +inf: some perturbed run failed
  Eigen::VectorXd worst_gains;  // natural gains of the worst perturbation
};

// What the robustness check measured (see the file comment), typed.
// result.json writes it under "robustness" (jobs/tune_result.h); the CLI
// renders its lines (cli/io/tune_report.h).
struct Robustness {
  int printed_digits = kPrintedDigits;
  Eigen::VectorXd printed_gains;                 // the best, rounded as the summary prints it
  double J_printed = INFINITY;                   // J at printed_gains; +inf: the run failed
  double best_J = NAN;                           // the best's own J
  std::string directions;                        // which sign vectors were used, in words
  std::vector<PerturbationLevel> perturbations;  // at the best, level by level
  double best_worst_J = NAN;                     // the best's worst J over every level
  size_t candidates = 0;                         // candidate optima ranked (the best included)
  std::string candidate_source;                  // where they came from, in words
  // The flattest candidate: the lowest worst J over both levels
  // (result.json "flattest_candidate").
  Eigen::VectorXd robust_gains;
  double robust_J = NAN, robust_worst_J = NAN;
  size_t robust_rank = 0;  // its rank among the candidates (0: the best)
  size_t evaluations = 0;  // simulated points, in one batch
  double wall_time_s = 0.0;
  // Human sentences: J_printed or a level's worst J above best_J * (1 +
  // kFragileRelative), values in full precision.
  std::vector<std::string> flags;

  bool fragile() const { return !flags.empty(); }
  // (j - best_J) / |best_J|: how far above the best, relatively.
  double RelativeToBest(double j) const;
};

// The robustness of `best` (natural gains, cost best_J) and of up to
// kMaxCandidates `candidates` (natural gains; candidates[0] should be the
// best itself). `threads` simulations run at once.
Robustness MeasureRobustness(const TuningProblem& problem, const Eigen::VectorXd& best,
                             double best_J, const std::vector<Eigen::VectorXd>& candidates,
                             const std::string& candidate_source, int threads);

// MeasureRobustness on a run's candidates, read from `recorder` (PSO: the
// swarm's personal bests; others: the best distinct points evaluated).
Robustness TuneRobustness(const TuningProblem& problem, const optim::ParameterTransform& transform,
                          const RecordingProblem& recorder, const optim::OptimizerOptions& options,
                          const Eigen::VectorXd& best, double best_J);

// The fragility sentences for a best J, the J at the printed gains and the
// worst J per level: those above best_J * (1 + kFragileRelative). `number`
// writes the values (in full in result.json, to a few digits on a terminal).
std::vector<std::string> FragilityFlags(double best_J, double j_printed,
                                        const std::vector<double>& levels,
                                        const std::vector<double>& worst,
                                        const std::function<std::string(double)>& number);

// A relative level as a percentage, to 3 significant digits ("1", "0.1").
std::string Percent(double relative);

// The warning for a gain at a bound ("lower" or "upper"): what to widen.
std::string AtBoundWarning(const std::string& gain, const std::string& side);

}  // namespace quadtune::jobs
