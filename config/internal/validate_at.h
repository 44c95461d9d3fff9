// Internal to config/: runs an options struct's Validate and places the
// CheckError it throws (core/check.h) at the YAML key that set the field.
//
// So each range is written once, in Validate: a reader reads the values
// (type checks stay in ConfigMap), builds the spec, calls ValidateAt with a
// small table from CheckError::field to the key, and the user gets
//
//   run.yaml:7:22: controller.roac.min_tilt_cosine = 1.5: must be in (0, 1]
//
// with the value as written and Validate's rule. A field that ends in an
// index ("a_min[2]") names an item of a list key; when the config gave one
// number for the whole list (NumberOrNumbers) the key itself is the place.
// A bound that is another field ("must be > w_min (350)") is renamed to its
// key path ("must be > vehicle.w_min (350)") when the table knows it.
//
// A field the table does not know, or a key the config did not write (a
// default, or a value computed from several keys), is reported at the
// fallback map with Validate's whole message.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/core/check.h"

namespace quadtune::config {

// One row of a section's table: CheckError::field (without a trailing index)
// and the map and key that set it.
struct FieldKey {
  std::string field;  // "time_step", "a_min", "changes[1].time"
  ConfigMap* map;     // must outlive the ValidateAt call
  std::string key;    // "time_step", "a_min", "time"
};

// The rows for `keys` of `map`, each setting the field named prefix + key +
// suffix: most fields are named as their key; simulation.control's
// "rate_hz" sets "control_rate_hz" (prefix "control_"), cost.weights'
// "sivcl" sets "sivcl_weight" (suffix "_weight").
inline std::vector<FieldKey> FieldKeys(ConfigMap* map, std::initializer_list<const char*> keys,
                                       const std::string& prefix = "",
                                       const std::string& suffix = "") {
  std::vector<FieldKey> rows;
  for (const char* key : keys) rows.push_back({prefix + key + suffix, map, key});
  return rows;
}

// Several sections' rows as one table, in order.
inline std::vector<FieldKey> Concat(std::initializer_list<std::vector<FieldKey>> parts) {
  std::vector<FieldKey> table;
  for (const std::vector<FieldKey>& part : parts)
    table.insert(table.end(), part.begin(), part.end());
  return table;
}

// Throws the ConfigError for `error` (see above).
[[noreturn]] inline void FailAtKey(const CheckError& error, const std::vector<FieldKey>& table,
                                   const ConfigMap& fallback) {
  auto find = [&table](const std::string& field) -> const FieldKey* {
    for (const FieldKey& row : table)
      if (row.field == field) return &row;
    return nullptr;
  };
  std::string rule = error.rule();
  if (!error.bound_field().empty()) {
    const std::string& bound = error.bound_field();
    const CheckError parsed("", bound, "", "");
    const FieldKey* b = find(parsed.FieldName());
    const size_t at = rule.find(bound);
    if (b != nullptr && at != std::string::npos) {
      std::string path = b->map->KeyPath(b->key);
      if (parsed.FieldIndex() >= 0) path += "[" + std::to_string(parsed.FieldIndex()) + "]";
      rule.replace(at, bound.size(), path);
    }
  }
  const FieldKey* row = find(error.FieldName());
  // Exactly the field, for fields whose own name ends in "]" (none today).
  if (row == nullptr && error.FieldIndex() >= 0) row = find(error.field());
  if (row != nullptr && row->map->Has(row->key)) {
    ConfigMap& m = *row->map;
    const ConfigValue* v = m.Raw(row->key);  // read already: Raw only marks it so again
    const long index = row->field == error.FieldName() ? error.FieldIndex() : -1;
    if (index >= 0 && v->kind == ConfigValue::Kind::kSequence &&
        static_cast<size_t>(index) < v->sequence.size() &&
        v->sequence[index].kind == ConfigValue::Kind::kScalar) {
      const ConfigValue& item = v->sequence[index];
      throw ConfigError(item.location.ToString() + ": " + m.KeyPath(row->key) + "[" +
                        std::to_string(index) + "] = " + item.scalar + ": " + rule);
    }
    m.Fail(row->key, rule);
  }
  throw ConfigError(fallback.location().ToString() + ": " +
                    (fallback.path().empty() ? "" : fallback.path() + ": ") + error.what());
}

// Calls validate(); a CheckError becomes a ConfigError at its key.
template <typename Validate>
void ValidateAt(const ConfigMap& fallback, const std::vector<FieldKey>& table,
                Validate&& validate) {
  try {
    validate();
  } catch (const CheckError& e) {
    FailAtKey(e, table, fallback);
  } catch (const std::invalid_argument& e) {
    // Not a field's rule (none today): at the section, with the whole message.
    throw ConfigError(fallback.location().ToString() + ": " +
                      (fallback.path().empty() ? "" : fallback.path() + ": ") + e.what());
  }
}

}  // namespace quadtune::config
