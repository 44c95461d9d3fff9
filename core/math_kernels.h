// quadtune's own elementary functions, written once over the scalar type T
// (double or a SIMD batch), so that the scalar path and every SIMD lane give
// bit-identical results. glibc's sin/cos/atan2 and xsimd's differ from each
// other by up to 1 ulp, and a PSO amplifies the smallest difference; here
// both paths run the very same operations in the same order. Multiply-adds
// are fused explicitly (MulAdd, core/scalar.h: one rounding, in every path).
//
// The algorithms and coefficients are Cephes' (S. L. Moshier; Log is
// fdlibm's, as in xsimd), restructured without branches: every case is
// computed and the lane-wise result picked with Select. Accuracy is about
// 1 ulp (2 for Tan and Atan2) on the ranges the physics uses
// (tests/core/math_kernels_test.cc measures it against glibc):
//   Sin, Cos, Tan  Cody-Waite reduction by pi/2 in three parts: accurate
//                  for |x| < 2^20 pi/2 (about 1.6e6), degrading beyond.
//   Atan2          every quadrant, signed zeros, infinities as C99.
//   Asin, Acos     NaN outside [-1, 1].
//   Exp            0 below -708.39 (no subnormal results), inf above 709.78.
//   Log            -inf at 0, NaN below, subnormal inputs exact.
#pragma once

#include "quadtune/core/scalar.h"  // LaneOps, SignBit, CopySign (this header is included at its end)

namespace quadtune {

namespace kernels {

template <typename T>
using Ops = LaneOps<T>;

// Horner evaluation c[0] x^n + ... + c[n], as Cephes' polevl.
template <typename T, int N>
inline T Polynomial(const T& x, const double (&c)[N]) {
  T y = T(c[0]);
  for (int i = 1; i < N; ++i) y = MulAdd(y, x, c[i]);
  return y;
}
// x^N + c[0] x^(N-1) + ... + c[N-1], as Cephes' p1evl.
template <typename T, int N>
inline T MonicPolynomial(const T& x, const double (&c)[N]) {
  T y = x + c[0];
  for (int i = 1; i < N; ++i) y = MulAdd(y, x, c[i]);
  return y;
}

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kPiOver2 = 1.57079632679489661923;
inline constexpr double kPiOver4 = 7.85398163397448309616E-1;
inline constexpr double kMoreBits = 6.123233995736765886130E-17;  // pi/2 - kPiOver2

// sin and cos of r in [-pi/4, pi/4] (Cephes sin.c).
template <typename T>
inline T SinPoly(const T& r) {
  static constexpr double kS[] = {1.58962301576546568060E-10, -2.50507477628578072866E-8,
                                  2.75573136213857245213E-6,  -1.98412698295895385996E-4,
                                  8.33333333332211858878E-3,  -1.66666666666666307295E-1};
  const T z = r * r;
  return MulAdd(r, z * Polynomial(z, kS), r);
}
template <typename T>
inline T CosPoly(const T& r) {
  static constexpr double kC[] = {-1.13585365213876817300E-11, 2.08757008419747316778E-9,
                                  -2.75573141792967388112E-7,  2.48015872888517045348E-5,
                                  -1.38888888888730564116E-3,  4.16666666666665929218E-2};
  const T z = r * r;
  return MulAdd(z * z, Polynomial(z, kC), NegMulAdd(z, 0.5, T(1)));
}

// x = q pi/2 + r with q integral and |r| <= pi/4; n = q mod 4 in {0,1,2,3}.
// pi/2 is split into three 33-bit parts (fdlibm's pio2_1, pio2_2, pio2_3),
// so q * part is exact for |q| < 2^20.
template <typename T>
inline T ReduceQuarterTurns(const T& x, T* n) {
  const T q = Ops<T>::Round(x * 6.36619772367581382433e-01);
  T r = NegMulAdd(q, 1.57079632673412561417e+00, x);
  r = NegMulAdd(q, 6.07710050630396597660e-11, r);
  r = NegMulAdd(q, 2.02226624871116645580e-21, r);
  *n = q - 4.0 * Ops<T>::Round(q * 0.25 - 0.375);
  return r;
}

template <typename T>
T Sin(const T& x) {
  T n;
  const T r = ReduceQuarterTurns(x, &n);
  const T s = SinPoly(r), c = CosPoly(r);
  const T v = Ops<T>::Select((n == T(1)) || (n == T(3)), c, s);
  return Ops<T>::Select(n >= T(2), -v, v);
}

template <typename T>
T Cos(const T& x) {
  T n;
  const T r = ReduceQuarterTurns(x, &n);
  const T s = SinPoly(r), c = CosPoly(r);
  const T v = Ops<T>::Select((n == T(1)) || (n == T(3)), s, c);
  return Ops<T>::Select((n == T(1)) || (n == T(2)), -v, v);
}

template <typename T>
T Tan(const T& x) {
  T n;
  const T r = ReduceQuarterTurns(x, &n);
  const T s = SinPoly(r), c = CosPoly(r);
  const auto odd = (n == T(1)) || (n == T(3));
  return Ops<T>::Select(odd, -c / s, s / c);
}

// atan(num / den) for 0 <= num <= den (Cephes atan.c without its
// t > tan(3 pi/8) case, t = num/den). Above t = 0.66 the argument is
// reduced by atan(t) = pi/4 + atan((t - 1)/(t + 1)), formed as
// (num - den)/(num + den): one division for the reduction and one for the
// rational, the costliest instructions here.
template <typename T>
[[gnu::always_inline]] inline T AtanRatio(const T& num, const T& den) {
  static constexpr double kP[] = {-8.750608600031904122785E-1, -1.615753718733365076637E1,
                                  -7.500855792314704667340E1, -1.228866684490136173410E2,
                                  -6.485021904942025371773E1};
  static constexpr double kQ[] = {2.485846490142306297962E1, 1.650270098316988542046E2,
                                  4.328810604912902668951E2, 4.853903996359136964868E2,
                                  1.945506571482613964425E2};
  // inf/inf is pi/4 (the quadrant's diagonal); 0/0 is 0.
  const auto both_infinite = num == T(INFINITY);
  const auto big = num > 0.66 * den || both_infinite;
  T u = Ops<T>::Select(big, num - den, num) / Ops<T>::Select(big, num + den, den);
  u = Ops<T>::Select(den == T(0) || both_infinite, T(0), u);
  const T z = u * u;
  const T p = z * Polynomial(z, kP) / MonicPolynomial(z, kQ);
  const T w = MulAdd(u, p, u);
  return Ops<T>::Select(big, T(kPiOver4) + (w + 0.5 * kMoreBits), w);
}

// Atan2 and Log come in two forms with the same body: forced inline (a
// batch's callers take these, so that their live registers are not spilled
// around a call: every zmm register is caller-saved, and an 8-lane
// attitude is nine of them) and an ordinary function (the double path
// calls it, where the compiler's own choice was the faster).
template <typename T>
[[gnu::always_inline]] inline T Atan2Inline(const T& y, const T& x) {
  const T ax = Ops<T>::Abs(x), ay = Ops<T>::Abs(y);
  const auto swap = ay > ax;
  const T a = AtanRatio(Ops<T>::Select(swap, ax, ay), Ops<T>::Select(swap, ay, ax));
  T r = Ops<T>::Select(swap, (T(kPiOver2) - a) + kMoreBits, a);
  r = Ops<T>::Select(SignBit(x), (T(kPi) - r) + 2.0 * kMoreBits, r);
  r = Ops<T>::Select(y != y || x != x, x + y, r);  // NaN in, NaN out
  return CopySign(r, y);
}

template <typename T>
T Atan2(const T& y, const T& x) {
  return Atan2Inline(y, x);
}

template <typename T>
T Atan(const T& x) {
  return Atan2(x, T(1));
}

template <typename T>
T Asin(const T& x) {
  static constexpr double kP[] = {4.253011369004428248960E-3, -6.019598008014123785661E-1,
                                  5.444622390564711410273E0,  -1.626247967210700244449E1,
                                  1.956261983317594739197E1,  -8.198089802484824371615E0};
  static constexpr double kQ[] = {-1.474091372988853791896E1, 7.049610280856842141659E1,
                                  -1.471791292232726029859E2, 1.395105614657485689735E2,
                                  -4.918853881490881290097E1};
  static constexpr double kR[] = {2.967721961301243206100E-3, -5.634242780008963776856E-1,
                                  6.968710824104713396794E0, -2.556901049652824852289E1,
                                  2.853665548261061424989E1};
  static constexpr double kS[] = {-2.194779531642920639778E1, 1.470656354026814941758E2,
                                  -3.838770957603691357202E2, 3.424398657913078477438E2};
  const T a = Ops<T>::Abs(x);
  const auto outer = a > T(0.625);
  // Both branches' rationals share one division (selected operands divide
  // to exactly what dividing each and selecting would give).
  // |x| > 0.625: asin(a) = pi/2 - 2 asin(sqrt((1 - a)/2)), by a rational in 1 - a.
  const T zz = T(1) - a;
  // |x| <= 0.625: asin(a) = a + a z P(z)/Q(z), z = a^2.
  const T z = a * a;
  const T ratio = Ops<T>::Select(outer, zz * Polynomial(zz, kR), z * Polynomial(z, kP)) /
                  Ops<T>::Select(outer, MonicPolynomial(zz, kS), MonicPolynomial(z, kQ));
  const T s = Ops<T>::Sqrt(zz + zz);
  const T high = ((T(kPiOver4) - s) - MulAdd(s, ratio, -kMoreBits)) + kPiOver4;
  const T low = MulAdd(a, ratio, a);
  T r = Ops<T>::Select(outer, high, low);
  r = Ops<T>::Select(a > T(1), T(NAN), r);
  return CopySign(r, x);
}

template <typename T>
T Acos(const T& x) {
  // Cephes acos.c: beyond |x| = 0.5 through asin(sqrt((1 -+ x)/2)).
  const T a = Ops<T>::Abs(x);
  const auto outer = a > T(0.5);
  const T s = Asin(Ops<T>::Select(outer, Ops<T>::Sqrt(0.5 * (T(1) - a)), x));
  const T inner = ((T(kPiOver4) - s) + kMoreBits) + kPiOver4;
  const T negative = T(kPi) - 2.0 * s;
  const T positive = 2.0 * s;
  return Ops<T>::Select(outer, Ops<T>::Select(x < T(0), negative, positive), inner);
}

template <typename T>
T Exp(const T& x_in) {
  static constexpr double kP[] = {1.26177193074810590878E-4, 3.02994407707441961300E-2,
                                  9.99999999999999999910E-1};
  static constexpr double kQ[] = {3.00198505138664455042E-6, 2.52448340349684104192E-3,
                                  2.27265548208155028766E-1, 2.00000000000000000009E0};
  constexpr double kMaxLog = 7.09782712893383996843E2, kMinLog = -7.08396418532264106224E2;
  const T x = Ops<T>::Select(x_in > T(kMaxLog), T(kMaxLog),
                             Ops<T>::Select(x_in < T(kMinLog), T(kMinLog), x_in));
  // x = k ln2 + r, |r| <= ln2/2, ln2 in two parts (Cephes C1, C2).
  const T k = Ops<T>::Round(x * 1.4426950408889634073599);
  T r = NegMulAdd(k, 6.93145751953125E-1, x);
  r = NegMulAdd(k, 1.42860682030941723212E-6, r);
  const T rr = r * r;
  const T px = r * Polynomial(rr, kP);
  const T e = T(1) + 2.0 * (px / (Polynomial(rr, kQ) - px));
  // e 2^k, with 2^k split so that both factors are normal: exact scaling.
  const auto up = k > T(0);
  const T scaled =
      (e * Ops<T>::Pow2(Ops<T>::Select(up, k - 1.0, k + 1.0))) * Ops<T>::Select(up, T(2), T(0.5));
  T out = Ops<T>::Select(x_in > T(kMaxLog), T(INFINITY), scaled);
  out = Ops<T>::Select(x_in < T(kMinLog), T(0), out);
  return Ops<T>::Select(x_in != x_in, x_in, out);
}

template <typename T>
[[gnu::always_inline]] inline T LogInline(const T& x_in) {
  // fdlibm's e_log.c: x = 2^k (1 + f), sqrt(2)/2 < 1 + f < sqrt(2),
  // log(1 + f) = f - f^2/2 + s (f^2/2 + R(s^2)), s = f / (2 + f).
  constexpr double kLg1 = 6.666666666666735130e-01, kLg2 = 3.999999999940941908e-01,
                   kLg3 = 2.857142874366239149e-01, kLg4 = 2.222219843214978396e-01,
                   kLg5 = 1.818357216161805012e-01, kLg6 = 1.531383769920937332e-01,
                   kLg7 = 1.479819860511658591e-01;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kSqrtHalf = 0.70710678118654752440;
  // Subnormals are scaled into the normal range first (exactly).
  const auto tiny = x_in < T(2.2250738585072014e-308);
  const T x = Ops<T>::Select(tiny, x_in * 18014398509481984.0, x_in);  // 2^54
  const T safe = Ops<T>::Select(x > T(0) && x < T(INFINITY), x, T(1));
  T k;
  const T m = Ops<T>::Frexp(safe, &k);  // safe = m 2^k, m in [0.5, 1)
  const auto low = m < T(kSqrtHalf);
  k = Ops<T>::Select(low, k - 1.0, k) - Ops<T>::Select(tiny, T(54), T(0));
  const T f = Ops<T>::Select(low, (m + m) - 1.0, m - 1.0);  // exact
  const T hfsq = 0.5 * (f * f);
  const T s = f / (2.0 + f);
  const T z = s * s, w = z * z;
  const T t1 = w * MulAdd(w, MulAdd(w, T(kLg6), kLg4), kLg2);
  const T t2 = z * MulAdd(w, MulAdd(w, MulAdd(w, T(kLg7), kLg5), kLg3), kLg1);
  const T r = t2 + t1;
  T out = MulAdd(k, kLn2Hi, -((hfsq - MulAdd(s, hfsq + r, k * kLn2Lo)) - f));
  out = Ops<T>::Select(x_in == T(INFINITY), x_in, out);
  out = Ops<T>::Select(x_in == T(0), T(-INFINITY), out);
  out = Ops<T>::Select(x_in < T(0) || x_in != x_in, T(NAN), out);
  return out;
}

template <typename T>
T Log(const T& x) {
  return LogInline(x);
}

}  // namespace kernels

template <typename T>
inline T Sin(const T& x) {
  return kernels::Sin(x);
}
template <typename T>
inline T Cos(const T& x) {
  return kernels::Cos(x);
}
template <typename T>
inline T Tan(const T& x) {
  return kernels::Tan(x);
}
template <typename T>
inline T Atan2(const T& y, const T& x) {
  if constexpr (std::is_same_v<T, double>)
    return kernels::Atan2(y, x);
  else
    return kernels::Atan2Inline(y, x);
}
template <typename T>
inline T Asin(const T& x) {
  return kernels::Asin(x);
}
template <typename T>
inline T Acos(const T& x) {
  return kernels::Acos(x);
}
template <typename T>
inline T Exp(const T& x) {
  return kernels::Exp(x);
}
template <typename T>
inline T Log(const T& x) {
  if constexpr (std::is_same_v<T, double>)
    return kernels::Log(x);
  else
    return kernels::LogInline(x);
}

}  // namespace quadtune
