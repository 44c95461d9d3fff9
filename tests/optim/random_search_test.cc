#include "quadtune/optim/random_search.h"

#include <gtest/gtest.h>

#include <vector>

#include "quadtune/optim/benchmark_functions.h"
#include "quadtune/optim/problem.h"
#include "tests/testing/matchers.h"

namespace quadtune::optim {
namespace {

TEST(RandomSearch, SpendsExactlyTheBudgetInBatches) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  RunOptions run;
  run.seed = 1;
  run.max_evaluations = 150;
  // The batch sizes as the problem sees them, counted outside the optimiser.
  class Recorder : public ForwardingProblem {
   public:
    using ForwardingProblem::ForwardingProblem;
    void EvaluateBatch(std::span<const Eigen::VectorXd> xs, std::span<Evaluation> out,
                       const EvaluateOptions& options) const override {
      sizes.push_back(xs.size());
      inner_.EvaluateBatch(xs, out, options);
    }
    mutable std::vector<size_t> sizes;
  } recorder(sphere);
  const Result r = MinimizeRandomSearch(recorder, run, RandomSearchOptions{});
  EXPECT_EQ(r.status, Status::kMaxEvaluations);
  EXPECT_EQ(r.evaluations, 150);
  EXPECT_EQ(r.iterations, 3);  // batches of 64, 64 and the remaining 22
  EXPECT_EQ(recorder.sizes, (std::vector<size_t>{64, 64, 22}));
  ASSERT_EQ(r.history.size(), 3u);
  EXPECT_EQ(r.history[0].evaluations, 64);
  EXPECT_EQ(r.history[1].evaluations, 128);
  EXPECT_EQ(r.history[2].evaluations, 150);
}

TEST(RandomSearch, ImprovesWithTheBudgetAsUniformSamplingPredicts) {
  // On the 2-D sphere in [-5.12, 5.12]^2, P(f < r^2) = pi r^2 / 10.24^2 per
  // draw, so 10000 draws make f < 0.05 all but certain (miss ~ e^-150).
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  RunOptions run;
  run.seed = 2;
  run.max_evaluations = 10000;
  EXPECT_LT(MinimizeRandomSearch(sphere, run, RandomSearchOptions{}).best_cost, 0.05);
}

TEST(RandomSearch, RejectsANonPositiveBatch) {
  const BenchmarkProblem sphere(BenchmarkFunction::kSphere, 2);
  RunOptions run;
  run.seed = 1;
  RandomSearchOptions o;
  o.batch_size = 0;
  EXPECT_THROW_MESSAGE(MinimizeRandomSearch(sphere, run, o),
                       "Invalid RandomSearchOptions::batch_size = 0: must be > 0");
}

}  // namespace
}  // namespace quadtune::optim
