// The strict, typed view of a map of the tree (ConfigMap) and its numeric
// ranges: each read checks the value, records the key as known and writes
// the value in force into the resolved tree.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/internal/config_value.h"
#include "quadtune/config/internal/config_yaml.h"
#include "quadtune/config/internal/resolved_tree.h"
#include "quadtune/core/format.h"

namespace quadtune::config {

using detail::Quote;
using detail::TagMeaning;

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  const bool lo = min_inclusive ? v >= min : v > min;
  const bool hi = max_inclusive ? v <= max : v < max;
  return lo && hi;
}

std::string Range::Describe() const {
  std::ostringstream os;
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    os << "must be in " << (min_inclusive ? "[" : "(") << min << ", " << max
       << (max_inclusive ? "]" : ")");
  } else if (has_min) {
    os << "must be " << (min_inclusive ? ">= " : "> ") << min;
  } else if (has_max) {
    os << "must be " << (max_inclusive ? "<= " : "< ") << max;
  } else {
    os << "must be a finite number";
  }
  return os.str();
}

ConfigMap::ConfigMap(const ConfigValue* value, std::string path, ResolvedTree resolved,
                     Location parent)
    : value_(value),
      path_(std::move(path)),
      resolved_(std::move(resolved)),
      parent_location_(std::move(parent)) {
  if (value_ != nullptr && value_->kind == ConfigValue::Kind::kNull) value_ = nullptr;
  if (value_ != nullptr && value_->kind != ConfigValue::Kind::kMap) {
    throw ConfigError(value_->location.ToString() + ": " + (path_.empty() ? "config" : path_) +
                      " = " + Quote(*value_) + ": must be a map of keys");
  }
}

const Location& ConfigMap::location() const {
  return value_ != nullptr ? value_->location : parent_location_;
}

std::string ConfigMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::vector<std::string> ConfigMap::Keys() const {
  std::vector<std::string> keys;
  if (value_ != nullptr)
    for (const auto& kv : value_->map) keys.push_back(kv.first);
  return keys;
}

bool ConfigMap::IsMap(const std::string& key) const {
  return Has(key) && value_->Find(key)->kind == ConfigValue::Kind::kMap;
}

bool ConfigMap::Has(const std::string& key) const {
  return value_ != nullptr && value_->Find(key) != nullptr &&
         value_->Find(key)->kind != ConfigValue::Kind::kNull;
}

void ConfigMap::Fail(const std::string& key, const std::string& rule) const {
  const ConfigValue* v = value_ != nullptr ? value_->Find(key) : nullptr;
  if (v != nullptr) {
    throw ConfigError(v->location.ToString() + ": " + KeyPath(key) + " = " + Quote(*v) + ": " +
                      rule);
  }
  throw ConfigError(location().ToString() + ": " + KeyPath(key) + ": " + rule);
}

const ConfigValue* ConfigMap::Scalar(const std::string& key, const char* expected) {
  read_.insert(key);
  if (!Has(key)) return nullptr;
  const ConfigValue* v = value_->Find(key);
  if (v->kind != ConfigValue::Kind::kScalar) Fail(key, std::string("must be ") + expected);
  return v;
}

double ConfigMap::ParseNumber(const ConfigValue& v, const std::string& key_path) const {
  RequireTag(v, key_path, {"!!float", "!!int"}, "a number");
  const std::string& s = v.scalar;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  const std::string where = v.location.ToString() + ": " + key_path + " = " + s + ": ";
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(d))
    throw ConfigError(where + "must be a finite number");
  // The rule: a number is any finite double, subnormals (down to 4.9e-324)
  // included; each key's range then does its own job. strtod reports
  // ERANGE for a subnormal result too, which once refused 5e-324 as "not
  // finite"; only a text too small for any double, which would read as 0,
  // is refused for it (an overflow gave inf, refused above).
  if (errno == ERANGE && d == 0.0)
    throw ConfigError(where +
                      "is nonzero but below the smallest double (4.9e-324), so it would read as "
                      "0; write 0, or a number of magnitude >= 4.9e-324");
  return d;
}

void ConfigMap::RequireTag(const ConfigValue& v, const std::string& key_path,
                           std::initializer_list<const char*> tags, const char* expected) const {
  if (v.tag.empty()) return;
  const bool quoted = v.tag == "!";
  for (const char* t : tags)
    if (v.tag == t || (quoted && std::string(t) == "!!str")) return;
  if (quoted)
    throw ConfigError(v.location.ToString() + ": " + key_path + " = " + Quote(v) +
                      ": quoted, so a string, not " + expected + " (write it without the quotes)");
  throw ConfigError(v.location.ToString() + ": " + key_path + " = " + Quote(v) + ": tagged " +
                    v.tag + ": " + TagMeaning(v.tag) + ", not " + expected);
}

void ConfigMap::RefuseTag(const ConfigValue& v, const std::string& key_path) const {
  // Quotes are no tag: the value is its text either way.
  if (v.tag.empty() || v.tag == "!") return;
  throw ConfigError(v.location.ToString() + ": " + key_path + " = " + Quote(v) + ": tagged " +
                    v.tag +
                    ", but this value is passed on as its text, which is typed where it "
                    "is used: a tag would be lost on the way; remove it");
}

double ConfigMap::Number(const std::string& key, double default_value, const Range& range) {
  const ConfigValue* v = Scalar(key, "a number");
  const double d = v != nullptr ? ParseNumber(*v, KeyPath(key)) : default_value;
  if (v != nullptr && !range.Contains(d)) Fail(key, range.Describe());
  resolved_.node_->yaml[key] = FormatDouble(d);
  return d;
}

double ConfigMap::RequiredNumber(const std::string& key, const Range& range) {
  if (!Has(key)) Fail(key, "is required");
  return Number(key, 0.0, range);
}

long ConfigMap::Integer(const std::string& key, long default_value, long min, long max) {
  const ConfigValue* v = Scalar(key, "an integer");
  long n = default_value;
  if (v != nullptr) {
    RequireTag(*v, KeyPath(key), {"!!int"}, "an integer");
    errno = 0;
    char* end = nullptr;
    n = std::strtol(v->scalar.c_str(), &end, 10);
    if (v->scalar.empty() || end != v->scalar.c_str() + v->scalar.size() || errno == ERANGE)
      Fail(key, "must be an integer");
    if (n < min || n > max) {
      // A bound at the limit of the type (long or int) is no rule of the
      // config's, so a value below `min` is told only that.
      const bool open_above = max == std::numeric_limits<long>::max() ||
                              (max == std::numeric_limits<int>::max() && n < min);
      Fail(key, open_above
                    ? "must be >= " + std::to_string(min)
                    : "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
  }
  resolved_.node_->yaml[key] = n;
  return n;
}

bool ConfigMap::Bool(const std::string& key, bool default_value) {
  const ConfigValue* v = Scalar(key, "true or false");
  bool b = default_value;
  if (v != nullptr) {
    RequireTag(*v, KeyPath(key), {"!!bool"}, "true or false");
    const std::string& s = v->scalar;
    if (s == "true" || s == "yes" || s == "on")
      b = true;
    else if (s == "false" || s == "no" || s == "off")
      b = false;
    else
      Fail(key, "must be true or false");
  }
  resolved_.node_->yaml[key] = b;
  return b;
}

std::string ConfigMap::String(const std::string& key, const std::string& default_value) {
  const ConfigValue* v = Scalar(key, "a string");
  if (v != nullptr) RequireTag(*v, KeyPath(key), {"!!str"}, "a string");
  const std::string s = v != nullptr ? v->scalar : default_value;
  resolved_.node_->yaml[key] = s;
  return s;
}

std::string ConfigMap::Choice(const std::string& key, const std::string& default_value,
                              const std::vector<std::string>& choices) {
  const std::string s = String(key, default_value);
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    std::string rule = "must be one of: " + list;
    const std::string best = ClosestMatch(s, choices);
    if (!best.empty()) rule += " (did you mean '" + best + "'?)";
    Fail(key, rule);
  }
  return s;
}

std::vector<double> ConfigMap::Numbers(const std::string& key,
                                       const std::vector<double>& default_value, size_t length,
                                       const Range& range) {
  read_.insert(key);
  std::vector<double> out = default_value;
  if (Has(key)) {
    const ConfigValue* v = value_->Find(key);
    if (v->kind != ConfigValue::Kind::kSequence)
      Fail(key, length ? "must be a list of " + std::to_string(length) + " numbers"
                       : "must be a list of numbers");
    RequireTag(*v, KeyPath(key), {"!!seq"}, "a list of numbers");
    // An empty list stands for "not given" where the default is empty (an
    // optional list), so that a resolved config reads back.
    const bool optional_empty = v->sequence.empty() && default_value.empty();
    if (length != 0 && v->sequence.size() != length && !optional_empty)
      Fail(key, "must be a list of " + std::to_string(length) + " numbers (got " +
                    std::to_string(v->sequence.size()) + ")");
    out.clear();
    for (size_t i = 0; i < v->sequence.size(); ++i) {
      const ConfigValue& item = v->sequence[i];
      const std::string item_path = KeyPath(key) + "[" + std::to_string(i) + "]";
      if (item.kind != ConfigValue::Kind::kScalar)
        throw ConfigError(item.location.ToString() + ": " + item_path + ": must be a number");
      const double d = ParseNumber(item, item_path);
      if (!range.Contains(d))
        throw ConfigError(item.location.ToString() + ": " + item_path + " = " + item.scalar + ": " +
                          range.Describe());
      out.push_back(d);
    }
  }
  YAML::Node seq(YAML::NodeType::Sequence);
  seq.SetStyle(YAML::EmitterStyle::Flow);
  for (double d : out) seq.push_back(FormatDouble(d));
  resolved_.node_->yaml[key] = seq;
  return out;
}

std::vector<double> ConfigMap::NumberOrNumbers(const std::string& key,
                                               const std::vector<double>& default_value,
                                               size_t length, const Range& range) {
  if (Has(key) && value_->Find(key)->kind == ConfigValue::Kind::kScalar) {
    const double d = Number(key, 0.0, range);
    std::vector<double> out(length, d);
    YAML::Node seq(YAML::NodeType::Sequence);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    for (double x : out) seq.push_back(FormatDouble(x));
    resolved_.node_->yaml[key] = seq;
    return out;
  }
  return Numbers(key, default_value, length, range);
}

ConfigMap ConfigMap::Map(const std::string& key) {
  read_.insert(key);
  const ConfigValue* v = value_ != nullptr ? value_->Find(key) : nullptr;
  if (v != nullptr) RequireTag(*v, KeyPath(key), {"!!map"}, "a map");
  const Location loc = v != nullptr ? v->location : location();
  YAML::Node child = resolved_.node_->yaml[key];
  if (!child.IsMap()) child = YAML::Node(YAML::NodeType::Map);
  resolved_.node_->yaml[key] = child;
  return ConfigMap(v, KeyPath(key),
                   ResolvedTree(std::make_shared<ResolvedTree::Node>(ResolvedTree::Node{child})),
                   loc);
}

std::vector<ConfigMap> ConfigMap::MapList(const std::string& key) {
  read_.insert(key);
  std::vector<ConfigMap> out;
  YAML::Node seq(YAML::NodeType::Sequence);
  resolved_.node_->yaml[key] = seq;
  if (!Has(key)) return out;
  const ConfigValue* v = value_->Find(key);
  if (v->kind != ConfigValue::Kind::kSequence) Fail(key, "must be a list of maps");
  RequireTag(*v, KeyPath(key), {"!!seq"}, "a list of maps");
  for (size_t i = 0; i < v->sequence.size(); ++i) {
    RequireTag(v->sequence[i], KeyPath(key) + "[" + std::to_string(i) + "]", {"!!map"}, "a map");
    YAML::Node item(YAML::NodeType::Map);
    seq.push_back(item);
    out.emplace_back(&v->sequence[i], KeyPath(key) + "[" + std::to_string(i) + "]",
                     ResolvedTree(std::make_shared<ResolvedTree::Node>(ResolvedTree::Node{seq[i]})),
                     v->location);
  }
  return out;
}

void ConfigMap::Ignore(const std::string& key) { read_.insert(key); }

void ConfigMap::Drop(const std::string& key) {
  read_.insert(key);
  resolved_.node_->yaml.remove(key);
}

const ConfigValue* ConfigMap::Raw(const std::string& key) {
  read_.insert(key);
  return value_ != nullptr ? value_->Find(key) : nullptr;
}

void ConfigMap::Finish() const {
  if (value_ == nullptr) return;
  for (const auto& [key, v] : value_->map) {
    if (read_.count(key)) continue;
    const std::string best =
        ClosestMatch(key, std::vector<std::string>(read_.begin(), read_.end()));
    std::string message = v.key_location.ToString() + ": unknown key '" + KeyPath(key) + "'";
    if (!best.empty()) message += " (did you mean '" + best + "'?)";
    std::string known_list;
    for (const std::string& k : read_) known_list += (known_list.empty() ? "" : ", ") + k;
    if (!known_list.empty()) message += "; known keys here: " + known_list;
    throw ConfigError(message);
  }
}

}  // namespace quadtune::config
