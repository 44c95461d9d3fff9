// The cost integrands that the simulator integrates as extra states of the
// same RK4 step as the plant (fourth order: the thesis's "lower Riemann sum"
// done accurately), so that a tuning run never stores a trajectory.
//
// Per rotor i (SIVCL, (3.18)-(3.20)): b * dist(w_cmd_i^2, [w_min^2, w_max^2]),
// the thrust-equivalent of how far the *commanded* squared speed lies outside
// the rotor limits, in N; its integral is in N s.
// Per input j (SLRS, (3.22)): |u_cmd_j - u_trim_j|, effort from trim
// (u1_trim = m g with the true mass in force, torques 0); N s and N m s.
// Per output k: |e_k|, e_k^2, t |e_k| (IAE, ISE, ITAE), with e = y - y_ref(t).
// Saturation: 1 while any rotor command is clipped, so its integral is the
// time spent in saturation.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "quadtune/core/rotors.h"

namespace quadtune {

// What SIVCL needs of the actuators: squared-speed limits and the thrust
// coefficient that turns a squared-speed violation into newtons (0 for a
// plant without rotors, whose SIVCL is then zero).
struct ActuatorCostConstants {
  double thrust_coeff = 0.0;
  double w2_min = 0.0;
  double w2_max = 0.0;
};

template <int kOutputs>
struct RunningCostLayout {
  static constexpr int kSivcl = 0;  // 4 rotors
  static constexpr int kSlrs = 4;   // 4 inputs
  static constexpr int kIae = 8;    // kOutputs
  static constexpr int kIse = kIae + kOutputs;
  static constexpr int kItae = kIse + kOutputs;
  static constexpr int kSaturated = kItae + kOutputs;
  static constexpr int kSize = kSaturated + 1;

  static std::vector<std::string> Names(const std::vector<std::string>& outputs) {
    std::vector<std::string> n;
    for (int i = 1; i <= 4; ++i) n.push_back("sivcl_w" + std::to_string(i));
    for (int i = 1; i <= 4; ++i) n.push_back("slrs_u" + std::to_string(i));
    for (const auto& o : outputs) n.push_back("iae_" + o);
    for (const auto& o : outputs) n.push_back("ise_" + o);
    for (const auto& o : outputs) n.push_back("itae_" + o);
    n.push_back("saturated_time");
    return n;
  }
};

// Writes the integrands at time t into out[0 .. kSize). With
// `error_terms` false the IAE, ISE and ITAE integrands are 0 and `outputs`
// is not read (SimulationOptions::error_integrals).
template <int kOutputs, typename T>
void RunningCostIntegrands(double t, const Actuation<T>& act, const ActuatorCostConstants& limits,
                           double trim_thrust, const std::array<T, kOutputs>& outputs,
                           const std::array<double, kOutputs>& references, T* out,
                           bool error_terms = true) {
  using L = RunningCostLayout<kOutputs>;
  const double thrust_coeff = limits.thrust_coeff, w2_min = limits.w2_min, w2_max = limits.w2_max;
  T saturated = T(0);
  for (int i = 0; i < 4; ++i) {
    const T w2 = act.w2_commanded[i];
    out[L::kSivcl + i] = thrust_coeff * DistanceToInterval(w2, T(w2_min), T(w2_max));
    saturated = Max(saturated, Select((w2 > T(w2_max)) || (w2 < T(w2_min)), T(1), T(0)));
  }
  out[L::kSlrs + 0] = Abs(act.commanded[0] - trim_thrust);
  for (int j = 1; j < 4; ++j) out[L::kSlrs + j] = Abs(act.commanded[j]);
  for (int k = 0; k < kOutputs; ++k) {
    if (!error_terms) {
      out[L::kIae + k] = out[L::kIse + k] = out[L::kItae + k] = T(0);
      continue;
    }
    const T e = outputs[k] - references[k];
    const T abs_e = Abs(e);
    out[L::kIae + k] = abs_e;
    out[L::kIse + k] = e * e;
    out[L::kItae + k] = t * abs_e;
  }
  out[L::kSaturated] = saturated;
}

}  // namespace quadtune
