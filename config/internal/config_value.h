// Internal to quadtune::config, not installed: helpers on the value tree
// (config_value.cc) that more than one part of the reader uses.
#pragma once

#include <string>

#include "quadtune/config/config_tree.h"

namespace quadtune::config::detail {

// A value as a message shows it: a scalar's text, "(a map)", "(a list)",
// "(empty)".
std::string Quote(const ConfigValue& v);
// Writes `child` over `base`: maps merge key by key, anything else replaces
// the base whole (the rule of `extends:` and of --set).
void Merge(const ConfigValue& child, ConfigValue* base);

}  // namespace quadtune::config::detail
