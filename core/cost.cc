#include "quadtune/core/cost.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"
#include "quadtune/core/running_cost.h"

namespace quadtune {
namespace {

// Empty (the grouped weight for every channel) or one weight >= 0 per channel.
void CheckWeights(const char* name, const std::vector<double>& w, size_t expected) {
  if (!w.empty() && w.size() != expected)
    CheckFail("CostOptions", name, "",
              "has " + std::to_string(w.size()) + " entries, expected " + std::to_string(expected));
  for (size_t i = 0; i < w.size(); ++i) CheckNonNegative("CostOptions", Indexed(name, i), w[i]);
}

double Finite(double v) { return std::isfinite(v) ? v : kFinishedCostCap; }

}  // namespace

std::string ToString(CostKind kind) { return kind == CostKind::kThesis ? "thesis" : "itae"; }

void CostOptions::Validate(int num_outputs) const {
  constexpr const char* kStruct = "CostOptions";
  CheckNonNegative(kStruct, "sivcl_weight", sivcl_weight);
  CheckNonNegative(kStruct, "sst_weight", sst_weight);
  CheckNonNegative(kStruct, "slrs_weight", slrs_weight);
  CheckWeights("sivcl_channel_weights", sivcl_channel_weights, 4);
  CheckWeights("sst_channel_weights", sst_channel_weights, static_cast<size_t>(num_outputs));
  CheckWeights("slrs_channel_weights", slrs_channel_weights, 4);
  CheckPositive(kStruct, "sivcl_reference", sivcl_reference);
  CheckPositive(kStruct, "sst_reference", sst_reference);
  CheckPositive(kStruct, "slrs_reference", slrs_reference);
  CheckNonNegative(kStruct, "unsettled_penalty", unsettled_penalty);
}

CostBreakdown EvaluateCost(const SimulationResult& r, const CostOptions& o) {
  const size_t n_out = r.output_names.size();
  o.Validate(static_cast<int>(n_out));
  CostBreakdown c;
  c.kind = o.kind;
  c.diverged = r.diverged;
  c.output_names = r.output_names;
  c.peak_rotor_speed = Finite(r.peak_rotor_speed);
  const double T = r.horizon;
  const double elapsed = r.final_time > 0.0 ? r.final_time : T;
  c.saturation_fraction = Finite(r.Integral("saturated_time") / elapsed);

  double sivcl = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double v = Finite(r.Integral("sivcl_w" + std::to_string(i + 1)));
    c.sivcl_per_rotor.push_back(v);
    sivcl += internal::CostWeight(o.sivcl_channel_weights, o.sivcl_weight, i) * v;
  }
  double slrs = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double v = Finite(r.Integral("slrs_u" + std::to_string(i + 1)));
    c.slrs_per_input.push_back(v);
    slrs += internal::CostWeight(o.slrs_channel_weights, o.slrs_weight, i) * v;
  }
  double sst = 0.0;
  for (size_t j = 0; j < n_out; ++j) {
    const std::string& name = r.output_names[j];
    const ResponseTracker& t = r.responses[j];
    const bool settled = !r.diverged && t.settling().settled();
    const double st = settled ? t.settling().settling_time() : T + o.unsettled_penalty;
    c.settled.push_back(settled);
    c.settling_time_s.push_back(st);
    c.overshoot_pct.push_back(Finite(t.overshoot_percent()));
    c.rise_time_s.push_back(Finite(t.rise_time(elapsed)));
    c.iae.push_back(Finite(r.Integral("iae_" + name)));
    c.ise.push_back(Finite(r.Integral("ise_" + name)));
    c.itae.push_back(Finite(r.Integral("itae_" + name)));
    const double w = internal::CostWeight(o.sst_channel_weights, o.sst_weight, j);
    sst += w * (o.kind == CostKind::kThesis ? st : c.itae.back());
  }
  c.SIVCL = sivcl / o.sivcl_reference;
  c.SST = sst / o.sst_reference;
  c.SLRS = slrs / o.slrs_reference;
  if (r.diverged) {
    // Ranks below every finished run, worse the earlier it diverged.
    c.J = kDivergedCostBase + kDivergedCostBase * std::fmax(0.0, T - r.divergence_time) / T;
  } else {
    c.J = std::fmin(c.SIVCL + c.SST + c.SLRS, kFinishedCostCap);
  }
  return c;
}

double CostLowerBound(const CostOptions& o, const double* integrals, const double* settling_times,
                      int num_outputs) {
  // One body for the scalar and the lane form, so they cannot drift apart.
  return CostLowerBoundLanes<double>(o, integrals, settling_times, num_outputs);
}

}  // namespace quadtune
