// The rotor mixer (2.21), its inverse (allocation) and rotor-speed saturation.
//
// Rotor i at hub position r_i = (x_i, y_i, z_i) (body frame) makes thrust
// f_i = b w_i^2 along body z, acting at r_i, and a yaw reaction -s_i d w_i^2:
//
//   u1 = b sum_i w_i^2                        total thrust, N
//   u2 = b sum_i y_i w_i^2                    roll torque, N m  (r_i x f_i e3)
//   u3 = -b sum_i x_i w_i^2                   pitch torque, N m
//   u4 = -d sum_i s_i w_i^2                   yaw torque, N m
//
// With the thesis's '+' layout (rotors 1 and 3 on the body x axis, 2 and 4
// on y) this is
//
//   u1 = b (w1^2 + w2^2 + w3^2 + w4^2)
//   u2 = b L (w4^2 - w2^2)
//   u3 = b L (w3^2 - w1^2)
//   u4 = d (-w1^2 + w2^2 - w3^2 + w4^2)
//
// which the '+' frame evaluates as written, operation for operation as
// before other layouts existed (so every '+' result keeps its bits); any
// other geometry goes through the 4x4 matrix and its inverse, formed once
// here in double. (2.18) prints u2 with the opposite sign; the matrix (2.21)
// is followed.
// Saturation acts on the squared speeds w_i^2 in [w_min^2, w_max^2]: the plant
// receives the clipped value; the commanded one is kept for the cost (SIVCL).
#pragma once

#include <array>

#include "quadtune/core/scalar.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// Thrust and body torques [u1 u2 u3 u4].
template <typename T>
using Wrench = std::array<T, 4>;

// Squared rotor speeds [w1^2 .. w4^2], rad^2/s^2.
template <typename T>
using RotorSquares = std::array<T, 4>;

// What the actuators did with one command.
template <typename T>
struct Actuation {
  Wrench<T> commanded{};           // U the controller asked for
  RotorSquares<T> w2_commanded{};  // allocation of `commanded` (may be outside limits)
  RotorSquares<T> w2_applied{};    // clipped to [w_min^2, w_max^2]
  Wrench<T> applied{};             // mixer of w2_applied: what the plant receives
};

class RotorModel {
 public:
  explicit RotorModel(const VehicleParams& params);

  // A 4x4 matrix, row-major: m[row][column].
  using Matrix = std::array<std::array<double, 4>, 4>;

  template <typename T>
  Wrench<T> Mix(const RotorSquares<T>& w2) const {
    if (plus_) {
      const double b = b_, bl = b_ * l_, d = d_;
      return {b * (w2[0] + w2[1] + w2[2] + w2[3]), bl * (w2[3] - w2[1]), bl * (w2[2] - w2[0]),
              d * (-w2[0] + w2[1] - w2[2] + w2[3])};
    }
    return Product(mixer_, w2);
  }

  // The exact inverse of Mix: the four squared speeds that produce U.
  template <typename T>
  RotorSquares<T> Allocate(const Wrench<T>& u) const {
    if (plus_) {
      const T thrust = u[0] * (0.25 / b_);
      const T roll = u[1] * (0.5 / (b_ * l_));
      const T pitch = u[2] * (0.5 / (b_ * l_));
      const T yaw = u[3] * (0.25 / d_);
      return {thrust - pitch - yaw, thrust - roll + yaw, thrust + pitch - yaw, thrust + roll + yaw};
    }
    return Product(allocation_, u);
  }

  // The mixer M (u = M w^2) and its inverse, as the geometry gives them
  // (the '+' frame evaluates its closed forms, which equal these to
  // round-off).
  const Matrix& mixer() const { return mixer_; }
  const Matrix& allocation() const { return allocation_; }
  // Whether the '+' closed forms are in use.
  bool is_plus() const { return plus_; }

  template <typename T>
  Actuation<T> Apply(const Wrench<T>& commanded) const {
    Actuation<T> a;
    Apply(commanded, &a);
    return a;
  }
  // The same, written into *out (every field).
  template <typename T>
  void Apply(const Wrench<T>& commanded, Actuation<T>* out) const {
    Actuation<T>& a = *out;
    a.commanded = commanded;
    a.w2_commanded = Allocate(commanded);
    for (int i = 0; i < 4; ++i) a.w2_applied[i] = Clamp(a.w2_commanded[i], T(w2_min_), T(w2_max_));
    a.applied = Mix(a.w2_applied);
  }

  double w2_min() const { return w2_min_; }
  double w2_max() const { return w2_max_; }

 private:
  // m v, each row one product and three fused multiply-adds.
  template <typename T>
  static std::array<T, 4> Product(const Matrix& m, const std::array<T, 4>& v) {
    std::array<T, 4> out;
    for (int r = 0; r < 4; ++r) {
      T acc = v[0] * m[r][0];
      for (int c = 1; c < 4; ++c) acc = MulAdd(v[c], m[r][c], acc);
      out[r] = acc;
    }
    return out;
  }

  double b_, l_, d_, w2_min_, w2_max_;
  bool plus_ = false;
  Matrix mixer_{}, allocation_{};
};

}  // namespace quadtune
