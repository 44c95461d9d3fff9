#include "quadtune/config/sweep_spec.h"

#include <filesystem>

namespace quadtune::config {

namespace fs = std::filesystem;

size_t SweepSpec::NumPoints() const {
  size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<size_t> SweepSpec::PointIndices(size_t index) const {
  std::vector<size_t> idx(axes.size());
  for (size_t a = axes.size(); a-- > 0;) {
    idx[a] = index % axes[a].values.size();
    index /= axes[a].values.size();
  }
  return idx;
}

RunConfig LoadSweepPoint(const SweepSpec& spec, size_t index, const std::optional<int>& threads) {
  ConfigValue point = LoadConfigFile(spec.base);
  for (const std::string& o : spec.set) ApplyOverride(o, &point);
  const std::vector<size_t> idx = spec.PointIndices(index);
  for (size_t a = 0; a < spec.axes.size(); ++a)
    ApplyOverrideValue(spec.axes[a].key, spec.axes[a].values[idx[a]], &point);
  if (threads) ApplyOverride("tuning.threads=" + std::to_string(*threads), &point);
  return ReadRunConfigTree(std::move(point), spec.base);
}

SweepSpec LoadSweepSpec(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigValue tree = LoadConfigFile(path);
  ConfigMap root(&tree, "", ResolvedTree(), Location{path, 1, 1});
  if (!root.IsMap("sweep")) root.Fail("sweep", "a sweep config needs a sweep: section");
  ConfigMap m = root.Map("sweep");
  SweepSpec s;
  s.source = path;
  const std::string base = m.String("base", "");
  if (base.empty()) m.Fail("base", "is required (the tuning config every point starts from)");
  s.base = (fs::path(path).parent_path() / base).string();
  if (!fs::exists(s.base)) m.Fail("base", "names a file that does not exist: " + s.base);
  if (const ConfigValue* set = m.Raw("set")) {
    if (set->kind != ConfigValue::Kind::kSequence)
      m.Fail("set", "must be a list of \"key.path=value\" strings");
    for (const ConfigValue& item : set->sequence) s.set.push_back(item.scalar);
  }
  s.set.insert(s.set.end(), overrides.begin(), overrides.end());
  for (ConfigMap& a : m.MapList("axes")) {
    SweepAxis axis;
    axis.key = a.String("key", "");
    if (axis.key.empty()) a.Fail("key", "is required (a config key path, e.g. cost.weights)");
    axis.label = a.String("label", axis.key);
    const ConfigValue* values = a.Raw("values");
    if (values == nullptr || values->kind != ConfigValue::Kind::kSequence ||
        values->sequence.empty())
      a.Fail("values", "must be a non-empty list");
    axis.values = values->sequence;
    a.Finish();
    for (const SweepAxis& prev : s.axes)
      if (prev.key == axis.key) a.Fail("key", "appears in two axes");
    s.axes.push_back(std::move(axis));
  }
  if (s.axes.empty()) m.Fail("axes", "must list at least one axis");
  m.Finish();
  root.Finish();
  // Every point must be a valid tuning config: check them all before running any.
  for (size_t i = 0; i < s.NumPoints(); ++i) {
    try {
      if (!LoadSweepPoint(s, i, std::nullopt).tuning.present)
        throw ConfigError(s.base + ": the sweep's base config has no tuning: section");
    } catch (const ConfigError& e) {
      throw ConfigError("sweep point " + std::to_string(i) + ": " + e.what());
    }
  }
  return s;
}

}  // namespace quadtune::config
