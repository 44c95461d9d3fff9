#include "quadtune/core/scenario_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {

double Distribution::Sample(std::mt19937_64& rng) const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniform: return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    case Kind::kNormal: return a + b * std::normal_distribution<double>(0.0, 1.0)(rng);
  }
  return a;
}

void Distribution::Validate(std::string_view struct_name, std::string_view field) const {
  if (!std::isfinite(a) || !std::isfinite(b))
    CheckFail(struct_name, field, "", "parameters must be finite");
  const std::string parameters = "[" + CheckValueText(a) + ", " + CheckValueText(b) + "]";
  if (kind == Kind::kUniform && !(a <= b))
    CheckFail(struct_name, std::string(field) + ".uniform", parameters,
              "lower end must not exceed the upper end");
  if (kind == Kind::kNormal && !(b >= 0.0))
    CheckFail(struct_name, std::string(field) + ".normal", parameters,
              "standard deviation must be >= 0");
}

void ScenarioSampling::Validate() const {
  constexpr const char* kStruct = "ScenarioSampling";
  CheckGe(kStruct, "samples", samples, 0);
  if (samples == 0 && !include_nominal)
    CheckFail(kStruct, "include_nominal", "false",
              "must be true when samples is 0 (the set would be empty)");
  mass_factor.Validate(kStruct, "mass_factor");
  inertia_factor.Validate(kStruct, "inertia_factor");
  disturbance_amplitude.Validate(kStruct, "disturbance_amplitude");
  disturbance_phase.Validate(kStruct, "disturbance_phase");
  initial_euler_offset.Validate(kStruct, "initial_euler_offset");
  noise.Validate();
}

std::string ToString(Aggregation a) {
  switch (a) {
    case Aggregation::kMean: return "mean";
    case Aggregation::kMax: return "max";
    case Aggregation::kCvar: return "cvar";
    case Aggregation::kWeightedSum: return "weighted_sum";
  }
  return "?";
}

void AggregationOptions::Validate(size_t n) const {
  if (rule == Aggregation::kCvar)
    CheckIn("AggregationOptions", "cvar_level", cvar_level, 0.0, 1.0, Ends::kClosedOpen);
  if (!weights.empty() && weights.size() != n)
    CheckFail("AggregationOptions", "weights", "",
              std::to_string(weights.size()) + " entries for " + std::to_string(n) + " scenarios");
  for (size_t i = 0; i < weights.size(); ++i)
    CheckNonNegative("AggregationOptions", Indexed("weights", i), weights[i]);
}

std::vector<Scenario> SampleScenarios(const Scenario& nominal, const ScenarioSampling& s) {
  s.Validate();
  std::vector<Scenario> out;
  if (s.include_nominal) out.push_back(nominal);
  std::mt19937_64 rng(s.seed);
  for (int i = 0; i < s.samples; ++i) {
    Scenario v = nominal;
    v.name = nominal.name + "#" + std::to_string(i + 1);
    // Draw in a fixed order so that adding a distribution later changes
    // nothing that came before it.
    const double mass = s.mass_factor.Sample(rng);
    const double inertia = s.inertia_factor.Sample(rng);
    const double amplitude = s.disturbance_amplitude.Sample(rng);
    const double phase = s.disturbance_phase.Sample(rng);
    Vec3<double> euler_offset;
    for (int k = 0; k < 3; ++k) euler_offset[k] = s.initial_euler_offset.Sample(rng);
    const uint64_t noise_seed = rng();
    if (!(mass > 0.0) || !(inertia > 0.0))
      throw std::invalid_argument(
          "SampleScenarios: sample " + std::to_string(i + 1) +
          " drew a non-positive mass or inertia factor; narrow the distribution");
    v.plant.mass *= mass;
    v.plant.Ixx *= inertia;
    v.plant.Iyy *= inertia;
    v.plant.Izz *= inertia;
    for (Signal& c : v.disturbance.channels) {
      c.constant *= amplitude;
      for (Step& st : c.steps) st.amplitude *= amplitude;
      for (Sinusoid& w : c.sinusoids) {
        w.amplitude *= amplitude;
        w.phase += phase;
      }
    }
    v.initial.euler += euler_offset;
    if (!s.noise.IsIdentity()) {
      v.measurement = s.noise;
      v.measurement.seed = noise_seed;
    }
    try {
      v.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("SampleScenarios: sample " + std::to_string(i + 1) + ": " +
                                  e.what());
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<double> AggregationShares(const std::vector<double>& costs,
                                      const AggregationOptions& o) {
  const size_t n = costs.size();
  o.Validate(n);
  std::vector<double> shares(n, 0.0);
  if (n == 0) return shares;
  switch (o.rule) {
    case Aggregation::kMean: std::fill(shares.begin(), shares.end(), 1.0 / n); break;
    case Aggregation::kWeightedSum:
      for (size_t i = 0; i < n; ++i) shares[i] = o.weights.empty() ? 1.0 : o.weights[i];
      break;
    case Aggregation::kMax:
    case Aggregation::kCvar: {
      // Worst first; ties broken by index so the result is deterministic.
      std::vector<size_t> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](size_t a, size_t b) { return costs[a] > costs[b]; });
      const size_t k =
          o.rule == Aggregation::kMax
              ? 1
              : std::max<size_t>(1,
                                 static_cast<size_t>(std::ceil((1.0 - o.cvar_level) * n - 1e-12)));
      for (size_t i = 0; i < k; ++i) shares[order[i]] = 1.0 / k;
      break;
    }
  }
  return shares;
}

}  // namespace quadtune
