// pagmo2's pso_gen against quadtune's PSO on the same cost and the same
// number of evaluations, in one process, one after the other. Built only
// where find_package(Pagmo) succeeds (libpagmo-dev); `quadtune bench` runs it
// as a child and folds its ratios into its own report.
//
//   pagmo_bench CONFIG [KEY=VALUE ...]
//
// prints one JSON object with three runs of N = tuning.max_evaluations
// evaluations (swarm tuning.pso.swarm_size, every core):
//   quadtune: RunReferenceTuning, as `quadtune bench` times it (SIMD lanes);
//   pagmo thread_bfe: pso_gen over a UDP whose fitness() simulates one
//     candidate on the scalar path, the swarm spread over threads by
//     thread_bfe: what a pagmo user writing the obvious UDP gets (the
//     issue's comparison, pagmo_ratio = its time / quadtune's);
//   pagmo member_bfe: the same with a batch_fitness() that hands the whole
//     swarm to quadtune's batch evaluator (lanes and threads): pagmo's
//     optimiser with quadtune's engine, which isolates the optimiser's cost
//     (pagmo_batch_ratio).
#include <chrono>
#include <iomanip>
#include <iostream>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/batch_evaluators/thread_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <string>
#include <thread>
#include <vector>

#include "bench/harness.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/simd.h"
#include "quadtune/optim/parallel_for.h"
#include "quadtune/problems/tuning_problem.h"

namespace {

using Clock = std::chrono::steady_clock;

// pagmo copies its UDP; every copy shares the one problem (immutable,
// thread-safe to evaluate).
const quadtune::TuningProblem* g_problem = nullptr;

std::pair<pagmo::vector_double, pagmo::vector_double> Bounds() {
  const Eigen::VectorXd lo = g_problem->LowerBounds(), hi = g_problem->UpperBounds();
  return {{lo.data(), lo.data() + lo.size()}, {hi.data(), hi.data() + hi.size()}};
}

// One candidate at a time (natural units), as a pagmo user would write it.
struct ScalarUdp {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const Eigen::VectorXd v =
        Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    return {g_problem->Evaluate(v).cost};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return Bounds(); }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
};

// The whole swarm at once through quadtune's batch evaluator.
struct BatchUdp : ScalarUdp {
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const size_t n = g_problem->Dimension();
    std::vector<Eigen::VectorXd> xs;
    for (size_t i = 0; i < dvs.size(); i += n)
      xs.push_back(Eigen::Map<const Eigen::VectorXd>(dvs.data() + i, static_cast<Eigen::Index>(n)));
    std::vector<quadtune::optim::Evaluation> out(xs.size());
    static quadtune::optim::ThreadPool pool(quadtune::optim::DefaultThreadCount());
    quadtune::optim::EvaluateOptions options;
    options.pool = &pool;
    g_problem->EvaluateBatch(xs, out, options);
    pagmo::vector_double f;
    for (const auto& e : out) f.push_back(e.cost);
    return f;
  }
};

struct PagmoRun {
  double seconds = 0.0, best = 0.0;
  unsigned long long evaluations = 0;
};

template <class Udp, class Bfe>
PagmoRun RunPagmo(int particles, int generations) {
  const auto start = Clock::now();
  pagmo::problem prob{Udp{}};
  pagmo::pso_gen pso(static_cast<unsigned>(generations - 1), 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u,
                     false, 1u);
  pso.set_bfe(pagmo::bfe{Bfe{}});
  pagmo::population pop{prob, pagmo::bfe{Bfe{}},
                        static_cast<pagmo::population::size_type>(particles), 1u};
  pop = pagmo::algorithm{pso}.evolve(pop);
  PagmoRun r;
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  r.best = pop.champion_f()[0];
  r.evaluations = pop.get_problem().get_fevals();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: pagmo_bench CONFIG [KEY=VALUE ...]\n";
    return 2;
  }
  try {
    const std::vector<std::string> overrides(argv + 2, argv + argc);
    const quadtune::config::RunConfig rc = quadtune::config::LoadRunConfig(argv[1], overrides);
    quadtune::CostEvaluator evaluator =
        quadtune::CostEvaluator::FromSampling(rc.scenario, rc.sampling, rc.cost, rc.aggregation);
    const quadtune::TuningProblem problem(evaluator, rc.controller, rc.tuning.gains,
                                          rc.tuning.requirements);
    g_problem = &problem;
    const int particles = rc.tuning.optimizer.pso.swarm_size;
    const int generations = static_cast<int>(rc.tuning.optimizer.max_evaluations / particles);

    const quadtune::bench::ReferenceTuningFigures ours =
        quadtune::bench::RunReferenceTuning(rc, quadtune::NativeLaneWidth());
    const PagmoRun scalar = RunPagmo<ScalarUdp, pagmo::thread_bfe>(particles, generations);
    const PagmoRun batch = RunPagmo<BatchUdp, pagmo::member_bfe>(particles, generations);

    std::cout << std::setprecision(6) << "{\"particles\": " << particles
              << ", \"generations\": " << generations << ", \"threads\": " << ours.threads
              << ", \"quadtune_s\": " << ours.wall_s
              << ", \"quadtune_evaluations\": " << ours.evaluations
              << ", \"quadtune_best_J\": " << ours.best_J << ", \"pagmo_s\": " << scalar.seconds
              << ", \"pagmo_evaluations\": " << scalar.evaluations
              << ", \"pagmo_best_J\": " << scalar.best << ", \"pagmo_batch_s\": " << batch.seconds
              << ", \"pagmo_batch_evaluations\": " << batch.evaluations
              << ", \"pagmo_batch_best_J\": " << batch.best
              << ", \"pagmo_ratio\": " << scalar.seconds / ours.wall_s
              << ", \"pagmo_batch_ratio\": " << batch.seconds / ours.wall_s << "}\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "pagmo_bench: " << e.what() << "\n";
    return 1;
  }
}
