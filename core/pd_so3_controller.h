// A minimal PD controller on SO(3): the attitude law of Lee, Leok and
// McClamroch, "Geometric tracking control of a quadrotor UAV on SE(3)"
// (CDC 2010), eqs. (10)-(11) and (16), without its feed-forward terms, and a
// PD altitude loop for the thrust. It is the worked example of
// docs/extending.md: the smallest controller that satisfies the Controller
// concept (core/concepts.h) and works on R itself, with no Euler angles in
// its law.
//
//   e_R     = 1/2 vee(R_d^T R - R^T R_d)                            (Lee 10)
//   e_Omega = Omega - R^T R_d Omega_d                                (Lee 11)
//   tau     = -K_R e_R - K_Omega e_Omega + Omega x J Omega          (Lee 16)
//   u1      = m (g + z_d'' + kp_z (z_d - z) + kd_z (z_d' - z')) / max(R22, 0.2)
//
// with K_R = k_R J and K_Omega = k_Omega J (J the model's inertia), so that
// for small errors each axis is the second-order loop e'' + k_Omega e' +
// k_R e = 0: natural frequency sqrt(k_R), damping k_Omega / (2 sqrt(k_R)),
// the same reading as the baseline's kp and kd (core/baseline_controller.h).
// R_d = Rz(psi_d) Ry(theta_d) Rx(phi_d) comes from the phi, theta, psi
// references and Omega_d = W^-1 eta_d' (2.8) from their rates. Lee's terms in
// Omega_d' and Hat(Omega) R^T R_d Omega_d are left out: for a set-point
// (Omega_d = 0) the law is exactly (16), and it is exponentially stable for
// any k_R, k_Omega > 0 while the attitude error stays below 90 degrees
// (Lee, Proposition 1, with K_R, K_Omega positive definite).
//
// Stateless (kStateSize = 0). Its outputs are the baseline's (z, phi, theta,
// psi), so the two are comparable on one cost.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "quadtune/core/check.h"
#include "quadtune/core/controller.h"
#include "quadtune/core/linalg.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/scalar.h"
#include "quadtune/core/so3.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// The gains, of type T so that a batch of lanes can carry different ones.
template <typename T = double>
struct PdSo3Gains {
  T k_R = T(16.0);     // 1/s^2: attitude natural frequency 4 rad/s
  T k_Omega = T(7.2);  // 1/s:   damping 0.9
  T kp_z = T(4.0);     // 1/s^2: altitude natural frequency 2 rad/s
  T kd_z = T(3.6);     // 1/s:   damping 0.9

  // Throws std::invalid_argument("Invalid PdSo3Gains::k_R = ...: must be > 0").
  void Validate() const {
    static_assert(std::is_same_v<T, double>, "Validate the double gains a batch is built from");
    CheckPositive("PdSo3Gains", "k_R", k_R);
    CheckPositive("PdSo3Gains", "k_Omega", k_Omega);
    CheckPositive("PdSo3Gains", "kp_z", kp_z);
    CheckPositive("PdSo3Gains", "kd_z", kd_z);
  }
};

// e_R and e_Omega of (10)-(11) for the measured R, Omega and the desired
// R_d, Omega_d (shared by every lane: the references are).
template <typename T>
struct So3Error {
  Vec3<T> e_R;
  Vec3<T> e_Omega;
};

template <typename T>
So3Error<T> EvaluateSo3Error(const Mat3<T>& r, const Vec3<T>& omega, const Mat3<double>& r_d,
                             const Vec3<double>& omega_d) {
  Mat3<T> rd;
  for (int k = 0; k < 9; ++k) rd.m[k] = T(r_d.m[k]);
  const Mat3<T> rt_rd = r.Transpose() * rd;  // R^T R_d
  So3Error<T> e;
  e.e_R = T(0.5) * Vee(rt_rd.Transpose() - rt_rd);  // (R_d^T R)^T = R^T R_d
  e.e_Omega = omega - rt_rd * Vec3<T>{T(omega_d.x), T(omega_d.y), T(omega_d.z)};
  return e;
}

template <typename T>
class PdSo3Controller {
 public:
  using Scalar = T;
  static constexpr int kStateSize = 0;
  static constexpr int kNumOutputs = 4;
  static constexpr bool kUsesRotorSpeeds = false;
  struct Evaluation {
    Wrench<T> command{};
    So3Error<T> error{};  // for the trajectory columns
  };

  // `model` is the controller's nominal vehicle (m, g, J). Throws
  // std::invalid_argument for invalid parameters or gains.
  PdSo3Controller(const VehicleParams& model, const PdSo3Gains<T>& gains)
      : model_(model), gains_(gains) {
    model_.Validate();
    // A batch is built from gains validated one by one.
    if constexpr (std::is_same_v<T, double>) gains_.Validate();
  }

  const PdSo3Gains<T>& gains() const { return gains_; }

  void SetInitialState(T*) const {}

  Evaluation Evaluate(double, const Measurement<T>& y, const ReferenceSample& r, const T*) const {
    Evaluation ev;
    const SignalSample& z = r.channel[0];
    const T az = MulAdd(z.rate - y.velocity.z, gains_.kd_z,
                        MulAdd(z.value - y.position.z, gains_.kp_z, T(z.acceleration)));
    ev.command[0] = model_.mass * (model_.g + az) / Max(y.rotation(2, 2), T(0.2));

    const Vec3<double> euler_d{r.channel[1].value, r.channel[2].value, r.channel[3].value};
    const Vec3<double> rates_d{r.channel[1].rate, r.channel[2].rate, r.channel[3].rate};
    const Mat3<double> r_d = RotationFromEuler(euler_d.x, euler_d.y, euler_d.z);
    ev.error =
        EvaluateSo3Error(y.rotation, y.body_rates, r_d, BodyRatesFromEulerRates(euler_d, rates_d));
    const Vec3<T>& omega = y.body_rates;
    const Vec3<T> inertia{T(model_.Ixx), T(model_.Iyy), T(model_.Izz)};
    const Vec3<T> gyro = Cross(omega, CwiseProduct(inertia, omega));  // Omega x J Omega
    for (int k = 0; k < 3; ++k) {
      const T pd =
          NegMulAdd(T(gains_.k_Omega), ev.error.e_Omega[k], (-gains_.k_R) * ev.error.e_R[k]);
      ev.command[k + 1] = MulAdd(inertia[k], pd, gyro[k]);  // (16) with K = k J
    }
    return ev;
  }

  void Derivative(double, const Measurement<T>&, const ReferenceSample&, const T*,
                  const Evaluation&, const Actuation<T>&, T*) const {}

  std::array<T, 4> Outputs(const Measurement<T>& y) const { return AltitudeAttitudeOutputs(y); }
  std::array<double, 4> OutputReferences(const ReferenceSample& r) const {
    return AltitudeAttitudeReferences(r);
  }
  std::vector<std::string> OutputNames() const { return AltitudeAttitudeOutputNames(); }

  std::vector<std::string> ColumnNames() const {
    return {"eR1", "eR2", "eR3", "eOmega1", "eOmega2", "eOmega3"};
  }
  void Columns(const Measurement<T>&, const ReferenceSample&, const T*, const Evaluation& ev,
               std::vector<double>* out) const {
    for (int i = 0; i < 3; ++i) out->push_back(ev.error.e_R[i]);
    for (int i = 0; i < 3; ++i) out->push_back(ev.error.e_Omega[i]);
  }

 private:
  VehicleParams model_;
  PdSo3Gains<T> gains_;
};

}  // namespace quadtune
