// Pure random search: the baseline every other optimiser must beat. Points
// are drawn uniformly in the box, batch_size at a time, each batch one
// Problem::EvaluateBatch call; the best under Deb's rules is kept.
#pragma once

#include <string>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

struct RandomSearchOptions {
  // Points per batch (one iteration). The last batch is cut to the budget.
  int batch_size = 64;

  // Throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

// Evaluates initial_points first (in the first batch), then uniform draws
// until the evaluation or iteration budget, the target or the callback stops
// it. Costs of infeasible points are skipped.
Result MinimizeRandomSearch(const Problem& problem, const RunOptions& run,
                            const RandomSearchOptions& options,
                            const std::string& optimizer_name = "random");

}  // namespace quadtune::optim
