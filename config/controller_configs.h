// The controller readers: one table with a row per controller.type, and the
// per-controller section readers it names, one file each
// (baseline_config.cc, roac_config.cc, gac_config.cc, pd_config.cc).
//
// run_config.cc's ReadController takes the valid types, their order in the
// error message, its did-you-mean and the default (the first row) from the
// table, and reads the chosen type's section with the row's reader. A new
// controller adds its reader below, its file, and one row in
// controller_configs.cc (docs/extending.md); the row's type name is the
// problems layer's (ControllerEntry<Spec>::kName, problems/controller_registry.h),
// so config and registry cannot disagree on it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/core/scenario.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune::config {

// `map` is the controller's own section (controller.baseline, controller.roac, ...).
BaselineSpec ReadBaselineSpec(ConfigMap map, const Scenario& scenario);
RoacSpec ReadRoacSpec(ConfigMap map, const Scenario& scenario);
GacSpec ReadGacSpec(ConfigMap map, const Scenario& scenario);
PdSo3Spec ReadPdSo3Spec(ConfigMap map, const Scenario& scenario);

// One controller.type.
struct ControllerReader {
  const char* type;  // controller.type, and the name of its section
  // Reads the section (controller.<type>) into its ControllerSpec alternative.
  ControllerSpec (*read)(ConfigMap section, const Scenario& scenario);
  // The regulated output names the controller reports (for settling bands).
  std::vector<std::string> (*output_names)(const ControllerSpec& spec);
};

// Every controller type, in the order the error message lists them; the
// first is the default. One row per ControllerSpec alternative.
std::span<const ControllerReader> ControllerReaders();

// The regulated output names each controller reports (for settling bands).
std::vector<std::string> ControllerOutputNames(const ControllerSpec& spec);

}  // namespace quadtune::config
