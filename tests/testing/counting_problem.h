// A problem that forwards every batch and counts the evaluations that came
// back stopped (exact early stopping), so that a test of "the same bits with
// stopping on and off" can show that something did stop.
#pragma once

#include <span>

#include "quadtune/optim/problem.h"

namespace quadtune::testing {

class CountingProblem : public optim::ForwardingProblem {
 public:
  using ForwardingProblem::ForwardingProblem;
  void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<optim::Evaluation> out,
                     const optim::EvaluateOptions& options) const override {
    inner_.EvaluateBatch(xs, out, options);
    for (const optim::Evaluation& e : out) stopped += e.status == optim::EvaluationStatus::kStopped;
  }
  mutable int stopped = 0;
};

}  // namespace quadtune::testing
