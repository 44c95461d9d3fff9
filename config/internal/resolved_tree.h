// Internal to quadtune::config, not installed: the yaml-cpp node behind a
// ResolvedTree, shared by the typed view that writes it (config_map.cc) and
// the emitter that renders it (resolved_tree.cc). The one header that names
// a yaml-cpp type; public headers never include it (docs/architecture.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include "quadtune/config/config_tree.h"

namespace quadtune::config {

struct ResolvedTree::Node {
  YAML::Node yaml;
};

}  // namespace quadtune::config
