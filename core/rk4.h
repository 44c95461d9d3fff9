// One classical fourth-order Runge-Kutta step for a fixed-size state.
#pragma once

#include <array>
#include <utility>

#include "core/scalar.h"

namespace quadtune {

// Advances x by h: x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4) with
// f(t, x, &xdot, stage_index). `f` is called four times in order; the first
// call (stage 0) is at (t, x) itself, which callers use to record the state.
// `t_end` is the time of the last stage, t + h unless the caller has it
// exactly: a simulator on the grid k dt passes (k + 1) dt, so that the last
// stage's time is bit for bit the next step's first (see core/time_memo.h).
template <typename T, size_t N, typename F>
void Rk4Step(double t, double h, std::array<T, N>* x, F&& f, double t_end) {
  std::array<T, N> k1, k2, k3, k4, tmp;
  f(t, *x, &k1, 0);
  for (size_t i = 0; i < N; ++i) tmp[i] = MulAdd(k1[i], 0.5 * h, (*x)[i]);
  f(t + 0.5 * h, tmp, &k2, 1);
  for (size_t i = 0; i < N; ++i) tmp[i] = MulAdd(k2[i], 0.5 * h, (*x)[i]);
  f(t + 0.5 * h, tmp, &k3, 2);
  for (size_t i = 0; i < N; ++i) tmp[i] = MulAdd(k3[i], h, (*x)[i]);
  f(t_end, tmp, &k4, 3);
  const double h6 = h / 6.0;
  // Fused: x + h k as one rounding (2 (k2 + k3) is exact either way).
  for (size_t i = 0; i < N; ++i)
    (*x)[i] = MulAdd(MulAdd(k2[i] + k3[i], 2.0, k1[i]) + k4[i], h6, (*x)[i]);
}

template <typename T, size_t N, typename F>
void Rk4Step(double t, double h, std::array<T, N>* x, F&& f) {
  Rk4Step(t, h, x, std::forward<F>(f), t + h);
}

}  // namespace quadtune
