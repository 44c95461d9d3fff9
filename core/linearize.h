// Numerical linearisation of the closed loop about a state: the Jacobian
// A = d f / d X of the joint plant + controller dynamics by central
// differences (the running cost integrals are left out: they are pure
// integrators that feed nothing back), and the modal summary a control
// engineer reads off it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "quadtune/core/closed_loop.h"

namespace quadtune {

// The closed-loop Jacobian at `initial` (t = 0, nominal parameters), over the
// plant and controller states. Step h_i = 1e-6 max(1, |x_i|): the central
// difference's truncation (h^2 f''') and rounding (eps/h) errors balance
// near cbrt(eps) ~ 6e-6; 1e-6 keeps the plant's rotation entries well inside
// their range.
template <class Plant, class Controller, class Initial>
Eigen::MatrixXd LinearizeClosedLoop(const Plant& plant, const Controller& controller,
                                    const std::array<Signal, 4>& references,
                                    const Initial& initial) {
  using Loop = ClosedLoop<Plant, Controller>;
  const Loop loop(plant, controller, references);
  typename Loop::State x, xp, xm, fp, fm;
  typename Loop::DiscreteState disc;
  typename Loop::Stage stage;
  loop.SetInitialState(initial, &x, &disc);
  const MassProperties mass = plant.MassPropertiesAt(0.0);
  const int n = Loop::kCostOffset;
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x[j]));
    xp = x;
    xm = x;
    xp[j] += h;
    xm[j] -= h;
    loop.Derivative(0.0, xp, disc, mass, &fp, &stage);
    loop.Derivative(0.0, xm, disc, mass, &fm, &stage);
    for (int i = 0; i < n; ++i) a(i, j) = (fp[i] - fm[i]) / (2.0 * h);
  }
  return a;
}

// Modes of a linearisation. Eigenvalues with |Re| below `marginal_tolerance`
// are marginal (integrators: horizontal position no controller regulates,
// adaptive estimates, the rotation matrix's redundant directions) and are
// counted apart from the slowest decaying mode. The default 1e-3 1/s (time
// constants beyond 1000 s, a hundred horizons) absorbs the finite-difference
// error, which splits the Jordan blocks of repeated zero eigenvalues (the
// double integrator of horizontal position) by about sqrt of the Jacobian's
// relative error.
struct ModalSummary {
  std::vector<std::complex<double>> eigenvalues;  // sorted by real part, largest first
  int marginal_modes = 0;
  int unstable_modes = 0;                // Re > marginal_tolerance
  std::complex<double> slowest;          // the decaying mode with the largest real part
  double slowest_damping = 0.0;          // zeta = -Re / |lambda|
  double slowest_time_constant_s = 0.0;  // tau = -1 / Re
};

inline ModalSummary SummarizeModes(const Eigen::MatrixXd& a, double marginal_tolerance = 1e-3) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  ModalSummary m;
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i)
    m.eigenvalues.push_back(solver.eigenvalues()[i]);
  std::sort(m.eigenvalues.begin(), m.eigenvalues.end(),
            [](const auto& p, const auto& q) { return p.real() > q.real(); });
  bool found = false;
  for (const auto& l : m.eigenvalues) {
    if (std::fabs(l.real()) <= marginal_tolerance) {
      ++m.marginal_modes;
    } else if (l.real() > 0.0) {
      ++m.unstable_modes;
    } else if (!found) {
      found = true;
      m.slowest = l;
      m.slowest_damping = -l.real() / std::abs(l);
      m.slowest_time_constant_s = -1.0 / l.real();
    }
  }
  return m;
}

}  // namespace quadtune
