// Reading the cost:, measurement: and scenarios: sections.
//
//   cost:
//     kind: thesis | itae              # itae: the smooth surrogate
//     weights: {sivcl: 1, sst: 1, slrs: 1}            # the thesis's a, b, c
//     channel_weights: {sivcl: [4], sst: [n], slrs: [4]}   # optional
//     references: {sivcl: 1, sst: 1, slrs: 1}         # each term is divided by its reference
//     references: auto     # or: each term's value at the initial gains (config/cost_references.h)
//     unsettled_penalty: 1.0           # s, added to T for an output that never settles
//     settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
//   measurement: {position_std, velocity_std, attitude_std_deg, body_rate_std_deg, delay_steps,
//   seed} scenarios:
//     samples: 0, seed: 1, include_nominal: true
//     mass_factor / inertia_factor / disturbance_amplitude: a number, {uniform: [lo, hi]} or
//     {normal: [mean, std]} disturbance_phase_deg / initial_euler_offset_deg: likewise, in degrees
//     noise: {as measurement:, without seed}
//     aggregation: mean | max | cvar | weighted_sum; cvar_level: 0.8; weights: [...]
#pragma once

#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/measurement_model.h"
#include "quadtune/core/response.h"
#include "quadtune/core/scenario_set.h"

namespace quadtune::config {

// The most sampled scenarios a config (scenarios.samples) or `evaluate
// --samples` may ask for: each is a whole simulation per evaluation.
inline constexpr int kMaxScenarioSamples = 100000;

// Also fills one settling band per output (positions get floor_position,
// angles floor_angle_deg). `auto_references`, when given, is set to whether
// the config says `references: auto` (the references are then left at 1
// for ResolveAutoReferences to replace).
CostOptions ReadCost(ConfigMap map, const std::vector<std::string>& outputs,
                     std::vector<SettlingBand>* bands, bool* auto_references = nullptr);
MeasurementNoise ReadMeasurementNoise(ConfigMap map);
void ReadScenarioSampling(ConfigMap map, ScenarioSampling* sampling,
                          AggregationOptions* aggregation);

}  // namespace quadtune::config
