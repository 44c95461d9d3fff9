// SIMD lanes for the physics: LaneOps for xsimd batches of doubles, the lane
// widths this build supports, and packing helpers.
//
// Lane<W> is a batch of W doubles (W = 2: SSE, 4: AVX, 8: AVX-512, as the
// compiler flags allow). Plant, controllers, cost integrands and response
// trackers instantiated with Lane<W> run W simulations at once, one per
// lane, with the same operations as the double path in the same order, so
// each lane's numbers equal the scalar run's bit for bit.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>
#include <xsimd/xsimd.hpp>

#include "quadtune/core/scalar.h"

namespace quadtune {

// The xsimd architecture that holds W doubles, where the build has one.
template <int W>
struct LaneArch {};
#if XSIMD_WITH_SSE2
template <>
struct LaneArch<2> {
#if XSIMD_WITH_SSE4_2
  using type = xsimd::sse4_2;
#else
  using type = xsimd::sse2;
#endif
};
#endif
#if XSIMD_WITH_AVX
template <>
struct LaneArch<4> {
#if XSIMD_WITH_AVX2
  using type = xsimd::avx2;
#else
  using type = xsimd::avx;
#endif
};
#endif
#if XSIMD_WITH_AVX512F
template <>
struct LaneArch<8> {
#if XSIMD_WITH_AVX512BW
  using type = xsimd::avx512bw;
#elif XSIMD_WITH_AVX512DQ
  using type = xsimd::avx512dq;
#else
  using type = xsimd::avx512f;
#endif
};
#endif

template <int W>
using Lane = xsimd::batch<double, typename LaneArch<W>::type>;

template <int W, typename = void>
struct HasLaneWidth : std::false_type {};
template <int W>
struct HasLaneWidth<W, std::void_t<typename LaneArch<W>::type>> : std::true_type {};

// The widths this build supports, 1 (the scalar path) first.
inline std::vector<int> SupportedLaneWidths() {
  std::vector<int> w = {1};
  if constexpr (HasLaneWidth<2>::value) w.push_back(2);
  if constexpr (HasLaneWidth<4>::value) w.push_back(4);
  if constexpr (HasLaneWidth<8>::value) w.push_back(8);
  return w;
}
// The widest register's width (the default for tuning).
inline int NativeLaneWidth() { return SupportedLaneWidths().back(); }
inline bool IsSupportedLaneWidth(int w) {
  for (int s : SupportedLaneWidths())
    if (s == w) return true;
  return false;
}
// "Invalid lanes = W: this build supports 1, 2, 4": the one statement of
// the rule's refusal.
inline std::string LaneWidthRefusal(int w) {
  std::string supported;
  for (int s : SupportedLaneWidths())
    supported += (supported.empty() ? "" : ", ") + std::to_string(s);
  return "Invalid lanes = " + std::to_string(w) + ": this build supports " + supported;
}
// Throws std::invalid_argument (LaneWidthRefusal) unless w is supported:
// CostEvaluator::set_lanes, and commands that refuse before their work.
inline void RequireSupportedLaneWidth(int w) {
  if (!IsSupportedLaneWidth(w)) throw std::invalid_argument(LaneWidthRefusal(w));
}
// The instruction set the build targets: "avx512", "avx2", "avx", "sse2" or "generic".
inline std::string InstructionSetName() {
#if defined(__AVX512F__)
  return "avx512";
#elif defined(__AVX2__)
  return "avx2";
#elif defined(__AVX__)
  return "avx";
#elif defined(__SSE2__)
  return "sse2";
#else
  return "generic";
#endif
}

// Calls f.template operator()<W>() with W = width, for a supported width
// above 1: the one place a run-time lane count becomes a type. Throws
// std::invalid_argument for any other width.
template <class F>
decltype(auto) DispatchLaneWidth(int width, F&& f) {
  if constexpr (HasLaneWidth<2>::value)
    if (width == 2) return f.template operator()<2>();
  if constexpr (HasLaneWidth<4>::value)
    if (width == 4) return f.template operator()<4>();
  if constexpr (HasLaneWidth<8>::value)
    if (width == 8) return f.template operator()<8>();
  throw std::invalid_argument(LaneWidthRefusal(width));
}

// Lane l of a batch made from per-lane values get(l) (l < n; the lanes
// beyond n repeat lane n - 1, the padding of a partial pack).
template <typename T, class Get>
T PackFrom(int n, Get&& get) {
  constexpr int kW = kLaneWidth<T>;
  double v[kW];
  for (int l = 0; l < kW; ++l) v[l] = get(l < n ? l : n - 1);
  return PackLanes<T>(v);
}

template <class A>
struct LaneOps<xsimd::batch<double, A>> {
  using T = xsimd::batch<double, A>;
  using M = xsimd::batch_bool<double, A>;
  static constexpr int kWidth = static_cast<int>(T::size);
  static T Select(const M& m, const T& a, const T& b) { return xsimd::select(m, a, b); }
  static T Abs(const T& x) { return xsimd::abs(x); }
  static M SignBit(const T& x) {
    using I = xsimd::batch<int64_t, A>;
    return xsimd::bool_cast(xsimd::bitwise_cast<I>(x) < I(int64_t{0}));
  }
  static T Sqrt(const T& x) { return xsimd::sqrt(x); }
  // a * b + c rounded once, as std::fma in every lane. xsimd 8's fma is
  // a * b + c unfused on these architectures (its generic fallback), so the
  // instruction is named here; without it each lane calls std::fma.
  static T Fma(const T& a, const T& b, const T& c) {
#if defined(__AVX512F__)
    if constexpr (kWidth == 8) return T(_mm512_fmadd_pd(a, b, c));
#endif
#if defined(__FMA__)
    if constexpr (kWidth == 4) return T(_mm256_fmadd_pd(a, b, c));
    if constexpr (kWidth == 2) return T(_mm_fmadd_pd(a, b, c));
#endif
    alignas(A::alignment()) std::array<double, kWidth> x, y, z;
    a.store_aligned(x.data());
    b.store_aligned(y.data());
    c.store_aligned(z.data());
    for (int l = 0; l < kWidth; ++l) x[l] = std::fma(x[l], y[l], z[l]);
    return T::load_aligned(x.data());
  }
  static T Round(const T& x) { return xsimd::nearbyint(x); }
  static M IsFinite(const T& x) { return xsimd::isfinite(x); }
  static bool Any(const M& m) { return xsimd::any(m); }
  static bool All(const M& m) { return xsimd::all(m); }
  static T Frexp(const T& x, T* exponent) {
    xsimd::batch<int64_t, A> e;
    const T m = xsimd::frexp(x, e);
    *exponent = xsimd::to_float(e);
    return m;
  }
  static T Pow2(const T& k) { return xsimd::ldexp(T(1.0), xsimd::to_int(k)); }
  static double Get(const T& x, int lane) {
    alignas(A::alignment()) std::array<double, kWidth> v;
    x.store_aligned(v.data());
    return v[lane];
  }
  static bool GetMask(const M& m, int lane) { return Get(Select(m, T(1.0), T(0.0)), lane) != 0.0; }
};

}  // namespace quadtune
