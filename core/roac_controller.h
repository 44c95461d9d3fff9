// ROAC, the robust optimal adaptive controller (Navabi & Mirzaei 2017;
// thesis 3.2, docs/model.md section 7): adaptive tracking of z, phi, theta, psi
// with parameter adaptation, an adaptive disturbance term and a nonlinear
// disturbance observer (NDO).
//
// Design model, in the rewritten form of docs/model.md (constant H, skew C):
//   H eta'' + C(eta') eta' + g = U + H d,   eta = [z phi theta psi]
//   H = diag(m, Ixx, Iyy, Izz), g = [m g 0 0 0],
//   C = -S(J eta') + C_gyro (zero z row and column),
//   C_gyro = Jr Omega_r [[0 1 0], [-1 0 0], [0 0 0]],
//   U = [v1 u2 u3 u4], v1 = c_phi c_theta u1.
//
// Control and adaptation:
//   e = eta - eta_d, eta_r' = eta_d' - Lambda e, s = e' + Lambda e = eta' - eta_r'
//   Y(eta', eta_r', eta_r'') a = H eta_r'' + C_J eta_r' + g,  a = [m Ixx Iyy Izz]
//   U   = Y a_hat + C_gyro eta_r' - D_hat - K_D s                     (3.13)
//   U_c = U - H_o d_hat                    (NDO compensation, when on)
//   u1 = U_c1 / max(c_phi c_theta, min_tilt_cosine), [u2 u3 u4] = U_c2..4
//   a_hat' = Proj(-Gamma1 Y^T s),  D_hat' = Proj(Gamma2 s)          (3.15)-(3.16)
// With constant a and D = H d and no saturation,
// V = 1/2 (s^T H s + a~^T Gamma1^-1 a~ + D~^T Gamma2^-1 D~) of (3.7)/(3.17)
// (a~ = a_hat - a, D~ = D - D_hat) has V' = -s^T K_D s + P, where P <= 0 is
// what the projection removes (0 away from the bounds), provided the true
// values lie inside the bounds. That needs the projection on the integrated
// state itself (docs/model.md section 7): the rate of a component on a bound is
// stopped only while it points outward, and after every step the state is
// put back on the bound (Project), so the estimate never leaves the box and
// is released the moment its rate turns inward. Between samples V can then
// rise only by the integration error.
//
// Normalised adaptation (RoacOptions::normalised_adaptation): Gamma1 acts on
// the relative errors delta of a_i = a_nom_i (1 + delta_i), with the
// regressor Y N (N = diag(a_nom)): delta_hat' = -Gamma1 N Y^T s, i.e.
// a_hat' = -Gamma1 N^2 Y^T s on the same state. V has delta~^T Gamma1^-1
// delta~ = a~^T (Gamma1 N^2)^-1 a~ in place of the a~ term, so V' is
// unchanged; the box on delta is the box on a_hat divided by N.
//
// NDO (3.24)-(3.34) on x = [z z' phi phi' theta theta' psi psi'] with the
// exosystem chi' = A chi, d = C_d chi, A = blockdiag([[0 1], [-w_j^2 0]]):
//   chi_hat = kappa + zeta(x), zeta_j = [l_j1 x_2j, l_j2 x_2j], L = d zeta / dx
//   kappa' = (A - L g2 C_d) kappa + A zeta - L (f + g1 u + g2 C_d zeta)
// fed the applied (clipped) inputs u. Block j's error obeys
//   lambda^2 + l_j1 lambda + (w_j^2 + l_j2) = 0.
// f, g1 and the compensation's H_o use the nominal model (or, as an option,
// the current estimates a_hat); with the model exact the error dynamics are
// exact.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "quadtune/core/check.h"
#include "quadtune/core/controller.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

template <typename T>
using Vec4 = std::array<T, 4>;
// Row-major 4x4: m[4 * row + col].
template <typename T>
using Mat4 = std::array<T, 16>;

// The four tuned gains, each diagonal (a scalar times the identity is the
// thesis's Table 4.2 form). Index order: Lambda, K_D per output (z, phi,
// theta, psi); Gamma1 per parameter (m, Ixx, Iyy, Izz); Gamma2 per
// disturbance channel (same order as the outputs). Of type T so that a
// batch of lanes can carry different gains.
template <typename T = double>
struct RoacGains {
  // 1/s. Table 4.2 (a = b = c = 1): Lambda = 1.5364.
  Vec4<T> lambda = {T(1.5364), T(1.5364), T(1.5364), T(1.5364)};
  // Adaptation gain of a_hat (units: [a]^2 / (Y s) per second; with
  // normalised adaptation, 1 / ([a] Y s) per second on the relative error).
  // Table 4.2: 1.2805. 0 freezes that estimate (the Lyapunov function then
  // drops its term); the config asks for an explicit switch to do that.
  Vec4<T> gamma1 = {T(1.2805), T(1.2805), T(1.2805), T(1.2805)};
  // N s/m and N m s/rad. Table 4.2: K_D = 1.2092.
  Vec4<T> k_d = {T(1.2092), T(1.2092), T(1.2092), T(1.2092)};
  // Adaptation gain of D_hat (N/(m/s) per s, N m/(rad/s) per s); 0 freezes
  // D_hat at 0. The thesis gives no value.
  Vec4<T> gamma2 = {T(0), T(0), T(0), T(0)};

  static RoacGains Scalar(double lambda, double gamma1, double k_d, double gamma2) {
    RoacGains g;
    g.lambda.fill(T(lambda));
    g.gamma1.fill(T(gamma1));
    g.k_d.fill(T(k_d));
    g.gamma2.fill(T(gamma2));
    return g;
  }

  // Lambda and K_D must be > 0 (Lyapunov: symmetric positive definite
  // diagonal), Gamma1 and Gamma2 >= 0 (0 = that estimate is frozen).
  // Throws CheckError("Invalid RoacGains::lambda[1] = -1: must be > 0").
  void Validate() const {
    static_assert(std::is_same_v<T, double>, "Validate the double gains a batch is built from");
    auto check = [](const char* name, const Vec4<T>& v, bool allow_zero) {
      for (int i = 0; i < 4; ++i) {
        if (allow_zero)
          CheckNonNegative("RoacGains", Indexed(name, i), v[i]);
        else
          CheckPositive("RoacGains", Indexed(name, i), v[i]);
      }
    };
    check("lambda", lambda, false);
    check("gamma1", gamma1, true);
    check("k_d", k_d, false);
    check("gamma2", gamma2, true);
  }
};

// Projection bounds. Each a_hat_i stays in [a_min_i, a_max_i], each D_hat_i
// in [-d_max_i, d_max_i]. For the Lyapunov argument the true values must lie
// inside (checked where they are known: the scenario).
struct RoacBounds {
  Vec4<double> a_min = {0.1, 1e-3, 1e-3, 1e-3};  // kg, kg m^2
  Vec4<double> a_max = {5.0, 0.1, 0.1, 0.1};     // kg, kg m^2
  // N, N m, N m, N m. Default: about half the nominal weight, and torques a
  // little below what the default rotors can make around hover.
  Vec4<double> d_max = {3.0, 0.5, 0.5, 0.1};

  bool Contains(const Vec4<double>& a) const {
    for (int i = 0; i < 4; ++i)
      if (!(a[i] >= a_min[i] && a[i] <= a_max[i])) return false;
    return true;
  }
  // Throws std::invalid_argument unless 0 < a_min < a_max and d_max > 0.
  void Validate() const;
};

// The nonlinear disturbance observer's settings.
struct RoacObserverOptions {
  bool enabled = false;
  // Exosystem frequencies w_j (rad/s) of d1..d4; the thesis's (3.28).
  Vec4<double> frequency = {2.0, 3.0, 2.0, 1.0};
  // Block j's gains: zeta_j = [l1[j] x_2j, l2[j] x_2j]. Default: poles at
  // -10 and -15 rad/s in every block (l1 = 25, l2 = 150 - w^2), so each
  // error falls to 1 % of its start in about 0.6 s: fast against the
  // parameter adaptation, which otherwise drifts into what the observer
  // should explain (docs/roac.md).
  Vec4<double> l1 = {25.0, 25.0, 25.0, 25.0};
  Vec4<double> l2 = {146.0, 141.0, 146.0, 149.0};
  // Which H the observer's model (f, g1) and the compensation H d_hat use.
  // false: the controller's nominal model. A fast observer then makes the
  // plant behave like the nominal model (d_hat takes up the true disturbance
  // and the parameter mismatch together), and a_hat adapts to that apparent
  // plant without a fight. true: the current estimates a_hat (certainty
  // equivalence): d_hat then takes up d plus what a_hat gets wrong, every
  // a_hat is consistent with the data, and the adaptation can drift a_hat
  // (and the plant's apparent inertia) far from the truth (docs/roac.md).
  bool use_estimates = false;

  // The gains that place block j's poles at the roots of
  // (lambda - p1)(lambda - p2): l1 = -(p1 + p2), l2 = p1 p2 - w^2.
  // `poles` = [p11 p12 p21 p22 ...] (real; both of a block in the left half-plane).
  void SetPoles(const std::array<double, 8>& poles);
  // Block j's two poles, the roots of lambda^2 + l1 lambda + (w^2 + l2).
  std::array<std::complex<double>, 2> Poles(int block) const;
  // Throws std::invalid_argument unless every block is Hurwitz
  // (l1 > 0 and w^2 + l2 > 0) and w >= 0.
  void Validate() const;
};

struct RoacOptions {
  RoacBounds bounds;
  RoacObserverOptions observer;
  // Normalised adaptation: Gamma1 acts on the relative parameter errors, so
  // a_hat_i' = -Gamma1_i a_nom_i^2 (Y^T s)_i (see the top of this file): one
  // scalar Gamma1 then means the same relative rate for mass and inertias.
  bool normalised_adaptation = false;
  // Anti-windup: while a rotor command is clipped, a component of a_hat' or
  // D_hat' whose effect on the commanded squared rotor speeds points further
  // outside the limits is stopped (see RoacController::Derivative).
  bool anti_windup = true;
  // Tilt guard of u1 = v1 / max(c_phi c_theta, min_tilt_cosine), in (0, 1].
  double min_tilt_cosine = 0.2;
  // [z' phi' theta' psi'] at t = 0, so that chi_hat(0) = kappa(0) + zeta(x(0))
  // is 0: kappa(0) = -zeta(x(0)). The controller's state block is set before
  // any measurement, so the initial rates are configuration.
  Vec4<double> initial_rates = {0.0, 0.0, 0.0, 0.0};

  void Validate() const;
};

// --- The pieces of the law, callable on their own (tests) -----------------

// Y (4x4, row-major) of H eta_r'' + C_J(eta') eta_r' + g = Y a with
// a = [m Ixx Iyy Izz], C_J = -S(J eta') (so C_J v = v x (J eta') on the
// angular part). With eta' = [z' p q r] (Euler rates), v = eta_r' angular:
//   row z:     [z_r'' + g, 0, 0, 0]
//   row phi:   [0, phi_r'', -v3 q, v2 r]
//   row theta: [0, v3 p, theta_r'', -v1 r]
//   row psi:   [0, -v2 p, v1 q, psi_r'']
//
// Written into *out, every entry (the controller's form: an 8-lane Mat4 is a
// kilobyte, which a returned value zero-fills and copies at every stage).
template <typename T>
void RoacRegressor(const Vec4<T>& eta_dot, const Vec4<T>& eta_r_dot, const Vec4<T>& eta_r_ddot,
                   double g, Mat4<T>* out) {
  const T p = eta_dot[1], q = eta_dot[2], r = eta_dot[3];
  const T v1 = eta_r_dot[1], v2 = eta_r_dot[2], v3 = eta_r_dot[3];
  Mat4<T>& y = *out;
  y[0] = eta_r_ddot[0] + g;
  y[1] = y[2] = y[3] = y[4] = y[8] = y[12] = T(0);
  y[5] = eta_r_ddot[1];
  y[6] = -v3 * q;
  y[7] = v2 * r;
  y[9] = v3 * p;
  y[10] = eta_r_ddot[2];
  y[11] = -v1 * r;
  y[13] = -v2 * p;
  y[14] = v1 * q;
  y[15] = eta_r_ddot[3];
}
template <typename T>
Mat4<T> RoacRegressor(const Vec4<T>& eta_dot, const Vec4<T>& eta_r_dot, const Vec4<T>& eta_r_ddot,
                      double g) {
  Mat4<T> y;
  RoacRegressor(eta_dot, eta_r_dot, eta_r_ddot, g, &y);
  return y;
}

// C(eta') = -S(J eta') + C_gyro (4x4, row-major, zero z row and column),
// J = diag(a[1..3]), jr_omega_r = Jr Omega_r. Skew-symmetric for any
// arguments.
template <typename T>
Mat4<T> RoacCoriolisMatrix(const Vec4<T>& a, const Vec4<T>& eta_dot, const T& jr_omega_r) {
  const T h1 = a[1] * eta_dot[1], h2 = a[2] * eta_dot[2], h3 = a[3] * eta_dot[3];  // J eta'
  Mat4<T> c{};
  // -S(h) = [[0, h3, -h2], [-h3, 0, h1], [h2, -h1, 0]] on rows/cols 1..3.
  c[4 * 1 + 2] = h3 + jr_omega_r;
  c[4 * 1 + 3] = -h2;
  c[4 * 2 + 1] = -h3 - jr_omega_r;
  c[4 * 2 + 3] = h1;
  c[4 * 3 + 1] = h2;
  c[4 * 3 + 2] = -h1;
  return c;
}

// The Lyapunov function (3.7),
//   V = 1/2 (s^T H s + a~^T Gamma1^-1 a~ + D~^T Gamma2^-1 D~),
// a~ = a_hat - a, D~ = D - D_hat, H = diag(a). A zero Gamma entry drops its
// term (that estimate is frozen, so its error is constant).
template <typename T>
T RoacLyapunov(const Vec4<T>& s, const Vec4<double>& a, const Vec4<T>& a_hat,
               const Vec4<double>& d_true, const Vec4<T>& d_hat, const RoacGains<T>& gains) {
  T v = T(0);
  for (int i = 0; i < 4; ++i) {
    const T a_err = a_hat[i] - a[i];
    const T d_err = T(d_true[i]) - d_hat[i];
    v += a[i] * s[i] * s[i];
    v += Select(gains.gamma1[i] > T(0), a_err * a_err / gains.gamma1[i], T(0));
    v += Select(gains.gamma2[i] > T(0), d_err * d_err / gains.gamma2[i], T(0));
  }
  return T(0.5) * v;
}

// The projection of a rate onto the box [lo, hi], decided on the integrated
// state `value`: at or beyond a bound only the inward part of `rate`
// survives. For diagonal Gamma this keeps the Lyapunov argument
// (a~_i (proj_i - rate_i) / gamma_i <= 0 when the true value lies inside).
template <typename T>
T ProjectRate(const T& value, const T& rate, double lo, double hi) {
  T out = Select(value >= T(hi), Min(rate, T(0)), rate);
  return Select(value <= T(lo), Max(out, T(0)), out);
}

// A state put back into [lo, hi] after an integration step. Unlike Clamp
// (Min(Max(NaN, lo), hi) = lo), a NaN stays NaN, so that the simulator
// still sees a diverged run.
template <typename T>
T ProjectState(const T& value, double lo, double hi) {
  return Select(value > T(hi), T(hi), Select(value < T(lo), T(lo), value));
}

template <typename T>
class RoacController {
 public:
  using Scalar = T;
  // [a_hat (4) | D_hat (4) | kappa (8)].
  static constexpr int kEstimates = 0, kDisturbance = 4, kKappa = 8;
  static constexpr int kStateSize = 16;
  static constexpr int kNumOutputs = 4;
  static constexpr bool kUsesRotorSpeeds = true;  // Omega_r of C_gyro

  struct Evaluation {
    Wrench<T> command{};
    Mat4<T> regressor{};
    Vec4<T> s{};
    Vec4<T> a_hat{};  // in force (clamped to the bounds)
    Vec4<T> d_hat{};  // the NDO's estimate (0 with the observer off)
    Vec4<T> big_d{};  // D_hat in force (clamped)
    T tilt{};         // the guarded c_phi c_theta that divided v1
  };

  // `model` is the controller's nominal vehicle: a_hat(0) = [m Ixx Iyy Izz]
  // of it, and its g, Jr, spins and rotor coefficients (for the anti-windup
  // direction). Throws std::invalid_argument for invalid gains or options,
  // or nominal values outside the projection bounds.
  RoacController(const VehicleParams& model, const RoacGains<T>& gains, const RoacOptions& options)
      : model_(model), gains_(gains), options_(options), rotors_(model) {
    if constexpr (std::is_same_v<T, double>) gains_.Validate();
    options_.Validate();
    if (!options_.bounds.Contains(NominalParameters()))
      throw std::invalid_argument(
          "Invalid RoacOptions::bounds: the nominal [m Ixx Iyy Izz] = a_hat(0) lies outside");
    // The rate gain on a_hat: Gamma1, or Gamma1 a_nom^2 (normalised). The
    // default keeps Gamma1 itself, so its numbers are bit for bit those of
    // the law without the option.
    const Vec4<double> a0 = NominalParameters();
    for (int i = 0; i < 4; ++i)
      adaptation_gain_[i] =
          options_.normalised_adaptation ? gains_.gamma1[i] * T(a0[i] * a0[i]) : gains_.gamma1[i];
  }

  const RoacGains<T>& gains() const { return gains_; }
  const RoacOptions& options() const { return options_; }
  Vec4<double> NominalParameters() const {
    return {model_.mass, model_.Ixx, model_.Iyy, model_.Izz};
  }

  void SetInitialState(T* xc) const {
    const Vec4<double> a0 = NominalParameters();
    for (int i = 0; i < 4; ++i) {
      xc[kEstimates + i] = T(a0[i]);
      xc[kDisturbance + i] = T(0);
      // chi_hat(0) = 0  =>  kappa(0) = -zeta(x(0)).
      xc[kKappa + 2 * i] = T(-options_.observer.l1[i] * options_.initial_rates[i]);
      xc[kKappa + 2 * i + 1] = T(-options_.observer.l2[i] * options_.initial_rates[i]);
    }
  }

  Evaluation Evaluate(double t, const Measurement<T>& y, const ReferenceSample& r,
                      const T* xc) const {
    Evaluation ev;
    Evaluate(t, y, r, xc, &ev);
    return ev;
  }
  // The same, written into *out (every field): the closed loop's form, with
  // no temporary to copy.
  void Evaluate(double, const Measurement<T>& y, const ReferenceSample& r, const T* xc,
                Evaluation* out) const {
    Evaluation& ev = *out;
    const Vec4<T> eta = Outputs(y);
    const Vec4<T> eta_dot = Rates(y);
    Vec4<T> eta_r_dot, eta_r_ddot;
    for (int i = 0; i < 4; ++i) {
      const SignalSample& ref = r.channel[i];
      // psi is unwrapped along the run and its error is not wrapped, so that
      // e and e' stay consistent.
      const T e = eta[i] - ref.value;
      const T e_dot = eta_dot[i] - ref.rate;
      eta_r_dot[i] = NegMulAdd(gains_.lambda[i], e, T(ref.rate));
      eta_r_ddot[i] = NegMulAdd(gains_.lambda[i], e_dot, T(ref.acceleration));
      ev.s[i] = MulAdd(gains_.lambda[i], e, e_dot);
    }
    RoacRegressor(eta_dot, eta_r_dot, eta_r_ddot, model_.g, &ev.regressor);
    const RoacBounds& b = options_.bounds;
    for (int i = 0; i < 4; ++i) {
      ev.a_hat[i] = Clamp(xc[kEstimates + i], T(b.a_min[i]), T(b.a_max[i]));
      ev.big_d[i] = Clamp(xc[kDisturbance + i], T(-b.d_max[i]), T(b.d_max[i]));
    }
    ev.d_hat = DisturbanceEstimate(eta_dot, xc);
    // C_gyro eta_r' with the net rotor speed the measurement holds (the
    // previous step's with an ideal motor: no algebraic loop).
    // Its z and psi entries are 0, and not added.
    const T jw = model_.Jr * y.net_rotor_speed;
    Vec4<T> u;
    const Vec4<T> inertia = ObserverInertia(ev);
    for (int i = 0; i < 4; ++i) {
      // (Y a_hat)_i over the regressor's nonzero pattern (RegressorColumns).
      const int j0 = RegressorFirst(i), j1 = RegressorEnd(i);
      T ya = ev.regressor[4 * i + j0] * ev.a_hat[j0];
      for (int j = j0 + 1; j < j1; ++j) ya = MulAdd(ev.regressor[4 * i + j], ev.a_hat[j], ya);
      if (i == 1) ya = MulAdd(jw, eta_r_dot[2], ya);
      if (i == 2) ya = NegMulAdd(jw, eta_r_dot[1], ya);
      u[i] = NegMulAdd(gains_.k_d[i], ev.s[i], ya - ev.big_d[i]);
      if (options_.observer.enabled)
        u[i] = NegMulAdd(inertia[i], ev.d_hat[i], u[i]);  // U_c = U - H d_hat
    }
    // c_phi c_theta = R22 (no trigonometry).
    ev.tilt = Max(y.rotation(2, 2), T(options_.min_tilt_cosine));
    ev.command = {u[0] / ev.tilt, u[1], u[2], u[3]};
  }

  // a_hat' = Proj(AW(-Gamma1 Y^T s)), D_hat' = Proj(AW(Gamma2 s)) and the
  // observer's kappa'. Anti-windup AW: with excess_k = w2_cmd_k - w2_app_k
  // (nonzero only for a clipped rotor), a rate component whose direction in
  // squared-rotor-speed space, Allocate(dU/d(estimate)), has a positive dot
  // product with the excess (times the rate's sign) would deepen the
  // saturation, and is stopped.
  void Derivative(double, const Measurement<T>& y, const ReferenceSample&, const T* xc,
                  const Evaluation& ev, const Actuation<T>& act, T* xc_dot) const {
    const RoacBounds& b = options_.bounds;
    const bool observer = options_.observer.enabled;
    RotorSquares<T> excess;
    bool clipped = false;
    for (int k = 0; k < 4; ++k) {
      excess[k] = act.w2_commanded[k] - act.w2_applied[k];
      clipped = clipped || AnyTrue(excess[k] != T(0));
    }
    // With no rotor clipped in any lane every excess is 0, so every dot
    // product below is 0 (or NaN) and stops nothing: skipping the eight
    // allocations then changes no bit.
    const bool anti_windup = options_.anti_windup && clipped;
    auto deepens = [&](const Wrench<T>& du) {
      // du is dU (in v1 units for the first entry); u1 = v1 / tilt.
      const Wrench<T> dcmd = {du[0] / ev.tilt, du[1], du[2], du[3]};
      const RotorSquares<T> dw2 = rotors_.Allocate(dcmd);
      return MulAdd(dw2[3], excess[3],
                    MulAdd(dw2[2], excess[2], MulAdd(dw2[1], excess[1], dw2[0] * excess[0])));
    };
    for (int i = 0; i < 4; ++i) {
      // (Y^T s)_i over the regressor's nonzero pattern (it is symmetric).
      const int j0 = RegressorFirst(i), j1 = RegressorEnd(i);
      T rate_a = ev.regressor[4 * j0 + i] * ev.s[j0];
      for (int j = j0 + 1; j < j1; ++j) rate_a = MulAdd(ev.regressor[4 * j + i], ev.s[j], rate_a);
      rate_a = -adaptation_gain_[i] * rate_a;
      T rate_d = gains_.gamma2[i] * ev.s[i];
      if (anti_windup) {
        Wrench<T> du_a;
        for (int j = 0; j < 4; ++j) du_a[j] = ev.regressor[4 * j + i];
        if (observer && options_.observer.use_estimates) du_a[i] -= ev.d_hat[i];
        rate_a = Select(deepens(du_a) * rate_a > T(0), T(0), rate_a);
        Wrench<T> du_d = {T(0), T(0), T(0), T(0)};
        du_d[i] = T(-1);
        rate_d = Select(deepens(du_d) * rate_d > T(0), T(0), rate_d);
      }
      xc_dot[kEstimates + i] = ProjectRate(xc[kEstimates + i], rate_a, b.a_min[i], b.a_max[i]);
      xc_dot[kDisturbance + i] = ProjectRate(xc[kDisturbance + i], rate_d, -b.d_max[i], b.d_max[i]);
    }
    ObserverDerivative(y, xc, ev, act, xc_dot);
  }

  // After each integration step (the simulator calls it, as it calls the
  // plant's Project for R): a_hat and D_hat back on their bounds. RK4 can
  // carry a state past a bound within a step; left there, the estimate in
  // force (clamped) would stay on the bound after its rate turned inward
  // until the state came back, and V of (3.7) would rise meanwhile.
  void Project(T* xc) const {
    const RoacBounds& b = options_.bounds;
    for (int i = 0; i < 4; ++i) {
      xc[kEstimates + i] = ProjectState(xc[kEstimates + i], b.a_min[i], b.a_max[i]);
      xc[kDisturbance + i] = ProjectState(xc[kDisturbance + i], -b.d_max[i], b.d_max[i]);
    }
  }

  std::array<T, 4> Outputs(const Measurement<T>& y) const { return AltitudeAttitudeOutputs(y); }
  std::array<double, 4> OutputReferences(const ReferenceSample& r) const {
    return AltitudeAttitudeReferences(r);
  }
  std::vector<std::string> OutputNames() const { return AltitudeAttitudeOutputNames(); }

  // m_hat Ixx_hat Iyy_hat Izz_hat and D1_hat..D4_hat (N, N m; when Gamma2
  // adapts): the estimates in force, i.e. the states clamped to the bounds
  // (at a step's start the state itself, which Project keeps in the box;
  // only an RK4 stage inside a step can lie past a bound).
  // s1..s4; d1_hat..d4_hat, the NDO's accelerations, when it runs.
  std::vector<std::string> ColumnNames() const {
    std::vector<std::string> c = {"m_hat", "Ixx_hat", "Iyy_hat", "Izz_hat", "s1", "s2", "s3", "s4"};
    if (AdaptsDisturbance())
      for (const char* n : {"D1_hat", "D2_hat", "D3_hat", "D4_hat"}) c.push_back(n);
    if (options_.observer.enabled)
      for (const char* n : {"d1_hat", "d2_hat", "d3_hat", "d4_hat"}) c.push_back(n);
    return c;
  }
  void Columns(const Measurement<T>&, const ReferenceSample&, const T* xc, const Evaluation& ev,
               std::vector<double>* out) const {
    static_assert(std::is_same_v<T, double>, "trajectory columns are recorded for double runs");
    for (int i = 0; i < 4; ++i) out->push_back(ev.a_hat[i]);
    for (int i = 0; i < 4; ++i) out->push_back(ev.s[i]);
    if (AdaptsDisturbance())
      for (int i = 0; i < 4; ++i) out->push_back(ev.big_d[i]);
    if (options_.observer.enabled)
      for (int i = 0; i < 4; ++i) out->push_back(ev.d_hat[i]);
  }

 private:
  // The regressor's nonzero pattern (RoacRegressor): row and column z hold
  // only entry (0, 0), rows and columns phi, theta, psi only entries 1..3.
  // The products with its structural zeros are not formed.
  static constexpr int RegressorFirst(int i) { return i == 0 ? 0 : 1; }
  static constexpr int RegressorEnd(int i) { return i == 0 ? 1 : 4; }

  static Vec4<T> Rates(const Measurement<T>& y) {
    return {y.velocity.z, y.euler_rates.x, y.euler_rates.y, y.euler_rates.z};
  }

  bool AdaptsDisturbance() const {
    if constexpr (std::is_same_v<T, double>) {
      for (int i = 0; i < 4; ++i)
        if (gains_.gamma2[i] > 0.0) return true;
      return false;
    } else {
      return true;
    }
  }

  // H of the observer's model and of the compensation: nominal or estimates.
  Vec4<T> ObserverInertia(const Evaluation& ev) const {
    if (options_.observer.use_estimates) return ev.a_hat;
    return {T(model_.mass), T(model_.Ixx), T(model_.Iyy), T(model_.Izz)};
  }

  // d_hat_j = chi_hat_{2j-1} = kappa_{2j-1} + l_j1 x_2j (0 with the observer off).
  Vec4<T> DisturbanceEstimate(const Vec4<T>& eta_dot, const T* xc) const {
    Vec4<T> d = {T(0), T(0), T(0), T(0)};
    if (!options_.observer.enabled) return d;
    for (int j = 0; j < 4; ++j) d[j] = xc[kKappa + 2 * j] + options_.observer.l1[j] * eta_dot[j];
    return d;
  }

  // kappa' per block j, with v = x_2j, F_j = (f + g1 u)_2j the model's
  // acceleration without disturbance and zeta_j = [l1 v, l2 v]:
  //   kappa_1' = -l1 kappa_1 + kappa_2 + l2 v - l1 (F_j + l1 v)
  //   kappa_2' = -(w^2 + l2) kappa_1 - w^2 l1 v - l2 (F_j + l1 v)
  void ObserverDerivative(const Measurement<T>& y, const T* xc, const Evaluation& ev,
                          const Actuation<T>& act, T* xc_dot) const {
    const RoacObserverOptions& o = options_.observer;
    if (!o.enabled) {
      for (int k = 0; k < 8; ++k) xc_dot[kKappa + k] = T(0);
      return;
    }
    // Omega_r as the plant sees it: the applied speeds of this evaluation
    // with an ideal motor, the motor state (measured) with a lag.
    T omega_r = T(0);
    if (model_.motor_time_constant > 0.0) {
      omega_r = y.net_rotor_speed;
    } else {
      for (int i = 0; i < 4; ++i)
        omega_r = MulAdd(Sqrt(act.w2_applied[i]), model_.spin[i], omega_r);
    }
    const Vec4<T> v = Rates(y);
    const T p = v[1], q = v[2], r = v[3];
    const Vec4<T> a = ObserverInertia(ev);
    const T jr = T(model_.Jr);
    const Wrench<T>& u = act.applied;
    // (f + g1 u) rows 2, 4, 6, 8: -g + c_phi c_theta u1 / m and -(J^-1 C eta') + J^-1 tau.
    // 1/H: from the nominal model's constants (formed in double, so a
    // multiply instead of a SIMD division) or from the estimates.
    Vec4<T> inv_a;
    for (int k = 0; k < 4; ++k)
      inv_a[k] = o.use_estimates ? T(1) / a[k] : T(1.0 / NominalParameters()[k]);
    const Vec4<T> f = {
        MulAdd(y.rotation(2, 2) * u[0], inv_a[0], T(-model_.g)),  // c_phi c_theta = R22
        MulAdd((a[2] - a[3]) * q, r, NegMulAdd(jr * q, omega_r, u[1])) * inv_a[1],
        MulAdd((a[3] - a[1]) * r, p, MulAdd(jr * p, omega_r, u[2])) * inv_a[2],
        MulAdd((a[1] - a[2]) * p, q, u[3]) * inv_a[3],
    };
    for (int j = 0; j < 4; ++j) {
      const double l1 = o.l1[j], l2 = o.l2[j], w2 = o.frequency[j] * o.frequency[j];
      const T k1 = xc[kKappa + 2 * j], k2 = xc[kKappa + 2 * j + 1];
      const T innovation = MulAdd(v[j], l1, f[j]);
      xc_dot[kKappa + 2 * j] = NegMulAdd(innovation, l1, MulAdd(v[j], l2, MulAdd(k1, -l1, k2)));
      xc_dot[kKappa + 2 * j + 1] =
          NegMulAdd(innovation, l2, MulAdd(v[j], -w2 * l1, k1 * -(w2 + l2)));
    }
  }

  VehicleParams model_;
  RoacGains<T> gains_;
  RoacOptions options_;
  RotorModel rotors_;
  Vec4<T> adaptation_gain_{};
};

}  // namespace quadtune
