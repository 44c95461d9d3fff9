// One classical fourth-order Runge-Kutta step for a fixed-size state.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "quadtune/core/scalar.h"

namespace quadtune {

// States that stay constant over a step: the half-open index range
// [begin, end) of x whose derivative the caller guarantees to be exactly 0.
// Rk4Step leaves them as they are and does not read their entries of the
// derivative, which f may then leave unwritten. Holding changes nothing:
// with +0 derivatives the update x + h/6 (0 + 2 (0 + 0) + 0) gives x back
// bit for bit for every finite x but -0 (which it turns into +0), so a
// held state that starts at +0 or any nonzero finite value has the bits
// it would have had.
struct HeldStates {
  size_t begin = 0, end = 0;  // empty: every state is integrated
};

// Advances x by h: x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4) with
// f(t, x, &xdot, stage_index). `f` is called four times in order; the first
// call (stage 0) is at (t, x) itself, which callers use to record the state.
// `t_end` is the time of the last stage, t + h unless the caller has it
// exactly: a simulator on the grid k dt passes (k + 1) dt, so that the last
// stage's time is bit for bit the next step's first (see core/time_memo.h).
// `held` names states that stay as they are (above); a range outside the
// N states throws std::invalid_argument.
template <typename T, size_t N, typename F>
void Rk4Step(double t, double h, std::array<T, N>* x, F&& f, double t_end, HeldStates held = {}) {
  if (held.begin > held.end || held.end > N)
    throw std::invalid_argument("Rk4Step: HeldStates [" + std::to_string(held.begin) + ", " +
                                std::to_string(held.end) + ") is not a range of the " +
                                std::to_string(N) + " states");
  std::array<T, N> k1, k2, k3, k4, tmp;
  // The stage sums over the integrated states: [0, b) and [e, N).
  const size_t b = held.begin, e = held.end;
  auto stage = [&](const std::array<T, N>& k, double c) {
    for (size_t i = 0; i < b; ++i) tmp[i] = MulAdd(k[i], c, (*x)[i]);
    for (size_t i = e; i < N; ++i) tmp[i] = MulAdd(k[i], c, (*x)[i]);
  };
  for (size_t i = b; i < e; ++i) tmp[i] = (*x)[i];
  f(t, *x, &k1, 0);
  stage(k1, 0.5 * h);
  f(t + 0.5 * h, tmp, &k2, 1);
  stage(k2, 0.5 * h);
  f(t + 0.5 * h, tmp, &k3, 2);
  stage(k3, h);
  f(t_end, tmp, &k4, 3);
  const double h6 = h / 6.0;
  // Fused: x + h k as one rounding (2 (k2 + k3) is exact either way).
  auto update = [&](size_t i) {
    (*x)[i] = MulAdd(MulAdd(k2[i] + k3[i], 2.0, k1[i]) + k4[i], h6, (*x)[i]);
  };
  for (size_t i = 0; i < b; ++i) update(i);
  for (size_t i = e; i < N; ++i) update(i);
}

template <typename T, size_t N, typename F>
void Rk4Step(double t, double h, std::array<T, N>* x, F&& f) {
  Rk4Step(t, h, x, std::forward<F>(f), t + h);
}

}  // namespace quadtune
