// `--set key.path=value` overrides (and the Python module's overrides),
// applied to a loaded tree.
#include <algorithm>
#include <sstream>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/internal/config_bytes.h"
#include "quadtune/config/internal/config_value.h"
#include "quadtune/config/internal/config_yaml.h"

namespace quadtune::config {

using detail::FirstInvalidUtf8;
using detail::HexByte;
using detail::Merge;
using detail::ParseYaml;

void ApplyOverride(const std::string& assignment, ConfigValue* root) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment +
                      "': expected key.path=value (for example --set simulation.horizon=2)");
  const std::string key_path = assignment.substr(0, eq);
  if (const size_t bad = FirstInvalidUtf8(assignment); bad != std::string::npos)
    throw ConfigError("--set " + key_path.substr(0, std::min(bad, key_path.size())) + ": byte " +
                      HexByte(static_cast<unsigned char>(assignment[bad])) + " at offset " +
                      std::to_string(bad) +
                      " of the assignment is not UTF-8 (values are UTF-8 text)");
  // An empty value would parse as null, which silently restores the default.
  if (assignment.find_first_not_of(" \t", eq + 1) == std::string::npos)
    throw ConfigError("--set '" + assignment + "': empty value; give one (for example --set " +
                      key_path + "=1), or leave the --set out to keep the config's value");
  ApplyOverrideValue(key_path, ParseYaml(assignment.substr(eq + 1), "--set " + key_path, key_path),
                     root);
}

void ApplyOverrideValue(const std::string& key_path, ConfigValue value, ConfigValue* root,
                        const std::string& source) {
  const std::string where = source.empty() ? "--set " + key_path : source;
  const Location loc{where, 0, 0};
  value.location = loc;
  value.key_location = loc;
  ConfigValue* node = root;
  std::stringstream parts(key_path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) {
    if (part.empty()) throw ConfigError(where + ": empty key in '" + key_path + "'");
    keys.push_back(part);
  }
  if (keys.empty()) throw ConfigError(where + ": empty key path");
  for (size_t i = 0; i < keys.size(); ++i) {
    if (node->kind == ConfigValue::Kind::kNull) node->kind = ConfigValue::Kind::kMap;
    if (node->kind != ConfigValue::Kind::kMap)
      throw ConfigError(where + ": '" + keys[i - 1] + "' is not a map");
    ConfigValue* child = node->Find(keys[i]);
    if (child == nullptr) {
      node->map.emplace_back(keys[i], ConfigValue{});
      child = &node->map.back().second;
      child->location = loc;
      child->key_location = loc;
    }
    node = child;
  }
  Merge(value, node);
  node->location = loc;
  node->key_location = loc;
}

}  // namespace quadtune::config
