// SO(3) value utilities, generic over the scalar type.
//
//   Hat(w)     the skew matrix with Hat(w) v = w x v
//   Vee(S)     inverse of Hat on skew matrices, (S - S^T)/2 read off
//   Exp(w)     Rodrigues: I + sin|w|/|w| Hat(w) + (1 - cos|w|)/|w|^2 Hat(w)^2
//   Log(R)     the rotation vector w with Exp(w) = R and |w| <= pi
//   RotationAngle(R)  |Log(R)|, the angle alone
//
// Exp and Log evaluate their small-angle Taylor branch and (for Log) the
// near-pi branch, then select lane-wise, so they are valid for SIMD batches.
// Euler angles are ZYX (yaw psi, pitch theta, roll phi): R = Rz(psi) Ry(theta) Rx(phi),
// the thesis's convention (1.3).
#pragma once

#include "quadtune/core/linalg.h"

namespace quadtune {

template <typename T>
inline Mat3<T> Hat(const Vec3<T>& w) {
  Mat3<T> s;
  s(0, 1) = -w.z;
  s(0, 2) = w.y;
  s(1, 0) = w.z;
  s(1, 2) = -w.x;
  s(2, 0) = -w.y;
  s(2, 1) = w.x;
  return s;
}

// Reads the vector of the skew part of S: Vee(Hat(w)) = w.
template <typename T>
inline Vec3<T> Vee(const Mat3<T>& s) {
  return {0.5 * (s(2, 1) - s(1, 2)), 0.5 * (s(0, 2) - s(2, 0)), 0.5 * (s(1, 0) - s(0, 1))};
}

template <typename T>
Mat3<T> Exp(const Vec3<T>& w) {
  const T theta2 = SquaredNorm(w);
  // Below 1e-8 rad^2 the series to theta^4 is exact to double precision.
  const auto small = theta2 < T(1e-8);
  const T theta = Sqrt(Select(small, T(1), theta2));
  const T a_series = 1.0 - theta2 * (1.0 / 6.0) + theta2 * theta2 * (1.0 / 120.0);
  const T b_series = 0.5 - theta2 * (1.0 / 24.0) + theta2 * theta2 * (1.0 / 720.0);
  const T a = Select(small, a_series, Sin(theta) / theta);
  const T b = Select(small, b_series, (1.0 - Cos(theta)) / (theta * theta));
  const Mat3<T> k = Hat(w);
  return Mat3<T>::Identity() + a * k + b * (k * k);
}

// The angle of the rotation R in [0, pi], rad: |Log(R)|, without the axis.
// atan2 of the skew part's norm (sin) and the trace's (cos) is well
// conditioned at every angle, where acos((tr R - 1) / 2) loses half the
// digits near 0 and pi (an angle below about 2e-8 rad reads as 0).
template <typename T>
T RotationAngle(const Mat3<T>& r) {
  return Atan2(Norm(Vee(r)), T(0.5) * (r.Trace() - 1.0));
}

template <typename T>
Vec3<T> Log(const Mat3<T>& r) {
  const T cos_theta = Clamp(T(0.5) * (r.Trace() - 1.0), T(-1), T(1));
  const Vec3<T> skew = Vee(r);  // = sin(theta) * axis
  const T sin_theta = Norm(skew);
  // atan2 is well conditioned at every angle, where acos(cos) loses half the
  // digits near 0 and pi.
  const T theta = Atan2(sin_theta, cos_theta);

  // Generic and small-angle: w = theta / sin(theta) * skew.
  const auto small = theta < T(1e-4);
  const T theta2 = theta * theta;
  const T factor_series = 1.0 + theta2 * (1.0 / 6.0) + theta2 * theta2 * (7.0 / 360.0);
  const T factor = Select(small, factor_series, theta / Select(small, T(1), sin_theta));
  const Vec3<T> w_generic = factor * skew;

  // Near pi the skew part vanishes; the symmetric part gives the axis:
  // (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) a a^T. Take the column with
  // the largest diagonal entry and fix its sign from the skew part.
  const T denom = Max(T(1) - cos_theta, T(1e-300));
  Vec3<T> col[3];
  T diag[3];
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const T sym = 0.5 * (r(i, j) + r(j, i)) - (i == j ? cos_theta : T(0));
      col[j][i] = sym / denom;
    }
    diag[j] = col[j][j];
  }
  const auto pick0 = (diag[0] >= diag[1]) && (diag[0] >= diag[2]);
  const auto pick1 = (!pick0) && (diag[1] >= diag[2]);
  Vec3<T> axis;
  for (int i = 0; i < 3; ++i)
    axis[i] = Select(pick0, col[0][i], Select(pick1, col[1][i], col[2][i]));
  const T axis_diag = Select(pick0, diag[0], Select(pick1, diag[1], diag[2]));
  axis = (1.0 / Sqrt(Max(axis_diag, T(1e-300)))) * axis;
  const T sign = Select(Dot(axis, skew) < T(0), T(-1), T(1));
  const Vec3<T> w_pi = (sign * theta) * axis;

  // cos(theta) < -0.99 is theta > 3.0: there the generic branch loses digits
  // as 1/sin(theta) grows, while the symmetric part is well conditioned.
  const auto near_pi = cos_theta < T(-0.99);
  return {Select(near_pi, w_pi.x, w_generic.x), Select(near_pi, w_pi.y, w_generic.y),
          Select(near_pi, w_pi.z, w_generic.z)};
}

// One Newton-Schulz step towards the nearest rotation (polar factor):
// R <- R (3 I - R^T R) / 2. The orthogonality error is squared each step,
// so one step after every integration step keeps ||R^T R - I|| at round-off.
// On row-major storage: out = r (3 I - r^T r) / 2 (out must not alias r).
// r^T r is symmetric, and its (i, j) and (j, i) entries are the same
// products summed in the same order, so the six distinct ones are formed
// once; N = 3/2 I - 1/2 r^T r is fused on the diagonal.
template <typename T>
void ReorthonormalizeRowMajor(const T* r, T* out) {
  T n[9];
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const T s = SumOfProducts(r[i], r[j], r[3 + i], r[3 + j], r[6 + i], r[6 + j]);
      n[3 * i + j] = i == j ? NegMulAdd(s, 0.5, T(1.5)) : -(T(0.5) * s);
      n[3 * j + i] = n[3 * i + j];
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[3 * i + j] =
          SumOfProducts(r[3 * i], n[j], r[3 * i + 1], n[3 + j], r[3 * i + 2], n[6 + j]);
}
template <typename T>
Mat3<T> Reorthonormalize(const Mat3<T>& r) {
  Mat3<T> out;
  ReorthonormalizeRowMajor(r.m.data(), out.m.data());
  return out;
}

// ZYX Euler angles (phi, theta, psi) -> R = Rz(psi) Ry(theta) Rx(phi).
template <typename T>
Mat3<T> RotationFromEuler(const T& phi, const T& theta, const T& psi) {
  const T cf = Cos(phi), sf = Sin(phi), ct = Cos(theta), st = Sin(theta), cp = Cos(psi),
          sp = Sin(psi);
  Mat3<T> r;
  r(0, 0) = cp * ct;
  r(0, 1) = cp * st * sf - sp * cf;
  r(0, 2) = cp * st * cf + sp * sf;
  r(1, 0) = sp * ct;
  r(1, 1) = sp * st * sf + cp * cf;
  r(1, 2) = sp * st * cf - cp * sf;
  r(2, 0) = -st;
  r(2, 1) = ct * sf;
  r(2, 2) = ct * cf;
  return r;
}

// R -> (phi, theta, psi) by (1.15); psi in (-pi, pi]. Unwrapping along a run
// is the simulator's job (it knows the previous value).
template <typename T>
Vec3<T> EulerFromRotation(const Mat3<T>& r) {
  return {Atan2(r(2, 1), r(2, 2)), -Asin(Clamp(r(2, 0), T(-1), T(1))), Atan2(r(1, 0), r(0, 0))};
}

// Euler rates from body rates, (2.8): [phi' theta' psi'] = W(phi, theta) Omega.
template <typename T>
Vec3<T> EulerRatesFromBodyRates(const Vec3<T>& euler, const Vec3<T>& omega) {
  const T sf = Sin(euler.x), cf = Cos(euler.x), ct = Cos(euler.y), tt = Tan(euler.y);
  return {omega.x + sf * tt * omega.y + cf * tt * omega.z, cf * omega.y - sf * omega.z,
          (sf * omega.y + cf * omega.z) / ct};
}

// The same rates read from R itself, without trigonometry: with
// R = Rz(psi) Ry(theta) Rx(phi), R21 = c_theta s_phi, R22 = c_theta c_phi and
// R20 = -s_theta, so W's entries are ratios of R's:
//   phi'   = p + (R21 q + R22 r) s_theta / c_theta^2
//   theta' = (R22 q - R21 r) / c_theta
//   psi'   = (R21 q + R22 r) / c_theta^2,      c_theta^2 = R21^2 + R22^2.
// Equal to EulerRatesFromBodyRates(EulerFromRotation(R), omega) up to rounding.
template <typename T>
Vec3<T> EulerRatesFromRotation(const Mat3<T>& r, const Vec3<T>& omega) {
  // One division: 1/c_theta^2, and 1/c_theta = c_theta / c_theta^2.
  const T a = r(2, 1), b = r(2, 2);
  const T ct2 = MulAdd(a, a, b * b);
  const T inv_ct2 = T(1) / ct2;
  const T inv_ct = Sqrt(ct2) * inv_ct2;
  const T yaw_rate = MulAdd(a, omega.y, b * omega.z) * inv_ct2;
  return {MulAdd(yaw_rate, -r(2, 0), omega.x), MulAdd(b, omega.y, -(a * omega.z)) * inv_ct,
          yaw_rate};
}

// Inverse of the above: Omega = W^-1 eta'.
template <typename T>
Vec3<T> BodyRatesFromEulerRates(const Vec3<T>& euler, const Vec3<T>& eta_dot) {
  const T sf = Sin(euler.x), cf = Cos(euler.x), st = Sin(euler.y), ct = Cos(euler.y);
  return {eta_dot.x - st * eta_dot.z, cf * eta_dot.y + sf * ct * eta_dot.z,
          -sf * eta_dot.y + cf * ct * eta_dot.z};
}

}  // namespace quadtune
