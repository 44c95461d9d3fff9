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
//     levels: the robust best is the candidate with the lowest worst J.
#pragma once

#include <Eigen/Core>
#include <mutex>
#include <nlohmann/json.hpp>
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
// {gain: "lower" | "upper" | null} in the problem's gain order.
nlohmann::ordered_json AtBoundJson(const std::vector<TunedGain>& gains, const Eigen::VectorXd& x);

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

// The robustness block of result.json (see the file comment). `best` and
// `candidates` are natural gains; candidates[0] should be the best itself.
// `threads` simulations run at once.
struct Robustness {
  nlohmann::ordered_json json;
  Eigen::VectorXd robust_best;     // natural gains of the robust best
  std::vector<std::string> flags;  // human sentences for the summary
};
Robustness MeasureRobustness(const TuningProblem& problem, const Eigen::VectorXd& best,
                             double best_J, const std::vector<Eigen::VectorXd>& candidates,
                             const std::string& candidate_source, int threads);

// What RunTuning stores under result.json's "robustness": MeasureRobustness
// on the run's candidates (read from `recorder`), with the summary's flags
// under "flags". *robust_natural receives the robust best's gains.
nlohmann::ordered_json TuneRobustness(const TuningProblem& problem,
                                      const optim::ParameterTransform& transform,
                                      const RecordingProblem& recorder,
                                      const optim::OptimizerOptions& options,
                                      const Eigen::VectorXd& best, double best_J,
                                      Eigen::VectorXd* robust_natural);

// The summary's lines about bounds and robustness (tune's stdout, gains.md),
// from result.json.
void PrintTuneReport(const nlohmann::ordered_json& result, std::ostream& os);
std::string TuneReportMarkdown(const nlohmann::ordered_json& result);

// Warnings for the summary: a gain at a bound, a fragile optimum.
std::vector<std::string> AtBoundWarnings(const nlohmann::ordered_json& at_bound);

}  // namespace quadtune::jobs
