// PSO checkpoints as JSON: the swarm, personal and global bests, history,
// stall counter and the random engine's state, so that a resumed run ends
// bit-identical to an uninterrupted one. Doubles are written in shortest
// round-trip form, so nothing is lost on the way through text.
#pragma once

#include <nlohmann/json.hpp>

#include "optim/pso.h"

namespace quadtune::cli {

nlohmann::ordered_json PsoStateToJson(const optim::PsoState& state);
// Throws std::runtime_error if the JSON is not a checkpoint, naming the
// first field that is missing or of the wrong type ("positions[2][1]: ...").
optim::PsoState PsoStateFromJson(const nlohmann::json& j);

// What a checkpoint of a run must agree with: its config's swarm, search box
// (search coordinates), constraints and budget.
struct CheckpointShape {
  int swarm_size = 0;
  Eigen::VectorXd lower, upper;
  double max_velocity_fraction = 1.0;
  int num_constraints = 0;
  int64_t max_evaluations = 0;
  double constraint_tolerance = 0.0;
};

// A checkpoint is data from a file, so it is checked, not trusted: counts
// (iteration >= 1, evaluations = iteration * swarm_size without overflow and
// within max_evaluations, room for one more generation without overflow,
// stall_iterations < iteration, one history entry per generation), shapes
// (swarm_size vectors of the problem's dimension), values (finite positions
// inside the box, velocities within the velocity limit, costs that fit
// their status, one constraint value per constraint), the random engine's
// state, and the best point: one of the personal bests, with nothing better
// among them, whose cost the last history entry records. Throws
// std::invalid_argument "FIELD = VALUE: RULE" for the first violation.
void ValidatePsoState(const optim::PsoState& state, const CheckpointShape& shape);

}  // namespace quadtune::cli
