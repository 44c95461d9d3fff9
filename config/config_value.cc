// The value tree itself: locations, lookups, the flow rendering, and the
// rule by which one value overrides another (`extends:` and --set alike).
#include "quadtune/config/internal/config_value.h"

#include <sstream>

namespace quadtune::config {
namespace detail {

std::string Quote(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigValue::Kind::kScalar: return v.scalar;
    case ConfigValue::Kind::kNull: return "(empty)";
    case ConfigValue::Kind::kMap: return "(a map)";
    case ConfigValue::Kind::kSequence: return "(a list)";
  }
  return "";
}

// Child keys override base keys; maps merge recursively.
void Merge(const ConfigValue& child, ConfigValue* base) {
  if (child.kind != ConfigValue::Kind::kMap || base->kind != ConfigValue::Kind::kMap) {
    const Location key_loc = base->key_location;
    *base = child;
    if (base->key_location.line == 0) base->key_location = key_loc;
    return;
  }
  for (const auto& [key, value] : child.map) {
    ConfigValue* existing = base->Find(key);
    if (existing == nullptr) {
      base->map.emplace_back(key, value);
    } else {
      Merge(value, existing);
      existing->key_location = value.key_location;
    }
  }
  base->location = child.location;
}

}  // namespace detail

std::string Location::ToString() const {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ":" << line << ":" << column;
  return os.str();
}

const ConfigValue* ConfigValue::Find(const std::string& key) const {
  for (const auto& kv : map)
    if (kv.first == key) return &kv.second;
  return nullptr;
}
ConfigValue* ConfigValue::Find(const std::string& key) {
  for (auto& kv : map)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

std::string RenderFlow(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigValue::Kind::kNull: return "null";
    case ConfigValue::Kind::kScalar: return v.scalar;
    case ConfigValue::Kind::kSequence: {
      std::string s = "[";
      for (size_t i = 0; i < v.sequence.size(); ++i)
        s += (i ? ", " : "") + RenderFlow(v.sequence[i]);
      return s + "]";
    }
    case ConfigValue::Kind::kMap: {
      std::string s = "{";
      for (size_t i = 0; i < v.map.size(); ++i)
        s += (i ? ", " : "") + v.map[i].first + ": " + RenderFlow(v.map[i].second);
      return s + "}";
    }
  }
  return "";
}

}  // namespace quadtune::config
