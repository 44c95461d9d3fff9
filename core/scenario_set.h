// Scenario sets for robust tuning: the nominal scenario plus N variants
// sampled from configured distributions, drawn once, up front, from one
// seed, so every candidate gain set is scored on the same samples (common
// random numbers); and the rules that aggregate their costs.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/core/scenario.h"

namespace quadtune {

struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal };
  Kind kind = Kind::kFixed;
  double a = 0.0;  // fixed: the value; uniform: lower end; normal: mean
  double b = 0.0;  // uniform: upper end; normal: standard deviation

  static Distribution Fixed(double v) { return {Kind::kFixed, v, 0.0}; }
  double Sample(std::mt19937_64& rng) const;
  // Throws CheckError naming `struct_name`::`field`, the options field that
  // holds this distribution ("field.uniform" or "field.normal" for a rule of
  // that kind's parameters).
  void Validate(std::string_view struct_name, std::string_view field) const;
};

struct ScenarioSampling {
  int samples = 0;                                      // variants besides the nominal scenario
  uint64_t seed = 1;                                    // fixes every sample
  bool include_nominal = true;                          // the nominal scenario is the first member
  Distribution mass_factor = Distribution::Fixed(1.0);  // multiplies the true mass
  Distribution inertia_factor = Distribution::Fixed(1.0);         // multiplies Ixx, Iyy, Izz
  Distribution disturbance_amplitude = Distribution::Fixed(1.0);  // multiplies every channel
  Distribution disturbance_phase = Distribution::Fixed(0.0);      // rad, added to every sinusoid
  Distribution initial_euler_offset = Distribution::Fixed(0.0);   // rad, each axis
  // Sensor noise and delay of the sampled variants (each variant gets its
  // own noise seed drawn from `seed`); the nominal keeps its own measurement model.
  MeasurementNoise noise;

  void Validate() const;
};

enum class Aggregation { kMean, kMax, kCvar, kWeightedSum };
std::string ToString(Aggregation a);

struct AggregationOptions {
  Aggregation rule = Aggregation::kMean;
  double cvar_level = 0.8;      // CVaR: mean of the worst (1 - level) share of scenarios
  std::vector<double> weights;  // kWeightedSum: one per scenario (empty: all 1)
  void Validate(size_t num_scenarios) const;
};

// Returns the members in a fixed order: nominal first (when included), then
// sample 1..N. Throws std::invalid_argument for an empty set or a sample
// whose heaviest mass cannot hover under the rotor limits.
std::vector<Scenario> SampleScenarios(const Scenario& nominal, const ScenarioSampling& sampling);

// The share of each scenario in the aggregate, for costs c: mean 1/N; max a
// one-hot on the worst (lowest index on ties); CVaR 1/k on the k = ceil((1 -
// level) N) worst; weighted sum the weights. Aggregating every component with
// the same shares keeps J = SIVCL + SST + SLRS for the aggregate.
std::vector<double> AggregationShares(const std::vector<double>& costs,
                                      const AggregationOptions& options);

}  // namespace quadtune
