#include "quadtune/config/compare_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace quadtune::config {
namespace {

namespace fs = std::filesystem;

// compare.set: a list of "key.path=value" strings (anything else reads as none).
std::vector<std::string> ReadSet(ConfigMap& m, const std::vector<std::string>& overrides) {
  std::vector<std::string> set;
  if (const ConfigValue* v = m.Raw("set"); v != nullptr) {
    for (const ConfigValue& o : v->sequence) set.push_back(o.scalar);
  }
  set.insert(set.end(), overrides.begin(), overrides.end());
  return set;
}

// A comparison's seeds: each becomes a run's tuning.seed (and its folder
// runs/NAME-seedN), so each is a whole number in tuning.seed's range, and
// none is listed twice (the two runs would be one run, in one folder). A
// fraction was cut to its whole part, 1e20 was out of a long's range.
std::vector<double> ReadSeeds(ConfigMap& m) {
  std::vector<double> seeds = m.Numbers("seeds", {1, 2, 3, 4, 5}, 0, Range::NonNegative());
  const ConfigValue* list = m.Raw("seeds");  // null: the defaults, which pass
  // Refused at the element, as a config's located errors are.
  auto fail = [&](size_t i, const std::string& rule) {
    throw ConfigError(list->sequence[i].location.ToString() + ": " + m.KeyPath("seeds") + "[" +
                      std::to_string(i) + "] = " + list->sequence[i].scalar + ": " + rule);
  };
  constexpr double kLargestSeed = 9223372036854775807.0;  // tuning.seed's: a signed 64-bit number
  for (size_t i = 0; list != nullptr && i < seeds.size(); ++i) {
    if (seeds[i] != std::floor(seeds[i]) || seeds[i] >= kLargestSeed)
      fail(i, "a seed is a whole number from 0 to 9223372036854775807");
    for (size_t j = 0; j < i; ++j)
      if (seeds[j] == seeds[i])
        fail(i, "listed twice (also [" + std::to_string(j) + "]); each seed is one run");
  }
  return seeds;
}

OptimizerComparison ReadOptimizers(ConfigMap& m, const std::string& source,
                                   const std::vector<std::string>& overrides,
                                   std::vector<std::string>* set) {
  OptimizerComparison c;
  c.base = (fs::path(source).parent_path() / m.String("base", "")).string();
  if (!fs::exists(c.base)) m.Fail("base", "names a file that does not exist: " + c.base);
  if (const ConfigValue* v = m.Raw("optimizers");
      v != nullptr && v->kind == ConfigValue::Kind::kSequence) {
    for (const ConfigValue& o : v->sequence) c.optimizers.push_back(o.scalar);
  }
  if (c.optimizers.empty()) m.Fail("optimizers", "must list at least one optimiser");
  c.seeds = ReadSeeds(m);
  c.max_evaluations = m.Integer("max_evaluations", 600, 1);
  c.cost_kind = m.Choice("cost_kind", "thesis", {"thesis", "itae"});
  c.target_relative = m.Number("target_relative", 0.01, Range::NonNegative());
  *set = ReadSet(m, overrides);
  m.Finish();
  return c;
}

ControllerComparison ReadControllers(ConfigMap& m, const std::string& source,
                                     const std::vector<std::string>& overrides,
                                     std::vector<std::string>* set) {
  ControllerComparison c;
  c.repetitions = m.Integer("repetitions", 5, 1, 1000);
  {
    ConfigMap b = m.Map("settling");
    c.settling.relative = b.Number("relative", 0.02, Range::Positive());
    c.settling.floor_position = b.Number("floor_position", 0.01, Range::NonNegative());
    c.settling.floor_angle = b.Number("floor_angle_deg", 0.5, Range::NonNegative()) * M_PI / 180.0;
    b.Finish();
  }
  // Tuning first (the fair Table 4.4): every controller with the same
  // optimiser, budget, seeds and cost kind; absent: only the configs' gains.
  ComparisonTuning& tune = c.tune;
  tune.present = m.Has("tune");
  {
    ConfigMap t = m.Map("tune");
    tune.seeds = ReadSeeds(t);
    if (tune.present && tune.seeds.empty()) t.Fail("seeds", "must list at least one seed");
    tune.max_evaluations = t.Integer("max_evaluations", 600, 1);
    tune.optimizer = t.String("optimizer", "pso");
    tune.cost_kind = t.Choice("cost_kind", "thesis", {"thesis", "itae"});
    tune.swarm_size = t.Integer("swarm_size", 0, 0);
    t.Finish();
  }
  *set = ReadSet(m, overrides);
  for (ConfigMap& e : m.MapList("controllers")) {
    ComparedController x;
    x.name = e.String("name", "");
    if (x.name.empty()) e.Fail("name", "is required");
    x.config = (fs::path(source).parent_path() / e.String("config", "")).string();
    if (!fs::exists(x.config)) e.Fail("config", "names a file that does not exist: " + x.config);
    x.rc = LoadRunConfig(x.config, *set);
    if (tune.present && (!x.rc.tuning.present || x.rc.tuning.gains.empty()))
      e.Fail("config",
             "has no tuning: section with gains, which compare's tune: needs: " + x.config);
    x.gains_from = e.String("gains_from", "");
    if (!x.gains_from.empty()) {
      std::ifstream in(x.gains_from);
      if (!in) e.Fail("gains_from", "cannot read " + x.gains_from);
    }
    e.Finish();
    c.controllers.push_back(std::move(x));
  }
  if (c.controllers.empty()) m.Fail("controllers", "must list at least one controller");
  m.Finish();
  return c;
}

}  // namespace

CompareSpec LoadCompareSpec(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigValue tree = LoadConfigFile(path);
  ConfigMap root(&tree, "", ResolvedTree(), Location{path, 1, 1});
  if (!root.IsMap("compare")) root.Fail("compare", "a compare config needs a compare: section");
  ConfigMap m = root.Map("compare");
  root.Finish();
  const bool controllers = m.Has("controllers");
  if (controllers == m.Has("optimizers"))
    m.Fail("optimizers", "give either optimizers: or controllers:");
  CompareSpec spec;
  spec.source = path;
  if (controllers)
    spec.comparison = ReadControllers(m, path, overrides, &spec.set);
  else
    spec.comparison = ReadOptimizers(m, path, overrides, &spec.set);
  return spec;
}

}  // namespace quadtune::config
