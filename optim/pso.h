// Particle swarm optimisation, with the options and the checkpoint state.
//
// Each particle i keeps a position x_i, a velocity v_i and its personal best
// p_i; l_i is the best personal best in its neighbourhood (the whole swarm for
// the global topology, i-k..i+k for the ring). Per dimension, with r1, r2
// drawn uniformly from [0, 1):
//
//   inertia:      v <- w v + c1 r1 (p - x) + c2 r2 (l - x)
//   constriction: v <- chi (v + c1 r1 (p - x) + c2 r2 (l - x)),
//                 chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, phi = c1 + c2 > 4
//                 (Clerc and Kennedy 2002; phi = 4.1 gives chi = 0.7298)
//
// then |v_d| <= max_velocity_fraction (upper_d - lower_d), x <- x + v, and a
// coordinate that leaves the box is reflected back (velocity reversed) or
// absorbed onto the bound (velocity zeroed). "Better" is Deb's rules
// (DebBetter in optim/run_tracker.h), so infeasible points are ranked by
// violation alone and their costs are never computed.
//
// Each generation is one Problem::EvaluateBatch call. All random numbers are
// drawn on the calling thread from one std::mt19937_64 seeded with the run's
// seed, so a seed gives the same history at any thread count.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/optim/problem.h"
#include "quadtune/optim/result.h"
#include "quadtune/optim/run_options.h"

namespace quadtune::optim {

// Everything a PSO run needs to carry on exactly where it was: captured
// after a generation has been evaluated and the stopping rules have let the
// run continue.
struct PsoState {
  int64_t iteration = 0;    // generations done (the initial swarm is 1)
  int64_t evaluations = 0;  // points evaluated so far
  std::vector<Eigen::VectorXd> positions;
  std::vector<Eigen::VectorXd> velocities;
  std::vector<Eigen::VectorXd> personal_best_positions;
  std::vector<Evaluation> personal_best;
  Eigen::VectorXd best_position;  // best over the whole run (Deb's rules)
  Evaluation best;
  std::vector<HistoryEntry> history;
  int64_t stall_iterations = 0;  // generations since the last significant improvement
  // The std::mt19937_64 written with operator<<; read back with operator>>.
  std::string rng_state;
};

struct PsoOptions {
  enum class VelocityRule {
    kInertia,       // v <- w v + ...: w from inertia_start to inertia_end
    kConstriction,  // Clerc's chi, from phi = cognitive + social > 4
  };
  enum class Topology {
    kGlobal,  // every particle follows the swarm's best
    kRing,    // particle i follows the best of i-k..i+k (k = ring_neighbours)
  };
  enum class Boundary {
    kReflect,  // mirror the overshoot back into the box, reverse the velocity
    kAbsorb,   // put the particle on the bound, zero that velocity component
  };
  enum class Initialization {
    kUniform,         // positions drawn independently and uniformly in the box
    kLatinHypercube,  // each dimension's range cut into swarm_size strata, one particle per stratum
  };

  // Particles per generation, and points per batch evaluation.
  int swarm_size = 40;
  VelocityRule velocity_rule = VelocityRule::kConstriction;
  // Inertia weight w, linearly decreasing from inertia_start (first velocity
  // update) to inertia_end (at max_iterations, or at the last generation the
  // evaluation budget allows); equal values give a constant w. Inertia rule
  // only. 0.9 -> 0.4 is Shi and Eberhart's classic schedule.
  double inertia_start = 0.9;
  double inertia_end = 0.4;
  // Acceleration coefficients c1 (towards p) and c2 (towards l). 2.05 each
  // gives phi = 4.1, the standard constriction setting.
  double cognitive = 2.05;
  double social = 2.05;
  Topology topology = Topology::kGlobal;
  // k of the ring topology (neighbourhood 2k+1 particles).
  int ring_neighbours = 1;
  // Speed limit per dimension as a fraction of the box width, in (0, 1].
  double max_velocity_fraction = 0.5;
  Boundary boundary = Boundary::kReflect;
  Initialization initialization = Initialization::kLatinHypercube;
  // Stop (kStalled) after this many generations in which the best did not
  // improve by more than stall_relative_tolerance * |best cost| (or, while
  // infeasible, the violation by that fraction of itself); 0 disables it.
  int stall_iterations = 100;
  double stall_relative_tolerance = 1e-12;

  // Called with the state every checkpoint_every generations (0: never).
  int checkpoint_every = 0;
  std::function<void(const PsoState&)> checkpoint_callback;
  // When set, the run continues from this state instead of starting afresh.
  // The problem and every other option must be those of the captured run.
  std::optional<PsoState> resume_from;

  // Throws std::invalid_argument naming the first invalid field, e.g.
  // "Invalid PsoOptions::swarm_size = 0: must be > 0".
  void Validate() const;
};

// Minimises `problem` with PSO. Throws std::invalid_argument for invalid
// options (including max_evaluations < swarm_size, a resume state of the wrong
// shape) and rethrows whatever the problem throws.
Result MinimizePso(const Problem& problem, const RunOptions& run, const PsoOptions& options,
                   const std::string& optimizer_name = "pso");

// Clerc's constriction factor chi for phi = c1 + c2 > 4.
double ConstrictionFactor(double phi);

}  // namespace quadtune::optim
