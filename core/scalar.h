// Lane-generic scalar helpers.
//
// Physics in core/ is written once over a scalar type T. With T = double it
// runs one simulation; with T a SIMD batch (core/simd.h) it runs one
// simulation per lane. Code that depends on a *value* therefore never
// branches on it: it computes both sides and picks with Select(mask, a, b).
//
// Every primitive here is a template that forwards to LaneOps<T>, the
// per-type backend (LaneOps<double> below; core/simd.h specialises it for
// xsimd batches). The transcendental functions (Sin, Cos, Tan, Atan2, Asin,
// Acos, Exp, Log) are quadtune's own kernels (core/math_kernels.h), built
// only from +, -, *, /, sqrt, rounding and exact exponent manipulation, so
// that a double and every lane of a batch round identically: the scalar
// path and the batched path agree bit for bit. The build uses
// -ffp-contract=off, so the compiler fuses no multiply-add behind the code's
// back; the code fuses them itself, where it says so, with MulAdd: one
// correctly rounded a * b + c (std::fma for double, the FMA instruction or a
// lane-by-lane std::fma for a batch), the same bits in every path.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

namespace quadtune {

// The per-type backend. Each specialisation provides, for its scalar T and
// mask type M: Select(M, T, T), Abs, SignBit, Sqrt, Round (to nearest, ties to
// even), IsFinite, Any(M), All(M), Frexp (mantissa in [0.5, 1) and the
// exponent as a T, for positive normal numbers), Pow2 (2^k for integral k
// in [-1022, 1023]), Fma (a * b + c rounded once), Get(T, lane),
// GetMask(M, lane) and kWidth.
template <typename T>
struct LaneOps;

template <>
struct LaneOps<double> {
  static constexpr int kWidth = 1;
  static double Select(bool mask, double a, double b) { return mask ? a : b; }
  static double Abs(double x) { return std::fabs(x); }
  static bool SignBit(double x) { return std::signbit(x); }
  static double Sqrt(double x) { return std::sqrt(x); }
  // One instruction where the target has FMA (-march=native here); a
  // portable build calls libm's fma, as exact and slower.
  static double Fma(double a, double b, double c) { return std::fma(a, b, c); }
  static double Round(double x) { return std::nearbyint(x); }
  static bool IsFinite(double x) { return std::isfinite(x); }
  static bool Any(bool m) { return m; }
  static bool All(bool m) { return m; }
  static double Frexp(double x, double* exponent) {
    int e = 0;
    const double m = std::frexp(x, &e);
    *exponent = e;
    return m;
  }
  static double Pow2(double k) { return std::ldexp(1.0, static_cast<int>(k)); }
  static double Get(double x, int) { return x; }
  static bool GetMask(bool m, int) { return m; }
};

// The mask type that comparisons of T produce (bool for double).
template <typename T>
struct MaskOf {
  using type = decltype(std::declval<T>() < std::declval<T>());
};
template <typename T>
using Mask = typename MaskOf<T>::type;

// The number of lanes of T (1 for double).
template <typename T>
inline constexpr int kLaneWidth = LaneOps<T>::kWidth;

template <typename T>
inline T Select(const Mask<T>& mask, const T& if_true, const T& if_false) {
  return LaneOps<T>::Select(mask, if_true, if_false);
}
inline bool AnyTrue(bool mask) { return mask; }
inline bool AllTrue(bool mask) { return mask; }
template <typename M>
inline bool AnyTrue(const M& mask) {
  return LaneOps<typename M::batch_type>::Any(mask);
}
template <typename M>
inline bool AllTrue(const M& mask) {
  return LaneOps<typename M::batch_type>::All(mask);
}

template <typename T>
inline T Abs(const T& x) {
  return LaneOps<T>::Abs(x);
}
template <typename T>
inline T Sqrt(const T& x) {
  return LaneOps<T>::Sqrt(x);
}
// a * b + c with a single rounding (a fused multiply-add). b and c convert
// to a's type, so a constant may stand there (a * 0.5 + c: MulAdd(a, 0.5, c)).
template <typename T>
inline T MulAdd(const T& a, const std::type_identity_t<T>& b, const std::type_identity_t<T>& c) {
  return LaneOps<T>::Fma(a, b, c);
}
// c - a * b with a single rounding.
template <typename T>
inline T NegMulAdd(const T& a, const std::type_identity_t<T>& b, const std::type_identity_t<T>& c) {
  return LaneOps<T>::Fma(-a, b, c);
}
// a0 b0 + a1 b1 + a2 b2 as fma(a2, b2, fma(a1, b1, a0 b0)): three
// roundings where the unfused sum had five.
template <typename T>
inline T SumOfProducts(const T& a0, const std::type_identity_t<T>& b0, const T& a1,
                       const std::type_identity_t<T>& b1, const T& a2,
                       const std::type_identity_t<T>& b2) {
  return MulAdd(a2, b2, MulAdd(a1, b1, a0 * b0));
}

template <typename T>
inline T Round(const T& x) {
  return LaneOps<T>::Round(x);
}
template <typename T>
inline Mask<T> IsFinite(const T& x) {
  return LaneOps<T>::IsFinite(x);
}
// As `a < b ? a : b` (so Min(NaN, b) = b and Min(a, NaN) = NaN).
template <typename T>
inline T Min(const T& a, const T& b) {
  return Select(a < b, a, b);
}
template <typename T>
inline T Max(const T& a, const T& b) {
  return Select(a > b, a, b);
}
// std::fmax's rule: a NaN argument loses to a number.
template <typename T>
inline T FMax(const T& a, const T& b) {
  return Select((b > a) || (a != a), b, a);
}
// True where x's sign bit is set: negative numbers, -0 and negative NaNs
// (a bit test: no arithmetic, in particular no division).
template <typename T>
inline Mask<T> SignBit(const T& x) {
  return LaneOps<T>::SignBit(x);
}
// |magnitude| with the sign of `sign`.
template <typename T>
inline T CopySign(const T& magnitude, const T& sign) {
  const T a = Abs(magnitude);
  return Select(SignBit(sign), -a, a);
}

// Lane i of x (x itself for double).
template <typename T>
inline double LaneValue(const T& x, int lane) {
  return LaneOps<T>::Get(x, lane);
}
template <typename T>
inline bool LaneMask(const Mask<T>& m, int lane) {
  return LaneOps<T>::GetMask(m, lane);
}

// A batch whose lane i is values[i] (double: values[0]).
template <typename T>
inline T PackLanes(const double* values) {
  if constexpr (std::is_same_v<T, double>) {
    return values[0];
  } else {
    return T::load_unaligned(values);
  }
}

// Clamps x into [lo, hi] without a branch on the value.
template <typename T>
inline T Clamp(const T& x, const T& lo, const T& hi) {
  return Min(Max(x, lo), hi);
}

// The distance from x to the interval [lo, hi]: 0 inside, positive outside.
template <typename T>
inline T DistanceToInterval(const T& x, const T& lo, const T& hi) {
  return Max(T(0), lo - x) + Max(T(0), x - hi);
}

// Wraps an angle difference into [-pi, pi] (branch-free).
template <typename T>
inline T WrapToPi(const T& a) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return a - kTwoPi * Round(a * (1.0 / kTwoPi));
}

}  // namespace quadtune

#include "quadtune/core/math_kernels.h"  // Sin, Cos, Tan, Atan2, Asin, Acos, Exp, Log
