// GAC: the geometric adaptive attitude controller on SO(3) with cone
// constraints (docs/model.md section 8; thesis 3.94-3.95; Kulumani & Lee).
//
//   u          = -k_R e_R - k_Omega e_Omega + Omega x J Omega - W Delta_bar   (3.94)
//   Delta_bar' = k_Delta W^T (e_Omega + c e_R)                                 (3.95)
//
// with e_R the gradient of the barrier-shaped error Psi = A B
// (core/gac_attitude_error.h), e_Omega = Omega (regulation: Omega_d = 0,
// R_d constant), J the controller's nominal inertia and W the constant
// matrix through which the controller models the disturbance (identity by
// default: Delta is then a body torque in N m). k_Delta = 0 switches the
// adaptation off (Delta_bar stays at its initial value).
//
// The controller's state is Delta_bar (3 values). Its regulated output is
// `attitude_error`, the rotation angle of R_d^T R (rad), regulated to 0.
//
// Inside the full quadrotor plant the controller also makes the thrust
// command[0] from an altitude loop (PD on z with gravity compensation and an
// optional integral term, divided by a guarded cos of the tilt):
//   u1  = m (g + z_d'' + kp_z (z_d - z) + kd_z (z_d' - z') + xi) / max(R_33, tilt_guard)
//   xi' = ki_z (z_d - z),  |xi| <= integral_limit (m/s^2; clamped after each step)
// m is the controller's model mass (the nominal vehicle.mass), not the
// plant's: on a plant of mass f m the PD alone settles at
// z_d - (f - 1) g / kp_z (docs/gac.md). The integral state xi exists only in
// the kAltitudeIntegral form of the controller (chosen where ki_z > 0), so
// that with ki_z = 0 the joint state, and every result, is what it was
// without it. With kRegulatesAltitude, z is a second regulated output (in the
// cost's settling term and the settling metrics) after attitude_error.
// On the attitude-only rigid body the thrust is not made (command[0] = 0).
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "quadtune/core/check.h"
#include "quadtune/core/controller.h"
#include "quadtune/core/gac_attitude_error.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// The gains that tuning may change (type T: one value per SIMD lane).
template <typename T>
struct GacGains {
  T k_R = T(0.4);        // attitude error gain, N m per unit e_R (thesis 4.3)
  T k_Omega = T(0.296);  // angular velocity gain, N m s/rad
  T c = T(1.0);          // weight of e_R in the adaptation (and in V (3.96)); bounded by c_max
  T k_Delta = T(0.5);    // adaptation gain; 0 = no adaptation
  // The altitude loop's gains (used inside the full plant only), lane by
  // lane like the attitude gains so that tuning may change them.
  T kp_z = T(4.0);  // 1/s^2: natural frequency 2 rad/s (as the baseline)
  T kd_z = T(3.6);  // 1/s: damping 0.9
  T ki_z = T(0.0);  // 1/s^3: integral action on z_d - z; 0 = none (no integral state)

  void Validate() const {
    auto check = [](const std::string& name, const T& v, bool allow_zero) {
      const bool ok = allow_zero ? AllTrue(v >= T(0)) : AllTrue(v > T(0));
      if (!ok)
        CheckFail("GacGains", name, CheckValueText(v), allow_zero ? "must be >= 0" : "must be > 0");
    };
    check("k_R", k_R, false);
    check("k_Omega", k_Omega, false);
    check("c", c, false);
    check("k_Delta", k_Delta, true);
    if constexpr (std::is_same_v<T, double>) {
      CheckGt("GacGains", "kp_z", kp_z, 0.0);
      CheckLe("GacGains", "kp_z", kp_z, 1e300);
      CheckGt("GacGains", "kd_z", kd_z, 0.0);
      CheckLe("GacGains", "kd_z", kd_z, 1e300);
      CheckGe("GacGains", "ki_z", ki_z, 0.0);
      CheckLe("GacGains", "ki_z", ki_z, 1e300);
    }
  }
};

// The altitude loop's settings that are not tuned (its gains are GacGains').
struct GacAltitudeLoop {
  double tilt_guard = 0.2;  // smallest R_33 the thrust is divided by (tilt up to ~78 deg)
  // Anti-windup: the integral state xi is an acceleration (m/s^2, the same
  // units as kp_z (z_d - z)), clamped to [-integral_limit, integral_limit]
  // after every step and where the thrust reads it. 5 m/s^2, about g / 2,
  // holds a plant up to about 1.5 times the model's mass
  // (xi = (f - 1) g at rest); infinity: no clamp.
  double integral_limit = 5.0;
  // z as GAC's second regulated output (cost, settling metrics); false:
  // attitude_error alone, as the controller's papers regulate.
  bool regulate_z = false;

  void Validate() const {
    CheckIn("GacAltitudeLoop", "tilt_guard", tilt_guard, 0.0, 1.0, Ends::kOpenClosed);
    CheckGt("GacAltitudeLoop", "integral_limit", integral_limit, 0.0);
  }
};

// Configuration of the controller that is not tuned.
struct GacSettings {
  GacGeometry geometry;                       // G, alpha, r, cones, R_d
  Mat3<double> W = Mat3<double>::Identity();  // disturbance model W (constant, 3 x 3)
  Vec3<double> initial_estimate{};            // Delta_bar(0)
  bool thrust_from_altitude_loop = false;     // true inside the full plant
  GacAltitudeLoop altitude;

  void Validate() const {
    geometry.Validate();
    altitude.Validate();
    for (int k = 0; k < 9; ++k) CheckFinite("GacSettings", Indexed("W", k), W.m[k]);
  }
};

// kAltitudeIntegral: the altitude loop's integral state xi (index 3) is
// part of the controller's state; without it ki_z is not read.
// kRegulatesAltitude: z is output 1 (after attitude_error).
template <typename T, bool kAltitudeIntegral = false, bool kRegulatesAltitude = false>
class GacController {
 public:
  using Scalar = T;
  static constexpr int kIntegralIndex = 3;
  static constexpr int kStateSize = kAltitudeIntegral ? 4 : 3;  // Delta_bar [, xi]
  static constexpr int kNumOutputs = kRegulatesAltitude ? 2 : 1;
  static constexpr bool kUsesRotorSpeeds = false;
  static constexpr bool kReadsEulerAngles = false;  // R and Omega only
  struct Evaluation {
    Wrench<T> command{};
    Vec3<T> e_R{};  // cached for the adaptation law
  };

  // `model` is the controller's nominal vehicle (J, m, g). Throws
  // std::invalid_argument for invalid gains or settings.
  GacController(const VehicleParams& model, const GacGains<T>& gains, const GacSettings& settings)
      : model_(model), gains_(gains), settings_(settings) {
    model_.Validate();
    // A batch is built from gains validated one by one (GacSpec::Validate).
    if constexpr (std::is_same_v<T, double>) gains_.Validate();
    settings_.Validate();
  }

  const GacGains<T>& gains() const { return gains_; }
  const GacSettings& settings() const { return settings_; }

  void SetInitialState(T* xc) const {
    for (int i = 0; i < 3; ++i) xc[i] = T(settings_.initial_estimate[i]);
    if constexpr (kAltitudeIntegral) xc[kIntegralIndex] = T(0);
  }

  Evaluation Evaluate(double t, const Measurement<T>& y, const ReferenceSample& r,
                      const T* xc) const {
    Evaluation ev;
    Evaluate(t, y, r, xc, &ev);
    return ev;
  }
  // The same, written into *out (every field): an 8-lane Evaluation is
  // 448 bytes, not to be zero-filled and copied at every stage.
  void Evaluate(double, const Measurement<T>& y, const ReferenceSample& r, const T* xc,
                Evaluation* out) const {
    Evaluation& ev = *out;
    ev.e_R = GacAttitudeGradient(settings_.geometry, cone_cosines_, y.rotation);
    const Vec3<T>& omega = y.body_rates;  // e_Omega = Omega (Omega_d = 0)
    const Vec3<T> j_omega = CwiseProduct(Inertia(), omega);
    const Vec3<T> delta_bar{xc[0], xc[1], xc[2]};
    // (3.94) u = -k_R e_R - k_Omega Omega + Omega x J Omega - W Delta_bar.
    const Vec3<T> gyro = Cross(omega, j_omega) - WTimes(delta_bar);
    for (int i = 0; i < 3; ++i)
      ev.command[i + 1] =
          NegMulAdd(gains_.k_Omega, omega[i], NegMulAdd(gains_.k_R, ev.e_R[i], gyro[i]));
    ev.command[0] = T(0);
    if (settings_.thrust_from_altitude_loop) {
      const SignalSample& z = r.channel[0];
      const GacAltitudeLoop& a = settings_.altitude;
      T az = MulAdd(z.rate - y.velocity.z, gains_.kd_z,
                    MulAdd(z.value - y.position.z, gains_.kp_z, T(z.acceleration)));
      if constexpr (kAltitudeIntegral) az = az + ClampIntegral(xc[kIntegralIndex]);
      ev.command[0] = model_.mass * (model_.g + az) / Max(y.rotation(2, 2), T(a.tilt_guard));
    }
  }

  void Derivative(double, const Measurement<T>& y, const ReferenceSample& r, const T*,
                  const Evaluation& ev, const Actuation<T>&, T* xc_dot) const {
    // xi' = ki_z (z_d - z); nothing to integrate without the altitude loop.
    if constexpr (kAltitudeIntegral)
      xc_dot[kIntegralIndex] = settings_.thrust_from_altitude_loop
                                   ? gains_.ki_z * (r.channel[0].value - y.position.z)
                                   : T(0);
    // (3.95) Delta_bar' = k_Delta W^T (e_Omega + c e_R).
    const Vec3<T> s{MulAdd(gains_.c, ev.e_R.x, y.body_rates.x),
                    MulAdd(gains_.c, ev.e_R.y, y.body_rates.y),
                    MulAdd(gains_.c, ev.e_R.z, y.body_rates.z)};
    const Mat3<double>& w = settings_.W;
    for (int j = 0; j < 3; ++j)
      xc_dot[j] = gains_.k_Delta * SumOfProducts(s.x, w(0, j), s.y, w(1, j), s.z, w(2, j));
  }

  // Anti-windup: xi back into [-integral_limit, integral_limit] after each
  // step (a NaN stays NaN, for the simulator's divergence check).
  void Project(T* xc) const requires kAltitudeIntegral {
    xc[kIntegralIndex] = ClampIntegral(xc[kIntegralIndex]);
  }

  std::array<T, kNumOutputs> Outputs(const Measurement<T>& y) const {
    if constexpr (kRegulatesAltitude)
      return {GacAttitudeAngle(settings_.geometry, y.rotation), y.position.z};
    else
      return {GacAttitudeAngle(settings_.geometry, y.rotation)};
  }
  std::array<double, kNumOutputs> OutputReferences(const ReferenceSample& r) const {
    if constexpr (kRegulatesAltitude)
      return {0.0, r.channel[0].value};
    else
      return {0.0};
  }
  std::vector<std::string> OutputNames() const {
    if constexpr (kRegulatesAltitude)
      return {"attitude_error", "z"};
    else
      return {"attitude_error"};
  }

  std::vector<std::string> ColumnNames() const {
    std::vector<std::string> c = {"Psi",     "A",          "B",          "eR1",
                                  "eR2",     "eR3",        "eOmega1",    "eOmega2",
                                  "eOmega3", "Delta_bar1", "Delta_bar2", "Delta_bar3"};
    for (int i = 0; i < settings_.geometry.num_cones; ++i)
      c.push_back("constraint_angle_deg_" + std::to_string(i + 1));
    for (const char* s : {"sensor_x", "sensor_y", "sensor_z"}) c.push_back(s);
    if constexpr (kAltitudeIntegral) c.push_back("altitude_integral");  // xi, m/s^2
    return c;
  }
  void Columns(const Measurement<T>& y, const ReferenceSample&, const T* xc, const Evaluation&,
               std::vector<double>* out) const {
    const GacAttitudeError<T> err =
        EvaluateGacAttitudeError(settings_.geometry, cone_cosines_, y.rotation);
    out->push_back(err.Psi);
    out->push_back(err.A);
    out->push_back(err.B);
    for (int i = 0; i < 3; ++i) out->push_back(err.e_R[i]);
    for (int i = 0; i < 3; ++i) out->push_back(y.body_rates[i]);
    for (int i = 0; i < 3; ++i) out->push_back(xc[i]);
    for (int i = 0; i < settings_.geometry.num_cones; ++i)
      out->push_back(std::acos(Clamp(err.cos_to_cone[i], -1.0, 1.0)) * 180.0 / M_PI);
    const Vec3<T> sensor =
        y.rotation * Vec3<T>{settings_.geometry.sensor.x, settings_.geometry.sensor.y,
                             settings_.geometry.sensor.z};
    for (int i = 0; i < 3; ++i) out->push_back(sensor[i]);
    if constexpr (kAltitudeIntegral) out->push_back(xc[kIntegralIndex]);
  }

 private:
  T ClampIntegral(const T& xi) const {
    const double l = settings_.altitude.integral_limit;
    return Select(xi > T(l), T(l), Select(xi < T(-l), T(-l), xi));
  }
  Vec3<T> Inertia() const { return {T(model_.Ixx), T(model_.Iyy), T(model_.Izz)}; }
  Vec3<T> WTimes(const Vec3<T>& v) const {
    const Mat3<double>& w = settings_.W;
    return {SumOfProducts(v.x, w(0, 0), v.y, w(0, 1), v.z, w(0, 2)),
            SumOfProducts(v.x, w(1, 0), v.y, w(1, 1), v.z, w(1, 2)),
            SumOfProducts(v.x, w(2, 0), v.y, w(2, 1), v.z, w(2, 2))};
  }

  VehicleParams model_;
  GacGains<T> gains_;
  GacSettings settings_;
  std::array<double, kMaxGacCones> cone_cosines_ = GacConeCosines(settings_.geometry);
};

}  // namespace quadtune
