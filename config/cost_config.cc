#include "quadtune/config/cost_config.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadtune/config/internal/validate_at.h"
#include "quadtune/core/format.h"

namespace quadtune::config {
namespace {

constexpr double kDeg = M_PI / 180.0;

// `field` is the ScenarioSampling field the distribution sets.
Distribution ReadDistribution(ConfigMap& parent, const std::string& key, const std::string& field,
                              double fixed, double scale) {
  if (!parent.IsMap(key)) return Distribution::Fixed(parent.Number(key, fixed / scale) * scale);
  ConfigMap m = parent.Map(key);
  if (m.Has("uniform") == m.Has("normal"))
    m.Fail("uniform", "give exactly one of uniform: [lo, hi] or normal: [mean, std]");
  Distribution d;
  if (m.Has("uniform")) {
    const std::vector<double> v = m.Numbers("uniform", {}, 2);
    d = {Distribution::Kind::kUniform, v[0] * scale, v[1] * scale};
    m.Ignore("normal");
  } else {
    const std::vector<double> v = m.Numbers("normal", {}, 2);
    d = {Distribution::Kind::kNormal, v[0] * scale, v[1] * scale};
    m.Ignore("uniform");
  }
  // Distribution::Validate's rules (the order of the ends, a standard
  // deviation >= 0) hold in degrees as in radians: the scale is positive.
  ValidateAt(m, FieldKeys(&m, {"uniform", "normal"}, field + "."),
             [&d, &field] { d.Validate("ScenarioSampling", field); });
  m.Finish();
  return d;
}

MeasurementNoise ReadNoise(ConfigMap& m, bool with_seed) {
  MeasurementNoise n;
  // The ranges are MeasurementNoise::Validate's (>= 0, so the same in
  // degrees as in radians).
  n.position_std = m.Number("position_std", 0.0);
  n.velocity_std = m.Number("velocity_std", 0.0);
  n.attitude_std = m.Number("attitude_std_deg", 0.0) * kDeg;
  n.body_rate_std = m.Number("body_rate_std_deg", 0.0) * kDeg;
  // The int conversion's own bounds; Validate's rule is [0, 100000].
  n.delay_steps = static_cast<int>(m.Integer("delay_steps", 0, std::numeric_limits<int>::min(),
                                             std::numeric_limits<int>::max()));
  if (with_seed) n.seed = static_cast<uint64_t>(m.Integer("seed", 1, 0));
  ValidateAt(m,
             {{"position_std", &m, "position_std"},
              {"velocity_std", &m, "velocity_std"},
              {"attitude_std", &m, "attitude_std_deg"},
              {"body_rate_std", &m, "body_rate_std_deg"},
              {"delay_steps", &m, "delay_steps"}},
             [&n] { n.Validate(); });
  m.Finish();
  return n;
}

}  // namespace

CostOptions ReadCost(ConfigMap m, const std::vector<std::string>& outputs,
                     std::vector<SettlingBand>* bands, bool* auto_references) {
  CostOptions o;
  const std::string kind = m.Choice("kind", "thesis", {"thesis", "itae"});
  o.kind = kind == "thesis" ? CostKind::kThesis : CostKind::kItae;
  // The ranges are CostOptions::Validate's, placed at the keys below; the
  // list lengths are the reader's (a list must have one entry per channel).
  ConfigMap w = m.Map("weights");
  o.sivcl_weight = w.Number("sivcl", 1.0);
  o.sst_weight = w.Number("sst", 1.0);
  o.slrs_weight = w.Number("slrs", 1.0);
  w.Finish();
  ConfigMap cw = m.Map("channel_weights");
  o.sivcl_channel_weights = cw.Numbers("sivcl", {}, 4);
  o.sst_channel_weights = cw.Numbers("sst", {}, outputs.size());
  o.slrs_channel_weights = cw.Numbers("slrs", {}, 4);
  cw.Finish();
  // references: a map of numbers (default 1 each: raw units), or `auto`
  // (config/cost_references.h: the reader keeps 1 here and the run-config
  // reader replaces them once the scenario and the initial gains are known).
  const bool is_auto = m.Has("references") && !m.IsMap("references");
  if (is_auto) {
    const ConfigValue* v = m.Raw("references");
    if (v->kind != ConfigValue::Kind::kScalar || v->scalar != "auto")
      m.Fail("references",
             "must be auto (each term divided by its value at the initial gains) or a map "
             "{sivcl, sst, slrs} of numbers > 0");
    m.String("references", "auto");  // the resolved form keeps `auto`
  }
  ConfigMap ref =
      is_auto ? ConfigMap(nullptr, "", ResolvedTree(), m.location()) : m.Map("references");
  o.sivcl_reference = ref.Number("sivcl", 1.0);
  o.sst_reference = ref.Number("sst", 1.0);
  o.slrs_reference = ref.Number("slrs", 1.0);
  ref.Finish();
  if (auto_references != nullptr) *auto_references = is_auto;
  o.unsettled_penalty = m.Number("unsettled_penalty", 1.0);
  ValidateAt(m,
             Concat({FieldKeys(&w, {"sivcl", "sst", "slrs"}, "", "_weight"),
                     FieldKeys(&cw, {"sivcl", "sst", "slrs"}, "", "_channel_weights"),
                     FieldKeys(&ref, {"sivcl", "sst", "slrs"}, "", "_reference"),
                     FieldKeys(&m, {"unsettled_penalty"})}),
             [&o, &outputs] { o.Validate(static_cast<int>(outputs.size())); });
  // With auto references J at the initial gains is the sum of the grouped
  // weights (config/cost_references.h); at or above the cap on a finished
  // run's cost every candidate near the start costs the cap, and the search
  // is flat. Only the weights' ratios trade the terms, so scaling them all
  // down changes nothing else.
  if (is_auto) {
    const double start = o.sivcl_weight + o.sst_weight + o.slrs_weight;
    if (!(start < kFinishedCostCap)) {
      const char* largest = o.sivcl_weight >= std::max(o.sst_weight, o.slrs_weight) ? "sivcl"
                            : o.sst_weight >= o.slrs_weight                         ? "sst"
                                                                                    : "slrs";
      w.Fail(largest, "with references: auto, J at the initial gains is sivcl + sst + slrs = " +
                          FormatDouble(start) + ", not below the cap on a finished run's cost (" +
                          FormatDouble(kFinishedCostCap) +
                          "): every candidate would cost the cap; only the weights' ratios "
                          "matter, so scale them down together");
    }
  }
  ConfigMap st = m.Map("settling");
  const double relative = st.Number("relative", 0.02, {0.0, 1.0, false, false});
  const double floor_position = st.Number("floor_position", 0.01, Range::NonNegative());
  const double floor_angle = st.Number("floor_angle_deg", 0.5, Range::NonNegative()) * kDeg;
  st.Finish();
  m.Finish();
  bands->clear();
  for (const std::string& output : outputs) {
    const bool is_position = output == "z" || output == "x" || output == "y";
    bands->push_back({relative, is_position ? floor_position : floor_angle});
  }
  return o;
}

MeasurementNoise ReadMeasurementNoise(ConfigMap m) { return ReadNoise(m, true); }

void ReadScenarioSampling(ConfigMap m, ScenarioSampling* s, AggregationOptions* a) {
  s->samples = static_cast<int>(m.Integer("samples", 0, 0, kMaxScenarioSamples));
  s->seed = static_cast<uint64_t>(m.Integer("seed", 1, 0));
  s->include_nominal = m.Bool("include_nominal", true);
  // Before the distributions are read (they still hold valid defaults).
  ValidateAt(m, {{"include_nominal", &m, "include_nominal"}}, [s] { s->Validate(); });
  s->mass_factor = ReadDistribution(m, "mass_factor", "mass_factor", 1.0, 1.0);
  s->inertia_factor = ReadDistribution(m, "inertia_factor", "inertia_factor", 1.0, 1.0);
  s->disturbance_amplitude =
      ReadDistribution(m, "disturbance_amplitude", "disturbance_amplitude", 1.0, 1.0);
  s->disturbance_phase =
      ReadDistribution(m, "disturbance_phase_deg", "disturbance_phase", 0.0, kDeg);
  s->initial_euler_offset =
      ReadDistribution(m, "initial_euler_offset_deg", "initial_euler_offset", 0.0, kDeg);
  ConfigMap noise = m.Map("noise");
  s->noise = ReadNoise(noise, false);
  const std::string rule = m.Choice("aggregation", "mean", {"mean", "max", "cvar", "weighted_sum"});
  a->rule = rule == "mean"   ? Aggregation::kMean
            : rule == "max"  ? Aggregation::kMax
            : rule == "cvar" ? Aggregation::kCvar
                             : Aggregation::kWeightedSum;
  a->cvar_level = m.Number("cvar_level", 0.8, {0.0, 1.0, true, false});
  const size_t members = static_cast<size_t>(s->samples) + (s->include_nominal ? 1 : 0);
  a->weights = m.Numbers("weights", {}, 0);
  if (!a->weights.empty() && a->weights.size() != members)
    m.Fail("weights", "must have one weight per scenario (" + std::to_string(members) + ")");
  // cvar_level keeps its range above for every rule (Validate checks it only
  // for cvar); the weights' range is Validate's.
  ValidateAt(m, {{"weights", &m, "weights"}}, [a, members] { a->Validate(members); });
  ValidateAt(m, {}, [s] { s->Validate(); });  // backstop: each part was placed above
  m.Finish();
}

}  // namespace quadtune::config
