#include "config/cost_config.h"

#include <cmath>

namespace quadtune::config {
namespace {

constexpr double kDeg = M_PI / 180.0;

Distribution ReadDistribution(ConfigMap& parent, const std::string& key, double fixed,
                              double scale) {
  if (!parent.IsMap(key)) return Distribution::Fixed(parent.Number(key, fixed / scale) * scale);
  ConfigMap m = parent.Map(key);
  if (m.Has("uniform") == m.Has("normal"))
    m.Fail("uniform", "give exactly one of uniform: [lo, hi] or normal: [mean, std]");
  Distribution d;
  if (m.Has("uniform")) {
    const std::vector<double> v = m.Numbers("uniform", {}, 2);
    if (!(v[0] <= v[1])) m.Fail("uniform", "lower end must not exceed the upper end");
    d = {Distribution::Kind::kUniform, v[0] * scale, v[1] * scale};
    m.Ignore("normal");
  } else {
    const std::vector<double> v = m.Numbers("normal", {}, 2);
    if (!(v[1] >= 0.0)) m.Fail("normal", "standard deviation must be >= 0");
    d = {Distribution::Kind::kNormal, v[0] * scale, v[1] * scale};
    m.Ignore("uniform");
  }
  m.Finish();
  return d;
}

MeasurementNoise ReadNoise(ConfigMap& m, bool with_seed) {
  MeasurementNoise n;
  n.position_std = m.Number("position_std", 0.0, Range::NonNegative());
  n.velocity_std = m.Number("velocity_std", 0.0, Range::NonNegative());
  n.attitude_std = m.Number("attitude_std_deg", 0.0, Range::NonNegative()) * kDeg;
  n.body_rate_std = m.Number("body_rate_std_deg", 0.0, Range::NonNegative()) * kDeg;
  n.delay_steps = static_cast<int>(m.Integer("delay_steps", 0, 0, 100000));
  if (with_seed) n.seed = static_cast<uint64_t>(m.Integer("seed", 1, 0));
  m.Finish();
  return n;
}

}  // namespace

CostOptions ReadCost(ConfigMap m, const std::vector<std::string>& outputs,
                     std::vector<SettlingBand>* bands) {
  CostOptions o;
  const std::string kind = m.Choice("kind", "thesis", {"thesis", "itae"});
  o.kind = kind == "thesis" ? CostKind::kThesis : CostKind::kItae;
  ConfigMap w = m.Map("weights");
  o.sivcl_weight = w.Number("sivcl", 1.0, Range::NonNegative());
  o.sst_weight = w.Number("sst", 1.0, Range::NonNegative());
  o.slrs_weight = w.Number("slrs", 1.0, Range::NonNegative());
  w.Finish();
  ConfigMap cw = m.Map("channel_weights");
  o.sivcl_channel_weights = cw.Numbers("sivcl", {}, 4, Range::NonNegative());
  o.sst_channel_weights = cw.Numbers("sst", {}, outputs.size(), Range::NonNegative());
  o.slrs_channel_weights = cw.Numbers("slrs", {}, 4, Range::NonNegative());
  cw.Finish();
  ConfigMap ref = m.Map("references");
  o.sivcl_reference = ref.Number("sivcl", 1.0, Range::Positive());
  o.sst_reference = ref.Number("sst", 1.0, Range::Positive());
  o.slrs_reference = ref.Number("slrs", 1.0, Range::Positive());
  ref.Finish();
  o.unsettled_penalty = m.Number("unsettled_penalty", 1.0, Range::NonNegative());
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
  if (s->samples == 0 && !s->include_nominal)
    m.Fail("include_nominal", "must be true when samples is 0");
  s->mass_factor = ReadDistribution(m, "mass_factor", 1.0, 1.0);
  s->inertia_factor = ReadDistribution(m, "inertia_factor", 1.0, 1.0);
  s->disturbance_amplitude = ReadDistribution(m, "disturbance_amplitude", 1.0, 1.0);
  s->disturbance_phase = ReadDistribution(m, "disturbance_phase_deg", 0.0, kDeg);
  s->initial_euler_offset = ReadDistribution(m, "initial_euler_offset_deg", 0.0, kDeg);
  ConfigMap noise = m.Map("noise");
  s->noise = ReadNoise(noise, false);
  const std::string rule = m.Choice("aggregation", "mean", {"mean", "max", "cvar", "weighted_sum"});
  a->rule = rule == "mean"   ? Aggregation::kMean
            : rule == "max"  ? Aggregation::kMax
            : rule == "cvar" ? Aggregation::kCvar
                             : Aggregation::kWeightedSum;
  a->cvar_level = m.Number("cvar_level", 0.8, {0.0, 1.0, true, false});
  const size_t members = static_cast<size_t>(s->samples) + (s->include_nominal ? 1 : 0);
  a->weights = m.Numbers("weights", {}, 0, Range::NonNegative());
  if (!a->weights.empty() && a->weights.size() != members)
    m.Fail("weights", "must have one weight per scenario (" + std::to_string(members) + ")");
  m.Finish();
}

}  // namespace quadtune::config
