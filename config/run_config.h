// A run config: the YAML file a user passes to `quadtune simulate` (and,
// later, `tune`), read into the core's plain structs. Sections:
//
//   name:        a label for reports
//   vehicle:     the controller's nominal model (VehicleParams; Table 4.1 defaults)
//   plant:       how the true plant differs: model (full | design), mass_factor,
//                inertia_factor, changes: [{time, mass_factor, inertia_factor}]
//   disturbance: kind (acceleration | force_torque), start_time, end_time, d1..d4
//   initial:     position, velocity, euler_deg (or euler), body_rates_deg (or body_rates)
//   reference:   z, phi_deg | phi, theta_deg | theta, psi_deg | psi (signals)
//   simulation:  time_step, horizon, integrator, cvode, control, record_every, envelope
//   controller:  type (baseline | roac | gac | pd_so3: config/controller_configs.h)
//                and a map named after the type
//   cost:        kind, weights, channel_weights, references, unsettled_penalty, settling
//   measurement: sensor noise and delay of the nominal scenario
//   scenarios:   sampled variants for robust costs, and their aggregation
//   tuning:      what `quadtune tune` searches and how (config/tuning_config.h)
//   limits:      workload caps: swarm size, steps per simulation, recorded rows,
//                threads (config/tuning_config.h, docs/troubleshooting.md)
//
// A signal is a number (a constant) or a map {constant, steps: [{time,
// amplitude}], sinusoids: [{amplitude, frequency, phase}]}; in a key ending
// in _deg the constant and amplitudes are degrees (frequency stays rad/s,
// phase rad).
#pragma once

#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/cost_references.h"
#include "quadtune/config/tuning_config.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/scenario.h"
#include "quadtune/core/scenario_set.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune::config {

struct RunConfig {
  std::string source;  // the file it was read from
  Scenario scenario;
  ControllerSpec controller;
  CostOptions cost;                    // cost:
  AutoCostReferences auto_references;  // what cost.references: auto resolved to
  ScenarioSampling sampling;           // scenarios: (variants of the nominal scenario)
  AggregationOptions aggregation;      // scenarios.aggregation
  TuningConfig tuning;                 // tuning: (present only in tuning configs)
  WorkloadLimits limits;               // limits:
  ResolvedTree resolved;               // every key in force, defaults included (EmitYaml)
  // Sections other commands read (tuning, cost, ...) stay in the tree.
  ConfigValue tree;
};

// Loads `path` (following `extends:`), applies `overrides` ("a.b=v") and reads
// it strictly. `extra_sections` are top-level keys the caller reads itself
// (they are not reported as unknown). Throws ConfigError.
RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides,
                        const std::vector<std::string>& extra_sections = {});
// Reads an already loaded (and overridden) tree; `source` names it in errors.
RunConfig ReadRunConfigTree(ConfigValue tree, const std::string& source);
// The same from YAML text (tests and embedded defaults).
RunConfig ParseRunConfig(const std::string& text, const std::string& name,
                         const std::vector<std::string>& overrides = {},
                         const std::vector<std::string>& extra_sections = {});

// Section readers, shared with the other config readers.
VehicleParams ReadVehicle(ConfigMap map, const VehicleParams& defaults);
Signal ReadSignal(ConfigMap& parent, const std::string& key, double scale);
ControllerSpec ReadController(ConfigMap map, const Scenario& scenario);

}  // namespace quadtune::config
