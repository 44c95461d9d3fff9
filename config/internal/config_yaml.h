// Internal to quadtune::config, not installed: the YAML reader of
// config_yaml.cc, shared by the extends: chain (config_load.cc), --set
// (config_overrides.cc) and the typed view (config_map.cc). No yaml-cpp
// type appears here.
#pragma once

#include <string>

#include "quadtune/config/config_tree.h"

namespace quadtune::config::detail {

// One config text as a tree of values (any root kind). `name` stands for the
// file in every location; `path` is the key path the text is the value of
// ("" for a whole config, the key of a --set value), for messages.
ConfigValue ParseYaml(const std::string& text, const std::string& name,
                      const std::string& path = "");
// What a core tag ("!!int") says a value is ("an integer"), for messages;
// "" for a tag that is not a core one.
const char* TagMeaning(const std::string& tag);

}  // namespace quadtune::config::detail
