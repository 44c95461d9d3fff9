// The tuning cost J = SIVCL + SST + SLRS (thesis (3.18)-(3.23), docs/model.md
// section 5), computed from one simulation's running integrals and online
// response trackers, and the classical indices reported beside it.
//
//   SIVCL = sum_i a_i * integral b dist(w_cmd_i^2, [w_min^2, w_max^2]) dt   (N s)
//           over the four rotors, on the *commanded* squared speed;
//   SST   = sum_j b_j * St_j                                                (s)
//           St_j the settling time of output j (relative band with an
//           absolute floor, interpolated exit); an output still outside its
//           band at T gets St_j = T + unsettled_penalty;
//   SLRS  = sum_k c_k * integral |u_k - u_k_trim| dt                        (N s, N m s)
//           effort from trim (u1_trim = m g, torques 0): raw thrust would add
//           m g T = 64 N s on a 10 s hover whatever the gains.
//
// Each term may be divided by a reference value (normalisation; default 1,
// raw units). The smooth surrogate replaces SST by sum_j b_j * ITAE_j, which
// is continuous in the gains where settling times jump (a response extremum
// touching the band edge), for gradient-based and local solvers.
//
// A diverged run ranks below every finished run: finished costs are capped
// at kFinishedCostCap, and a diverged run costs
// kDivergedCostBase + kDivergedCostBase * (T - t_div) / T, larger the earlier
// it diverged. Nothing here returns NaN.
#pragma once

#include <string>
#include <vector>

#include "quadtune/core/scalar.h"
#include "quadtune/core/simulation_options.h"

namespace quadtune {

enum class CostKind {
  kThesis,  // SIVCL + SST + SLRS
  kItae,    // SIVCL + sum b_j ITAE_j + SLRS (smooth surrogate)
};
std::string ToString(CostKind kind);

inline constexpr double kFinishedCostCap = 1e6;
inline constexpr double kDivergedCostBase = 2e6;

struct CostOptions {
  CostKind kind = CostKind::kThesis;
  // Grouped weights a, b, c of the thesis (a1 = a2 = ..., Table 4.2).
  double sivcl_weight = 1.0;
  double sst_weight = 1.0;
  double slrs_weight = 1.0;
  // Optional per-channel weights (empty: the grouped weight for every
  // channel): 4 rotors, one per regulated output, 4 inputs.
  std::vector<double> sivcl_channel_weights;
  std::vector<double> sst_channel_weights;
  std::vector<double> slrs_channel_weights;
  // Normalisation: each term is divided by its reference value.
  double sivcl_reference = 1.0;  // N s
  double sst_reference = 1.0;    // s (or s^2 for the ITAE surrogate)
  double slrs_reference = 1.0;   // N s
  // Added to T for an output that has not settled by the end, s.
  double unsettled_penalty = 1.0;

  // Throws std::invalid_argument naming the field (negative weights,
  // non-positive references, channel lists of the wrong length).
  void Validate(int num_outputs) const;
};

// The cost of one run and the indices reported with it.
struct CostBreakdown {
  CostKind kind = CostKind::kThesis;
  double J = 0.0;
  double SIVCL = 0.0;
  double SST = 0.0;  // the settling term, or the ITAE term for the surrogate
  double SLRS = 0.0;
  bool diverged = false;
  std::vector<std::string> output_names;
  std::vector<double> settling_time_s;  // St_j as charged (T + penalty when unsettled)
  std::vector<bool> settled;
  std::vector<double> overshoot_pct, rise_time_s, iae, ise, itae;
  std::vector<double> sivcl_per_rotor;  // N s, unweighted
  std::vector<double> slrs_per_input;   // unweighted
  double peak_rotor_speed = 0.0;        // rad/s
  double saturation_fraction = 0.0;     // share of the run with a rotor clipped
};

CostBreakdown EvaluateCost(const SimulationResult& result, const CostOptions& options);

// Whether J itself reads the output-error integrals (the ITAE surrogate):
// a run for this cost alone may skip them otherwise
// (SimulationOptions::error_integrals).
inline bool ReadsErrorIntegrals(const CostOptions& options) {
  return options.kind == CostKind::kItae;
}

// A lower bound on EvaluateCost(...).J of a run still in progress, valid at
// every step (exact early stopping, docs/performance.md):
//   - `integrals` are the running integrals so far (RunningCostLayout order:
//     4 SIVCL, 4 SLRS, then IAE, ISE, ITAE per output): their integrands are
//     non-negative, so they only grow;
//   - `settling_times[j]` is output j's tracker time so far
//     (BasicSettlingTracker::settling_time(): the last band exit, or the last
//     sample's time while outside the band): a later exit only moves it
//     later, and an output unsettled at T is charged T + unsettled_penalty,
//     no less;
//   - a diverged run costs at least kDivergedCostBase > kFinishedCostCap.
// The bound is the same arithmetic as EvaluateCost, in the same order, on
// values no larger than the final ones; IEEE rounding is monotone, so the
// bound never exceeds J in floating point either (not only in exact
// arithmetic). At the end of a finished run it equals J bit for bit.
double CostLowerBound(const CostOptions& options, const double* integrals,
                      const double* settling_times, int num_outputs);

// CostLowerBound on the lanes of T (a SIMD batch, core/simd.h, or double):
// lane l is CostLowerBound of lane l's values, bit for bit (CostLowerBound
// is this template on double; Finite is a Select, and fmin(a, cap) is
// Min(a, cap), which returns the cap for a NaN a, as fmin does). The
// simulator evaluates it on a batch's running integrals in place, without
// taking the lanes apart.
template <typename T>
T CostLowerBoundLanes(const CostOptions& options, const T* integrals, const T* settling_times,
                      int num_outputs);

namespace internal {
// A channel's weight: the per-channel list's entry, or the grouped weight.
inline double CostWeight(const std::vector<double>& channel, double grouped, size_t i) {
  return channel.empty() ? grouped : channel[i];
}
}  // namespace internal

template <typename T>
T CostLowerBoundLanes(const CostOptions& o, const T* integrals, const T* settling_times,
                      int num_outputs) {
  // Indices of RunningCostLayout<num_outputs> (core/running_cost.h).
  const int n = num_outputs;
  const int kSivcl = 0, kSlrs = 4, kItae = 8 + 2 * n;
  const T cap(kFinishedCostCap);
  // Finite() as EvaluateCost applies it: a non-finite integral is a run that
  // diverges at this step (costing more than the cap), and the cap is then
  // a valid bound.
  auto finite = [&](const T& v) { return Select(IsFinite(v), v, cap); };
  T sivcl(0.0);
  for (int i = 0; i < 4; ++i)
    sivcl = sivcl + internal::CostWeight(o.sivcl_channel_weights, o.sivcl_weight, i) *
                        finite(integrals[kSivcl + i]);
  T slrs(0.0);
  for (int i = 0; i < 4; ++i)
    slrs = slrs + internal::CostWeight(o.slrs_channel_weights, o.slrs_weight, i) *
                      finite(integrals[kSlrs + i]);
  T sst(0.0);
  for (int j = 0; j < n; ++j) {
    const double w = internal::CostWeight(o.sst_channel_weights, o.sst_weight, j);
    sst =
        sst + w * (o.kind == CostKind::kThesis ? settling_times[j] : finite(integrals[kItae + j]));
  }
  return Min(sivcl / o.sivcl_reference + sst / o.sst_reference + slrs / o.slrs_reference, cap);
}

}  // namespace quadtune
