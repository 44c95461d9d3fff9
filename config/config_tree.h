// The configuration tree: YAML read into plain values that remember where
// they came from (file, line, column), composed through `extends:` and
// `--set key.path=value` overrides, and read through a strict typed view.
//
// This is the only part of quadtune that knows YAML. Every error it raises is
// a ConfigError whose message names the file, line and column, the key path,
// the offending value and the rule broken, for example
//
//   configs/hover.yaml:12:14: simulation.time_step = -0.001: must be > 0
//
// Unknown keys are errors (with a "did you mean" suggestion): a typo in a
// gain name must never be silently ignored.
//
// The resolved form (`config.resolved.yaml`, `quadtune check`) holds every
// key in force, defaults included, and ONLY keys that apply to the chosen
// plant model, controller and optimiser: a reader removes with
// ConfigMap::Drop what does not apply (ROAC's gamma2 with adapt_disturbance
// false, GAC's altitude gains on plant.model = rigid_body, the sections of
// the optimisers not chosen, ...). So a resolved config loads back, resolves
// to the same text and reproduces the run bit for bit (tests/cli/
// round_trip_test.cc, and the fuzzer checks the property on every input
// that loads).
//
// Inputs are bounded (docs/troubleshooting.md lists every limit): a config
// text is at most kMaxConfigBytes and must be UTF-8 (so is a config's file
// name and a --set value: results record them, and their JSON writer refuses
// anything else), an `extends:` chain at most kMaxExtendsDepth bases, a text
// at most kMaxConfigValues values nested at most kMaxConfigNesting levels.
#pragma once

#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace quadtune::config {

// Input limits (docs/troubleshooting.md). Configs are a few KB; these only
// stop a device, a stream or a runaway generator before it costs memory.
inline constexpr size_t kMaxConfigBytes = 1 << 20;  // one config text (file or --set value)
inline constexpr size_t kMaxConfigValues = 100000;  // values one text expands to (aliases included)
inline constexpr int kMaxConfigNesting = 100;       // lists and maps inside each other
inline constexpr int kMaxExtendsDepth = 64;  // bases an extends: chain may read below the top file

struct Location {
  std::string file;  // "<command line>" for --set overrides
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;
  std::string ToString() const;
};

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

struct ConfigEntry;

struct ConfigValue {
  enum class Kind { kNull, kScalar, kMap, kSequence };
  Kind kind = Kind::kNull;
  std::string scalar;  // the text of a scalar, as written
  // The YAML core tag written on the value ("!!str", "!!int", "!!float",
  // "!!bool", "!!null", "!!map", "!!seq"), "" for none. A tag is a type the
  // file asks for: a typed read refuses a value whose tag is not its type
  // (`!!str 0.5` is a string, not a number); any other tag is refused when
  // the text is read.
  std::string tag;
  // In file order. Not a std::pair<std::string, ConfigValue>: a pair of a type
  // still being defined is not allowed (clang with libstdc++ rejects it).
  std::vector<ConfigEntry> map;
  std::vector<ConfigValue> sequence;
  Location location;
  Location key_location;  // where the key naming this value was written

  const ConfigValue* Find(const std::string& key) const;
  ConfigValue* Find(const std::string& key);
};

// One key of a map and its value (`first`, `second`, as in a std::pair).
struct ConfigEntry {
  ConfigEntry(std::string key, ConfigValue value)
      : first(std::move(key)), second(std::move(value)) {}
  std::string first;
  ConfigValue second;
};

// A config text is one YAML document: a second one (after `---`) is
// refused at its line, not dropped.
//
// Reads `path` and, recursively, the files its `extends:` names (relative to
// the including file). The child's keys override the base's, maps merge key
// by key, sequences and scalars are replaced whole. Cycles are an error.
ConfigValue LoadConfigFile(const std::string& path);
// Parses YAML text (for tests and embedded defaults); `name` stands for the file.
ConfigValue ParseConfigText(const std::string& text, const std::string& name);

// Applies "a.b.c=value" (value parsed as YAML, so lists like [1, 2] work).
// Throws ConfigError for a malformed assignment.
void ApplyOverride(const std::string& assignment, ConfigValue* root);
// Sets (merging maps) the value at a dotted key path. `source` names where
// the value came from in every message about it (default "--set KEY"; the
// Python module's "overrides['KEY']").
void ApplyOverrideValue(const std::string& key_path, ConfigValue value, ConfigValue* root,
                        const std::string& source = {});
// A value as one line of YAML flow text: 1, [1, 2], {a: 1, b: 2}.
std::string RenderFlow(const ConfigValue& value);

// Numeric rule for ConfigMap::Number.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range Closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range Any() { return {}; }
  bool Contains(double v) const;
  std::string Describe() const;
};

// The resolved tree a ConfigMap writes into (see the top of this file): every
// key read, with the value in force. A handle, as a yaml-cpp node is: copies
// share one tree, so a sub-map's view writes into its parent's. The node
// itself is defined in config/internal/resolved_tree.h, which only the
// config readers' own sources include, so that yaml-cpp is private to
// quadtune::config and no consumer needs its headers.
class ResolvedTree {
 public:
  ResolvedTree();  // an empty map

 private:
  friend class ConfigMap;
  friend std::string EmitYaml(const ResolvedTree& tree);

  struct Node;  // holds the YAML::Node
  explicit ResolvedTree(std::shared_ptr<Node> node);
  std::shared_ptr<Node> node_;
};

// A strict, typed view of one map in the tree. Each read records the key as
// known and writes the value in force (given or default) into the resolved
// tree, so that `config.resolved.yaml` shows every default. Call Finish()
// once all keys are read: it rejects any key that was not.
class ConfigMap {
 public:
  // `value` may be null (an absent optional section: every read gives the default).
  ConfigMap(const ConfigValue* value, std::string path, ResolvedTree resolved, Location parent);

  bool Has(const std::string& key) const;
  bool IsMap(const std::string& key) const;
  // The keys written in this map, in file order (for pass-through maps).
  std::vector<std::string> Keys() const;
  double Number(const std::string& key, double default_value, const Range& range = Range::Any());
  double RequiredNumber(const std::string& key, const Range& range = Range::Any());
  long Integer(const std::string& key, long default_value,
               long min = std::numeric_limits<long>::min(),
               long max = std::numeric_limits<long>::max());
  bool Bool(const std::string& key, bool default_value);
  std::string String(const std::string& key, const std::string& default_value);
  // One of `choices`; the message lists them.
  std::string Choice(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& choices);
  // A list of numbers of the given length (0: any length), each in range.
  std::vector<double> Numbers(const std::string& key, const std::vector<double>& default_value,
                              size_t length = 0, const Range& range = Range::Any());
  // A number or a list of `length` numbers; a number is repeated.
  std::vector<double> NumberOrNumbers(const std::string& key,
                                      const std::vector<double>& default_value, size_t length,
                                      const Range& range = Range::Any());
  // A sub-map; absent gives an empty view (all defaults).
  ConfigMap Map(const std::string& key);
  // A list of maps (absent: empty).
  std::vector<ConfigMap> MapList(const std::string& key);
  // The raw value of a key (null when absent), marked as read. Its text
  // is passed on untyped (a --set value, an Ipopt option), so a reader
  // refuses a tag on it with RefuseTag.
  const ConfigValue* Raw(const std::string& key);
  // Throws for a tagged `value` (a key's value, or an item of one),
  // located at it: `key_path` names it.
  void RefuseTag(const ConfigValue& value, const std::string& key_path) const;
  // Marks a key as known without reading it (handled elsewhere).
  void Ignore(const std::string& key);
  // Marks a key as known and removes it from the resolved tree: it does not
  // apply to this config (see the resolved form above), so the resolved
  // text must not hold it. Call it after the key was read.
  void Drop(const std::string& key);

  // Throws ConfigError for the first key that was never read.
  void Finish() const;

  // Errors located at a key (or at this map when the key is absent).
  [[noreturn]] void Fail(const std::string& key, const std::string& rule) const;
  const std::string& path() const { return path_; }
  const Location& location() const;
  std::string KeyPath(const std::string& key) const;

 private:
  const ConfigValue* Scalar(const std::string& key, const char* expected);
  // Throws unless `v`'s tag (if any) is one of `tags`; `expected` names the
  // type the key reads ("a number").
  void RequireTag(const ConfigValue& v, const std::string& key_path,
                  std::initializer_list<const char*> tags, const char* expected) const;
  double ParseNumber(const ConfigValue& v, const std::string& key_path) const;

  const ConfigValue* value_;
  std::string path_;
  ResolvedTree resolved_;
  Location parent_location_;
  std::set<std::string> read_;
};

// Renders the resolved tree as YAML text (config.resolved.yaml).
std::string EmitYaml(const ResolvedTree& tree);

// The "did you mean" of every message here: the candidate closest to `text`
// by edit distance when it is within max(2, |text| / 3) edits, else "".
std::string ClosestMatch(const std::string& text, const std::vector<std::string>& candidates);

}  // namespace quadtune::config
