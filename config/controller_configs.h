// The per-controller section readers, one file each (roac_config.cc,
// gac_config.cc, pd_config.cc), called by run_config.cc's ReadController.
#pragma once

#include <string>
#include <vector>

#include "config/config_tree.h"
#include "core/scenario.h"
#include "problems/controller_spec.h"

namespace quadtune::config {

// `map` is the controller's own section (controller.roac / controller.gac).
RoacSpec ReadRoacSpec(ConfigMap map, const Scenario& scenario);
GacSpec ReadGacSpec(ConfigMap map, const Scenario& scenario);
PdSo3Spec ReadPdSo3Spec(ConfigMap map, const Scenario& scenario);

// The regulated output names each controller reports (for settling bands).
std::vector<std::string> ControllerOutputNames(const ControllerSpec& spec);

}  // namespace quadtune::config
