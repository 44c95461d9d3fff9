// The baseline controller: PD on altitude and on the three Euler angles with
// gravity and reference feed-forward. It has no state and no adaptation; it
// is what the adaptive controllers are compared against, and what the engine
// was first tested with.
//
//   v1 = m (g + z_d'' + kp_z (z_d - z) + kd_z (z_d' - z'))
//   u1 = v1 / max(cos(phi) cos(theta), 0.2)         (tilt guard)
//   tau_k = I_k (eta_d_k'' + kp_k (eta_d_k - eta_k) + kd_k (eta_d_k' - eta_k'))
//
// with eta' the Euler rates and the yaw error wrapped into [-pi, pi]. Each
// channel is a second-order loop with natural frequency sqrt(kp) and damping
// kd / (2 sqrt(kp)) on the design model.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "quadtune/core/check.h"
#include "quadtune/core/controller.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// The gains, of type T so that a batch of lanes can carry different ones.
template <typename T = double>
struct BasicBaselineGains {
  T kp_z = T(4.0);  // 1/s^2: altitude natural frequency 2 rad/s
  T kd_z = T(3.6);  // 1/s:   damping 0.9
  std::array<T, 3> kp_attitude = {T(16.0), T(16.0), T(16.0)};  // 4 rad/s
  std::array<T, 3> kd_attitude = {T(7.2), T(7.2), T(7.2)};     // damping 0.9

  // Throws CheckError("Invalid BaselineGains::kp_z = ...: must be > 0").
  void Validate() const {
    static_assert(std::is_same_v<T, double>, "Validate the double gains a batch is built from");
    CheckGt("BaselineGains", "kp_z", kp_z, 0.0);
    CheckGt("BaselineGains", "kd_z", kd_z, 0.0);
    for (int i = 0; i < 3; ++i) {
      CheckGt("BaselineGains", Indexed("kp_attitude", i), kp_attitude[i], 0.0);
      CheckGt("BaselineGains", Indexed("kd_attitude", i), kd_attitude[i], 0.0);
    }
  }
};
using BaselineGains = BasicBaselineGains<double>;

template <typename T>
class BaselineController {
 public:
  using Scalar = T;
  static constexpr int kStateSize = 0;
  static constexpr int kNumOutputs = 4;
  static constexpr bool kUsesRotorSpeeds = false;
  struct Evaluation {
    Wrench<T> command{};
  };

  // `model` is the controller's nominal model of the vehicle.
  BaselineController(const VehicleParams& model, const BasicBaselineGains<T>& gains)
      : model_(model), gains_(gains) {
    if constexpr (std::is_same_v<T, double>) gains_.Validate();
  }

  void SetInitialState(T*) const {}

  Evaluation Evaluate(double, const Measurement<T>& y, const ReferenceSample& r, const T*) const {
    Evaluation ev;
    const SignalSample& z = r.channel[0];
    const T az = z.acceleration + gains_.kp_z * (z.value - y.position.z) +
                 gains_.kd_z * (z.rate - y.velocity.z);
    const T tilt = Max(y.rotation(2, 2), T(0.2));  // c_phi c_theta = R22
    ev.command[0] = model_.mass * (model_.g + az) / tilt;
    const double inertia[3] = {model_.Ixx, model_.Iyy, model_.Izz};
    for (int k = 0; k < 3; ++k) {
      const SignalSample& ref = r.channel[k + 1];
      T error = T(ref.value) - y.euler[k];
      if (k == 2) error = WrapToPi(error);
      const T a = ref.acceleration + gains_.kp_attitude[k] * error +
                  gains_.kd_attitude[k] * (ref.rate - y.euler_rates[k]);
      ev.command[k + 1] = inertia[k] * a;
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
  std::vector<std::string> ColumnNames() const { return {}; }
  void Columns(const Measurement<T>&, const ReferenceSample&, const T*, const Evaluation&,
               std::vector<double>*) const {}

 private:
  VehicleParams model_;
  BasicBaselineGains<T> gains_;
};

}  // namespace quadtune
