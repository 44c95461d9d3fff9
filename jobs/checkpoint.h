// PSO checkpoints as JSON: the swarm, personal and global bests, history,
// stall counter and the random engine's state, so that a resumed run ends
// bit-identical to an uninterrupted one. Doubles are written in shortest
// round-trip form, so nothing is lost on the way through text.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "quadtune/optim/pso.h"

namespace quadtune::jobs {

nlohmann::ordered_json PsoStateToJson(const optim::PsoState& state);
// Throws std::runtime_error if the JSON is not a checkpoint, naming the
// first field that is missing or of the wrong type ("positions[2][1]: ...").
optim::PsoState PsoStateFromJson(const nlohmann::json& j);

// What a checkpoint was written for: its run's resolved config, as the text
// of config.resolved.yaml and its SHA-256, with the seed, optimiser and
// budget spelled out for a reader. A resume continues the run its checkpoint
// came from and no other: the swarm of one config carried on under another
// is neither run's result.
struct CheckpointConfig {
  std::string resolved_yaml;
  std::string sha256;  // of resolved_yaml
  std::optional<uint64_t> seed;
  std::string optimizer;
  int64_t max_evaluations = 0;
};

// The checkpoint.json a run writes: the state and, under "config", what it
// was written for.
nlohmann::ordered_json CheckpointToJson(const optim::PsoState& state,
                                        const CheckpointConfig& config);
// The "config" of a checkpoint. Throws std::runtime_error naming the field;
// a checkpoint without one (from a quadtune that did not record it) is
// refused, since nothing tells whether its config still holds.
CheckpointConfig CheckpointConfigFromJson(const nlohmann::json& j);

// Keys of the resolved config a resume may change: they change how a run
// is computed, never its result (docs/model.md: bit-identical for any
// number of threads).
inline const char* const kResumeMayChange[] = {"tuning.threads"};

// Throws config::ConfigError unless `resolved_yaml_now` (the folder's
// config.resolved.yaml with this command's overrides, resolved again) is
// the config `recorded` was written for, up to kResumeMayChange. The
// message names the first key that differs, in the recorded config's
// order: "CHECKPOINT: written for tuning.seed = 1, but CONFIG now says
// tuning.seed = 7 ...".
void CheckCheckpointConfig(const CheckpointConfig& recorded, const std::string& resolved_yaml_now,
                           const std::string& checkpoint_file, const std::string& config_file);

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

}  // namespace quadtune::jobs
