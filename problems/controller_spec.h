// Which controller closes the loop, with its gains and settings. One
// alternative per controller type.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "quadtune/core/baseline_controller.h"
#include "quadtune/problems/gac_spec.h"
#include "quadtune/problems/pd_so3_spec.h"
#include "quadtune/problems/roac_spec.h"

namespace quadtune {

struct BaselineSpec {
  BaselineGains gains;
};

// A new controller adds its spec here, at the end, and its ControllerEntry
// in problems/controller_registry.h (docs/extending.md).
using ControllerSpec = std::variant<BaselineSpec, RoacSpec, GacSpec, PdSo3Spec>;

// "baseline", "roac", "gac" or "pd_so3": controller.type in a config.
std::string ControllerTypeName(const ControllerSpec& spec);

}  // namespace quadtune
